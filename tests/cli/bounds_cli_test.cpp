// Every input that once made the program allocate gigabytes or loop for
// minutes, run under a memory and CPU limit: each must end at once with one
// sentence (exit 1), not be killed by the limit. The cases are those of the
// hardening issue; each is also tested where its bound is checked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "run_aerie.hpp"

using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;
namespace fs = std::filesystem;

namespace {

// 1 GB of address space (the program maps about 0.3 GB at start) and 10 s of
// CPU. AddressSanitizer reserves terabytes of address space, so the memory
// limit is left out under it; the CPU limit still holds. (GCC says so with
// __SANITIZE_ADDRESS__, clang with __has_feature.)
#if defined(__SANITIZE_ADDRESS__)
#define AERIE_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AERIE_UNDER_ASAN 1
#endif
#endif
#if defined(AERIE_UNDER_ASAN)
const std::string kLimits = "ulimit -t 10; ";
#else
const std::string kLimits = "ulimit -v 1000000; ulimit -t 10; ";
#endif

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("aerie_bounds_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  }
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Bounds, EveryCaseEndsAtOnceWithOneSentenceUnderALimit) {
  const Scratch s;
  const std::string pelican =
      replaced(slurp(source_path("config/vehicles/pelican.yaml")), "file: ../cameras/downward.yaml",
               "file: " + source_path("config/cameras/downward.yaml"));
  const std::string camera = slurp(source_path("config/cameras/downward.yaml"));
  const std::string bundle = source_path("config/bundles/flight.yaml");
  const std::string mission = source_path("config/missions/survey-2min.yaml");
  const std::string hover = s.write("hover.yaml",
                                    "name: h\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n"
                                    "  - {p: [0, 0, 5], hover_s: 1e9}\n  - {p: [5, 0, 5]}\n");
  std::string big_tag = slurp(bundle);
  big_tag = replaced(big_tag, "size: 0.48", "size: 1e6");
  struct Case {
    std::string args, expected;
  } cases[] = {
      {"mission check --vehicle " +
           s.write("zero.yaml",
                   replaced(pelican, source_path("config/cameras/downward.yaml"), "/dev/zero")) +
           " " + mission,
       "/dev/zero: larger than 1 MiB"},
      {"sim " + s.write("huge.yaml", "name: x\n" + std::string(50u << 20, '#') + "\n"),
       "larger than 1 MiB"},
      {"mission check " + hover, "hover_s: expected a number in [0, 3600], got '1e9'"},
      {"mission plan " + hover + " --out " + (s.dir / "p.csv").string(), "hover_s"},
      {"mission plan " + mission + " --rate 1e7 --out " + (s.dir / "p.csv").string(), "--rate"},
      {"pad render " + bundle + " --dpi 1200 --out " + (s.dir / "pad.png").string(), "megapixels"},
      {"pad render " + s.write("bigtag.yaml", big_tag) + " --out " + (s.dir / "t.png").string(),
       "size: expected a number in (0, 2], got '1e6'"},
      {"camera render --camera " +
           s.write("cam.yaml",
                   replaced(camera, "resolution: [752, 480]", "resolution: [20000, 20000]")) +
           " --bundle " + bundle + " --pose 0 0 3 180 0 0 --out " + (s.dir / "f.png").string(),
       "resolution: expected numbers in [8, 8192]"},
      {"mission check --vehicle " +
           s.write("imu.yaml", replaced(pelican, "rate_hz: 200", "rate_hz: 1000000")) + " " +
           mission,
       "rate_hz: expected a number in [1, 8000]"},
      {"sim --set pad.size_m=1e9", "pad.size_m: expected a number in (0, 5]"},
      {"sim --set pad.x=1e300", "pad.x: expected a number in [-10000, 10000]"},
      {"sim --duration 2600000h", "--duration"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args.substr(0, 160));
    const auto r = run_aerie(c.args, kLimits);
    EXPECT_EQ(r.exit_code, 1) << r.err.substr(0, 400);
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err.substr(0, 400);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 400);
  }
}

}  // namespace
