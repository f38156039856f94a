#pragma once
/// The links a MAVLink conversation runs over: UDP (PX4's conventions: the
/// autopilot's onboard link on 14540, the ground station's on 14550) and a
/// serial port (termios, 8N1, raw). A transport moves bytes; the Parser
/// (codec.hpp) turns them into frames -- a datagram at a time on UDP, as a
/// stream on a serial line.
///
/// Addresses, as the command line gives them:
///   udp://HOST:PORT      send to HOST:PORT from a port of our own, and hear
///                        its answers (a companion computer reaching an
///                        autopilot that listens there)
///   udpin://HOST:PORT    listen on HOST:PORT and answer whoever sent last
///                        (an autopilot's side; HOST 0.0.0.0 for every
///                        interface)
///   serial:DEVICE:BAUD   a serial port, e.g. serial:/dev/ttyUSB0:921600

#include <netinet/in.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/mavlink/codec.hpp"

namespace aerie::mavlink {

struct LinkAddress {
  enum class Kind { kUdpOut, kUdpIn, kSerial };
  Kind kind = Kind::kUdpOut;
  std::string host;  ///< UDP: a numeric IPv4 address or a host name
  uint16_t port = 0;
  std::string device;  ///< serial
  int baud = 0;
};

/// HOST (a numeric IPv4 address or a name) and PORT as a socket address, or
/// why not ("cannot resolve host ...").
[[nodiscard]] Result<sockaddr_in> resolve_ipv4(const std::string& host, uint16_t port);

/// The address in `text`, or one sentence naming what is wrong with it.
[[nodiscard]] Result<LinkAddress> parse_link_address(std::string_view text);

/// What a transport has counted.
struct TransportStats {
  uint64_t bytes_in = 0, bytes_out = 0;
  uint64_t datagrams_in = 0, datagrams_out = 0;
  uint64_t send_errors = 0;  ///< sends the system refused (or no peer yet)
  uint64_t foreign_in = 0;   ///< datagrams from other than the fixed peer, dropped
};

class Transport {
 public:
  virtual ~Transport() = default;
  /// Sends the bytes of one or more frames (one datagram on UDP). An error
  /// is counted and returned; the link stays open.
  virtual Status send(std::span<const uint8_t> bytes) = 0;
  /// Waits at most `timeout_ms` for input, then reads all there is into
  /// `parser`, appending the frames it completes to `out`. Returns the
  /// number of bytes read.
  virtual Result<size_t> poll(Parser& parser, std::vector<Frame>& out, int timeout_ms) = 0;
  [[nodiscard]] const TransportStats& stats() const { return stats_; }

 protected:
  TransportStats stats_;
};

class UdpTransport final : public Transport {
 public:
  /// Binds `host:port` (udpin) or an ephemeral port with `host:port` as the
  /// fixed peer (udp).
  [[nodiscard]] static Result<std::unique_ptr<UdpTransport>> open(const LinkAddress& address);
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  Status send(std::span<const uint8_t> bytes) override;
  Result<size_t> poll(Parser& parser, std::vector<Frame>& out, int timeout_ms) override;
  /// The port bound locally (an ephemeral one for udp://).
  [[nodiscard]] uint16_t local_port() const;
  /// Whether there is a peer to send to (udpin: once one has sent).
  [[nodiscard]] bool has_peer() const { return peer_.has_value(); }

 private:
  UdpTransport(int fd, std::optional<sockaddr_in> fixed_peer);
  int fd_ = -1;
  bool fixed_ = false;  // udp://: only the configured peer is heard
  std::optional<sockaddr_in> peer_;
};

class SerialTransport final : public Transport {
 public:
  /// Opens the device raw at the address's baud rate (8N1, no flow control).
  [[nodiscard]] static Result<std::unique_ptr<SerialTransport>> open(const LinkAddress& address);
  ~SerialTransport() override;
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  Status send(std::span<const uint8_t> bytes) override;
  Result<size_t> poll(Parser& parser, std::vector<Frame>& out, int timeout_ms) override;

 private:
  explicit SerialTransport(int fd, std::string device) : fd_(fd), device_(std::move(device)) {}
  int fd_ = -1;
  std::string device_;
};

/// The transport for an address.
[[nodiscard]] Result<std::unique_ptr<Transport>> open_transport(const LinkAddress& address);

}  // namespace aerie::mavlink
