// Fuzz targets of the data formats: InertialNav flight logs and the camera
// images `aerie detect` reads.
#include <filesystem>
#include <memory>
#include <string>

#include "aerie/estimation/inertialnav_log.hpp"
#include "aerie/recording/csv_export.hpp"
#include "aerie/vision/bundle_pose.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/image_file.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"
#include "aerie/vision/undistorter.hpp"
#include "fuzz_targets.hpp"
#include "scratch.hpp"

namespace aerie::fuzz {
namespace fs = std::filesystem;

void inertialnav(const uint8_t* data, size_t size) {
  // A log is a folder of tables. The input packs them: a line "@@ NAME"
  // starts the file NAME (one of the log's), the lines up to the next such
  // line are its content. Bytes before the first "@@" line are ignored.
  const fs::path dir = fs::path(scratch_dir()) / "log";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const char* const kFiles[] = {"IMU.txt",  "GPS.txt",         "GPSraw.txt", "MAG.txt",
                                       "NTUN.txt", "GPOSonboard.txt", "timing.txt"};
  size_t at = text.rfind("@@ ", 0) == 0 ? 0 : text.find("\n@@ ");
  while (at != std::string::npos) {
    if (text[at] == '\n') ++at;
    const size_t name_end = std::min(text.find('\n', at), text.size());
    const std::string name = text.substr(at + 3, name_end - at - 3);
    const size_t next = text.find("\n@@ ", name_end);
    const size_t body_end = next == std::string::npos ? text.size() : next + 1;
    for (const char* f : kFiles) {
      if (name == f) {
        const std::string body =
            name_end < text.size() ? text.substr(name_end + 1, body_end - name_end - 1) : "";
        (void)write_input("log", name, reinterpret_cast<const uint8_t*>(body.data()), body.size());
      }
    }
    at = next;
  }
  (void)estimation::read_inertialnav_log(dir.string());
}

void image(const uint8_t* data, size_t size) {
  struct Pipeline {
    vision::CameraConfig cam =
        vision::load_camera_file(config_file("cameras/downward.yaml")).value();
    vision::TagBundle bundle = vision::load_bundle_file(config_file("bundles/flight.yaml")).value();
    vision::TagDetector detector{vision::TagFamily::create(bundle.family).value(),
                                 vision::DetectorParams::full_resolution()};
    vision::Undistorter undistorter{cam.model, cam.model.rectified()};
  };
  static const Pipeline p;
  const std::span<const uint8_t> bytes(data, size);
  // First as `aerie detect` reads it: the camera's size, then the rest of
  // the pipeline. Then at the header's own size, when small, so that the
  // decoder is reached by inputs of any size.
  if (const auto gray =
          vision::decode_gray_image(bytes, "fuzz", p.cam.model.width(), p.cam.model.height())) {
    cv::Mat pin;
    p.undistorter.undistort(*gray, pin);
    const auto dets = p.detector.detect(pin);
    (void)vision::estimate_bundle_pose(p.bundle, dets, p.undistorter.target());
  }
  if (const auto h = vision::read_image_header(bytes, "fuzz");
      h && int64_t{h->width} * h->height <= 1 << 20) {
    (void)vision::decode_gray_image(bytes, "fuzz", h->width, h->height);
  }
}

// A recording read back (`aerie log export`): the MCAP reader (records,
// chunks, zstd, CRCs), then each message's JSON into CSV columns, images
// decoded from base64 into files.
void recording(const uint8_t* data, size_t size) {
  const std::string file = write_input("recordings", "input.mcap", data, size);
  const fs::path out = fs::path(scratch_dir()) / "recordings" / "csv";
  (void)recording::export_csv(file, out.string());
  std::error_code ec;
  fs::remove_all(out, ec);
}

}  // namespace aerie::fuzz
