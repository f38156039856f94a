#pragma once
// The recording's messages as JSON text, one function a message type
// (internal to the recorder; the schemas are in channels.cpp).

#include <string>
#include <string_view>
#include <vector>

#include "aerie/runtime/run_observer.hpp"

namespace aerie::recording::detail {

/// Foxglove's log levels (foxglove.LogLevel).
enum class LogLevel { kInfo = 2, kWarning = 3, kError = 4 };

[[nodiscard]] std::string frame_transform(Timestamp t, std::string_view parent,
                                          std::string_view child, const runtime::FramePose& T);
[[nodiscard]] std::string pose_in_frame(Timestamp t, std::string_view frame,
                                        const runtime::FramePose& T);
[[nodiscard]] std::string setpoint(const runtime::RunTick& k);
[[nodiscard]] std::string covariance(const runtime::RunTick& k);
[[nodiscard]] std::string battery(const runtime::RunTick& k);
[[nodiscard]] std::string wind(const runtime::RunTick& k);
[[nodiscard]] std::string motors(const runtime::RunTick& k);
[[nodiscard]] std::string location_fix(const runtime::TickGps& g);
[[nodiscard]] std::string pad_filter(const runtime::RunTick& k, const runtime::FramePose& T_WP);
/// The pad where the filter has it: a translucent square, with its state.
[[nodiscard]] std::string pad_estimate(Timestamp t, const runtime::TickPad& pad, double size_m);
/// The true pad and its tags, and the planned track.
[[nodiscard]] std::string scene(Timestamp t, const runtime::RunSetup& s);
[[nodiscard]] std::string compressed_jpeg(Timestamp t, const std::vector<uint8_t>& jpeg);
[[nodiscard]] std::string image_annotations(Timestamp t,
                                            const std::vector<runtime::FrameTag>& tags);
[[nodiscard]] std::string log(Timestamp t, LogLevel level, std::string_view name,
                              std::string_view message);

/// RFC 4648 base64 (with padding).
void append_base64(std::string& out, const uint8_t* bytes, size_t n);
/// Its inverse; false when `text` is not padded base64.
[[nodiscard]] bool decode_base64(std::string_view text, std::vector<uint8_t>& out);

}  // namespace aerie::recording::detail
