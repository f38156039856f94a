// Built as C++17 (CMakeLists.txt): websocketpp 0.8's headers are not C++20.
#include "ws_endpoint.hpp"

// websocketpp on the standalone Asio of Debian's libasio-dev (no Boost).
#define ASIO_STANDALONE
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace aerie::recording::detail {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

struct WsEndpoint::Impl {
  Server ws;
  std::thread thread;
  Handlers handlers;
  std::vector<std::string> subprotocols;
  uint16_t port = 0;
  // The endpoint's thread only:
  std::map<ClientId, Hdl> clients;
  std::map<Hdl, ClientId, std::owner_less<Hdl>> ids;
  ClientId next = 1;
  std::atomic<int> open_count{0};

  bool validate(Hdl h) {
    Server::connection_ptr con = ws.get_con_from_hdl(h);
    const std::vector<std::string>& offered = con->get_requested_subprotocols();
    for (const std::string& ours : subprotocols) {
      if (std::find(offered.begin(), offered.end(), ours) != offered.end()) {
        con->select_subprotocol(ours);
        return true;
      }
    }
    con->set_status(websocketpp::http::status_code::bad_request);
    return false;
  }
  void opened(Hdl h) {
    const ClientId id = next++;
    clients[id] = h;
    ids[h] = id;
    ++open_count;
    if (handlers.open) handlers.open(id);
  }
  void closed(Hdl h) {
    const auto it = ids.find(h);
    if (it == ids.end()) return;
    const ClientId id = it->second;
    ids.erase(it);
    clients.erase(id);
    --open_count;
    if (handlers.close) handlers.close(id);
  }
};

WsEndpoint::WsEndpoint() : impl_(std::make_unique<Impl>()) {}
WsEndpoint::~WsEndpoint() {
  stop();
}

std::string WsEndpoint::start(const std::string& host, uint16_t port,
                              const std::vector<std::string>& subprotocols,
                              size_t max_message_bytes, Handlers handlers) {
  Impl& m = *impl_;
  m.handlers = std::move(handlers);
  m.subprotocols = subprotocols;
  m.ws.clear_access_channels(websocketpp::log::alevel::all);
  m.ws.clear_error_channels(websocketpp::log::elevel::all);
  asio::error_code ec;
  m.ws.init_asio(ec);
  if (ec) return ec.message();
  m.ws.set_reuse_addr(true);
  m.ws.set_max_message_size(max_message_bytes);
  m.ws.set_validate_handler([&m](Hdl h) { return m.validate(h); });
  m.ws.set_open_handler([&m](Hdl h) { m.opened(h); });
  m.ws.set_close_handler([&m](Hdl h) { m.closed(h); });
  m.ws.set_fail_handler([&m](Hdl h) { m.closed(h); });
  m.ws.set_message_handler([&m](Hdl h, Server::message_ptr msg) {
    const auto it = m.ids.find(h);
    if (it == m.ids.end() || !m.handlers.message) return;
    m.handlers.message(it->second, msg->get_payload(),
                       msg->get_opcode() == websocketpp::frame::opcode::binary);
  });
  const asio::ip::address address = asio::ip::make_address(host, ec);
  if (ec) return "expected an IP address, got '" + host + "'";
  m.ws.listen(asio::ip::tcp::endpoint(address, port), ec);
  if (ec)
    return "cannot listen on " + host + ":" + std::to_string(port) + " (" + ec.message() + ")";
  m.ws.start_accept(ec);
  if (ec) return "cannot accept connections (" + ec.message() + ")";
  const auto local = m.ws.get_local_endpoint(ec);
  m.port = ec ? port : local.port();
  m.thread = std::thread([&m] { m.ws.run(); });
  return "";
}

uint16_t WsEndpoint::port() const {
  return impl_->port;
}

void WsEndpoint::post(std::function<void()> work) {
  asio::post(impl_->ws.get_io_service(), std::move(work));
}

void WsEndpoint::send(ClientId c, const std::string& bytes, bool binary) {
  const auto it = impl_->clients.find(c);
  if (it == impl_->clients.end()) return;
  asio::error_code ec;
  impl_->ws.send(it->second, bytes.data(), bytes.size(),
                 binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text,
                 ec);
}

size_t WsEndpoint::buffered(ClientId c) const {
  const auto it = impl_->clients.find(c);
  if (it == impl_->clients.end()) return 0;
  asio::error_code ec;
  Server::connection_ptr con = impl_->ws.get_con_from_hdl(it->second, ec);
  return ec ? 0 : con->get_buffered_amount();
}

void WsEndpoint::stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  post([&m] {
    asio::error_code ec;
    m.ws.stop_listening(ec);
    for (auto& [id, h] : m.clients)
      m.ws.close(h, websocketpp::close::status::going_away, "run ended", ec);
  });
  for (int i = 0; i < 100 && m.open_count.load() > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  m.ws.stop();
  m.thread.join();
}

}  // namespace aerie::recording::detail
