// Fuzz targets of the landing station's input: requests as the network
// brings them to a running station, and the capture files it and the
// onboard store read back.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "aerie/payload/capture.hpp"
#include "aerie/payload/png16.hpp"
#include "aerie/station/api.hpp"
#include "aerie/station/client.hpp"
#include "aerie/station/server.hpp"
#include "fuzz_targets.hpp"
#include "scratch.hpp"

namespace aerie::fuzz {
namespace fs = std::filesystem;

namespace {

// One station for the whole fuzzing process, on a loopback port.
struct Station {
  std::unique_ptr<station::Server> server;
  std::unique_ptr<station::StationClient> vehicle, op, anyone;
  Station() {
    station::ServerOptions o;
    o.data_dir = fs::path(scratch_dir()) / "station";
    o.port = 0;
    o.validate_mission = [](const std::string& text, const std::string&) -> Result<std::string> {
      if (text.size() < 6 || text.rfind("name: ", 0) != 0) return Error{"expected 'name: '"};
      return text.substr(6, 40);
    };
    server = std::move(station::Server::create(o)).value();
    server->start();
    auto make = [&](const std::string& token) {
      return std::move(station::StationClient::create(server->url(), token, 10.0)).value();
    };
    vehicle = make(server->tokens().vehicle());
    op = make(server->tokens().operator_token());
    anyone = make("");
  }
};

}  // namespace

void station_request(const uint8_t* data, size_t size) {
  // The input: a byte for who asks (vehicle, operator, no token), a byte for
  // the method (GET, POST, PUT), a line with the path and query, then the
  // body. Whatever it is, the station answers with a status of the API
  // (docs/station.md) and goes on answering.
  static Station s;
  if (size < 2) return;
  const uint8_t who = data[0] % 3, method = data[1] % 3;
  const std::string rest(reinterpret_cast<const char*>(data + 2), size - 2);
  const size_t eol = rest.find('\n');
  std::string path = rest.substr(0, eol);
  const std::string body = eol == std::string::npos ? "" : rest.substr(eol + 1);
  // A request line holds printable ASCII only (RFC 9112 §3): no client can
  // send another, so other paths are not the station's input.
  if (path.empty() || path[0] != '/') return;
  for (unsigned char ch : path)
    if (ch <= 0x20 || ch >= 0x7f) return;
  station::StationClient& c = who == 0 ? *s.vehicle : who == 1 ? *s.op : *s.anyone;
  auto send = [&] {
    return method == 0 ? c.get(path) : method == 1 ? c.post(path, body) : c.put(path, body);
  };
  // No answer at all (status 0) is the client's connection closed under it
  // by the station's previous answer (Connection: close after an error):
  // the vehicle's link retries then, and so does this.
  station::Reply r = send();
  if (r.status == 0) r = send();
  // httplib answers a request line it cannot take with 400 itself.
  const int st = r.status;
  const bool known = st == 200 || st == 400 || st == 401 || st == 403 || st == 404 || st == 405 ||
                     st == 409 || st == 413 || st == 414 || st == 422;
  if (!known) {  // a status outside the API is a finding
    std::fprintf(stderr, "station_request: %d for %s (%s)\n", st, path.c_str(), r.body.c_str());
    std::abort();
  }
  if (s.anyone->get("/api/v1/health").status != 200) std::abort();  // it stopped answering
}

void capture_png(const uint8_t* data, size_t size) {
  // A capture file as the station's thumbnail and the store's recovery read
  // it: decoded (bounded), its metadata record parsed, a thumbnail made.
  const std::vector<uint8_t> bytes(data, data + size);
  const auto img = payload::decode_png16(bytes, "fuzz", int64_t{1} << 20);
  if (!img) return;
  (void)payload::CaptureMeta::from_json(img->text, "fuzz");
  (void)payload::thumbnail_png(*img, 2);
}

}  // namespace aerie::fuzz
