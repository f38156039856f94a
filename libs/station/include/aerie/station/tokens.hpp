#pragma once
/// The station's two bearer tokens (RFC 6750), one for the vehicle and one
/// for the operator: 32 random bytes from OpenSSL's RAND_bytes, as 64
/// hexadecimal digits, created at the station's first start in
/// DATA/tokens/{vehicle,operator}.token with mode 0600 and compared in
/// constant time (CRYPTO_memcmp).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "aerie/core/result.hpp"
#include "aerie/station/api.hpp"

namespace aerie::station {

class Tokens {
 public:
  /// Reads the tokens under `data_dir`, creating the ones that are missing.
  /// A token file readable by others than its owner is refused.
  [[nodiscard]] static Result<Tokens> load_or_create(const std::filesystem::path& data_dir);
  /// Reads one token file (what `aerie station` commands are given).
  [[nodiscard]] static Result<std::string> read_file(const std::filesystem::path& path);

  /// The role the bearer token `presented` belongs to, if any.
  [[nodiscard]] std::optional<Role> role_of(std::string_view presented) const;
  [[nodiscard]] const std::string& vehicle() const { return vehicle_; }
  [[nodiscard]] const std::string& operator_token() const { return operator_; }

 private:
  std::string vehicle_, operator_;
};

}  // namespace aerie::station
