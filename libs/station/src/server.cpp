#include "aerie/station/server.hpp"

#include <httplib.h>

namespace aerie::station {

Server::Server(ServerOptions options, Tokens tokens, std::unique_ptr<Catalogue> catalogue)
    : options_(std::move(options)), tokens_(std::move(tokens)), catalogue_(std::move(catalogue)) {}

Server::~Server() {
  stop();
}

std::string Server::url() const {
  return std::string(options_.tls_cert ? "https" : "http") + "://" + options_.host + ":" +
         std::to_string(port_);
}

Result<std::unique_ptr<Server>> Server::create(ServerOptions options) {
  if (options.tls_cert.has_value() != options.tls_key.has_value())
    return Error{"--tls-cert and --tls-key go together"};
  auto catalogue = Catalogue::open(options.data_dir);
  if (!catalogue) return catalogue.error();
  auto tokens = Tokens::load_or_create(options.data_dir);
  if (!tokens) return tokens.error();
  // The campaign's first state, written once.
  auto sentinel = (*catalogue)->events(1);
  if (!sentinel) return sentinel.error();
  if (sentinel->empty()) {
    if (Status s = (*catalogue)->set_campaign(options.initial_campaign); !s) return s.error();
    if (Status s = (*catalogue)->log({0.0, "station", "station created"}); !s) return s.error();
  }
  std::unique_ptr<Server> s(
      new Server(std::move(options), std::move(tokens).value(), std::move(catalogue).value()));
  if (s->options_.tls_cert) {
    s->http_ = std::make_unique<httplib::SSLServer>(s->options_.tls_cert->c_str(),
                                                    s->options_.tls_key->c_str());
    if (!s->http_->is_valid())
      return Error{*s->options_.tls_cert + ": cannot use this certificate and key for TLS"};
  } else {
    s->http_ = std::make_unique<httplib::Server>();
  }
  s->http_->set_payload_max_length(kMaxBodyBytes);
  s->http_->set_tcp_nodelay(true);
  s->http_->set_read_timeout(10, 0);
  s->http_->set_write_timeout(10, 0);
  s->routes();
  s->port_ =
      s->options_.port == 0
          ? s->http_->bind_to_any_port(s->options_.host)
          : (s->http_->bind_to_port(s->options_.host, s->options_.port) ? s->options_.port : -1);
  if (s->port_ < 0)
    return Error{s->options_.host + ":" + std::to_string(s->options_.port) +
                 ": cannot listen there (in use, or not an address of this machine)"};
  return s;
}

void Server::start() {
  thread_ = std::thread([this] { http_->listen_after_bind(); });
  // Until it runs, httplib's stop() would not reach it: wait for that.
  while (!http_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void Server::serve() {
  http_->listen_after_bind();
}

void Server::stop() {
  if (http_) http_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace aerie::station
