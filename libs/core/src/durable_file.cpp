#include "aerie/core/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace aerie {

namespace fs = std::filesystem;

namespace {

Error failure(const fs::path& p, const std::string& what, int err) {
  return Error{p.string() + ": " + what + " (" + std::strerror(err) + ")"};
}

}  // namespace

fs::path durable_temporary(const fs::path& target) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict) on a chain of
  // operator+ here, wrongly (its bug 105651).
  std::string name(1, '.');
  name.append(target.filename().string());
  name.append(".part");
  return target.parent_path() / name;
}

bool is_durable_temporary(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.size() > 6 && n.front() == '.' && n.ends_with(".part");
}

Status sync_directory(const fs::path& dir) {
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return failure(d, "cannot open the directory to sync it", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) return failure(d, "cannot sync the directory", err);
  return {};
}

Status write_all(int fd, std::span<const uint8_t> bytes, const fs::path& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return failure(path, "write failed", n < 0 ? errno : EIO);
    done += static_cast<size_t>(n);
  }
  return {};
}

Status write_durably(const fs::path& target, std::span<const uint8_t> bytes) {
  const fs::path tmp = durable_temporary(target);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return failure(tmp, "cannot create", errno);
  if (Status s = write_all(fd, bytes, tmp); !s) {
    ::close(fd);
    ::unlink(tmp.c_str());
    return s;
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    return failure(tmp, "cannot sync", err);
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;  // kept before the clean-up can overwrite it
    ::unlink(tmp.c_str());
    return failure(target, "cannot put the file in place", err);
  }
  return sync_directory(target.parent_path());
}

}  // namespace aerie
