#pragma once
/// The simulated navigation camera (paper §8.1): renders the 752 x 480
/// grayscale frame the real camera would see from a pose -- the landing
/// station with the bundle's real tag bitmaps at true size on a textured
/// ground -- through the same lens model the vision pipeline undistorts.
///
/// Per frame:
///  1. every raw pixel's ray (precomputed through the lens model) meets the
///     ground plane; the ground texture and the pad texture are sampled there
///     (bilinear, from the mip level that matches the pixel footprint, so
///     distant tags are anti-aliased, not aliased; src/ground_shader.hpp);
///  2. motion blur: a line kernel along the image motion of the exposure
///     (vehicle translation and rotation between shutter open and close);
///  3. lens blur (Gaussian PSF);
///  4. radiometry: scene albedo x illumination x exposure -> photo-electrons,
///     shot noise (Poisson, as Gaussian) and read noise, analog gain, 8-bit
///     quantisation and clipping;
///  5. auto-exposure: exposure (then gain) is steered towards a target mean.
/// Sensor figures are those of the MT9V034 global-shutter sensor of the
/// mvBlueFOX-MLC200w (see docs/vision.md and CameraSensorParams).

#include <opencv2/core.hpp>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/random.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/msgs/camera_frame.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/vision/camera_model.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_family.hpp"

namespace aerie::sim {

struct CameraSensorParams {
  friend bool operator==(const CameraSensorParams&, const CameraSensorParams&) = default;
  double full_well_e = 10000.0;  ///< MT9V034: 6 um pixels
  double read_noise_e = 18.0;    ///< gives its ~55 dB linear dynamic range
  double max_gain = 4.0;         ///< analog gain used once exposure is at its maximum
  double exposure_min_s = 2e-5;
  double exposure_max_s = 8e-3;
  double target_mean_dn = 110.0;    ///< auto-exposure set-point
  double auto_exposure_rate = 0.5;  ///< fraction of the log-error corrected per frame
  double lens_blur_px = 0.6;        ///< sigma of the lens point-spread function
  /// Photo-electrons per second a white (albedo 1) surface gives a pixel in
  /// full daylight: the full well fills in 0.5 ms.
  double daylight_e_per_s = 2e7;

  [[nodiscard]] static CameraSensorParams read(const params::Reader& r);
};

/// The ground plane z = 0 as the camera sees it: a procedural soil texture
/// and the landing station (charging surface and tag bundle) at the pad pose.
class GroundScene {
 public:
  GroundScene(const vision::TagBundle& bundle, const vision::TagFamily& family,
              const PadParams& pad, uint64_t seed);

  struct Texture {
    std::vector<cv::Mat> levels;  ///< mip pyramid, level 0 finest, CV_8UC1 albedo
    double texel_m = 0.01;        ///< at level 0
    Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  ///< texture (0,0) in its frame
  };
  [[nodiscard]] const Texture& ground() const { return ground_; }
  [[nodiscard]] const Texture& pad() const { return pad_; }
  [[nodiscard]] const PadParams& pad_pose() const { return pad_pose_; }

 private:
  Texture ground_, pad_;
  PadParams pad_pose_;
};

class CameraRenderer {
 public:
  CameraRenderer(const vision::CameraModel& model, const GroundScene& scene,
                 const CameraSensorParams& params, Rng rng);

  /// Renders one frame exposed from T_WC at shutter open to T_WC at close;
  /// `illumination` scales daylight (1 = full sun). Updates the auto-exposure.
  [[nodiscard]] cv::Mat render(const geometry::Pose& T_WC_open, const geometry::Pose& T_WC_close,
                               double illumination);

  /// Exposure and gain the next frame will use.
  [[nodiscard]] double exposure_s() const { return exposure_s_; }
  [[nodiscard]] double gain() const { return gain_; }
  /// Sets exposure and gain directly (for stationary studies).
  void set_exposure(double exposure_s, double gain) {
    exposure_s_ = exposure_s;
    gain_ = gain;
  }
  [[nodiscard]] const vision::CameraModel& model() const { return model_; }

 private:
  void sample_scene(const geometry::Pose& T_WC, cv::Mat& albedo);
  void apply_motion_blur(const geometry::Pose& open, const geometry::Pose& close,
                         cv::Mat& img) const;
  void apply_radiometry(const cv::Mat& albedo, double illumination, cv::Mat& out);

  vision::CameraModel model_;
  const GroundScene& scene_;
  CameraSensorParams p_;
  Rng rng_;
  std::vector<float> ray_x_, ray_y_;  // undistorted normalised coordinates per raw pixel
  std::vector<float> ray_valid_;      // 1 where the lens model gives a ray
  std::vector<int> border_rays_;      // pixels on the image border (horizon test)
  std::vector<float> noise_pool_;
  cv::Mat albedo_, blurred_;
  double exposure_s_ = 1e-3;
  double gain_ = 1.0;
};

}  // namespace aerie::sim
