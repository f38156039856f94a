#pragma once
// The image decoders of image_file.cpp (internal): bytes of a PNG or a JPEG
// into `gray`, which the caller has allocated as CV_8UC1 at the size the
// file's header gives. nullopt on success, else what the library reported.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>

namespace aerie::vision::detail {

[[nodiscard]] std::optional<std::string> decode_png_gray(std::span<const uint8_t> bytes,
                                                         cv::Mat& gray);
[[nodiscard]] std::optional<std::string> decode_jpeg_gray(std::span<const uint8_t> bytes,
                                                          cv::Mat& gray);

}  // namespace aerie::vision::detail
