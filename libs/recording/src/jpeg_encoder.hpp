#pragma once
// 8-bit gray images to baseline JPEG through libjpeg (internal).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerie/msgs/camera_frame.hpp"

namespace aerie::recording::detail {

/// The JPEG of `image` at `quality` (1-100) into `out`; what libjpeg
/// reported when it could not.
[[nodiscard]] std::optional<std::string> encode_jpeg(const msgs::GrayImage& image, int quality,
                                                     std::vector<uint8_t>& out);

}  // namespace aerie::recording::detail
