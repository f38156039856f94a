#include "aerie/station/client.hpp"

#include <httplib.h>

#include <nlohmann/json.hpp>

#include "aerie/payload/sha256.hpp"
#include "json_fields.hpp"

namespace aerie::station {

using nlohmann::json;

namespace {

// The station's error sentence in a reply body, if it sent one.
std::string error_sentence(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("error") && j["error"].is_string()) {
    std::string s = j["error"].get<std::string>();
    if (s.size() > 300) s.resize(300);
    return s;
  }
  return "no explanation";
}

Reply reply_of(const httplib::Result& r) {
  if (!r) return Reply{0, httplib::to_string(r.error())};
  return Reply{r->status, r->body};
}

}  // namespace

std::string Reply::describe(const std::string& what) const {
  if (status == 0) return what + ": no answer (" + body + ")";
  return what + ": " + std::to_string(status) + " " + error_sentence(body);
}

StationClient::StationClient(std::string url, std::unique_ptr<httplib::Client> http)
    : url_(std::move(url)), http_(std::move(http)) {}
StationClient::~StationClient() = default;

Result<std::unique_ptr<StationClient>> StationClient::create(const std::string& url,
                                                             const std::string& token,
                                                             double timeout_s) {
  const bool http = url.rfind("http://", 0) == 0, https = url.rfind("https://", 0) == 0;
  if (!http && !https) return Error{url + ": expected a station URL such as http://127.0.0.1:8620"};
  const std::string rest = url.substr(http ? 7 : 8);
  if (rest.empty() || rest.find_first_of("/?#@ ") != std::string::npos ||
      rest.find(':') == std::string::npos)
    return Error{url +
                 ": expected a station URL such as http://127.0.0.1:8620 (host and port, no path)"};
  auto c = std::make_unique<httplib::Client>(url);
  if (!c->is_valid()) return Error{url + ": cannot make a client for it"};
  c->set_bearer_token_auth(token);
  const auto sec = static_cast<time_t>(timeout_s);
  const auto usec = static_cast<time_t>((timeout_s - static_cast<double>(sec)) * 1e6);
  c->set_connection_timeout(sec, usec);
  c->set_read_timeout(sec, usec);
  c->set_write_timeout(sec, usec);
  c->set_keep_alive(true);
  c->set_tcp_nodelay(true);
  return std::unique_ptr<StationClient>(new StationClient(url, std::move(c)));
}

Reply StationClient::get(const std::string& path) {
  Reply r = reply_of(http_->Get(path.c_str()));
  unreachable_ = r.status == 0;
  return r;
}

Reply StationClient::post(const std::string& path, const std::string& body,
                          const std::string& type) {
  Reply r = reply_of(http_->Post(path.c_str(), body, type.c_str()));
  unreachable_ = r.status == 0;
  return r;
}

Reply StationClient::put(const std::string& path, std::string_view body) {
  Reply r =
      reply_of(http_->Put(path.c_str(), body.data(), body.size(), "application/octet-stream"));
  unreachable_ = r.status == 0;
  return r;
}

Result<CheckInReply> StationClient::checkin(const CheckIn& c) {
  const Reply r = post("/api/v1/checkin", c.to_json());
  if (!r.ok()) return Error{r.describe(url_ + " check-in")};
  auto reply = CheckInReply::from_json(r.body);
  if (!reply) return Error{url_ + " check-in: the station's answer: " + reply.error().message};
  return reply;
}

Result<UploadStatus> StationClient::upload_status(const Reply& r, const std::string& what) {
  try {
    const detail::JsonFields f(r.body);
    UploadStatus s;
    const auto state = parse_upload_state(f.text("state", 16));
    if (!state) return Error{what + ": the station's answer has no valid 'state'"};
    s.state = *state;
    s.received =
        static_cast<int64_t>(f.number("received", 0, static_cast<double>(kMaxCaptureBytes)));
    s.sha256 = f.text("sha256", 64);
    return s;
  } catch (const detail::FieldError& e) {
    return Error{what + ": the station's answer: " + e.what()};
  }
}

Result<UploadStatus> StationClient::announce(const payload::StoredCapture& c) {
  const json body = {
      {"meta", json::parse(c.meta.to_json())}, {"sha256", c.sha256}, {"bytes", c.bytes}};
  const Reply r = post("/api/v1/captures", body.dump());
  if (!r.ok()) return Error{r.describe(url_ + " announce " + c.meta.name)};
  return upload_status(r, url_ + " announce " + c.meta.name);
}

Result<UploadStatus> StationClient::send(const std::string& name, int64_t offset,
                                         std::string_view chunk) {
  const Reply r = put("/api/v1/captures/" + name + "/data?offset=" + std::to_string(offset), chunk);
  if (r.status == 409) {
    // Out of step (a retry after a lost answer): continue where the station is.
    try {
      const detail::JsonFields f(r.body);
      return UploadStatus{
          UploadState::kPartial,
          static_cast<int64_t>(f.number("received", 0, static_cast<double>(kMaxCaptureBytes))), ""};
    } catch (const detail::FieldError&) {
      return Error{r.describe(url_ + " upload " + name)};
    }
  }
  if (!r.ok()) return Error{r.describe(url_ + " upload " + name)};
  return upload_status(r, url_ + " upload " + name);
}

Status StationClient::report_flight(const FlightReport& f) {
  const Reply r = post("/api/v1/flights", f.to_json());
  if (!r.ok()) return Error{r.describe(url_ + " flight report")};
  return {};
}

Status StationClient::event(double t_s, const std::string& text) {
  const Reply r = post("/api/v1/events", json{{"t_s", t_s}, {"text", text}}.dump());
  if (!r.ok()) return Error{r.describe(url_ + " event")};
  return {};
}

Result<StationClient::Mission> StationClient::mission() {
  const Reply r = get("/api/v1/mission");
  if (!r.ok()) return Error{r.describe(url_ + " mission")};
  try {
    const detail::JsonFields f(r.body);
    Mission m;
    m.version = f.integer("version", 1, 1'000'000'000);
    m.name = f.text("name", 128);
    m.format = f.text("format", 8);
    // The file may hold line breaks: read it directly, bounded.
    const json j = json::parse(r.body);
    if (!j["text"].is_string() || j["text"].get<std::string>().size() > kMaxMissionBytes)
      return Error{url_ + " mission: the station's answer has no valid 'text'"};
    m.text = j["text"].get<std::string>();
    return m;
  } catch (const detail::FieldError& e) {
    return Error{url_ + " mission: the station's answer: " + e.what()};
  }
}

}  // namespace aerie::station
