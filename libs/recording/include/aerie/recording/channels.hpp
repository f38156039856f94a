#pragma once
/// The recording's channels and their schemas (docs/recording.md). Every
/// message is JSON; a schema is a JSON Schema of the message. Channels that a
/// Foxglove panel draws carry Foxglove's well-known schema names
/// (https://docs.foxglove.dev/docs/visualization/message-schemas), whose
/// fields are laid out as Foxglove's schema reference gives them; the rest
/// are aerie's own (`aerie.*`), plain numbers for the Plot panel.

#include <array>
#include <string>
#include <string_view>

namespace aerie::recording {

enum class MessageType {
  kFrameTransform,    ///< foxglove.FrameTransform
  kPoseInFrame,       ///< foxglove.PoseInFrame
  kLocationFix,       ///< foxglove.LocationFix
  kCompressedImage,   ///< foxglove.CompressedImage
  kImageAnnotations,  ///< foxglove.ImageAnnotations
  kSceneUpdate,       ///< foxglove.SceneUpdate
  kLog,               ///< foxglove.Log
  kSetpoint,          ///< aerie.Setpoint
  kCovariance,        ///< aerie.EstimateCovariance
  kBattery,           ///< aerie.Battery
  kWind,              ///< aerie.Wind
  kMotors,            ///< aerie.Motors
  kPadFilter,         ///< aerie.PadFilter
};
inline constexpr int kMessageTypes = 13;

enum class Channel {
  kTf,
  kTruthPose,
  kEstimatePose,
  kSetpoint,
  kCovariance,
  kBattery,
  kWind,
  kMotors,
  kGps,
  kCameraImage,
  kCameraDetections,
  kPadEstimate,
  kPadFilter,
  kScene,
  kState,
  kEvents,
};
inline constexpr int kChannels = 16;

struct ChannelInfo {
  Channel channel;
  std::string_view topic;
  MessageType type;
};

/// Every channel, in the order their ids are given (id = index + 1).
[[nodiscard]] const std::array<ChannelInfo, kChannels>& channels();
[[nodiscard]] const ChannelInfo& info(Channel c);

/// "foxglove.FrameTransform", "aerie.Setpoint", ...
[[nodiscard]] std::string_view schema_name(MessageType t);
/// The message type's JSON Schema (draft 2020-12), as text.
[[nodiscard]] std::string json_schema(MessageType t);

}  // namespace aerie::recording
