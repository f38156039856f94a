#include "aerie/core/params.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using aerie::params::Bounds;
using aerie::params::ConfigError;
using aerie::params::Reader;

namespace {

// Runs `f` and returns the ConfigError message it throws (fails the test otherwise).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

constexpr const char* kDoc =
    "name: pelican\n"
    "limits:\n"
    "  max_speed_mps: 5.0\n"
    "  max_tilt_deg: 20\n"
    "points:\n"
    "  - {p: [1, 2, 3]}\n"
    "  - {p: [4, 5, 6], hover_s: 2}\n";

TEST(Params, ReadsTypedValuesAndNestedSections) {
  Reader r = Reader::from_string(kDoc, "v.yaml");
  EXPECT_EQ(r.text("name"), "pelican");
  Reader lim = r.section("limits");
  EXPECT_DOUBLE_EQ(lim.number("max_speed_mps", Bounds::positive()), 5.0);
  EXPECT_DOUBLE_EQ(lim.number("max_tilt_deg"), 20.0);
  EXPECT_DOUBLE_EQ(lim.number_or("max_jerk_mps3", 7.0), 7.0);
  lim.finish();
  auto pts = r.list("points", 2);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].numbers("p", 3)[2], 6.0);
  EXPECT_DOUBLE_EQ(pts[1].number_or("hover_s", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(pts[0].number_or("hover_s", 0.0), 0.0);
  r.finish();
}

TEST(Params, UnknownKeyNamesFileLineAndKey) {
  Reader r = Reader::from_string("a: 1\nlimits:\n  speed: 2\n  sped: 3\n", "v.yaml");
  (void)r.number("a");
  Reader lim = r.section("limits");
  (void)lim.number("speed");
  EXPECT_EQ(error_of([&] { lim.finish(); }),
            "v.yaml:4: limits.sped: unknown key (expected one of: speed)");
}

TEST(Params, MissingKeyNamesFileLineAndKey) {
  Reader r = Reader::from_string("a: 1\nlimits:\n  speed: 2\n", "v.yaml");
  Reader lim = r.section("limits");
  EXPECT_EQ(error_of([&] { (void)lim.number("max_tilt_deg"); }),
            "v.yaml:3: missing required key 'limits.max_tilt_deg' in 'limits'");
}

TEST(Params, WrongTypeNamesFileLineAndKey) {
  Reader r = Reader::from_string("a: 1\nspeed: fast\nflag: maybe\nlist: [1, x]\n", "v.yaml");
  EXPECT_EQ(error_of([&] { (void)r.number("speed"); }),
            "v.yaml:2: speed: expected a number, got 'fast'");
  EXPECT_EQ(error_of([&] { (void)r.boolean("flag"); }),
            "v.yaml:3: flag: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of([&] { (void)r.numbers("list", 2); }),
            "v.yaml:4: list: expected a list of 2 numbers, got a list");
  EXPECT_EQ(error_of([&] { (void)r.integer("a", Bounds::at_least(2)); }),
            "v.yaml:1: a: expected an integer >= 2, got '1'");
  EXPECT_EQ(error_of([&] { (void)r.section("a"); }),
            "v.yaml:1: a: expected a section (a map of keys), got '1'");
}

TEST(Params, OutOfRangeNamesFileLineAndKey) {
  Reader r = Reader::from_string("x: -2\ny: 1.5\n", "v.yaml");
  EXPECT_EQ(error_of([&] { (void)r.number("x", Bounds::positive()); }),
            "v.yaml:1: x: expected a number > 0, got '-2'");
  EXPECT_EQ(error_of([&] { (void)r.number("y", Bounds::closed(0, 1)); }),
            "v.yaml:2: y: expected a number in [0, 1], got '1.5'");
}

TEST(Params, RejectsNanChoicesAndDuplicates) {
  Reader r = Reader::from_string("x: .nan\nmode: sometimes\n", "v.yaml");
  EXPECT_EQ(error_of([&] { (void)r.number("x"); }), "v.yaml:1: x: expected a number, got '.nan'");
  EXPECT_EQ(error_of([&] {
              (void)r.choice("mode", {"once", "cyclic"});
            }),
            "v.yaml:2: mode: expected one of once, cyclic, got 'sometimes'");
  EXPECT_EQ(error_of([] { (void)Reader::from_string("x: 1\nx: 2\n", "d.yaml"); }),
            "d.yaml:2: x: key appears twice");
}

TEST(Params, SyntaxErrorsAndMissingFiles) {
  EXPECT_EQ(error_of([] { (void)Reader::from_string("a: [1, 2\n", "s.yaml"); }).rfind("s.yaml:", 0),
            0u);
  EXPECT_NE(
      error_of([] { (void)Reader::from_string("a: [1, 2\n", "s.yaml"); }).find("not valid YAML"),
      std::string::npos);
  EXPECT_EQ(error_of([] { (void)Reader::from_string("- 1\n- 2\n", "l.yaml"); }),
            "l.yaml:1: expected a YAML map of keys at the top level, got a list");
  EXPECT_EQ(error_of([] { (void)Reader::from_file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open the file for reading (No such file or directory)");
}

// A path to something that is not a configuration file is refused after
// reading at most kMaxFileBytes + 1 bytes: /dev/zero had grown to 14.9 GB,
// a 50 MB scenario to 5.8 GB before its error.
TEST(Params, FilesThatAreNotConfigurationAreRefusedWithoutReadingThemWhole) {
  namespace fs = std::filesystem;
  EXPECT_EQ(error_of([] { (void)Reader::from_file("/dev/zero"); }),
            "/dev/zero: larger than 1 MiB, expected a YAML file");
  const fs::path dir = fs::temp_directory_path() / ("aerie_params_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_EQ(error_of([&] { (void)Reader::from_file(dir.string()); }),
            dir.string() + ": is a directory, expected a YAML file");
  const fs::path big = dir / "big.yaml";
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 1100; ++i) out << line;
  }
  EXPECT_EQ(error_of([&] { (void)Reader::from_file(big.string()); }),
            big.string() + ": larger than 1 MiB, expected a YAML file");
  std::ofstream(dir / "nul.yaml") << std::string("a: 1\n\0\0", 7);
  EXPECT_EQ(error_of([&] { (void)Reader::from_file((dir / "nul.yaml").string()); }),
            (dir / "nul.yaml").string() + ": holds NUL bytes, expected a YAML file");
  fs::remove_all(dir);
}

TEST(Params, OverridesReplaceValuesAndAreCheckedStrictly) {
  Reader r = Reader::from_string("seed: 1\nwind:\n  mean_kmh: 0\n", "s.yaml");
  r.apply_override("wind.mean_kmh=30");
  r.apply_override("seed=7");
  EXPECT_EQ(r.integer("seed"), 7);
  Reader wind = r.section("wind");
  EXPECT_DOUBLE_EQ(wind.number("mean_kmh"), 30.0);

  Reader bad = Reader::from_string("wind:\n  mean_kmh: 0\n", "s.yaml");
  bad.apply_override("wind.mean_kmh=-3");
  bad.apply_override("wind.gusty=1");
  Reader bw = bad.section("wind");
  EXPECT_EQ(error_of([&] { (void)bw.number("mean_kmh", Bounds::non_negative()); }),
            "--set wind.mean_kmh: expected a number >= 0, got '-3'");
  EXPECT_EQ(error_of([&] { bw.finish(); }),
            "--set wind.gusty: unknown key (expected one of: mean_kmh)");
  EXPECT_EQ(error_of([&] { bad.apply_override("wind.mean_kmh.x=1"); }),
            "--set wind.mean_kmh.x=1: 'wind.mean_kmh' is a value, not a section");
  EXPECT_EQ(error_of([&] { bad.apply_override("noequals"); }),
            "--set noequals: expected KEY=VALUE with a dotted KEY");
}

TEST(Params, LoadTurnsErrorsIntoResults) {
  auto res =
      aerie::params::load<double>("/nonexistent.yaml", [](Reader& r) { return r.number("x"); });
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.error().message,
            "/nonexistent.yaml: cannot open the file for reading (No such file or directory)");
}

}  // namespace
