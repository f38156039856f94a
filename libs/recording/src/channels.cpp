#include "aerie/recording/channels.hpp"

#include <initializer_list>
#include <utility>

#include "aerie/recording/json_text.hpp"

namespace aerie::recording {
namespace {

// ---- JSON Schema pieces (each a schema's text) ----

std::string type_of(std::string_view t) {
  return std::string(R"({"type":")") + std::string(t) + "\"}";
}
const std::string kNumber = type_of("number");
const std::string kString = type_of("string");
const std::string kBool = type_of("boolean");
const std::string kInteger = type_of("integer");
const std::string kNothing = R"({"type":"array","maxItems":0})";  // primitives never written

std::string integer_in(int64_t lo, int64_t hi) {
  Json j;
  j.begin()
      .key("type")
      .string("integer")
      .key("minimum")
      .integer(lo)
      .key("maximum")
      .integer(hi)
      .end();
  return j.take();
}

std::string array_of(const std::string& item, int exactly = -1) {
  Json j;
  j.begin().key("type").string("array").key("items").raw(item);
  if (exactly >= 0) j.key("minItems").integer(exactly).key("maxItems").integer(exactly);
  return j.end().take();
}

// An object whose every property is required.
std::string object(std::string_view title,
                   std::initializer_list<std::pair<std::string_view, std::string>> fields) {
  Json j;
  j.begin().key("type").string("object");
  if (!title.empty()) j.key("title").string(title);
  j.key("properties").begin();
  for (const auto& [name, schema] : fields) j.key(name).raw(schema);
  j.end().key("required").begin_array();
  for (const auto& [name, schema] : fields) j.string(name);
  return j.end().end().take();
}

std::string time_schema() {
  return object("time", {{"sec", integer_in(0, 4294967295)}, {"nsec", integer_in(0, 999999999)}});
}
std::string duration_schema() {
  return object("duration", {{"sec", kInteger}, {"nsec", integer_in(0, 999999999)}});
}
std::string vector3() {
  return object("foxglove.Vector3", {{"x", kNumber}, {"y", kNumber}, {"z", kNumber}});
}
std::string quaternion() {
  return object("foxglove.Quaternion",
                {{"x", kNumber}, {"y", kNumber}, {"z", kNumber}, {"w", kNumber}});
}
std::string pose() {
  return object("foxglove.Pose", {{"position", vector3()}, {"orientation", quaternion()}});
}
std::string color() {
  return object("foxglove.Color", {{"r", kNumber}, {"g", kNumber}, {"b", kNumber}, {"a", kNumber}});
}
std::string point2() {
  return object("foxglove.Point2", {{"x", kNumber}, {"y", kNumber}});
}
std::string key_values() {
  return array_of(object("foxglove.KeyValuePair", {{"key", kString}, {"value", kString}}));
}
std::string one_of_integers(std::initializer_list<int> values) {
  Json j;
  j.begin().key("type").string("integer").key("enum").begin_array();
  for (int v : values) j.integer(v);
  return j.end().end().take();
}

std::string frame_transform() {
  return object("foxglove.FrameTransform", {{"timestamp", time_schema()},
                                            {"parent_frame_id", kString},
                                            {"child_frame_id", kString},
                                            {"translation", vector3()},
                                            {"rotation", quaternion()}});
}

std::string pose_in_frame() {
  return object("foxglove.PoseInFrame",
                {{"timestamp", time_schema()}, {"frame_id", kString}, {"pose", pose()}});
}

std::string location_fix() {
  // position_covariance_type: 0 unknown, 1 approximated, 2 diagonal known, 3 known.
  return object("foxglove.LocationFix",
                {{"timestamp", time_schema()},
                 {"frame_id", kString},
                 {"latitude", kNumber},
                 {"longitude", kNumber},
                 {"altitude", kNumber},
                 {"position_covariance", array_of(kNumber, 9)},
                 {"position_covariance_type", one_of_integers({0, 1, 2, 3})}});
}

std::string compressed_image() {
  // data: the JPEG's bytes in base64 (how JSON carries a bytes field).
  return object("foxglove.CompressedImage", {{"timestamp", time_schema()},
                                             {"frame_id", kString},
                                             {"data", kString},
                                             {"format", kString}});
}

std::string image_annotations() {
  // points' type: 0 unknown, 1 points, 2 line loop, 3 line strip, 4 line list.
  const std::string points =
      object("foxglove.PointsAnnotation", {{"timestamp", time_schema()},
                                           {"type", one_of_integers({0, 1, 2, 3, 4})},
                                           {"points", array_of(point2())},
                                           {"outline_color", color()},
                                           {"outline_colors", array_of(color())},
                                           {"fill_color", color()},
                                           {"thickness", kNumber}});
  const std::string texts = object("foxglove.TextAnnotation", {{"timestamp", time_schema()},
                                                               {"position", point2()},
                                                               {"text", kString},
                                                               {"font_size", kNumber},
                                                               {"text_color", color()},
                                                               {"background_color", color()}});
  return object("foxglove.ImageAnnotations",
                {{"circles", kNothing}, {"points", array_of(points)}, {"texts", array_of(texts)}});
}

std::string scene_update() {
  const std::string cube =
      object("foxglove.CubePrimitive", {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  // line type: 0 strip, 1 loop, 2 list.
  const std::string line = object("foxglove.LinePrimitive", {{"type", one_of_integers({0, 1, 2})},
                                                             {"pose", pose()},
                                                             {"thickness", kNumber},
                                                             {"scale_invariant", kBool},
                                                             {"points", array_of(vector3())},
                                                             {"color", color()},
                                                             {"colors", array_of(color())},
                                                             {"indices", array_of(kInteger)}});
  const std::string text = object("foxglove.TextPrimitive", {{"pose", pose()},
                                                             {"billboard", kBool},
                                                             {"font_size", kNumber},
                                                             {"scale_invariant", kBool},
                                                             {"color", color()},
                                                             {"text", kString}});
  const std::string entity = object("foxglove.SceneEntity", {{"timestamp", time_schema()},
                                                             {"frame_id", kString},
                                                             {"id", kString},
                                                             {"lifetime", duration_schema()},
                                                             {"frame_locked", kBool},
                                                             {"metadata", key_values()},
                                                             {"arrows", kNothing},
                                                             {"cubes", array_of(cube)},
                                                             {"spheres", kNothing},
                                                             {"cylinders", kNothing},
                                                             {"lines", array_of(line)},
                                                             {"triangles", kNothing},
                                                             {"texts", array_of(text)},
                                                             {"models", kNothing}});
  return object("foxglove.SceneUpdate", {{"deletions", kNothing}, {"entities", array_of(entity)}});
}

std::string log_schema() {
  // level: 0 unknown, 1 debug, 2 info, 3 warning, 4 error, 5 fatal.
  return object("foxglove.Log", {{"timestamp", time_schema()},
                                 {"level", one_of_integers({0, 1, 2, 3, 4, 5})},
                                 {"message", kString},
                                 {"name", kString},
                                 {"file", kString},
                                 {"line", integer_in(0, 4294967295)}});
}

std::string setpoint() {
  return object("aerie.Setpoint", {{"timestamp", time_schema()},
                                   {"position_m", vector3()},
                                   {"velocity_mps", vector3()},
                                   {"acceleration_mps2", vector3()},
                                   {"yaw_rad", kNumber},
                                   {"error_m", vector3()}});
}

std::string covariance() {
  return object("aerie.EstimateCovariance", {{"timestamp", time_schema()},
                                             {"valid", kBool},
                                             {"position_var_m2", vector3()},
                                             {"velocity_var_m2ps2", vector3()},
                                             {"attitude_var_rad2", vector3()},
                                             {"position_error_m", vector3()}});
}

std::string battery() {
  return object("aerie.Battery", {{"timestamp", time_schema()},
                                  {"soc", kNumber},
                                  {"voltage_v", kNumber},
                                  {"current_a", kNumber},
                                  {"charging", kBool}});
}

std::string wind() {
  return object(
      "aerie.Wind",
      {{"timestamp", time_schema()}, {"velocity_mps", vector3()}, {"speed_mps", kNumber}});
}

std::string motors() {
  return object("aerie.Motors", {{"timestamp", time_schema()}, {"rpm", array_of(kNumber, 4)}});
}

std::string pad_filter() {
  return object("aerie.PadFilter", {{"timestamp", time_schema()},
                                    {"initialised", kBool},
                                    {"converged", kBool},
                                    {"position_m", vector3()},
                                    {"yaw_rad", kNumber},
                                    {"position_var_m2", vector3()},
                                    {"yaw_var_rad2", kNumber},
                                    {"measurements", kInteger},
                                    {"error_m", vector3()}});
}

// Draft 2020-12, as Foxglove reads JSON schemas.
std::string with_dialect(std::string schema) {
  return std::string(R"({"$schema":"https://json-schema.org/draft/2020-12/schema",)") +
         schema.substr(1);
}

}  // namespace

const std::array<ChannelInfo, kChannels>& channels() {
  using C = Channel;
  using T = MessageType;
  static const std::array<ChannelInfo, kChannels> all{{
      {C::kTf, "/tf", T::kFrameTransform},
      {C::kTruthPose, "/truth/pose", T::kPoseInFrame},
      {C::kEstimatePose, "/estimate/pose", T::kPoseInFrame},
      {C::kSetpoint, "/setpoint", T::kSetpoint},
      {C::kCovariance, "/estimate/covariance", T::kCovariance},
      {C::kBattery, "/battery", T::kBattery},
      {C::kWind, "/wind", T::kWind},
      {C::kMotors, "/motors", T::kMotors},
      {C::kGps, "/gps", T::kLocationFix},
      {C::kCameraImage, "/camera/image", T::kCompressedImage},
      {C::kCameraDetections, "/camera/detections", T::kImageAnnotations},
      {C::kPadEstimate, "/pad/estimate", T::kSceneUpdate},
      {C::kPadFilter, "/pad/filter", T::kPadFilter},
      {C::kScene, "/scene", T::kSceneUpdate},
      {C::kState, "/autonomy/state", T::kLog},
      {C::kEvents, "/autonomy/events", T::kLog},
  }};
  return all;
}

const ChannelInfo& info(Channel c) {
  return channels()[static_cast<size_t>(c)];
}

std::string_view schema_name(MessageType t) {
  switch (t) {
    case MessageType::kFrameTransform:
      return "foxglove.FrameTransform";
    case MessageType::kPoseInFrame:
      return "foxglove.PoseInFrame";
    case MessageType::kLocationFix:
      return "foxglove.LocationFix";
    case MessageType::kCompressedImage:
      return "foxglove.CompressedImage";
    case MessageType::kImageAnnotations:
      return "foxglove.ImageAnnotations";
    case MessageType::kSceneUpdate:
      return "foxglove.SceneUpdate";
    case MessageType::kLog:
      return "foxglove.Log";
    case MessageType::kSetpoint:
      return "aerie.Setpoint";
    case MessageType::kCovariance:
      return "aerie.EstimateCovariance";
    case MessageType::kBattery:
      return "aerie.Battery";
    case MessageType::kWind:
      return "aerie.Wind";
    case MessageType::kMotors:
      return "aerie.Motors";
    case MessageType::kPadFilter:
      return "aerie.PadFilter";
  }
  return "";
}

std::string json_schema(MessageType t) {
  switch (t) {
    case MessageType::kFrameTransform:
      return with_dialect(frame_transform());
    case MessageType::kPoseInFrame:
      return with_dialect(pose_in_frame());
    case MessageType::kLocationFix:
      return with_dialect(location_fix());
    case MessageType::kCompressedImage:
      return with_dialect(compressed_image());
    case MessageType::kImageAnnotations:
      return with_dialect(image_annotations());
    case MessageType::kSceneUpdate:
      return with_dialect(scene_update());
    case MessageType::kLog:
      return with_dialect(log_schema());
    case MessageType::kSetpoint:
      return with_dialect(setpoint());
    case MessageType::kCovariance:
      return with_dialect(covariance());
    case MessageType::kBattery:
      return with_dialect(battery());
    case MessageType::kWind:
      return with_dialect(wind());
    case MessageType::kMotors:
      return with_dialect(motors());
    case MessageType::kPadFilter:
      return with_dialect(pad_filter());
  }
  return "{}";
}

}  // namespace aerie::recording
