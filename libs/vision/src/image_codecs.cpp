// PNG and JPEG decoding to 8-bit gray through libpng and libjpeg directly,
// with their error and warning handlers ours: the libraries' default
// handlers write to stderr ("libpng error: PNG input buffer is incomplete",
// "Corrupt JPEG data: ..."), which would put a second, foreign line beside
// the one sentence a bad image gets, and libjpeg would hand back a truncated
// file's image padded with grey as if it were whole.
//
// The conversions are those of OpenCV's imdecode with IMREAD_GRAYSCALE, which
// the images were read with before: for PNG, 16-bit samples to their high
// byte, alpha dropped, palettes and low bit depths expanded, colour to gray
// with weights 0.299/0.587/0.114; for JPEG, libjpeg's own gray output.
//
// libpng and libjpeg report a fatal error by longjmp. No object with a
// destructor is created between a setjmp and the calls that may jump to it.

#include "image_codecs.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>

extern "C" {
#include <jpeglib.h>
#include <png.h>
}

namespace aerie::vision::detail {
namespace {

// ---- PNG (libpng 1.6) ----

struct PngSource {
  const uint8_t* data;
  size_t left;
  char message[160];
};

extern "C" void png_on_error(png_structp png, png_const_charp msg) {
  auto* src = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(src->message, sizeof(src->message), "%s", msg);
  png_longjmp(png, 1);
}

// Warnings (a benign ancillary chunk, an unknown profile) are recovered from
// by libpng itself; they are not the caller's business.
extern "C" void png_on_warning(png_structp, png_const_charp) {}

extern "C" void png_read_memory(png_structp png, png_bytep out, size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->left) png_error(png, "the file ends before its data does");
  std::memcpy(out, src->data, n);
  src->data += n;
  src->left -= n;
}

// Sets the transformations to 8-bit gray; OpenCV's order (grfmt_png.cpp).
void png_to_gray(png_structp png, png_infop info) {
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((color & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color & PNG_COLOR_MASK_COLOR) png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
}

// ---- JPEG (libjpeg-turbo's libjpeg 6b API) ----

struct JpegErrors {
  jpeg_error_mgr mgr;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  bool corrupt;  // a warning: libjpeg goes on, with made-up data
};

extern "C" void jpeg_on_error(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

// level -1 is a warning about the data (libjpeg's jerror.h: corrupt or
// truncated input); higher levels are trace messages.
extern "C" void jpeg_on_message(j_common_ptr c, int level) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  if (level < 0 && !e->corrupt) {
    (*c->err->format_message)(c, e->message);
    e->corrupt = true;
  }
}

}  // namespace

std::optional<std::string> decode_png_gray(std::span<const uint8_t> bytes, cv::Mat& gray) {
  PngSource src{bytes.data(), bytes.size(), {}};
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, png_on_error, png_on_warning);
  if (png == nullptr) return "libpng could not start";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "libpng could not start";
  }
  // The caller has sized `gray` from the header; rows point into it.
  std::vector<png_bytep> rows(static_cast<size_t>(gray.rows));
  for (int r = 0; r < gray.rows; ++r) rows[static_cast<size_t>(r)] = gray.ptr<uint8_t>(r);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return std::string(src.message);
  }
  png_set_read_fn(png, &src, png_read_memory);
  // Ancillary chunks are allocated at the length the file gives: capped, as
  // in payload/src/png16.cpp (a 1.8 GB iTXt chunk was found by fuzzing there).
  png_set_chunk_malloc_max(png, size_t{1} << 20);
  png_set_chunk_cache_max(png, 64);
  png_read_info(png, info);
  if (static_cast<int>(png_get_image_width(png, info)) != gray.cols ||
      static_cast<int>(png_get_image_height(png, info)) != gray.rows) {
    png_error(png, "the header's size changed between two reads");
  }
  png_to_gray(png, info);
  if (png_get_channels(png, info) != 1 || png_get_rowbytes(png, info) != size_t(gray.cols)) {
    png_error(png, "the image does not reduce to one 8-bit channel");
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return std::nullopt;
}

std::optional<std::string> decode_jpeg_gray(std::span<const uint8_t> bytes, cv::Mat& gray) {
  jpeg_decompress_struct jpeg{};
  JpegErrors errors{};
  jpeg.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = jpeg_on_error;
  errors.mgr.emit_message = jpeg_on_message;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&jpeg);
    return std::string(errors.message);
  }
  jpeg_create_decompress(&jpeg);
  jpeg_mem_src(&jpeg, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&jpeg, TRUE);
  jpeg.out_color_space = JCS_GRAYSCALE;
  jpeg_start_decompress(&jpeg);
  if (static_cast<int>(jpeg.output_width) != gray.cols ||
      static_cast<int>(jpeg.output_height) != gray.rows || jpeg.output_components != 1) {
    std::snprintf(errors.message, sizeof(errors.message), "the frame header disagrees with %dx%d",
                  gray.cols, gray.rows);
    jpeg_destroy_decompress(&jpeg);
    return std::string(errors.message);
  }
  while (jpeg.output_scanline < jpeg.output_height && !errors.corrupt) {
    JSAMPROW row = gray.ptr<uint8_t>(static_cast<int>(jpeg.output_scanline));
    jpeg_read_scanlines(&jpeg, &row, 1);
  }
  if (!errors.corrupt) jpeg_finish_decompress(&jpeg);
  jpeg_destroy_decompress(&jpeg);
  if (errors.corrupt) return std::string(errors.message);
  return std::nullopt;
}

}  // namespace aerie::vision::detail
