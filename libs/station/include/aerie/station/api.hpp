#pragma once
/// The landing station's HTTP API, version 1 (docs/station.md): the messages
/// the vehicle and the operator exchange with the base-station computer
/// (paper §3: while landed the vehicle downlinks its mission data and
/// receives updated mission plans, such as the operator's mission-end
/// command). Every message is a JSON object; every field read from the
/// network is checked (type, finite, range) before it is used.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "aerie/core/result.hpp"

namespace aerie::station {

inline constexpr int kApiVersion = 1;
/// Largest request body: one capture chunk or one mission file.
inline constexpr size_t kMaxBodyBytes = size_t{8} << 20;
/// Largest JSON request body (a check-in, a flight, an event, a command).
inline constexpr size_t kMaxJsonBytes = size_t{64} << 10;
/// Largest mission file accepted for upload.
inline constexpr size_t kMaxMissionBytes = size_t{1} << 20;
/// Largest capture the station takes (a 1280 x 1024 16-bit PNG and more).
inline constexpr int64_t kMaxCaptureBytes = int64_t{8} << 20;

enum class Role { kVehicle, kOperator };

/// What the operator can ask for: start the campaign, end it (the vehicle
/// finishes its flight, lands and stays charged on the pad), pause it (no
/// new takeoffs) and resume it.
enum class OperatorCommand { kStart, kEnd, kPause, kResume };
[[nodiscard]] std::string_view to_string(OperatorCommand c);
[[nodiscard]] std::optional<OperatorCommand> parse_command(std::string_view s);

/// Where the campaign stands, as the station tells the vehicle.
enum class Campaign { kWaiting, kRunning, kPaused, kEnded };
[[nodiscard]] std::string_view to_string(Campaign c);
[[nodiscard]] std::optional<Campaign> parse_campaign(std::string_view s);

/// The vehicle's report at each check-in (while it rests on the pad).
struct CheckIn {
  double t_s = 0.0;   ///< the vehicle's clock
  std::string state;  ///< the master state's name
  double soc = 0.0;   ///< battery state of charge, 0-1
  double voltage_v = 0.0;
  int flights = 0;
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  std::string health;           ///< "ok" or the health monitor's warnings
  double next_flight_s = -1.0;  ///< time to the next takeoff, -1 unknown
  int mission_version = 0;      ///< the mission it flies
  std::string mission_name;
  [[nodiscard]] std::string to_json() const;
  [[nodiscard]] static Result<CheckIn> from_json(std::string_view text);
};

/// The station's answer: the campaign's state and the latest mission.
struct CheckInReply {
  Campaign campaign = Campaign::kWaiting;
  int mission_version = 0;  ///< 0: no mission uploaded
  [[nodiscard]] std::string to_json() const;
  [[nodiscard]] static Result<CheckInReply> from_json(std::string_view text);
};

/// One flight as the vehicle reports it after its touchdown.
struct FlightReport {
  int number = 0;
  double takeoff_s = 0.0, touchdown_s = 0.0;
  std::string outcome;          ///< flights.csv's `outcome`
  double x_m = 0.0, y_m = 0.0;  ///< touchdown in the pad frame
  std::string mission_name;
  int mission_version = 0;
  [[nodiscard]] std::string to_json() const;
  [[nodiscard]] static Result<FlightReport> from_json(std::string_view text);
};

/// An entry of the station's event log.
struct StationEvent {
  double t_s = 0.0;
  std::string source;  ///< "vehicle", "operator", "station"
  std::string text;
  [[nodiscard]] std::string to_json() const;
};

/// The state of one capture at the station.
enum class UploadState { kAbsent, kPartial, kComplete };
[[nodiscard]] std::string_view to_string(UploadState s);
[[nodiscard]] std::optional<UploadState> parse_upload_state(std::string_view s);

}  // namespace aerie::station
