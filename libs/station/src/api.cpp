#include "aerie/station/api.hpp"

#include <array>
#include <nlohmann/json.hpp>

#include "json_fields.hpp"

namespace aerie::station {

using detail::FieldError;
using detail::JsonFields;
using nlohmann::json;

namespace {

constexpr std::array<std::string_view, 4> kCommands{"start", "end", "pause", "resume"};
constexpr std::array<std::string_view, 4> kCampaigns{"waiting", "running", "paused", "ended"};
constexpr std::array<std::string_view, 3> kUploads{"absent", "partial", "complete"};

template <class E, size_t N>
std::optional<E> parse_enum(const std::array<std::string_view, N>& names, std::string_view s) {
  for (size_t i = 0; i < N; ++i)
    if (names[i] == s) return static_cast<E>(i);
  return std::nullopt;
}

// Runs `read` on the parsed fields; a bad field becomes the Error.
template <class T, class F>
Result<T> read_json(std::string_view text, F read) {
  try {
    const JsonFields f(text);
    return read(f);
  } catch (const FieldError& e) {
    return Error{e.what()};
  }
}

constexpr double kMaxTime_s = 1e10;  // three centuries of uptime

}  // namespace

std::string_view to_string(OperatorCommand c) {
  return kCommands[static_cast<size_t>(c)];
}
std::optional<OperatorCommand> parse_command(std::string_view s) {
  return parse_enum<OperatorCommand>(kCommands, s);
}
std::string_view to_string(Campaign c) {
  return kCampaigns[static_cast<size_t>(c)];
}
std::optional<Campaign> parse_campaign(std::string_view s) {
  return parse_enum<Campaign>(kCampaigns, s);
}
std::string_view to_string(UploadState s) {
  return kUploads[static_cast<size_t>(s)];
}
std::optional<UploadState> parse_upload_state(std::string_view s) {
  return parse_enum<UploadState>(kUploads, s);
}

std::string CheckIn::to_json() const {
  return json{{"t_s", t_s},
              {"state", state},
              {"soc", soc},
              {"voltage_v", voltage_v},
              {"flights", flights},
              {"lat_deg", lat_deg},
              {"lon_deg", lon_deg},
              {"alt_m", alt_m},
              {"health", health},
              {"next_flight_s", next_flight_s},
              {"mission_version", mission_version},
              {"mission_name", mission_name}}
      .dump();
}

Result<CheckIn> CheckIn::from_json(std::string_view text) {
  return read_json<CheckIn>(text, [](const JsonFields& f) {
    CheckIn c;
    c.t_s = f.number("t_s", 0, kMaxTime_s);
    c.state = f.text("state", 32);
    c.soc = f.number("soc", 0, 1);
    c.voltage_v = f.number("voltage_v", 0, 100);
    c.flights = f.integer("flights", 0, 1'000'000'000);
    c.lat_deg = f.number("lat_deg", -90, 90);
    c.lon_deg = f.number("lon_deg", -180, 180);
    c.alt_m = f.number("alt_m", -1e4, 1e5);
    c.health = f.text("health", 256);
    c.next_flight_s = f.number("next_flight_s", -1, kMaxTime_s);
    c.mission_version = f.integer("mission_version", 0, 1'000'000'000);
    c.mission_name = f.text("mission_name", 128);
    return c;
  });
}

std::string CheckInReply::to_json() const {
  return json{{"campaign", std::string(to_string(campaign))}, {"mission_version", mission_version}}
      .dump();
}

Result<CheckInReply> CheckInReply::from_json(std::string_view text) {
  return read_json<CheckInReply>(text, [](const JsonFields& f) {
    CheckInReply r;
    const auto c = parse_campaign(f.text("campaign", 16));
    if (!c) throw FieldError("'campaign' must be waiting, running, paused or ended");
    r.campaign = *c;
    r.mission_version = f.integer("mission_version", 0, 1'000'000'000);
    return r;
  });
}

std::string FlightReport::to_json() const {
  return json{{"number", number},
              {"takeoff_s", takeoff_s},
              {"touchdown_s", touchdown_s},
              {"outcome", outcome},
              {"x_m", x_m},
              {"y_m", y_m},
              {"mission_name", mission_name},
              {"mission_version", mission_version}}
      .dump();
}

Result<FlightReport> FlightReport::from_json(std::string_view text) {
  return read_json<FlightReport>(text, [](const JsonFields& f) {
    FlightReport r;
    r.number = f.integer("number", 1, 1'000'000'000);
    r.takeoff_s = f.number("takeoff_s", -1, kMaxTime_s);
    r.touchdown_s = f.number("touchdown_s", -1, kMaxTime_s);
    r.outcome = f.text("outcome", 32);
    r.x_m = f.number("x_m", -1e6, 1e6);
    r.y_m = f.number("y_m", -1e6, 1e6);
    r.mission_name = f.text("mission_name", 128);
    r.mission_version = f.integer("mission_version", 0, 1'000'000'000);
    return r;
  });
}

std::string StationEvent::to_json() const {
  return json{{"t_s", t_s}, {"source", source}, {"text", text}}.dump();
}

}  // namespace aerie::station
