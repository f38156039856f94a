#pragma once
/// The base station (`aerie station serve`): an HTTP server (cpp-httplib)
/// with the versioned JSON API of docs/station.md over the catalogue, and
/// the operator's console as static files. It listens on loopback unless
/// told otherwise, and serves HTTPS when given a certificate and key.

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "aerie/core/result.hpp"
#include "aerie/station/api.hpp"
#include "aerie/station/catalogue.hpp"
#include "aerie/station/tokens.hpp"

namespace httplib {
class Server;
}

namespace aerie::station {

/// Checks a mission file the operator uploads as `aerie mission check`
/// would; returns the mission's name, or the same sentence it would print.
using MissionValidator =
    std::function<Result<std::string>(const std::string& text, const std::string& format)>;

struct ServerOptions {
  std::filesystem::path data_dir;
  std::string host = "127.0.0.1";
  int port = 8620;  ///< 0: any free port
  std::optional<std::string> tls_cert, tls_key;
  /// Where the console's files are (index.html, console.js, console.css).
  std::filesystem::path console_dir;
  /// Where Chart.js is served from (Debian's libjs-chart.js).
  std::filesystem::path chart_js = "/usr/share/javascript/chart.js/chart.min.js";
  MissionValidator validate_mission;
  /// The charging pad's side [m], for the console's touchdown plot.
  double pad_size_m = 0.9;
  /// The campaign's state when the station is first created.
  Campaign initial_campaign = Campaign::kWaiting;
};

class Server {
 public:
  [[nodiscard]] static Result<std::unique_ptr<Server>> create(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The port it is bound to.
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] const Tokens& tokens() const { return tokens_; }
  [[nodiscard]] std::string url() const;
  /// Serves on a thread of its own until `stop`.
  void start();
  /// Serves on this thread until `stop` (from another thread or a signal).
  void serve();
  void stop();

 private:
  Server(ServerOptions options, Tokens tokens, std::unique_ptr<Catalogue> catalogue);
  void routes();

  ServerOptions options_;
  Tokens tokens_;
  std::unique_ptr<Catalogue> catalogue_;
  std::mutex mutex_;  ///< one request at a time touches the catalogue
  std::unique_ptr<httplib::Server> http_;
  int port_ = 0;
  std::thread thread_;
};

}  // namespace aerie::station
