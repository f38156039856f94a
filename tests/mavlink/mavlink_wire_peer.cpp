// The C++ side of the MAVLink wire test (tests/mavlink/wire_test.mjs): aerie's
// codec behind a line protocol, so that an independent implementation can
// check our frames and send us its own.
//
// One JSON request per line on stdin, one JSON answer per line on stdout:
//   {"op": "describe"}
//     -> {"messages": [{"id", "name", "crc_extra", "min_length", "max_length",
//                       "fields": [{"name", "type", "length", "offset", "extension"}]}]}
//        with the fields in wire order, as the codec derives them;
//   {"op": "encode", "message": "HEARTBEAT", "fields": {...}, "version": 1|2,
//    "system": S, "component": C, "sequence": N,
//    "signing": {"secret": "<64 hex>", "link_id": L, "timestamp": "<10 us units>"}}
//     -> {"frame": "<hex>"}
//   {"op": "decode", "frames": "<hex of a byte stream>",
//    "signing": {...} (optional: then only frames signed with that key pass)}
//     -> {"frames": [{"message", "version", "system", "component", "sequence",
//                     "signed", "link_id", "timestamp", "payload_length", "fields"}],
//         "stats": {...}}
// Fields are named as in the message definitions (common.xml). 64-bit
// integers and signing timestamps travel as decimal strings (JSON numbers
// lose them), char arrays as strings, other arrays as lists.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/wire.hpp"

namespace ml = aerie::mavlink;
using nlohmann::json;

