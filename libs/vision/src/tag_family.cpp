#include "aerie/vision/tag_family.hpp"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
}

namespace aerie::vision {

TagFamily::TagFamily(apriltag_family* f, std::string name, void (*destroy)(apriltag_family*))
    : family_(f), name_(std::move(name)), destroy_(destroy) {}

TagFamily::~TagFamily() {
  if (family_ != nullptr) destroy_(family_);
}

Result<std::shared_ptr<TagFamily>> TagFamily::create(const std::string& name) {
  apriltag_family* f = nullptr;
  void (*destroy)(apriltag_family*) = nullptr;
  if (name == "tag36h11")
    f = tag36h11_create(), destroy = tag36h11_destroy;
  else if (name == "tag25h9")
    f = tag25h9_create(), destroy = tag25h9_destroy;
  else if (name == "tag16h5")
    f = tag16h5_create(), destroy = tag16h5_destroy;
  else if (name == "tagStandard41h12")
    f = tagStandard41h12_create(), destroy = tagStandard41h12_destroy;
  else {
    return Error{"unknown tag family '" + name +
                 "' (expected tag36h11, tag25h9, tag16h5 or tagStandard41h12)"};
  }
  return std::shared_ptr<TagFamily>(new TagFamily(f, name, destroy));
}

int TagFamily::count() const {
  return static_cast<int>(family_->ncodes);
}
int TagFamily::width_at_border() const {
  return family_->width_at_border;
}
int TagFamily::total_width() const {
  return family_->total_width;
}

cv::Mat TagFamily::bitmap(int id) const {
  image_u8_t* im = apriltag_to_image(family_, id);
  cv::Mat out(im->height, im->width, CV_8UC1);
  for (int y = 0; y < im->height; ++y) {
    for (int x = 0; x < im->width; ++x) out.at<uint8_t>(y, x) = im->buf[y * im->stride + x];
  }
  image_u8_destroy(im);
  return out;
}

}  // namespace aerie::vision
