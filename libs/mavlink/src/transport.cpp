#include "aerie/mavlink/transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>

namespace aerie::mavlink {

namespace {

constexpr std::string_view kForms =
    "expected udp://HOST:PORT, udpin://HOST:PORT or serial:DEVICE:BAUD";

Error bad_address(std::string_view text, const std::string& why) {
  return Error{"MAVLink address '" + std::string(text) + "': " + why};
}

std::optional<long> whole_number(std::string_view s) {
  long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// The baud rates termios names (cfsetspeed takes only these).
std::optional<speed_t> termios_speed(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    default:
      return std::nullopt;
  }
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

Result<LinkAddress> parse_link_address(std::string_view text) {
  LinkAddress a;
  std::string_view rest;
  if (text.starts_with("udp://")) {
    a.kind = LinkAddress::Kind::kUdpOut;
    rest = text.substr(6);
  } else if (text.starts_with("udpin://")) {
    a.kind = LinkAddress::Kind::kUdpIn;
    rest = text.substr(8);
  } else if (text.starts_with("serial:")) {
    a.kind = LinkAddress::Kind::kSerial;
    rest = text.substr(7);
    const size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0)
      return bad_address(text, std::string(kForms));
    a.device = std::string(rest.substr(0, colon));
    const auto baud = whole_number(rest.substr(colon + 1));
    if (!baud || !termios_speed(static_cast<int>(*baud)))
      return bad_address(text,
                         "the baud rate must be one a serial port can be set to "
                         "(9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, "
                         "576000, 921600, 1000000, 1500000, 2000000 or 3000000)");
    a.baud = static_cast<int>(*baud);
    return a;
  } else {
    return bad_address(text, std::string(kForms));
  }
  const size_t colon = rest.rfind(':');
  if (colon == std::string_view::npos || colon == 0) return bad_address(text, std::string(kForms));
  a.host = std::string(rest.substr(0, colon));
  const auto port = whole_number(rest.substr(colon + 1));
  if (!port || *port < 1 || *port > 65535)
    return bad_address(text, "the port must be a whole number from 1 to 65535");
  a.port = static_cast<uint16_t>(*port);
  return a;
}

// --- UDP -------------------------------------------------------------------

Result<sockaddr_in> resolve_ipv4(const std::string& host, uint16_t port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0 || !found)
    return Error{"cannot resolve host '" + host + "': " + ::gai_strerror(rc)};
  sockaddr_in a{};
  std::memcpy(&a, found->ai_addr, sizeof a);
  ::freeaddrinfo(found);
  a.sin_port = htons(port);
  return a;
}

namespace {

bool same_peer(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

std::string describe(const sockaddr_in& a) {
  std::array<char, INET_ADDRSTRLEN> text{};
  ::inet_ntop(AF_INET, &a.sin_addr, text.data(), text.size());
  return std::string(text.data()) + ":" + std::to_string(ntohs(a.sin_port));
}

}  // namespace

UdpTransport::UdpTransport(int fd, std::optional<sockaddr_in> fixed_peer)
    : fd_(fd), fixed_(fixed_peer.has_value()), peer_(fixed_peer) {}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<UdpTransport>> UdpTransport::open(const LinkAddress& address) {
  if (address.kind == LinkAddress::Kind::kSerial)
    return Error{"MAVLink: a serial address is not a UDP one"};
  auto target = resolve_ipv4(address.host, address.port);
  if (!target) return Error{"MAVLink: " + target.error().message};
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"MAVLink: cannot open a UDP socket: " + errno_text()};
  sockaddr_in local{};
  local.sin_family = AF_INET;
  if (address.kind == LinkAddress::Kind::kUdpIn) {
    local = *target;
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  } else {
    local.sin_addr.s_addr = htonl(INADDR_ANY);
    local.sin_port = 0;
  }
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    return Error{"MAVLink: cannot listen on " + describe(local) + ": " + why};
  }
  const std::optional<sockaddr_in> fixed =
      address.kind == LinkAddress::Kind::kUdpOut ? std::optional(*target) : std::nullopt;
  return std::unique_ptr<UdpTransport>(new UdpTransport(fd, fixed));
}

uint16_t UdpTransport::local_port() const {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n) != 0) return 0;
  return ntohs(a.sin_port);
}

