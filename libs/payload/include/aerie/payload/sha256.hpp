#pragma once
/// SHA-256 (FIPS 180-4) through OpenSSL's libcrypto EVP interface: the
/// checksum a capture carries from the camera to the station.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace aerie::payload {

/// An incremental digest; `hex()` ends it.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void add(const void* data, size_t n);
  /// The digest as 64 lower-case hexadecimal digits.
  [[nodiscard]] std::string hex();

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

[[nodiscard]] std::string sha256_hex(const void* data, size_t n);
[[nodiscard]] inline std::string sha256_hex(std::string_view s) {
  return sha256_hex(s.data(), s.size());
}
/// True for 64 lower-case hexadecimal digits.
[[nodiscard]] bool is_sha256_hex(std::string_view s);

}  // namespace aerie::payload
