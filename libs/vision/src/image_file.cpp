#include "aerie/vision/image_file.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "image_codecs.hpp"

namespace aerie::vision {
namespace {

uint32_t big_endian(std::span<const uint8_t> b, size_t at, size_t n) {
  uint32_t v = 0;
  for (size_t i = 0; i < n; ++i) v = (v << 8) | b[at + i];
  return v;
}

constexpr std::array<uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

Result<ImageHeader> png_header(std::span<const uint8_t> b, const std::string& name) {
  // Signature, then the IHDR chunk: length (4), type (4), width (4), height (4).
  if (b.size() < 24 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) {
    return Error{name + ": a PNG file without its IHDR header chunk"};
  }
  const uint32_t w = big_endian(b, 16, 4), h = big_endian(b, 20, 4);
  // PNG limits each dimension to 2^31 - 1; anything near that is rejected later.
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu) {
    return Error{name + ": the PNG header gives an invalid size " + std::to_string(w) + "x" +
                 std::to_string(h)};
  }
  return ImageHeader{ImageFormat::kPng, static_cast<int>(w), static_cast<int>(h)};
}

bool is_start_of_frame(uint8_t marker) {
  // SOF0-SOF15 except DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
}

Result<ImageHeader> jpeg_header(std::span<const uint8_t> b, const std::string& name) {
  // Walk the marker segments after SOI: FF xx, then a 2-byte length that
  // counts itself, until a start-of-frame: precision (1), height (2), width (2).
  size_t at = 2;
  while (at + 4 <= b.size()) {
    if (b[at] != 0xff) break;
    const uint8_t marker = b[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    const size_t length = big_endian(b, at + 2, 2);
    if (length < 2) break;
    if (is_start_of_frame(marker)) {
      if (at + 9 > b.size()) break;
      const int h = static_cast<int>(big_endian(b, at + 5, 2));
      const int w = static_cast<int>(big_endian(b, at + 7, 2));
      if (w == 0 || h == 0) {
        return Error{name + ": the JPEG header gives an invalid size " + std::to_string(w) + "x" +
                     std::to_string(h)};
      }
      return ImageHeader{ImageFormat::kJpeg, w, h};
    }
    if (marker == 0xda || marker == 0xd9) break;  // scan data or end before any frame
    at += 2 + length;
  }
  return Error{name + ": a JPEG file without a readable start-of-frame header"};
}

}  // namespace

Result<ImageHeader> read_image_header(std::span<const uint8_t> bytes, const std::string& name) {
  if (bytes.size() >= kPngSignature.size() &&
      std::memcmp(bytes.data(), kPngSignature.data(), kPngSignature.size()) == 0) {
    return png_header(bytes, name);
  }
  if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) {
    return jpeg_header(bytes, name);
  }
  return Error{name + ": not a PNG or JPEG image"};
}

Result<cv::Mat> decode_gray_image(std::span<const uint8_t> bytes, const std::string& name,
                                  int width, int height) {
  auto header = read_image_header(bytes, name);
  if (!header) return header.error();
  if (header->width != width || header->height != height) {
    return Error{name + ": image is " + std::to_string(header->width) + "x" +
                 std::to_string(header->height) + ", the camera's resolution is " +
                 std::to_string(width) + "x" + std::to_string(height)};
  }
  cv::Mat gray(height, width, CV_8UC1);
  const auto failure = header->format == ImageFormat::kPng ? detail::decode_png_gray(bytes, gray)
                                                           : detail::decode_jpeg_gray(bytes, gray);
  if (failure) return Error{name + ": the image data cannot be decoded (" + *failure + ")"};
  return gray;
}

Result<cv::Mat> read_gray_image(const std::string& path, int width, int height) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path + ": is a directory, not an image"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the image (" + std::strerror(errno) + ")"};
  std::vector<uint8_t> bytes;
  std::array<char, 65536> chunk{};
  while (in) {
    in.read(chunk.data(), chunk.size());
    const auto n = static_cast<size_t>(in.gcount());
    if (bytes.size() + n > kMaxImageFileBytes) {
      return Error{path + ": larger than " + std::to_string(kMaxImageFileBytes >> 20) +
                   " MiB, too large for a camera image"};
    }
    bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return decode_gray_image(bytes, path, width, height);
}

}  // namespace aerie::vision
