#include "aerie/autopilot/sitl_camera.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "aerie/mavlink/transport.hpp"

namespace aerie::autopilot {

namespace {

constexpr uint8_t kMagic[4] = {'A', 'E', 'F', '1'};

// The channel is little-endian, as every machine aerie is built for.
template <class T>
void put(uint8_t* at, T v) {
  std::memcpy(at, &v, sizeof(T));
}

template <class T>
T get(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

std::vector<uint8_t> encode_camera_frame(const msgs::CameraFrame& f) {
  std::vector<uint8_t> out(kCameraFrameHeaderBytes + f.image.pixels.size());
  std::memcpy(out.data(), kMagic, 4);
  put(out.data() + 4, static_cast<uint16_t>(f.image.width_px));
  put(out.data() + 6, static_cast<uint16_t>(f.image.height_px));
  put(out.data() + 8, static_cast<int64_t>(f.t.ns()));
  put(out.data() + 16, static_cast<float>(f.exposure_s));
  put(out.data() + 20, static_cast<float>(f.gain));
  if (!f.image.pixels.empty())
    std::memcpy(out.data() + kCameraFrameHeaderBytes, f.image.pixels.data(), f.image.pixels.size());
  return out;
}

bool CameraFrameParser::push(const uint8_t* data, size_t n, std::vector<msgs::CameraFrame>& out) {
  if (!error_.empty()) return false;
  buffer_.insert(buffer_.end(), data, data + n);
  size_t at = 0;
  while (buffer_.size() - at >= kCameraFrameHeaderBytes) {
    const uint8_t* h = buffer_.data() + at;
    if (std::memcmp(h, kMagic, 4) != 0) {
      error_ = "not a camera frame (bad magic)";
      return false;
    }
    const int w = get<uint16_t>(h + 4), ht = get<uint16_t>(h + 6);
    const int64_t t_ns = get<int64_t>(h + 8);
    const float exposure = get<float>(h + 16), gain = get<float>(h + 20);
    if (w < 1 || ht < 1 || w > kCameraMaxSide_px || ht > kCameraMaxSide_px) {
      error_ = "a frame of " + std::to_string(w) + " x " + std::to_string(ht) +
               " px (each side must be 1 to " + std::to_string(kCameraMaxSide_px) + ")";
      return false;
    }
    if (t_ns < 0 || (last_t_ns_ && t_ns <= *last_t_ns_)) {
      error_ = "a frame time that does not advance (" + std::to_string(t_ns) + " ns)";
      return false;
    }
    if (!std::isfinite(exposure) || exposure < 0.0f || !std::isfinite(gain) || gain <= 0.0f) {
      error_ = "a frame with an exposure or gain that is not a positive number";
      return false;
    }
    const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(ht);
    if (buffer_.size() - at < kCameraFrameHeaderBytes + pixels) break;
    msgs::CameraFrame f;
    f.t = Timestamp::from_ns(t_ns);
    f.exposure_s = exposure;
    f.gain = gain;
    f.image.width_px = w;
    f.image.height_px = ht;
    const auto* p = h + kCameraFrameHeaderBytes;
    f.image.pixels.assign(p, p + pixels);
    out.push_back(std::move(f));
    last_t_ns_ = t_ns;
    at += kCameraFrameHeaderBytes + pixels;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
  return true;
}

// --- the simulator's side ----------------------------------------------------

Result<std::unique_ptr<CameraChannelServer>> CameraChannelServer::listen(const std::string& host,
                                                                         uint16_t port) {
  const auto where = mavlink::resolve_ipv4(host, port);
  if (!where) return Error{"camera channel: " + where.error().message};
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{std::string("camera channel: cannot open a socket: ") + strerror(errno)};
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&*where), sizeof *where) != 0 ||
      ::listen(fd, 2) != 0) {
    const std::string why = strerror(errno);
    ::close(fd);
    return Error{"camera channel: cannot listen on " + host + ":" + std::to_string(port) +
                 " (TCP): " + why};
  }
  return std::unique_ptr<CameraChannelServer>(new CameraChannelServer(fd));
}

uint16_t CameraChannelServer::port() const {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  if (::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &n) != 0) return 0;
  return ntohs(a.sin_port);
}

CameraChannelServer::~CameraChannelServer() {
  close_client();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void CameraChannelServer::close_client() {
  if (client_ >= 0) ::close(client_);
  client_ = -1;
  pending_.clear();
  sent_ = 0;
}

void CameraChannelServer::service() {
  if (const int c = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC); c >= 0) {
    close_client();  // the newest reader is the one that is listening
    client_ = c;
    ++stats_.connections;
  }
  while (client_ >= 0 && sent_ < pending_.size()) {
    const ssize_t n =
        ::send(client_, pending_.data() + sent_, pending_.size() - sent_, MSG_NOSIGNAL);
    if (n > 0) {
      sent_ += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      return;
    } else {
      close_client();  // the reader went away
    }
  }
  if (sent_ == pending_.size()) {
    pending_.clear();
    sent_ = 0;
  }
}

void CameraChannelServer::send(const msgs::CameraFrame& f) {
  service();
  if (client_ < 0) return;
  if (!pending_.empty()) {
    ++stats_.frames_dropped;
    return;
  }
  pending_ = encode_camera_frame(f);
  ++stats_.frames;
  service();
}

// --- the companion's side ----------------------------------------------------

CameraChannelReader::CameraChannelReader(std::string host, uint16_t port)
    : host_(std::move(host)), port_(port) {}

CameraChannelReader::~CameraChannelReader() {
  if (fd_ >= 0) ::close(fd_);
}

void CameraChannelReader::drop(std::string why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  parser_ = CameraFrameParser{};
  last_error_ = std::move(why);
}

void CameraChannelReader::connect_once() {
  const auto where = mavlink::resolve_ipv4(host_, port_);
  if (!where) return drop(where.error().message);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&*where), sizeof *where) != 0) {
    ::close(fd);
    return;  // nobody listens yet: tried again on the next call
  }
  fd_ = fd;
  ++stats_.connections;
}

std::vector<msgs::CameraFrame> CameraChannelReader::take(int timeout_ms) {
  std::vector<msgs::CameraFrame> out;
  if (fd_ < 0) connect_once();
  if (fd_ < 0) return out;
  pollfd p{fd_, POLLIN, 0};
  int wait = timeout_ms;
  uint8_t chunk[65536];
  // At most 4 MB a call: a peer that never stops sending cannot hold the
  // caller here, nor pile up frames without end.
  constexpr int kMaxReads = 64;
  for (int reads = 0; reads<kMaxReads&& ::poll(&p, 1, wait)> 0; ++reads) {
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      drop("the simulator closed the camera channel");
      break;
    }
    if (n < 0) break;
    if (!parser_.push(chunk, static_cast<size_t>(n), out)) {
      ++stats_.malformed;
      drop("camera channel: " + parser_.error());
      break;
    }
    wait = 0;  // read what is there, then hand it on
  }
  stats_.frames += out.size();
  return out;
}

}  // namespace aerie::autopilot
