#pragma once
/// Camera images read from files (`aerie detect`, `aerie calibrate-bundle`):
/// PNG or JPEG, of exactly the camera's resolution, decoded to 8-bit gray.
///
/// An image file is input from outside, so its header is checked before any
/// pixel is decoded: a PNG whose IHDR claims 60000 x 60000 would otherwise
/// make the decoder allocate gigabytes. Every failure becomes one sentence
/// naming the file, and nothing else reaches stderr: libpng and libjpeg are
/// called with error handlers of our own (src/image_codecs.cpp). A JPEG that
/// libjpeg can only finish with made-up data (truncated, corrupt) is refused.

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>

#include "aerie/core/result.hpp"

namespace aerie::vision {

enum class ImageFormat { kPng, kJpeg };

/// Width and height as an image's header states them.
struct ImageHeader {
  ImageFormat format = ImageFormat::kPng;
  int width = 0;
  int height = 0;
};

/// The largest image file read (a 752 x 480 PNG is about 0.3 MB).
inline constexpr size_t kMaxImageFileBytes = size_t{64} << 20;

/// Reads the dimensions from a PNG's IHDR chunk (PNG spec §11.2.2) or a
/// JPEG's first start-of-frame marker (ITU-T T.81 §B.2.2); `name` is used in
/// the message when the bytes are neither.
[[nodiscard]] Result<ImageHeader> read_image_header(std::span<const uint8_t> bytes,
                                                    const std::string& name);

/// Decodes `bytes` to a CV_8UC1 image of `width` x `height` pixels, or says
/// why not (wrong format or size, corrupt data).
[[nodiscard]] Result<cv::Mat> decode_gray_image(std::span<const uint8_t> bytes,
                                                const std::string& name, int width, int height);

/// Reads and decodes the file `path` (at most kMaxImageFileBytes).
[[nodiscard]] Result<cv::Mat> read_gray_image(const std::string& path, int width, int height);

}  // namespace aerie::vision
