#include "station_commands.hpp"

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "aerie/payload/sha256.hpp"
#include "aerie/runtime/mission_check.hpp"
#include "aerie/station/client.hpp"
#include "aerie/station/tokens.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The console's files: AERIE_CONSOLE_DIR, else the source tree's.
fs::path console_dir() {
  if (const char* d = std::getenv("AERIE_CONSOLE_DIR"); d && *d) return d;
  return AERIE_DEFAULT_CONSOLE_DIR;
}

station::MissionValidator validator_for(const runtime::VehicleConfig& vehicle) {
  return [vehicle](const std::string& text, const std::string& format) -> Result<std::string> {
    const auto kind = runtime::mission_format(format);
    if (!kind) return Error{"mission upload: format '" + format + "' is neither yaml nor plan"};
    // Without a station origin here, a plan is converted around its planned
    // home and geodetic YAML waypoints are refused; the vehicle checks the
    // mission again against its own home when it fetches it.
    auto m = runtime::check_mission_text(text, "uploaded mission", vehicle, *kind);
    if (!m) return m.error();
    return m->spec.name;
  };
}

struct StationOptions {
  std::string data, listen = "127.0.0.1:8620", vehicle, tls_cert, tls_key;
  double pad_size_m = 0.9;
  std::string url, token_file, file, command, out;
};

// SIGINT and SIGTERM stop `station serve`.
station::Server* g_serving = nullptr;
extern "C" void stop_serving(int) {
  if (g_serving) g_serving->stop();
}

void serve(const StationOptions& o) {
  const size_t colon = o.listen.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw CommandError("--listen: expected HOST:PORT, e.g. 127.0.0.1:8620");
  const std::string port_text = o.listen.substr(colon + 1);
  if (port_text.empty() || port_text.size() > 5 ||
      port_text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port_text) > 65535)
    throw CommandError("--listen: the port must be a number from 0 to 65535");
  auto vehicle = runtime::load_vehicle_config(
      o.vehicle.empty() ? config_path("vehicles/pelican.yaml") : o.vehicle);
  if (!vehicle) throw CommandError(vehicle.error().message);
  station::ServerOptions so;
  so.data_dir = o.data;
  so.host = o.listen.substr(0, colon);
  so.port = std::stoi(port_text);
  if (!o.tls_cert.empty()) so.tls_cert = o.tls_cert;
  if (!o.tls_key.empty()) so.tls_key = o.tls_key;
  so.console_dir = console_dir();
  so.validate_mission = validator_for(*vehicle);
  so.pad_size_m = o.pad_size_m;
  auto server = station::Server::create(so);
  if (!server) throw CommandError(server.error().message);
  std::printf("station serving %s at %s\n", o.data.c_str(), (*server)->url().c_str());
  std::printf("  console: %s/  (operator token in %s)\n", (*server)->url().c_str(),
              (fs::path(o.data) / "tokens" / "operator.token").c_str());
  std::fflush(stdout);
  g_serving = server->get();
  std::signal(SIGINT, stop_serving);
  std::signal(SIGTERM, stop_serving);
  (*server)->serve();
  g_serving = nullptr;
}

std::unique_ptr<station::StationClient> client_of(const StationOptions& o) {
  if (o.token_file.empty()) throw CommandError("--token: give the operator's token file");
  auto token = station::Tokens::read_file(o.token_file);
  if (!token) throw CommandError(token.error().message);
  auto c = station::StationClient::create(o.url, *token);
  if (!c) throw CommandError(c.error().message);
  return std::move(c).value();
}

