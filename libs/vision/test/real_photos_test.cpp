// The detector wrapper on real photographs (../shared/data/apriltag-photos):
// every annotated tag found, corners within 1 px of the annotation (made by
// libapriltag's own regression test with quad_decimate 1 and refine_edges 0).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "aerie/vision/image_file.hpp"
#include "aerie/vision/tag_detector.hpp"

namespace v = aerie::vision;
namespace fs = std::filesystem;

namespace {

fs::path photos_dir() {
  return fs::path(AERIE_SOURCE_DIR) / ".." / "shared" / "data" / "apriltag-photos";
}

struct Annotation {
  int id;
  std::array<Eigen::Vector2d, 4> corners;
};

std::vector<Annotation> read_annotations(const fs::path& p) {
  std::vector<Annotation> out;
  std::ifstream in(p);
  const std::regex num(R"([-+]?[0-9]*\.?[0-9]+)");
  for (std::string line; std::getline(in, line);) {
    std::vector<double> v;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), num);
         it != std::sregex_iterator(); ++it) {
      v.push_back(std::stod(it->str()));
    }
    if (v.size() != 9) continue;
    Annotation a;
    a.id = static_cast<int>(v[0]);
    for (int k = 0; k < 4; ++k) a.corners[k] = Eigen::Vector2d(v[1 + 2 * k], v[2 + 2 * k]);
    out.push_back(a);
  }
  return out;
}

TEST(RealPhotos, EveryAnnotatedTagFoundWithCornersWithinOnePixel) {
  if (!fs::exists(photos_dir()))
    GTEST_SKIP() << "no ../shared/data/apriltag-photos beside the clone";
  auto family = v::TagFamily::create("tag36h11").value();
  v::DetectorParams p;
  p.quad_decimate = 1.0f;
  p.refine_edges = false;
  p.min_decision_margin = 0.0;
  p.max_hamming = 2;
  const v::TagDetector detector(family, p);
  int images = 0, annotated = 0;
  double worst = 0.0;
  for (const auto& entry : fs::directory_iterator(photos_dir())) {
    if (entry.path().extension() != ".jpg") continue;
    // Through aerie's own reader (what `detect` uses), which must agree with OpenCV's.
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    const auto header = v::read_image_header(bytes, entry.path().string());
    ASSERT_TRUE(header.ok()) << header.error().message;
    const auto decoded =
        v::decode_gray_image(bytes, entry.path().string(), header->width, header->height);
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    const cv::Mat gray = *decoded;
    EXPECT_EQ(cv::norm(gray, cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE), cv::NORM_INF),
              0.0)
        << entry.path();
    const auto truth = read_annotations(fs::path(entry.path()).replace_extension(".txt"));
    ASSERT_FALSE(truth.empty());
    const auto found = detector.detect(gray);
    ++images;
    for (const auto& a : truth) {
      ++annotated;
      // The detection whose corners best match this annotation (same corner order).
      double best = 1e9;
      for (const auto& d : found) {
        if (d.id != a.id) continue;
        double err = 0.0;
        // The annotations are in libapriltag's pixel convention.
        const Eigen::Vector2d shift(v::kLibraryPixelOffset, v::kLibraryPixelOffset);
        for (int k = 0; k < 4; ++k)
          err = std::max(err, (d.corners[k] + shift - a.corners[k]).norm());
        best = std::min(best, err);
      }
      EXPECT_LT(best, 1.0) << entry.path().filename() << " tag at " << a.corners[0].transpose();
      worst = std::max(worst, best);
    }
  }
  EXPECT_EQ(images, 3);
  std::printf("%d annotated tags in %d photos, worst corner error %.3f px\n", annotated, images,
              worst);
}

}  // namespace
