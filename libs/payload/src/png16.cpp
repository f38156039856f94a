// libpng reports fatal errors by longjmp: every object whose destructor
// matters lives outside the setjmp frames below (the rows, the output
// buffer), and the handlers only copy the message.
#include "aerie/payload/png16.hpp"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

extern "C" {
#include <png.h>
#include <zlib.h>
}

namespace aerie::payload {
namespace {

struct Io {
  std::vector<uint8_t>* out = nullptr;  // writing
  const uint8_t* in = nullptr;          // reading
  size_t left = 0;
  char message[160] = {};
};

extern "C" void on_png_error(png_structp png, png_const_charp msg) {
  auto* io = static_cast<Io*>(png_get_error_ptr(png));
  std::snprintf(io->message, sizeof io->message, "%s", msg);
  png_longjmp(png, 1);
}
extern "C" void on_png_warning(png_structp, png_const_charp) {}

extern "C" void write_to_vector(png_structp png, png_bytep data, size_t n) {
  auto* io = static_cast<Io*>(png_get_io_ptr(png));
  io->out->insert(io->out->end(), data, data + n);
}
extern "C" void flush_nothing(png_structp) {}

extern "C" void read_from_memory(png_structp png, png_bytep data, size_t n) {
  auto* io = static_cast<Io*>(png_get_io_ptr(png));
  if (n > io->left) png_error(png, "the data ends before the image does");
  std::memcpy(data, io->in, n);
  io->in += n;
  io->left -= n;
}

}  // namespace

namespace {

// Encodes rows of `depth`-bit gray samples (8 or 16, host order).
Result<std::vector<uint8_t>> encode_gray(const uint8_t* px, int width, int height, int depth,
                                         const std::string& meta, int level) {
  std::vector<uint8_t> out;
  out.reserve(static_cast<size_t>(width) * height * (depth / 8) / 2);
  const size_t row_bytes = static_cast<size_t>(width) * (depth / 8);
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int r = 0; r < height; ++r) {
    // libpng takes non-const rows but only reads them when writing.
    rows[static_cast<size_t>(r)] = const_cast<png_bytep>(px + static_cast<size_t>(r) * row_bytes);
  }
  Io io;
  io.out = &out;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, on_png_error, on_png_warning);
  if (png == nullptr) return Error{"libpng could not start"};
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Error{std::string("PNG encoding failed (") + io.message + ")"};
  }
  png_set_write_fn(png, &io, write_to_vector, flush_nothing);
  png_set_compression_level(png, level);
  // After the Up filter a thermal scene's residuals are small numbers:
  // Huffman coding alone takes most of what deflate's matching would, at a
  // fraction of its time (measured: docs/performance.md).
  if (level <= 1) png_set_compression_strategy(png, Z_HUFFMAN_ONLY);
  // Neighbouring pixels of a thermal scene differ little: the Up filter
  // alone compresses nearly as well as libpng's adaptive choice, faster.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), depth,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_text text{};
  if (!meta.empty()) {
    text.compression = PNG_ITXT_COMPRESSION_NONE;
    text.key = const_cast<char*>(kMetadataKeyword);
    text.text = const_cast<char*>(meta.c_str());
    text.itxt_length = meta.size();
    png_set_text(png, info, &text, 1);
  }
  png_write_info(png, info);
  if (depth == 16) png_set_swap(png);  // PNG's samples are big-endian; ours are the host's
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

// True when every chunk's length (PNG §5.3: 4 bytes big-endian, then the
// type, the data and a CRC) fits in the bytes there are: libpng allocates a
// chunk at the length the file claims, so a 1.8 GB claim in a 367-byte
// file (fuzz/regressions/capture_png/) must not reach it.
bool chunks_fit(const std::vector<uint8_t>& b) {
  size_t at = 8;
  while (at + 12 <= b.size()) {
    const uint64_t len = (uint64_t{b[at]} << 24) | (uint64_t{b[at + 1]} << 16) |
                         (uint64_t{b[at + 2]} << 8) | uint64_t{b[at + 3]};
    if (len > b.size() - at - 12) return false;
    const bool end = std::memcmp(&b[at + 4], "IEND", 4) == 0;
    at += 12 + static_cast<size_t>(len);
    if (end) return true;
  }
  return at == b.size();
}

}  // namespace

