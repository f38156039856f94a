// The API's routes (docs/station.md lists them with their roles and errors).
// Every handler runs under the station's one mutex, after the bearer token
// has been checked against the roles the route allows.
#include <httplib.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "aerie/payload/png16.hpp"
#include "aerie/payload/sha256.hpp"
#include "aerie/station/server.hpp"
#include "json_fields.hpp"

namespace aerie::station {

namespace fs = std::filesystem;
using httplib::Request;
using httplib::Response;
using nlohmann::json;

namespace {

void reply_error(Response& res, int status, const std::string& sentence) {
  res.status = status;
  res.set_content(json{{"error", sentence}}.dump(), "application/json");
}

void reply(Response& res, const json& body) {
  res.status = 200;
  res.set_content(body.dump(), "application/json");
}

json capture_json(const CaptureRecord& c) {
  return json{{"name", c.meta.name},    {"state", std::string(to_string(c.state))},
              {"received", c.received}, {"bytes", c.bytes},
              {"sha256", c.sha256},     {"meta", json::parse(c.meta.to_json())}};
}

std::optional<std::string_view> bearer(const Request& req) {
  const auto it = req.headers.find("Authorization");
  if (it == req.headers.end()) return std::nullopt;
  const std::string_view v = it->second;
  if (v.size() < 7 || v.substr(0, 7) != "Bearer ") return std::nullopt;
  return v.substr(7);
}

std::string_view role_name(Role r) {
  return r == Role::kVehicle ? "vehicle" : "operator";
}

// A non-negative integer query parameter, or nullopt when absent or malformed.
std::optional<int64_t> integer_param(const Request& req, const char* key) {
  if (!req.has_param(key)) return std::nullopt;
  const std::string v = req.get_param_value(key);
  if (v.empty() || v.size() > 15 || v.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoll(v);
}

std::optional<std::string> read_small_file(const fs::path& p, size_t max_bytes) {
  std::error_code ec;
  const auto n = fs::file_size(p, ec);
  if (ec || n > max_bytes) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  if (!in.read(s.data(), static_cast<std::streamsize>(n))) return std::nullopt;
  return s;
}

// RFC 3629 UTF-8: what JSON strings must be, so what an uploaded mission
// file (whose name and errors go back out as JSON) must be.
bool valid_utf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    // The sequence's length from its first byte; C0, C1 and F5-FF never start one.
    size_t n = 0;
    if (c < 0x80) {
      n = 0;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
    } else {
      return false;
    }
    if (i + n >= s.size() && n > 0) return false;
    for (size_t k = 1; k <= n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    i += n + 1;
  }
  return true;
}

int status_of(UploadRefusal r) {
  switch (r) {
    case UploadRefusal::kNone:
      return 200;
    case UploadRefusal::kUnknown:
      return 404;
    case UploadRefusal::kConflict:
      return 409;
    case UploadRefusal::kOffset:
      return 409;
    case UploadRefusal::kTooLarge:
      return 413;
    case UploadRefusal::kChecksum:
      return 422;
  }
  return 500;
}

void reply_step(Response& res, const Result<UploadStep>& step) {
  if (!step) return reply_error(res, 500, step.error().message);
  if (step->refusal == UploadRefusal::kNone) return reply(res, capture_json(step->record));
  res.status = status_of(step->refusal);
  res.set_content(json{{"error", step->message}, {"received", step->record.received}}.dump(),
                  "application/json");
}

// A campaign's next state under an operator command, if the command applies.
std::optional<Campaign> next_campaign(Campaign now, OperatorCommand c) {
  switch (c) {
    case OperatorCommand::kStart:
      if (now == Campaign::kWaiting || now == Campaign::kEnded) return Campaign::kRunning;
      return std::nullopt;
    case OperatorCommand::kEnd:
      if (now == Campaign::kEnded) return std::nullopt;
      return Campaign::kEnded;
    case OperatorCommand::kPause:
      if (now == Campaign::kRunning) return Campaign::kPaused;
      return std::nullopt;
    case OperatorCommand::kResume:
      if (now == Campaign::kPaused) return Campaign::kRunning;
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

void Server::routes() {
  using Handler = std::function<void(const Request&, Response&, Role)>;
  // Wraps `h`: the token must be one of this station's, of a role in `allowed`.
  auto guarded = [this](std::vector<Role> allowed, Handler h) {
    return [this, allowed = std::move(allowed), h = std::move(h)](const Request& req,
                                                                  Response& res) {
      const auto token = bearer(req);
      if (!token) {
        res.set_header("WWW-Authenticate", "Bearer");
        return reply_error(res, 401, "this request needs the header 'Authorization: Bearer TOKEN'");
      }
      const auto role = tokens_.role_of(*token);
      if (!role) {
        res.set_header("WWW-Authenticate", "Bearer error=\"invalid_token\"");
        return reply_error(res, 401, "the bearer token is not one of this station's");
      }
      if (std::find(allowed.begin(), allowed.end(), *role) == allowed.end()) {
        return reply_error(res, 403,
                           "the " + std::string(role_name(*role)) + " token may not do this");
      }
      std::lock_guard<std::mutex> lock(mutex_);
      h(req, res, *role);
    };
  };
  const std::vector<Role> vehicle{Role::kVehicle}, op{Role::kOperator},
      both{Role::kVehicle, Role::kOperator};
  // JSON bodies are small; anything larger is refused before it is parsed.
  auto json_body = [](const Request& req, Response& res) {
    if (req.body.size() > kMaxJsonBytes) {
      reply_error(res, 413, "a JSON request body may hold at most 64 KiB");
      return false;
    }
    return true;
  };
  auto& http = *http_;
  http.set_exception_handler([](const Request&, Response& res, std::exception_ptr) {
    reply_error(res, 500, "the station could not handle this request");
  });

  http.Get("/api/v1/health", [](const Request&, Response& res) {
    reply(res, json{{"ok", true}, {"api", kApiVersion}});
  });

  http.Post("/api/v1/checkin",
            guarded(vehicle, [this, json_body](const Request& req, Response& res, Role) {
              if (!json_body(req, res)) return;
              auto c = CheckIn::from_json(req.body);
              if (!c) return reply_error(res, 400, "check-in: " + c.error().message);
              if (Status s = catalogue_->record_checkin(*c); !s)
                return reply_error(res, 500, s.error().message);
              auto campaign = catalogue_->campaign();
              auto mission = catalogue_->mission();
              if (!campaign || !mission)
                return reply_error(res, 500, "the catalogue cannot be read");
              CheckInReply r;
              r.campaign = *campaign;
              r.mission_version = *mission ? (*mission)->version : 0;
              res.set_content(r.to_json(), "application/json");
            }));

  http.Post("/api/v1/captures",
            guarded(vehicle, [this, json_body](const Request& req, Response& res, Role) {
              if (!json_body(req, res)) return;
              try {
                const detail::JsonFields f(req.body);
                const json j = json::parse(req.body);
                if (!j.contains("meta") || !j["meta"].is_object())
                  return reply_error(res, 400, "capture: missing object 'meta'");
                auto meta = payload::CaptureMeta::from_json(j["meta"].dump(), "capture: meta");
                if (!meta) return reply_error(res, 400, meta.error().message);
                const std::string sha = f.text("sha256", 64);
                if (!payload::is_sha256_hex(sha))
                  return reply_error(res, 400,
                                     "capture: 'sha256' must be 64 lower-case hexadecimal digits");
                const auto bytes = static_cast<int64_t>(
                    f.number("bytes", 1, static_cast<double>(kMaxCaptureBytes)));
                reply_step(res, catalogue_->announce(*meta, sha, bytes));
              } catch (const detail::FieldError& e) {
                reply_error(res, 400, std::string("capture: ") + e.what());
              }
            }));

  http.Put(R"(/api/v1/captures/([^/]+)/data)",
           guarded(vehicle, [this](const Request& req, Response& res, Role) {
             const std::string name = req.matches[1];
             if (!payload::is_capture_name(name))
               return reply_error(res, 400, "not a capture name");
             const auto offset = integer_param(req, "offset");
             if (!offset) return reply_error(res, 400, "the query needs 'offset', a byte count");
             reply_step(res, catalogue_->append(name, *offset, req.body));
           }));

  http.Get(R"(/api/v1/captures/([^/]+))",
           guarded(both, [this](const Request& req, Response& res, Role) {
             const std::string name = req.matches[1];
             if (!payload::is_capture_name(name))
               return reply_error(res, 400, "not a capture name");
             auto c = catalogue_->capture(name);
             if (!c) return reply_error(res, 500, c.error().message);
             if (!*c) return reply_error(res, 404, name + " is not catalogued");
             reply(res, capture_json(**c));
           }));

  auto capture_bytes = [this](const Request& req,
                              Response& res) -> std::optional<std::vector<uint8_t>> {
    const std::string name = req.matches[1];
    if (!payload::is_capture_name(name)) {
      reply_error(res, 400, "not a capture name");
      return std::nullopt;
    }
    auto c = catalogue_->capture(name);
    if (!c || !*c || (*c)->state != UploadState::kComplete) {
      reply_error(res, 404, name + " is not complete at the station");
      return std::nullopt;
    }
    auto bytes = catalogue_->capture_file(**c);
    if (!bytes) {
      reply_error(res, 500, bytes.error().message);
      return std::nullopt;
    }
    return std::move(bytes).value();
  };
  http.Get(R"(/api/v1/captures/([^/]+)/image)",
           guarded(op, [capture_bytes](const Request& req, Response& res, Role) {
             auto bytes = capture_bytes(req, res);
             if (!bytes) return;
             res.set_content(std::string(bytes->begin(), bytes->end()), "image/png");
           }));
  http.Get(R"(/api/v1/captures/([^/]+)/thumbnail)",
           guarded(op, [capture_bytes](const Request& req, Response& res, Role) {
             auto bytes = capture_bytes(req, res);
             if (!bytes) return;
             // The bytes are what the vehicle sent, checked by their checksum
             // only: one that is not a 16-bit capture has no thumbnail.
             auto img = payload::decode_png16(*bytes, req.matches[1]);
             if (!img) return reply_error(res, 422, img.error().message);
             auto thumb = payload::thumbnail_png(*img, 2);
             if (!thumb) return reply_error(res, 422, thumb.error().message);
             res.set_content(std::string(thumb->begin(), thumb->end()), "image/png");
           }));
  http.Get("/api/v1/captures", guarded(op, [this](const Request& req, Response& res, Role) {
             const auto flight = integer_param(req, "flight");
             if (req.has_param("flight") && !flight)
               return reply_error(res, 400, "'flight' must be a flight number");
             auto list = catalogue_->captures(flight ? static_cast<int>(*flight) : -1);
             if (!list) return reply_error(res, 500, list.error().message);
             json out = json::array();
             for (const auto& c : *list) out.push_back(capture_json(c));
             reply(res, json{{"captures", out}});
           }));

  http.Get("/api/v1/mission", guarded(both, [this](const Request&, Response& res, Role) {
             auto m = catalogue_->mission();
             if (!m) return reply_error(res, 500, m.error().message);
             if (!*m) return reply_error(res, 404, "no mission has been uploaded");
             reply(res, json{{"version", (*m)->version},
                             {"name", (*m)->name},
                             {"format", (*m)->format},
                             {"text", (*m)->text}});
           }));
  http.Post("/api/v1/mission", guarded(op, [this](const Request& req, Response& res, Role) {
              if (req.body.size() > kMaxMissionBytes)
                return reply_error(res, 413, "a mission file may hold at most 1 MiB");
              const std::string format =
                  req.has_param("format") ? req.get_param_value("format") : "yaml";
              if (format != "yaml" && format != "plan")
                return reply_error(res, 400, "'format' must be yaml or plan");
              if (!valid_utf8(req.body))
                return reply_error(res, 400, "a mission file must be UTF-8 text");
              if (!options_.validate_mission)
                return reply_error(res, 500, "this station cannot check missions");
              auto name = options_.validate_mission(req.body, format);
              if (!name) {
                (void)catalogue_->log(
                    {0.0, "operator", "mission upload refused: " + name.error().message});
                return reply_error(res, 422, name.error().message);
              }
              auto version = catalogue_->put_mission(*name, req.body, format);
              if (!version) return reply_error(res, 500, version.error().message);
              (void)catalogue_->log(
                  {0.0, "operator",
                   "mission " + *name + " uploaded as version " + std::to_string(*version)});
              reply(res, json{{"version", *version}, {"name", *name}});
            }));

  http.Post("/api/v1/commands",
            guarded(op, [this, json_body](const Request& req, Response& res, Role) {
              if (!json_body(req, res)) return;
              try {
                const detail::JsonFields f(req.body);
                const auto cmd = parse_command(f.text("command", 16));
                if (!cmd)
                  return reply_error(res, 400, "'command' must be start, end, pause or resume");
                auto now = catalogue_->campaign();
                if (!now) return reply_error(res, 500, now.error().message);
                const auto next = next_campaign(*now, *cmd);
                if (!next)
                  return reply_error(res, 409,
                                     "the campaign is " + std::string(to_string(*now)) + "; '" +
                                         std::string(to_string(*cmd)) + "' does not apply");
                if (Status s = catalogue_->set_campaign(*next); !s)
                  return reply_error(res, 500, s.error().message);
                (void)catalogue_->log({0.0, "operator",
                                       std::string(to_string(*cmd)) + ": the campaign is " +
                                           std::string(to_string(*next))});
                reply(res, json{{"campaign", std::string(to_string(*next))}});
              } catch (const detail::FieldError& e) {
                reply_error(res, 400, std::string("command: ") + e.what());
              }
            }));

  http.Post("/api/v1/flights",
            guarded(vehicle, [this, json_body](const Request& req, Response& res, Role) {
              if (!json_body(req, res)) return;
              auto f = FlightReport::from_json(req.body);
              if (!f) return reply_error(res, 400, "flight: " + f.error().message);
              if (Status s = catalogue_->record_flight(*f); !s)
                return reply_error(res, 500, s.error().message);
              reply(res, json{{"ok", true}});
            }));
  http.Get("/api/v1/flights", guarded(op, [this](const Request&, Response& res, Role) {
             auto list = catalogue_->flights();
             if (!list) return reply_error(res, 500, list.error().message);
             json out = json::array();
             for (const auto& f : *list) out.push_back(json::parse(f.to_json()));
             reply(res, json{{"flights", out}});
           }));

  http.Post("/api/v1/events",
            guarded(vehicle, [this, json_body](const Request& req, Response& res, Role) {
              if (!json_body(req, res)) return;
              try {
                const detail::JsonFields f(req.body);
                StationEvent e{f.number("t_s", 0, 1e10), "vehicle", f.text("text", 1024)};
                if (Status s = catalogue_->log(e); !s)
                  return reply_error(res, 500, s.error().message);
                reply(res, json{{"ok", true}});
              } catch (const detail::FieldError& e) {
                reply_error(res, 400, std::string("event: ") + e.what());
              }
            }));
  http.Get("/api/v1/events", guarded(op, [this](const Request& req, Response& res, Role) {
             const auto last = integer_param(req, "last").value_or(200);
             auto list = catalogue_->events(static_cast<size_t>(std::min<int64_t>(last, 10000)));
             if (!list) return reply_error(res, 500, list.error().message);
             json out = json::array();
             for (const auto& e : *list) out.push_back(json::parse(e.to_json()));
             reply(res, json{{"events", out}});
           }));
  http.Get("/api/v1/checkins", guarded(op, [this](const Request& req, Response& res, Role) {
             const auto last = integer_param(req, "last").value_or(500);
             auto list = catalogue_->checkins(static_cast<size_t>(std::min<int64_t>(last, 100000)));
             if (!list) return reply_error(res, 500, list.error().message);
             json out = json::array();
             for (const auto& c : *list) {
               json j = json::parse(c.checkin.to_json());
               j["received_utc"] = c.received_utc;
               out.push_back(j);
             }
             reply(res, json{{"checkins", out}});
           }));

  http.Get("/api/v1/status", guarded(both, [this](const Request&, Response& res, Role) {
             auto campaign = catalogue_->campaign();
             auto mission = catalogue_->mission();
             auto last = catalogue_->checkins(1);
             auto caps = catalogue_->captures();
             auto flights = catalogue_->flights();
             if (!campaign || !mission || !last || !caps || !flights)
               return reply_error(res, 500, "the catalogue cannot be read");
             int64_t complete = 0, bytes = 0;
             for (const auto& c : *caps) {
               if (c.state == UploadState::kComplete) ++complete, bytes += c.bytes;
             }
             json j = {{"api", kApiVersion},
                       {"campaign", std::string(to_string(*campaign))},
                       {"captures", static_cast<int64_t>(caps->size())},
                       {"captures_complete", complete},
                       {"capture_bytes", bytes},
                       {"flights", static_cast<int64_t>(flights->size())},
                       {"pad_size_m", options_.pad_size_m}};
             j["mission"] = *mission
                                ? json{{"version", (*mission)->version}, {"name", (*mission)->name}}
                                : json(nullptr);
             if (!last->empty()) {
               j["vehicle"] = json::parse(last->back().checkin.to_json());
               j["vehicle"]["received_utc"] = last->back().received_utc;
             } else {
               j["vehicle"] = nullptr;
             }
             reply(res, j);
           }));

  // The console: static files, public (they hold no data; the page asks for
  // the operator's token and keeps it in the browser).
  auto serve_file = [](const fs::path& p, const char* type) {
    return [p, type](const Request&, Response& res) {
      const auto text = read_small_file(p, size_t{4} << 20);
      if (!text) return reply_error(res, 404, p.filename().string() + " is not installed");
      // The console runs only the station's own scripts, and shows only
      // its own data (thumbnails arrive as blobs).
      res.set_header("Content-Security-Policy",
                     "default-src 'self'; img-src 'self' blob: data:; object-src 'none'; "
                     "base-uri 'none'; frame-ancestors 'none'");
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_content(*text, type);
    };
  };
  http.Get("/", serve_file(options_.console_dir / "index.html", "text/html; charset=utf-8"));
  http.Get("/console.js", serve_file(options_.console_dir / "console.js", "text/javascript"));
  http.Get("/console.css", serve_file(options_.console_dir / "console.css", "text/css"));
  http.Get("/vendor/chart.js", serve_file(options_.chart_js, "text/javascript"));
}

}  // namespace aerie::station
