#include "aerie/recording/live_view.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "aerie/core/text.hpp"
#include "ws_endpoint.hpp"

namespace aerie::recording {

namespace {

using nlohmann::json;

constexpr size_t kMaxClientMessageBytes = 64 * 1024;
/// A client with more than this waiting to be sent misses messages.
constexpr size_t kMaxBufferedBytes = size_t{16} << 20;
/// Channels whose last message a new subscriber is sent at once (they change
/// rarely: the scene, the pad's estimate, the master state).
bool latched(Channel c) {
  return c == Channel::kScene || c == Channel::kPadEstimate || c == Channel::kState;
}

// The protocol's binary messages (spec, "Binary messages"): an opcode, then
// little-endian fields.
enum class BinaryOp : uint8_t { kMessageData = 0x01, kTime = 0x02 };

void put_le(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

uint64_t ns_of(Timestamp t) {
  return static_cast<uint64_t>(std::max<int64_t>(t.ns(), 0));
}

}  // namespace

class LiveView::Server {
 public:
  using ClientId = detail::WsEndpoint::ClientId;

  Status listen(const LiveOptions& o) {
    session_ = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
    detail::WsEndpoint::Handlers h;
    h.open = [this](ClientId c) { open(c); };
    h.close = [this](ClientId c) { drop(c); };
    h.message = [this](ClientId c, const std::string& p, bool binary) { receive(c, p, binary); };
    const std::vector<std::string> subprotocols(std::begin(kLiveSubprotocols),
                                                std::end(kLiveSubprotocols));
    const std::string why = ws_.start(o.host, o.port, subprotocols, kMaxClientMessageBytes, h);
    if (!why.empty()) return Error{"--live: " + why};
    return {};
  }

  void stop() { ws_.stop(); }
  [[nodiscard]] uint16_t port() const { return ws_.port(); }
  [[nodiscard]] int clients() const { return clients_count_.load(); }
  [[nodiscard]] uint64_t dropped() const { return dropped_.load(); }
  [[nodiscard]] bool wanted(Channel c) const {
    return subscribers_[static_cast<size_t>(c)].load(std::memory_order_relaxed) > 0;
  }

  /// From the run's thread: a message for the channel's subscribers.
  void publish(Channel c, Timestamp t, const std::string& json_text) {
    auto text = std::make_shared<const std::string>(json_text);
    ws_.post([this, c, t, text] { deliver(c, t, text); });
  }

  /// From the run's thread: the run's clock, to every client.
  void time(Timestamp t) {
    if (clients_count_.load(std::memory_order_relaxed) == 0) return;
    ws_.post([this, t] {
      std::string frame(1, static_cast<char>(BinaryOp::kTime));
      put_le(frame, ns_of(t), 8);
      for (auto& [c, client] : clients_) send(c, frame);
    });
  }

 private:
  struct Subscription {
    uint32_t id;
    Channel channel;
  };
  struct Client {
    std::vector<Subscription> subs;
  };

  void open(ClientId c) {
    clients_[c] = Client{};
    ++clients_count_;
    const json info = {{"op", "serverInfo"},
                       {"name", "aerie"},
                       {"capabilities", json::array({"time"})},
                       {"supportedEncodings", json::array()},
                       {"metadata", json::object()},
                       {"sessionId", session_}};
    ws_.send(c, info.dump(), false);
    json channels = json::array();
    for (size_t i = 0; i < recording::channels().size(); ++i) {
      const ChannelInfo& ch = recording::channels()[i];
      channels.push_back({{"id", i + 1},
                          {"topic", ch.topic},
                          {"encoding", "json"},
                          {"schemaName", schema_name(ch.type)},
                          {"schema", json_schema(ch.type)},
                          {"schemaEncoding", "jsonschema"}});
    }
    ws_.send(c, json{{"op", "advertise"}, {"channels", channels}}.dump(), false);
  }

  void drop(ClientId c) {
    const auto it = clients_.find(c);
    if (it == clients_.end()) return;
    for (const Subscription& s : it->second.subs) --subscribers_[static_cast<size_t>(s.channel)];
    clients_.erase(it);
    --clients_count_;
  }

  // The protocol's Status message; level 0 info, 1 warning, 2 error.
  void status(ClientId c, int level, const std::string& message) {
    ws_.send(c, json{{"op", "status"}, {"level", level}, {"message", message}}.dump(), false);
  }

  void receive(ClientId c, const std::string& payload, bool binary) {
    const auto it = clients_.find(c);
    if (it == clients_.end()) return;
    if (binary)
      return status(c, 2, "binary messages are not accepted (the server has no clientPublish)");
    const json j = json::parse(payload, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("op") || !j["op"].is_string())
      return status(c, 2, "expected a JSON object with a string \"op\"");
    const std::string op = j["op"];
    if (op == "subscribe") return subscribe(c, it->second, j);
    if (op == "unsubscribe") return unsubscribe(it->second, j);
    status(c, 1, "operation '" + printable(op, 40) + "' is not supported by this server");
  }

