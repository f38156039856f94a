#include "aerie/station/tokens.hpp"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "aerie/payload/sha256.hpp"

namespace aerie::station {

namespace fs = std::filesystem;

namespace {

Result<std::string> create_token(const fs::path& path) {
  unsigned char raw[32];
  if (RAND_bytes(raw, sizeof raw) != 1) return Error{"OpenSSL could not draw a random token"};
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string token(64, '0');
  for (size_t i = 0; i < sizeof raw; ++i) {
    token[2 * i] = kDigits[raw[i] >> 4];
    token[2 * i + 1] = kDigits[raw[i] & 15];
  }
  // O_EXCL: never overwrite a token another process has just made.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    return Error{path.string() + ": cannot create the token (" + std::strerror(errno) + ")"};
  const std::string line = token + "\n";
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size()) &&
                  ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) return Error{path.string() + ": cannot write the token"};
  return token;
}

}  // namespace

Result<std::string> Tokens::read_file(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return Error{path.string() + ": cannot read the token (" + std::strerror(errno) + ")"};
  if (!S_ISREG(st.st_mode) || st.st_size > 128)
    return Error{path.string() + ": not a token file (expected 64 hexadecimal digits)"};
  if ((st.st_mode & 077) != 0)
    return Error{path.string() + ": the token file can be read by others; chmod 600 it"};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return Error{path.string() + ": cannot read the token (" + std::strerror(errno) + ")"};
  char buf[129] = {};
  const ssize_t n = ::read(fd, buf, 128);
  ::close(fd);
  std::string token(buf, n > 0 ? static_cast<size_t>(n) : 0);
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r')) token.pop_back();
  if (!payload::is_sha256_hex(token))
    return Error{path.string() + ": not a token file (expected 64 hexadecimal digits)"};
  return token;
}

Result<Tokens> Tokens::load_or_create(const fs::path& data_dir) {
  const fs::path dir = data_dir / "tokens";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create it (" + ec.message() + ")"};
  fs::permissions(dir, fs::perms::owner_all, ec);
  Tokens t;
  for (auto [name, out] :
       {std::pair{"vehicle.token", &t.vehicle_}, std::pair{"operator.token", &t.operator_}}) {
    const fs::path p = dir / name;
    auto token = fs::exists(p) ? read_file(p) : create_token(p);
    if (!token) return token.error();
    *out = std::move(token).value();
  }
  return t;
}

std::optional<Role> Tokens::role_of(std::string_view presented) const {
  auto same = [&](const std::string& mine) {
    return presented.size() == mine.size() &&
           CRYPTO_memcmp(presented.data(), mine.data(), mine.size()) == 0;
  };
  // Both compared, whichever matches, so the time says nothing either.
  const bool v = same(vehicle_), o = same(operator_);
  if (v) return Role::kVehicle;
  if (o) return Role::kOperator;
  return std::nullopt;
}

}  // namespace aerie::station