Status UdpTransport::send(std::span<const uint8_t> bytes) {
  if (!peer_) {
    ++stats_.send_errors;
    return Error{"MAVLink: nobody has been heard on this link yet"};
  }
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                             reinterpret_cast<const sockaddr*>(&*peer_), sizeof *peer_);
  if (n < 0 || static_cast<size_t>(n) != bytes.size()) {
    ++stats_.send_errors;
    return Error{"MAVLink: sending to " + describe(*peer_) + " failed: " + errno_text()};
  }
  stats_.bytes_out += bytes.size();
  ++stats_.datagrams_out;
  return {};
}

Result<size_t> UdpTransport::poll(Parser& parser, std::vector<Frame>& out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) < 0 && errno != EINTR)
    return Error{"MAVLink: waiting for UDP input failed: " + errno_text()};
  size_t total = 0;
  std::array<uint8_t, 65536> buffer;
  for (;;) {
    sockaddr_in from{};
    socklen_t n = sizeof from;
    const ssize_t got =
        ::recvfrom(fd_, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &n);
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) break;
      // An ICMP "port unreachable" for an earlier send: the peer is not
      // there yet; nothing to read.
      if (errno == ECONNREFUSED) continue;
      return Error{"MAVLink: reading UDP input failed: " + errno_text()};
    }
    if (fixed_ && !same_peer(from, *peer_)) {
      ++stats_.foreign_in;
      continue;
    }
    if (!fixed_) peer_ = from;  // answer whoever sent last
    ++stats_.datagrams_in;
    stats_.bytes_in += static_cast<uint64_t>(got);
    total += static_cast<size_t>(got);
    parser.push_datagram(std::span<const uint8_t>(buffer.data(), static_cast<size_t>(got)), out);
  }
  return total;
}

// --- Serial ----------------------------------------------------------------

SerialTransport::~SerialTransport() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<SerialTransport>> SerialTransport::open(const LinkAddress& address) {
  const auto speed = termios_speed(address.baud);
  if (address.kind != LinkAddress::Kind::kSerial || !speed)
    return Error{"MAVLink: not a serial address with a baud rate a port can be set to"};
  const int fd = ::open(address.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Error{"MAVLink: cannot open " + address.device + ": " + errno_text()};
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    return Error{"MAVLink: " + address.device + " is not a serial port: " + why};
  }
  // Raw 8N1, no flow control, reads that return what there is.
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (::cfsetispeed(&t, *speed) != 0 || ::cfsetospeed(&t, *speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &t) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    return Error{"MAVLink: cannot set " + address.device + " to " + std::to_string(address.baud) +
                 " baud: " + why};
  }
  ::tcflush(fd, TCIOFLUSH);
  return std::unique_ptr<SerialTransport>(new SerialTransport(fd, address.device));
}

Status SerialTransport::send(std::span<const uint8_t> bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + sent, bytes.size() - sent);
    if (n > 0) {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      // The port's buffer is full: wait a little for it to drain, no more.
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 100) > 0) continue;
    }
    ++stats_.send_errors;
    return Error{"MAVLink: writing to " + device_ + " failed: " + errno_text()};
  }
  stats_.bytes_out += bytes.size();
  return {};
}

Result<size_t> SerialTransport::poll(Parser& parser, std::vector<Frame>& out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) < 0 && errno != EINTR)
    return Error{"MAVLink: waiting for " + device_ + " failed: " + errno_text()};
  if (p.revents & (POLLERR | POLLNVAL)) return Error{"MAVLink: " + device_ + " has gone away"};
  size_t total = 0;
  std::array<uint8_t, 4096> buffer;
  for (;;) {
    const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
    if (got > 0) {
      total += static_cast<size_t>(got);
      stats_.bytes_in += static_cast<uint64_t>(got);
      parser.push(std::span<const uint8_t>(buffer.data(), static_cast<size_t>(got)), out);
      continue;
    }
    if (got == 0 || errno == EAGAIN || errno == EINTR) break;
    return Error{"MAVLink: reading " + device_ + " failed: " + errno_text()};
  }
  return total;
}

Result<std::unique_ptr<Transport>> open_transport(const LinkAddress& address) {
  if (address.kind == LinkAddress::Kind::kSerial) {
    auto s = SerialTransport::open(address);
    if (!s) return s.error();
    return std::unique_ptr<Transport>(std::move(s).value());
  }
  auto u = UdpTransport::open(address);
  if (!u) return u.error();
  return std::unique_ptr<Transport>(std::move(u).value());
}

}  // namespace aerie::mavlink
