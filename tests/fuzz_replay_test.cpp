// Replays the fuzz corpora and the regression inputs (every crash, hang or
// sanitizer report fuzzing found) through the fuzz targets: in the default
// suite they must return, and under scripts/test.sh --sanitize they must do
// so without a report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzReplay : public ::testing::TestWithParam<aerie::fuzz::NamedTarget> {};

TEST_P(FuzzReplay, EveryCorpusAndRegressionInputReturns) {
  const auto& t = GetParam();
  int replayed = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(AERIE_SOURCE_DIR) / "fuzz" / kind / std::string(t.name);
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      SCOPED_TRACE(entry.path().string());
      const auto bytes = read_bytes(entry.path());
      t.run(bytes.data(), bytes.size());
      ++replayed;
    }
  }
  // Every target has a seed corpus in the repository.
  EXPECT_GT(replayed, 0) << "no inputs under fuzz/corpus/" << t.name;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(aerie::fuzz::targets()),
                         [](const ::testing::TestParamInfo<aerie::fuzz::NamedTarget>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