Result<std::vector<uint8_t>> encode_png16(const Gray16& image, int level) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.px.size() != static_cast<size_t>(image.width_px) * image.height_px)
    return Error{"a 16-bit image must have as many pixels as its width times its height"};
  return encode_gray(reinterpret_cast<const uint8_t*>(image.px.data()), image.width_px,
                     image.height_px, 16, image.text, level);
}

Result<std::vector<uint8_t>> encode_png8(const std::vector<uint8_t>& px, int width, int height) {
  if (width <= 0 || height <= 0 || px.size() != static_cast<size_t>(width) * height)
    return Error{"an 8-bit image must have as many pixels as its width times its height"};
  return encode_gray(px.data(), width, height, 8, "", 6);
}

Result<std::vector<uint8_t>> thumbnail_png(const Gray16& image, int factor) {
  const int w = image.width_px / factor, h = image.height_px / factor;
  if (w <= 0 || h <= 0) return Error{"the image is smaller than its thumbnail's step"};
  // Stretched between the image's 1st and 99th percentiles ("brighter
  // pixels show higher temperatures", as in the paper's figure).
  std::vector<uint16_t> sorted = image.px;
  const size_t lo_i = sorted.size() / 100, hi_i = sorted.size() - 1 - sorted.size() / 100;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(lo_i), sorted.end());
  const double lo = sorted[lo_i];
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(hi_i), sorted.end());
  const double hi = std::max(static_cast<double>(sorted[hi_i]), lo + 1.0);
  std::vector<uint8_t> px(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double sum = 0.0;
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx)
          sum += image.px[static_cast<size_t>(y * factor + dy) * image.width_px + x * factor + dx];
      const double v = (sum / (factor * factor) - lo) / (hi - lo) * 255.0;
      px[static_cast<size_t>(y) * w + x] =
          static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    }
  }
  return encode_png8(px, w, h);
}

Result<Gray16> decode_png16(const std::vector<uint8_t>& bytes, const std::string& what,
                            int64_t max_pixels) {
  Gray16 img;
  std::vector<png_bytep> rows;
  Io io;
  io.in = bytes.data();
  io.left = bytes.size();
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    return Error{what + ": not a PNG file"};
  if (!chunks_fit(bytes)) return Error{what + ": a chunk claims more bytes than the file holds"};
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &io, on_png_error, on_png_warning);
  if (png == nullptr) return Error{"libpng could not start"};
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error{what + ": " + io.message};
  }
  png_set_read_fn(png, &io, read_from_memory);
  // Caps on top of chunks_fit: a capture's metadata is a few hundred bytes.
  png_set_chunk_malloc_max(png, size_t{1} << 20);
  png_set_chunk_cache_max(png, 64);
  png_set_user_limits(png, 16384, 16384);
  png_read_info(png, info);
  const auto w = static_cast<int64_t>(png_get_image_width(png, info));
  const auto h = static_cast<int64_t>(png_get_image_height(png, info));
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY ||
      png_get_interlace_type(png, info) != PNG_INTERLACE_NONE)
    png_error(png, "expected a 16-bit grayscale image, not interlaced");
  if (w * h > max_pixels) png_error(png, "the image is larger than a capture can be");
  img.width_px = static_cast<int>(w);
  img.height_px = static_cast<int>(h);
  img.px.resize(static_cast<size_t>(w * h));
  rows.resize(static_cast<size_t>(h));
  for (int64_t r = 0; r < h; ++r)
    rows[static_cast<size_t>(r)] = reinterpret_cast<png_bytep>(img.px.data() + r * w);
  png_set_swap(png);
  png_read_image(png, rows.data());
  png_read_end(png, info);
  png_textp texts = nullptr;
  int count = 0;
  png_get_text(png, info, &texts, &count);
  for (int i = 0; i < count; ++i) {
    if (std::strcmp(texts[i].key, kMetadataKeyword) == 0)
      img.text.assign(texts[i].text, texts[i].compression == PNG_ITXT_COMPRESSION_NONE
                                         ? texts[i].itxt_length
                                         : texts[i].text_length);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace aerie::payload