namespace {

template <class E>
json element_to_json(E e) {
  if constexpr (sizeof(E) == 8 && std::is_integral_v<E>) {
    return std::to_string(e);
  } else {
    return e;
  }
}

template <class E>
E element_from_json(const json& j) {
  if constexpr (sizeof(E) == 8 && std::is_integral_v<E>) {
    if constexpr (std::is_signed_v<E>) {
      return static_cast<E>(std::stoll(j.get<std::string>()));
    } else {
      return static_cast<E>(std::stoull(j.get<std::string>()));
    }
  } else {
    return j.get<E>();
  }
}

struct ToJson {
  json& out;
  bool with_extensions;
  bool in_extensions = false;
  void extensions() { in_extensions = true; }
  template <class T>
  void operator()(const T& field, std::string_view name) {
    if (in_extensions && !with_extensions) return;
    json& slot = out[std::string(name)];
    using S = ml::detail::Shape<T>;
    if constexpr (S::count > 0 && std::is_same_v<typename S::Element, char>) {
      std::string s(field.data(), field.size());
      slot = s.substr(0, s.find('\0'));
    } else if constexpr (S::count > 0) {
      slot = json::array();
      for (const auto& e : field) slot.push_back(element_to_json(e));
    } else {
      slot = element_to_json(field);
    }
  }
};

struct FromJson {
  const json& in;
  void extensions() {}
  template <class T>
  void operator()(T& field, std::string_view name) {
    const auto it = in.find(std::string(name));
    if (it == in.end()) return;  // absent: the field keeps its zero
    using S = ml::detail::Shape<T>;
    if constexpr (S::count > 0 && std::is_same_v<typename S::Element, char>) {
      const std::string s = it->template get<std::string>();
      field.fill('\0');
      for (size_t i = 0; i < s.size() && i < field.size(); ++i) field[i] = s[i];
    } else if constexpr (S::count > 0) {
      for (size_t i = 0; i < field.size() && i < it->size(); ++i)
        field[i] = element_from_json<typename T::value_type>((*it)[i]);
    } else {
      field = element_from_json<T>(*it);
    }
  }
};

template <size_t I = 0>
std::optional<ml::Message> message_named(const std::string& name, const json& fields) {
  if constexpr (I < std::variant_size_v<ml::Message>) {
    using M = std::variant_alternative_t<I, ml::Message>;
    if (M::kName == name) {
      // All zeros (an empty payload), not the struct's defaults: the peer
      // states every field it wants non-zero.
      M m = ml::decode_payload<M>({});
      FromJson reader{fields};
      M::describe(m, reader);
      return ml::Message{m};
    }
    return message_named<I + 1>(name, fields);
  } else {
    return std::nullopt;
  }
}

uint8_t hex_digit(char c) {
  if (c >= '0' && c <= '9') return static_cast<uint8_t>(c - '0');
  if (c >= 'a' && c <= 'f') return static_cast<uint8_t>(c - 'a' + 10);
  if (c >= 'A' && c <= 'F') return static_cast<uint8_t>(c - 'A' + 10);
  throw std::runtime_error(std::string("not a hex digit: '") + c + "'");
}

std::vector<uint8_t> from_hex(const std::string& s) {
  if (s.size() % 2 != 0) throw std::runtime_error("odd number of hex digits");
  std::vector<uint8_t> out;
  for (size_t i = 0; i < s.size(); i += 2)
    out.push_back(static_cast<uint8_t>(hex_digit(s[i]) << 4 | hex_digit(s[i + 1])));
  return out;
}

std::string to_hex(const std::vector<uint8_t>& b) {
  std::string s;
  char two[3];
  for (uint8_t x : b) {
    std::snprintf(two, sizeof two, "%02x", x);
    s += two;
  }
  return s;
}

ml::SigningKey key_of(const json& j) {
  ml::SigningKey k;
  const std::vector<uint8_t> secret = from_hex(j.at("secret").get<std::string>());
  if (secret.size() != k.secret.size()) throw std::runtime_error("a secret has 32 bytes");
  std::copy(secret.begin(), secret.end(), k.secret.begin());
  k.link_id = j.at("link_id").get<uint8_t>();
  return k;
}

json encode(const json& req) {
  const auto m = message_named(req.at("message").get<std::string>(), req.at("fields"));
  if (!m) return {{"error", "unknown message"}};
  const ml::Endpoint from{req.at("system").get<uint8_t>(), req.at("component").get<uint8_t>()};
  const auto version = req.at("version").get<int>() == 1 ? ml::Version::kV1 : ml::Version::kV2;
  std::optional<ml::SigningKey> key;
  uint64_t timestamp = 0;
  if (req.contains("signing")) {
    key = key_of(req["signing"]);
    timestamp = std::stoull(req["signing"].at("timestamp").get<std::string>());
  }
  const auto frame = ml::encode(*m, from, req.at("sequence").get<uint8_t>(), version,
                                key ? &*key : nullptr, timestamp);
  if (!frame) return {{"error", "not encodable"}};
  return {{"frame", to_hex(*frame)}};
}

template <class M>
json describe_message() {
  const ml::MessageInfo* info = ml::find_message(M::kId);
  json fields = json::array();
  M m{};
  size_t offset = 0;
  ml::detail::in_wire_order(m, [&](auto& field, std::string_view name, bool extension) {
    using T = std::remove_cvref_t<decltype(field)>;
    using S = ml::detail::Shape<T>;
    fields.push_back({{"name", name},
                      {"type", ml::detail::ElementName<typename S::Element>::v},
                      {"length", S::count},
                      {"offset", offset},
                      {"extension", extension}});
    offset += ml::detail::field_size<T>();
  });
  return {{"id", M::kId},
          {"name", M::kName},
          {"crc_extra", info->crc_extra},
          {"min_length", info->min_length},
          {"max_length", info->max_length},
          {"fields", fields}};
}

template <class... Ms>
json describe_all(const std::variant<Ms...>*) {
  return {{"messages", json::array({describe_message<Ms>()...})}};
}

json stats_of(const ml::ParserStats& s) {
  return {{"frames", s.frames},
          {"garbage_bytes", s.garbage_bytes},
          {"bad_checksum", s.bad_checksum},
          {"unknown_message", s.unknown_message},
          {"bad_flags", s.bad_flags},
          {"truncated", s.truncated},
          {"unsigned_refused", s.unsigned_refused},
          {"bad_signature", s.bad_signature},
          {"replayed", s.replayed}};
}

json decode(const json& req) {
  std::optional<ml::SigningKey> key;
  if (req.contains("signing")) key = key_of(req["signing"]);
  ml::Parser parser(key);
  std::vector<ml::Frame> frames;
  parser.push(from_hex(req.at("frames").get<std::string>()), frames);
  json out = {{"frames", json::array()}, {"stats", stats_of(parser.stats())}};
  for (const ml::Frame& f : frames) {
    const auto m = ml::decode(f);
    if (!m) continue;
    json fields = json::object();
    std::visit(
        [&](const auto& msg) {
          // A v1 frame carries no extensions.
          ToJson w{fields, f.version == ml::Version::kV2};
          std::remove_cvref_t<decltype(msg)>::describe(msg, w);
        },
        *m);
    out["frames"].push_back({{"message", std::visit([](const auto& x) { return x.kName; }, *m)},
                             {"version", f.version == ml::Version::kV1 ? 1 : 2},
                             {"system", f.from.system_id},
                             {"component", f.from.component_id},
                             {"sequence", f.sequence},
                             {"signed", f.is_signed},
                             {"link_id", f.link_id},
                             {"timestamp", std::to_string(f.timestamp)},
                             {"payload_length", f.payload.size()},
                             {"fields", fields}});
  }
  return out;
}

}  // namespace

int main() {
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    json answer;
    try {
      const json req = json::parse(line);
      const std::string op = req.at("op").get<std::string>();
      if (op == "describe") {
        answer = describe_all(static_cast<const ml::Message*>(nullptr));
      } else if (op == "encode") {
        answer = encode(req);
      } else if (op == "decode") {
        answer = decode(req);
      } else {
        answer = {{"error", "unknown op '" + op + "'"}};
      }
    } catch (const std::exception& e) {
      answer = {{"error", e.what()}};
    }
    std::cout << answer.dump() << '\n';
  }
  return 0;
}
