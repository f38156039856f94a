#include "scratch.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace aerie::fuzz {
namespace fs = std::filesystem;

namespace {

struct Scratch {
  std::string dir;
  Scratch() {
    dir = (fs::temp_directory_path() / ("aerie-fuzz-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir);
    for (const char* folder : {"vehicles", "missions", "bundles", "cameras", "scenarios"}) {
      const fs::path mirror = fs::path(dir) / folder;
      fs::create_directories(mirror);
      for (const auto& entry : fs::directory_iterator(config_file(folder))) {
        fs::create_symlink(entry.path(), mirror / entry.path().filename());
      }
    }
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

const std::string& scratch_dir() {
  static const Scratch scratch;
  return scratch.dir;
}

std::string write_input(const std::string& folder, const std::string& name, const uint8_t* data,
                        size_t size) {
  const fs::path dir = fs::path(scratch_dir()) / folder;
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

std::string config_file(const std::string& relative) {
  return std::string(AERIE_SOURCE_DIR) + "/config/" + relative;
}

}  // namespace aerie::fuzz