json get_json(station::StationClient& c, const std::string& path) {
  const station::Reply r = c.get(path);
  if (!r.ok()) throw CommandError(r.describe(c.url() + path));
  json j = json::parse(r.body, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw CommandError(c.url() + path + ": the station's answer is not a JSON object");
  return j;
}

void status(const StationOptions& o) {
  auto c = client_of(o);
  std::cout << get_json(*c, "/api/v1/status").dump(2) << "\n";
}

void upload(const StationOptions& o) {
  auto c = client_of(o);
  std::ifstream in(o.file, std::ios::binary);
  if (!in) throw CommandError(o.file + ": cannot read the mission file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string format = fs::path(o.file).extension() == ".plan" ? "plan" : "yaml";
  const station::Reply r = c->post("/api/v1/mission?format=" + format, text, "text/plain");
  if (!r.ok()) throw CommandError(r.describe(o.file));
  const json j = json::parse(r.body, nullptr, false);
  std::printf("mission %s is version %d\n", j.value("name", std::string("?")).c_str(),
              j.value("version", 0));
}

void command(const StationOptions& o) {
  auto c = client_of(o);
  const station::Reply r = c->post("/api/v1/commands", json{{"command", o.command}}.dump());
  if (!r.ok()) throw CommandError(r.describe(o.command));
  std::printf("the campaign is %s\n",
              json::parse(r.body, nullptr, false).value("campaign", std::string("?")).c_str());
}

void export_all(const StationOptions& o) {
  auto c = client_of(o);
  const json list = get_json(*c, "/api/v1/captures");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw CommandError(o.out + ": cannot create it (" + ec.message() + ")");
  std::string lines;
  int n = 0;
  for (const json& cap : list.value("captures", json::array())) {
    if (cap.value("state", std::string()) != "complete") continue;
    const std::string name = cap.value("name", std::string());
    if (!payload::is_capture_name(name))
      throw CommandError(o.url + ": the station listed a capture with a bad name");
    const station::Reply img = c->get("/api/v1/captures/" + name + "/image");
    if (!img.ok()) throw CommandError(img.describe(name));
    if (payload::sha256_hex(img.body) != cap.value("sha256", std::string()))
      throw CommandError(name + ": the bytes exported do not match the station's checksum");
    write_file_atomically((fs::path(o.out) / name).string(), img.body);
    json meta = cap["meta"];
    meta["sha256"] = cap["sha256"];
    meta["bytes"] = cap["bytes"];
    lines += meta.dump() + "\n";
    ++n;
  }
  write_file_atomically((fs::path(o.out) / "captures.jsonl").string(), lines);
  std::printf("%d captures and captures.jsonl written to %s\n", n, o.out.c_str());
}

}  // namespace

std::unique_ptr<station::Server> start_embedded_station(const fs::path& data_dir,
                                                        const runtime::VehicleConfig& vehicle,
                                                        double pad_size_m) {
  station::ServerOptions so;
  so.pad_size_m = pad_size_m;
  so.data_dir = data_dir;
  so.port = 0;
  so.console_dir = console_dir();
  so.validate_mission = validator_for(vehicle);
  so.initial_campaign = station::Campaign::kRunning;
  auto server = station::Server::create(so);
  if (!server) throw CommandError(server.error().message);
  (*server)->start();
  return std::move(server).value();
}

void add_station_commands(CLI::App& app) {
  auto o = std::make_shared<StationOptions>();
  CLI::App* st = app.add_subcommand("station", "The landing station: serve it, or talk to one");
  st->require_subcommand(1);
  CLI::App* serve_cmd = st->add_subcommand("serve", "Serve a landing station's API and console");
  serve_cmd->add_option("--data", o->data, "The station's data directory")->required();
  serve_cmd->add_option("--listen", o->listen, "HOST:PORT to listen on")->capture_default_str();
  serve_cmd->add_option(
      "--vehicle", o->vehicle,
      "Vehicle YAML missions are checked against (default: vehicles/pelican.yaml)");
  serve_cmd->add_option("--pad-size", o->pad_size_m, "The charging pad's side [m], for the console")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 5.0));
  serve_cmd->add_option("--tls-cert", o->tls_cert, "PEM certificate: serve HTTPS");
  serve_cmd->add_option("--tls-key", o->tls_key, "PEM private key of --tls-cert");
  serve_cmd->callback([o] { serve(*o); });

  auto with_client = [&](CLI::App* c) {
    c->add_option("URL", o->url, "The station, e.g. http://127.0.0.1:8620")->required();
    c->add_option("--token", o->token_file,
                  "The operator's token file (DATA/tokens/operator.token)")
        ->required();
  };
  CLI::App* status_cmd = st->add_subcommand("status", "Print a station's status as JSON");
  with_client(status_cmd);
  status_cmd->callback([o] { status(*o); });

  CLI::App* mission_cmd = st->add_subcommand("mission", "Upload a mission to a station");
  mission_cmd->require_subcommand(1);
  CLI::App* upload_cmd = mission_cmd->add_subcommand("upload", "Upload a mission file");
  with_client(upload_cmd);
  upload_cmd->add_option("FILE", o->file, "Mission file")->required();
  upload_cmd->callback([o] { upload(*o); });

  CLI::App* command_cmd = st->add_subcommand("command", "Send the operator's command");
  with_client(command_cmd);
  command_cmd->add_option("COMMAND", o->command, "start, end, pause or resume")
      ->required()
      ->check(CLI::IsMember({"start", "end", "pause", "resume"}));
  command_cmd->callback([o] { command(*o); });

  CLI::App* export_cmd =
      st->add_subcommand("export", "Copy every capture and its metadata (JSON Lines) to DIR");
  with_client(export_cmd);
  export_cmd->add_option("DIR", o->out, "Output directory")->required();
  export_cmd->callback([o] { export_all(*o); });
}

}  // namespace aerie::cli
