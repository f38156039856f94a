// The fault matrix (config/fault-matrix.yaml, docs/reliability.md) flown in
// full SITL, cell by cell: each fault kind at each phase of flight must end
// in its expected safe outcome, never in a crash or a fly-away. The default
// suite flies each cell on the matrix's first seed; the long test on all.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fault_matrix_check.hpp"

namespace {

namespace rt = aerie::runtime;
namespace t = aerie::testing;

const rt::FaultMatrix& matrix() {
  return t::fault_matrix();
}

struct Cell {
  size_t row;
  size_t phase;
};

// How gtest names a cell in its output (and ctest in its list).
void PrintTo(const Cell& c, std::ostream* os) {
  *os << matrix().rows[c.row].name << " at " << aerie::sim::to_string(rt::kMatrixPhases[c.phase]);
}

std::vector<Cell> cells() {
  std::vector<Cell> out;
  for (size_t r = 0; r < matrix().rows.size(); ++r) {
    for (size_t p = 0; p < rt::kMatrixPhases.size(); ++p) out.push_back({r, p});
  }
  return out;
}

std::string cell_name(const ::testing::TestParamInfo<Cell>& info) {
  return matrix().rows[info.param.row].name + "_" +
         std::string(aerie::sim::to_string(rt::kMatrixPhases[info.param.phase]));
}

class FaultMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(FaultMatrix, TheFirstSeedEndsInTheExpectedSafeOutcome) {
  t::check_cell(matrix().rows[GetParam().row], GetParam().phase, matrix().seeds.front());
}

INSTANTIATE_TEST_SUITE_P(Cells, FaultMatrix, ::testing::ValuesIn(cells()), cell_name);

// docs/reliability.md carries the matrix's table between its markers.
TEST(FaultMatrixDocs, TheTableIsTheMatrixFile) {
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/docs/reliability.md");
  ASSERT_TRUE(in) << "docs/reliability.md not found";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto a = doc.find("<!-- fault-matrix:begin -->\n");
  const auto b = doc.find("<!-- fault-matrix:end -->");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const size_t from = a + std::string("<!-- fault-matrix:begin -->\n").size();
  EXPECT_EQ(doc.substr(from, b - from), rt::fault_matrix_table(matrix()));
}

}  // namespace
