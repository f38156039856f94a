#include "aerie/campaign/local_backend.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

class LocalBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aerie_local_backend_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Job sh(const std::string& script, const std::string& name) const {
    return Job{{"-c", script}, dir_ / (name + ".out"), dir_ / (name + ".err")};
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path dir_;
};

TEST_F(LocalBackendTest, EveryJobRunsOnceWithItsOutputAndExitStatus) {
  const std::vector<Job> jobs{sh("echo one; echo bad >&2; exit 2", "a"), sh("echo two", "b"),
                              sh("kill -9 $$", "c")};
  std::vector<JobEnd> ends;
  const LocalBackend backend("/bin/sh", 2);
  ASSERT_TRUE(backend.run(
      jobs, [&](const JobEnd& e) { ends.push_back(e); }, [] { return false; }));
  ASSERT_EQ(ends.size(), 3u);
  std::vector<int> exit_of(3, -1);
  for (const auto& e : ends) exit_of[e.index] = e.exit_code;
  EXPECT_EQ(exit_of, (std::vector<int>{2, 0, 128 + 9}));
  EXPECT_EQ(read(dir_ / "a.out"), "one\n");
  EXPECT_EQ(read(dir_ / "a.err"), "bad\n");
  EXPECT_EQ(read(dir_ / "b.out"), "two\n");
}

TEST_F(LocalBackendTest, NoMoreThanTheJobsGivenRunAtOnce) {
  // Each job counts itself in while it runs; the most seen at once is kept.
  std::vector<Job> jobs;
  const std::string count = (dir_ / "count").string();
  const std::string script =
      R"(mkdir "$1.$2"; ls -d "$1".* | wc -l > "$1-seen.$2"; sleep 0.3; rmdir "$1.$2")";
  for (int i = 0; i < 6; ++i) {
    const std::string n = std::to_string(i);
    jobs.push_back(
        Job{{"-c", script, "sh", count, n}, dir_ / ("j" + n + ".out"), dir_ / ("j" + n + ".err")});
  }
  const LocalBackend backend("/bin/sh", 2);
  int ended = 0;
  ASSERT_TRUE(backend.run(
      jobs, [&](const JobEnd&) { ++ended; }, [] { return false; }));
  EXPECT_EQ(ended, 6);
  for (int i = 0; i < 6; ++i) {
    const std::string seen = read(fs::path(count + "-seen." + std::to_string(i)));
    EXPECT_LE(std::stoi(seen), 2) << i;
  }
}

TEST_F(LocalBackendTest, AStopEndsTheRunningJobsAndStartsNoMore) {
  const std::vector<Job> jobs{sh("trap 'kill $!; exit 143' TERM; sleep 30 & wait", "a"),
                              sh("echo never", "b")};
  const auto start = std::chrono::steady_clock::now();
  std::vector<JobEnd> ends;
  const LocalBackend backend("/bin/sh", 1);
  ASSERT_TRUE(backend.run(
      jobs, [&](const JobEnd& e) { ends.push_back(e); },
      [&] { return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300); }));
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0].index, 0u);
  EXPECT_EQ(ends[0].exit_code, 143);
  EXPECT_FALSE(fs::exists(dir_ / "b.out"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

}  // namespace
}  // namespace aerie::campaign
