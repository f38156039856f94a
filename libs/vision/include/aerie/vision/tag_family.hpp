#pragma once
/// An AprilTag family of libapriltag (owned), and the printed bitmap of each
/// tag: the family's own rendering, with its white outer border.

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "aerie/core/result.hpp"

struct apriltag_family;

namespace aerie::vision {

class TagFamily {
 public:
  /// tag36h11 (the default), tag25h9, tag16h5 or tagStandard41h12.
  [[nodiscard]] static Result<std::shared_ptr<TagFamily>> create(const std::string& name);
  ~TagFamily();
  TagFamily(const TagFamily&) = delete;
  TagFamily& operator=(const TagFamily&) = delete;

  [[nodiscard]] apriltag_family* raw() const { return family_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int count() const;
  /// Cells across the black border square (the tag `size` spans these).
  [[nodiscard]] int width_at_border() const;
  /// Cells across the whole bitmap, white border included.
  [[nodiscard]] int total_width() const;
  /// The bitmap of tag `id`: total_width^2 cells, 0 black, 255 white, row 0 at
  /// the top of the printed tag.
  [[nodiscard]] cv::Mat bitmap(int id) const;

 private:
  TagFamily(apriltag_family* f, std::string name, void (*destroy)(apriltag_family*));
  apriltag_family* family_;
  std::string name_;
  void (*destroy_)(apriltag_family*);
};

}  // namespace aerie::vision
