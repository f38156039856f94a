// The fault matrix on every seed of config/fault-matrix.yaml (labelled long:
// about 1300 runs). The default suite's fault_matrix_test flies the first.

#include <gtest/gtest.h>

#include "fault_matrix_check.hpp"

namespace {

namespace rt = aerie::runtime;
namespace t = aerie::testing;

const rt::FaultMatrix& matrix() {
  return t::fault_matrix();
}

class FaultMatrixAllSeeds : public ::testing::TestWithParam<size_t> {};

// One test per row: all phases, all seeds.
TEST_P(FaultMatrixAllSeeds, EveryPhaseAndSeedEndsInTheExpectedSafeOutcome) {
  const rt::FaultMatrix& m = matrix();
  const rt::FaultMatrixRow& row = m.rows[GetParam()];
  for (size_t p = 0; p < rt::kMatrixPhases.size(); ++p) {
    for (uint64_t seed : m.seeds) t::check_cell(row, p, seed);
  }
}

std::vector<size_t> rows() {
  std::vector<size_t> r(matrix().rows.size());
  for (size_t i = 0; i < r.size(); ++i) r[i] = i;
  return r;
}

INSTANTIATE_TEST_SUITE_P(Rows, FaultMatrixAllSeeds, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<size_t>& i) {
                           return matrix().rows[i.param].name;
                         });

}  // namespace
