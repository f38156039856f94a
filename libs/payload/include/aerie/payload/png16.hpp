#pragma once
/// 16-bit grayscale PNG files for the thermal captures (PNG, ISO/IEC 15948:2004;
/// written and read with libpng 1.6), with the capture's metadata in an iTXt
/// chunk so that a file alone says what it is, and a store that lost its
/// index can rebuild it from its files.

#include <cstdint>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"

namespace aerie::payload {

struct Gray16 {
  int width_px = 0, height_px = 0;
  std::vector<uint16_t> px;  ///< row-major
  std::string text;          ///< the metadata chunk (empty: none)
};

/// The iTXt keyword the metadata is stored under.
inline constexpr const char* kMetadataKeyword = "aerie.capture";

/// Encodes `image` (zlib `level` 0-9; 1 is fast and, on thermal scenes,
/// within a few per cent of 9).
[[nodiscard]] Result<std::vector<uint8_t>> encode_png16(const Gray16& image, int level = 1);

/// Encodes 8-bit gray pixels (a thumbnail for a browser).
[[nodiscard]] Result<std::vector<uint8_t>> encode_png8(const std::vector<uint8_t>& px, int width,
                                                       int height);
/// An 8-bit thumbnail of a capture, `factor` times smaller each way, its
/// contrast stretched between the image's 1st and 99th percentiles.
[[nodiscard]] Result<std::vector<uint8_t>> thumbnail_png(const Gray16& image, int factor);

/// Decodes a 16-bit grayscale PNG of at most `max_pixels`; `what` names the
/// data in messages.
[[nodiscard]] Result<Gray16> decode_png16(const std::vector<uint8_t>& bytes,
                                          const std::string& what,
                                          int64_t max_pixels = int64_t{1} << 22);

}  // namespace aerie::payload
