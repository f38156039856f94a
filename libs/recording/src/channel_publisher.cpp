#include "aerie/recording/channel_publisher.hpp"

#include "jpeg_encoder.hpp"
#include "messages.hpp"

namespace aerie::recording {

using autonomy::MasterState;
using detail::LogLevel;

namespace {

// The fixed frames (the pad, the camera on the body) are sent again at this
// period, and the scene at the longer one, so that a panel opened anywhere in
// a recording (or a client that connects late) finds them soon.
constexpr double kStaticTfPeriod_s = 1.0;
constexpr double kScenePeriod_s = 60.0;

LogLevel level_of(MasterState s) {
  switch (s) {
    case MasterState::kEmergencyLanding:
    case MasterState::kEmergencyControl:
    case MasterState::kLandedAway:
    case MasterState::kGrounded:
      return LogLevel::kWarning;
    default:
      return LogLevel::kInfo;
  }
}

}  // namespace

ChannelPublisher::ChannelPublisher(Emit emit, int jpeg_quality, std::function<bool(Channel)> wanted)
    : emit_(std::move(emit)), jpeg_quality_(jpeg_quality), wanted_(std::move(wanted)) {}

void ChannelPublisher::setup(const runtime::RunSetup& s) {
  setup_ = s;
  last_static_tf_.reset();
  last_scene_.reset();
}

void ChannelPublisher::tick(const runtime::RunTick& k) {
  if (wants(Channel::kTf)) {
    publish(Channel::kTf, k.t, detail::frame_transform(k.t, "world", "body", k.T_WB));
    publish(Channel::kTf, k.t, detail::frame_transform(k.t, "world", "estimate", k.T_WE));
  }
  if (setup_ && due(last_static_tf_, k.t, kStaticTfPeriod_s)) {
    last_static_tf_ = k.t;
    if (wants(Channel::kTf)) {
      publish(Channel::kTf, k.t, detail::frame_transform(k.t, "world", "pad", setup_->T_WP));
      if (setup_->T_BC)
        publish(Channel::kTf, k.t, detail::frame_transform(k.t, "body", "camera", *setup_->T_BC));
    }
  }
  if (setup_ && due(last_scene_, k.t, kScenePeriod_s)) {
    last_scene_ = k.t;
    if (wants(Channel::kScene)) publish(Channel::kScene, k.t, detail::scene(k.t, *setup_));
  }
  const auto put = [&](Channel c, auto make) {
    if (wants(c)) publish(c, k.t, make());
  };
  put(Channel::kTruthPose, [&] { return detail::pose_in_frame(k.t, "world", k.T_WB); });
  put(Channel::kEstimatePose, [&] { return detail::pose_in_frame(k.t, "world", k.T_WE); });
  put(Channel::kSetpoint, [&] { return detail::setpoint(k); });
  put(Channel::kCovariance, [&] { return detail::covariance(k); });
  put(Channel::kBattery, [&] { return detail::battery(k); });
  put(Channel::kWind, [&] { return detail::wind(k); });
  put(Channel::kMotors, [&] { return detail::motors(k); });
  if (k.gps && wants(Channel::kGps)) publish(Channel::kGps, k.gps->t, detail::location_fix(*k.gps));
  if (k.pad.measurements != last_pad_measurements_) {
    last_pad_measurements_ = k.pad.measurements;
    if (setup_) put(Channel::kPadFilter, [&] { return detail::pad_filter(k, setup_->T_WP); });
    put(Channel::kPadEstimate,
        [&] { return detail::pad_estimate(k.t, k.pad, setup_ ? setup_->pad_size_m : 1.0); });
  }
  if (k.state != last_state_) {
    last_state_ = k.state;
    put(Channel::kState, [&] { return detail::log(k.t, level_of(k.master), "master", k.state); });
  }
}

void ChannelPublisher::frame(Timestamp t, const msgs::GrayImage* image,
                             const std::vector<runtime::FrameTag>& tags) {
  if (image && !image->empty() && wants(Channel::kCameraImage)) {
    std::vector<uint8_t> jpeg;
    if (auto why = detail::encode_jpeg(*image, jpeg_quality_, jpeg)) {
      error_ = "a camera frame could not be encoded: " + *why;
      return;
    }
    publish(Channel::kCameraImage, t, detail::compressed_jpeg(t, jpeg));
  }
  if (wants(Channel::kCameraDetections))
    publish(Channel::kCameraDetections, t, detail::image_annotations(t, tags));
}

void ChannelPublisher::event(const autonomy::EventRecord& e) {
  if (!wants(Channel::kEvents)) return;
  std::string text = e.event;
  if (e.from != e.to) text.append(": ").append(e.from).append(" -> ").append(e.to);
  if (!e.detail.empty()) text.append(" (").append(e.detail).append(")");
  const Timestamp t = Timestamp::from_seconds(e.t_s);
  publish(Channel::kEvents, t, detail::log(t, LogLevel::kInfo, e.event, text));
}

}  // namespace aerie::recording