  void subscribe(ClientId c, Client& client, const json& j) {
    if (!j.contains("subscriptions") || !j["subscriptions"].is_array())
      return status(c, 2, "subscribe: expected an array \"subscriptions\"");
    for (const json& s : j["subscriptions"]) {
      if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
          !s["id"].is_number_unsigned() || !s["channelId"].is_number_unsigned()) {
        status(c, 2, "subscribe: each subscription needs an unsigned \"id\" and \"channelId\"");
        continue;
      }
      const uint64_t id = s["id"], channel = s["channelId"];
      if (id > UINT32_MAX || channel < 1 || channel > static_cast<uint64_t>(kChannels)) {
        status(c, 2, "subscribe: no channel " + std::to_string(channel));
        continue;
      }
      const bool taken = std::any_of(client.subs.begin(), client.subs.end(),
                                     [&](const Subscription& x) { return x.id == id; });
      if (taken) {
        status(c, 2, "subscribe: subscription id " + std::to_string(id) + " is in use");
        continue;
      }
      const auto ch = static_cast<Channel>(channel - 1);
      client.subs.push_back({static_cast<uint32_t>(id), ch});
      ++subscribers_[static_cast<size_t>(ch)];
      if (const auto& last = latched_[static_cast<size_t>(ch)]; last)
        send(c, data_frame(static_cast<uint32_t>(id), last->first, *last->second));
    }
  }

  static void unsubscribe_one(Client& client, uint64_t id,
                              std::array<std::atomic<int>, kChannels>& subscribers) {
    const auto it = std::find_if(client.subs.begin(), client.subs.end(),
                                 [&](const Subscription& x) { return x.id == id; });
    if (it == client.subs.end()) return;
    --subscribers[static_cast<size_t>(it->channel)];
    client.subs.erase(it);
  }

  void unsubscribe(Client& client, const json& j) {
    if (!j.contains("subscriptionIds") || !j["subscriptionIds"].is_array()) return;
    for (const json& id : j["subscriptionIds"])
      if (id.is_number_unsigned()) unsubscribe_one(client, id.get<uint64_t>(), subscribers_);
  }

  static std::string data_frame(uint32_t sub, Timestamp t, const std::string& payload) {
    std::string frame(1, static_cast<char>(BinaryOp::kMessageData));
    put_le(frame, sub, 4);
    put_le(frame, ns_of(t), 8);
    frame += payload;
    return frame;
  }

  void deliver(Channel ch, Timestamp t, const std::shared_ptr<const std::string>& text) {
    if (latched(ch)) latched_[static_cast<size_t>(ch)] = std::make_pair(t, text);
    for (auto& [c, client] : clients_) {
      for (const Subscription& s : client.subs)
        if (s.channel == ch) send(c, data_frame(s.id, t, *text));
    }
  }

  void send(ClientId c, const std::string& frame) {
    if (ws_.buffered(c) > kMaxBufferedBytes) {
      ++dropped_;
      return;
    }
    ws_.send(c, frame, true);
  }

  detail::WsEndpoint ws_;
  std::string session_;
  // The endpoint's thread only:
  std::map<ClientId, Client> clients_;
  std::array<std::optional<std::pair<Timestamp, std::shared_ptr<const std::string>>>, kChannels>
      latched_;
  // Read from the run's thread too:
  std::array<std::atomic<int>, kChannels> subscribers_{};
  std::atomic<int> clients_count_{0};
  std::atomic<uint64_t> dropped_{0};
};

Result<std::unique_ptr<LiveView>> LiveView::start(const LiveOptions& o) {
  if (!std::isfinite(o.realtime) || o.realtime < 0.0)
    return Error{"--realtime: expected simulated seconds per wall second, 0 or more"};
  if (o.jpeg_quality < 1 || o.jpeg_quality > 100) return Error{"--live: JPEG quality in [1, 100]"};
  auto server = std::make_unique<Server>();
  if (Status st = server->listen(o); !st) return st.error();
  return std::unique_ptr<LiveView>(new LiveView(std::move(server), o));
}

LiveView::LiveView(std::unique_ptr<Server> server, const LiveOptions& options)
    : server_(std::move(server)),
      o_(options),
      publisher_(
          [this](Channel c, Timestamp t, const std::string& json) { server_->publish(c, t, json); },
          options.jpeg_quality, [this](Channel c) { return server_->wanted(c); }) {}

LiveView::~LiveView() {
  if (server_) server_->stop();
}

uint16_t LiveView::port() const {
  return server_->port();
}
int LiveView::clients() const {
  return server_->clients();
}
uint64_t LiveView::dropped() const {
  return server_->dropped();
}

void LiveView::pace(Timestamp t) {
  if (o_.realtime <= 0.0) return;
  const auto now = std::chrono::steady_clock::now();
  if (!start_) start_.emplace(t, now);
  const auto ahead = std::chrono::duration<double>((t - start_->first).seconds() / o_.realtime);
  std::this_thread::sleep_until(
      start_->second + std::chrono::duration_cast<std::chrono::steady_clock::duration>(ahead));
}

void LiveView::setup(const runtime::RunSetup& s) {
  publisher_.setup(s);
}

void LiveView::tick(const runtime::RunTick& t) {
  pace(t.t);
  server_->time(t.t);
  publisher_.tick(t);
}

void LiveView::frame(const runtime::RunFrame& f) {
  const bool image = keep_image(f.landing, f.t, o_.image_rate_hz, last_image_);
  publisher_.frame(f.t, image ? &f.image : nullptr, f.tags);
}

void LiveView::event(const autonomy::EventRecord& e) {
  publisher_.event(e);
}

}  // namespace aerie::recording
