#pragma once
// A WebSocket server endpoint on websocketpp (internal to the live view).
// websocketpp 0.8 does not compile as C++20, so ws_endpoint.cpp alone is
// built as C++17 and this interface uses nothing but the standard library.
// Every handler runs on the endpoint's own thread, and so must every call
// below but `start`, `post` and `stop`: `post` puts work on that thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aerie::recording::detail {

class WsEndpoint {
 public:
  using ClientId = uint64_t;
  struct Handlers {
    std::function<void(ClientId)> open, close;
    std::function<void(ClientId, const std::string& payload, bool binary)> message;
  };

  WsEndpoint();
  ~WsEndpoint();
  WsEndpoint(const WsEndpoint&) = delete;
  WsEndpoint& operator=(const WsEndpoint&) = delete;

  /// Listens on host:port and starts the thread; "" when it does, else why
  /// not. A client must offer one of `subprotocols` (the first it offers,
  /// in this order, is chosen); messages above `max_message_bytes` close
  /// its connection.
  [[nodiscard]] std::string start(const std::string& host, uint16_t port,
                                  const std::vector<std::string>& subprotocols,
                                  size_t max_message_bytes, Handlers handlers);
  [[nodiscard]] uint16_t port() const;
  void post(std::function<void()> work);
  void send(ClientId c, const std::string& bytes, bool binary);
  /// Bytes waiting to be sent to the client (0: none, or it is gone).
  [[nodiscard]] size_t buffered(ClientId c) const;
  /// Closes every connection, waits for the closes for at most a second,
  /// and ends the thread.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerie::recording::detail
