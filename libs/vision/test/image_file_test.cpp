// Image files are hostile input: the header is checked before decoding, and
// every failure is a sentence naming the file.
#include "aerie/vision/image_file.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace v = aerie::vision;

namespace {

std::vector<uint8_t> encode(const std::string& ext, const cv::Mat& img) {
  std::vector<uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, img, bytes));
  return bytes;
}

cv::Mat gradient(int w, int h) {
  cv::Mat img(h, w, CV_8UC1);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) img.at<uint8_t>(r, c) = static_cast<uint8_t>((r + 3 * c) % 251);
  }
  return img;
}

void put_big_endian(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

TEST(ImageFile, PngAndJpegOfTheCamerasSizeDecodeToGray) {
  const cv::Mat img = gradient(752, 480);
  const auto png = encode(".png", img);
  auto h = v::read_image_header(png, "a.png");
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->format, v::ImageFormat::kPng);
  auto g = v::decode_gray_image(png, "a.png", 752, 480);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(cv::norm(*g, img, cv::NORM_INF), 0.0);
  const auto jpg = encode(".jpg", img);
  auto hj = v::read_image_header(jpg, "a.jpg");
  ASSERT_TRUE(hj.ok()) << hj.error().message;
  EXPECT_EQ(hj->format, v::ImageFormat::kJpeg);
  EXPECT_EQ(hj->width, 752);
  EXPECT_EQ(hj->height, 480);
  EXPECT_TRUE(v::decode_gray_image(jpg, "a.jpg", 752, 480).ok());
}

// The decoders (libpng and libjpeg called directly) give what OpenCV's
// imdecode(IMREAD_GRAYSCALE) gave, for the layouts a camera image comes in.
TEST(ImageFile, DecodesAsOpenCvDidForEveryLayout) {
  const cv::Mat g = gradient(752, 480);
  cv::Mat bgr, bgra, g16;
  cv::merge(std::vector<cv::Mat>{g, 255 - g, g / 2}, bgr);
  cv::merge(std::vector<cv::Mat>{g, 255 - g, g / 2, g}, bgra);
  g.convertTo(g16, CV_16UC1, 257.0);
  const std::vector<std::pair<std::string, cv::Mat>> cases = {
      {".png", g}, {".png", bgr}, {".png", bgra}, {".png", g16}, {".jpg", g}, {".jpg", bgr}};
  for (const auto& [ext, img] : cases) {
    const auto bytes = encode(ext, img);
    const cv::Mat expected = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
    auto got = v::decode_gray_image(bytes, "a" + ext, 752, 480);
    ASSERT_TRUE(got.ok()) << got.error().message;
    EXPECT_EQ(cv::norm(*got, expected, cv::NORM_INF), 0.0)
        << ext << " with " << img.channels() << " channels of depth " << img.depth();
  }
}

TEST(ImageFile, AHeaderClaimingAHugeImageIsRefusedBeforeDecoding) {
  auto png = encode(".png", gradient(16, 16));
  put_big_endian(png, 16, 60000);
  put_big_endian(png, 20, 60000);
  const auto t0 = std::chrono::steady_clock::now();
  auto g = v::decode_gray_image(png, "bomb.png", 752, 480);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().message,
            "bomb.png: image is 60000x60000, the camera's resolution is 752x480");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
}

TEST(ImageFile, CorruptTruncatedOrForeignBytesGiveOneSentence) {
  auto png = encode(".png", gradient(752, 480));
  png.resize(png.size() / 2);
  auto t = v::decode_gray_image(png, "half.png", 752, 480);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message.rfind("half.png: the image data cannot be decoded", 0), 0u)
      << t.error().message;
  const std::string text = "P5 this is not an image";
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  auto f = v::decode_gray_image(bytes, "x.pgm", 752, 480);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().message, "x.pgm: not a PNG or JPEG image");
  std::vector<uint8_t> stub = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0};
  auto s = v::decode_gray_image(stub, "stub.png", 752, 480);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "stub.png: a PNG file without its IHDR header chunk");
  // libjpeg finishes a cut JPEG with grey and a warning: refused, not guessed at.
  auto jpg = encode(".jpg", gradient(752, 480));
  jpg.resize(jpg.size() / 2);
  auto cut = v::decode_gray_image(jpg, "half.jpg", 752, 480);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().message.rfind("half.jpg: the image data cannot be decoded (", 0), 0u)
      << cut.error().message;
  const std::vector<uint8_t> soi = {0xff, 0xd8, 0xff, 0xe0, 0x00};
  auto j = v::decode_gray_image(soi, "stub.jpg", 752, 480);
  ASSERT_FALSE(j.ok());
  EXPECT_EQ(j.error().message, "stub.jpg: a JPEG file without a readable start-of-frame header");
}

TEST(ImageFile, FilesThatCannotBeReadSayWhy) {
  const auto dir = std::filesystem::temp_directory_path();
  auto d = v::read_gray_image(dir.string(), 752, 480);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().message, dir.string() + ": is a directory, not an image");
  auto m = v::read_gray_image((dir / "no-such-image.png").string(), 752, 480);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("cannot open the image (No such file or directory)"),
            std::string::npos);
  const auto empty = dir / "empty-image.png";
  std::ofstream(empty).close();
  auto e = v::read_gray_image(empty.string(), 752, 480);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, empty.string() + ": not a PNG or JPEG image");
}

}  // namespace
