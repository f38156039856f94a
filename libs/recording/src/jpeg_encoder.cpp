#include "jpeg_encoder.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
// clang-format off: jpeglib.h needs stdio's declarations first.
#include <jpeglib.h>
// clang-format on

namespace aerie::recording::detail {
namespace {

// libjpeg reports a fatal error by calling error_exit, which must not
// return: it jumps back into encode_jpeg with the library's message.
struct Errors {
  jpeg_error_mgr mgr;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

extern "C" void on_jpeg_error(j_common_ptr c) {
  auto* e = reinterpret_cast<Errors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

extern "C" void on_jpeg_message(j_common_ptr, int) {}  // nothing on stderr

}  // namespace

std::optional<std::string> encode_jpeg(const msgs::GrayImage& image, int quality,
                                       std::vector<uint8_t>& out) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.pixels.size() !=
          static_cast<size_t>(image.width_px) * static_cast<size_t>(image.height_px))
    return "the image's size does not match its pixels";
  jpeg_compress_struct c{};
  Errors errors{};
  c.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = on_jpeg_error;
  errors.mgr.emit_message = on_jpeg_message;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(errors.jump)) {
    jpeg_destroy_compress(&c);
    std::free(buffer);
    return std::string(errors.message);
  }
  jpeg_create_compress(&c);
  jpeg_mem_dest(&c, &buffer, &size);
  c.image_width = static_cast<JDIMENSION>(image.width_px);
  c.image_height = static_cast<JDIMENSION>(image.height_px);
  c.input_components = 1;
  c.in_color_space = JCS_GRAYSCALE;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, quality, TRUE);
  c.dct_method = JDCT_IFAST;  // libjpeg's fast integer DCT: a recording's frames are for looking at
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row =
        const_cast<JSAMPROW>(image.pixels.data() + static_cast<size_t>(c.next_scanline) *
                                                       static_cast<size_t>(image.width_px));
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  out.assign(buffer, buffer + size);
  std::free(buffer);
  return std::nullopt;
}

}  // namespace aerie::recording::detail
