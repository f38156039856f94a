#pragma once
/// How a message's fields become payload bytes, derived from one description
/// per message: its `describe` lists the fields in the order and with the
/// names and types of the message's definition in common.xml (minimal.xml for
/// HEARTBEAT), and an `extensions()` marker where the definition has
/// `<extensions/>`. From it come, by the rules of the MAVLink serialization
/// specification (mavlink.io/en/guide/serialization.html):
///   - the wire order: the fields before the marker sorted by the size of
///     their (element) type, largest first, keeping the definition's order
///     among equals; then the extension fields in the definition's order;
///   - the CRC_EXTRA byte, a checksum of the message's name and its
///     non-extension fields' types and names in wire order (array fields
///     add their length as one byte);
///   - the payload's minimum (no extensions) and maximum length.
/// All fields are little-endian.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>

#include "aerie/mavlink/crc.hpp"

namespace aerie::mavlink {

/// Writes `v` little-endian at out[at...] and advances `at`.
template <class U, size_t N>
constexpr void put_le(U v, std::array<uint8_t, N>& out, size_t& at) {
  for (size_t i = 0; i < sizeof(U); ++i) out[at++] = static_cast<uint8_t>(v >> (8 * i));
}

/// Reads a little-endian U at bytes[at...] (zero beyond the end) and advances `at`.
template <class U>
constexpr U get_le(std::span<const uint8_t> bytes, size_t& at) {
  U v = 0;
  for (size_t i = 0; i < sizeof(U); ++i, ++at) {
    if (at < bytes.size())
      v = static_cast<U>(v | static_cast<U>(static_cast<U>(bytes[at]) << (8 * i)));
  }
  return v;
}

namespace detail {

template <class T>
struct ElementName;
template <>
struct ElementName<uint8_t> {
  static constexpr std::string_view v = "uint8_t";
};
template <>
struct ElementName<int8_t> {
  static constexpr std::string_view v = "int8_t";
};
template <>
struct ElementName<uint16_t> {
  static constexpr std::string_view v = "uint16_t";
};
template <>
struct ElementName<int16_t> {
  static constexpr std::string_view v = "int16_t";
};
template <>
struct ElementName<uint32_t> {
  static constexpr std::string_view v = "uint32_t";
};
template <>
struct ElementName<int32_t> {
  static constexpr std::string_view v = "int32_t";
};
template <>
struct ElementName<uint64_t> {
  static constexpr std::string_view v = "uint64_t";
};
template <>
struct ElementName<int64_t> {
  static constexpr std::string_view v = "int64_t";
};
template <>
struct ElementName<float> {
  static constexpr std::string_view v = "float";
};
template <>
struct ElementName<double> {
  static constexpr std::string_view v = "double";
};
template <>
struct ElementName<char> {
  static constexpr std::string_view v = "char";
};

/// A field's element type and array length (0: not an array).
template <class T>
struct Shape {
  using Element = T;
  static constexpr size_t count = 0;
};
template <class T, size_t N>
struct Shape<std::array<T, N>> {
  using Element = T;
  static constexpr size_t count = N;
};

template <class T>
constexpr size_t element_size() {
  return sizeof(typename Shape<std::remove_const_t<T>>::Element);
}
template <class T>
constexpr size_t field_size() {
  using S = Shape<std::remove_const_t<T>>;
  return sizeof(typename S::Element) * (S::count == 0 ? 1 : S::count);
}

/// Passes each field of one size class (`size`; 0: the extensions) to `fn`.
template <class Fn>
struct SizeClassVisitor {
  Fn& fn;
  size_t size;
  bool in_extensions = false;
  constexpr void extensions() { in_extensions = true; }
  template <class T>
  constexpr void operator()(T& field, std::string_view name) {
    if (size == 0 ? in_extensions : (!in_extensions && element_size<T>() == size))
      fn(field, name, in_extensions);
  }
};

/// Walks the fields in wire order: `fn(field, name, is_extension)` once per
/// non-extension field, largest element size first, then once per extension.
template <class M, class Fn>
constexpr void in_wire_order(M& m, Fn&& fn) {
  for (size_t size : {size_t{8}, size_t{4}, size_t{2}, size_t{1}, size_t{0}}) {
    SizeClassVisitor<std::remove_reference_t<Fn>> v{fn, size};
    std::remove_const_t<M>::describe(m, v);
  }
}

}  // namespace detail

/// CRC_EXTRA of message M (see above).
template <class M>
constexpr uint8_t crc_extra() {
  M m{};
  uint16_t crc = crc_accumulate(M::kName, kCrcInit);
  crc = crc_accumulate(uint8_t{' '}, crc);
  detail::in_wire_order(m, [&](auto& field, std::string_view name, bool extension) {
    if (extension) return;
    using T = std::remove_reference_t<decltype(field)>;
    using S = detail::Shape<std::remove_const_t<T>>;
    crc = crc_accumulate(detail::ElementName<typename S::Element>::v, crc);
    crc = crc_accumulate(uint8_t{' '}, crc);
    crc = crc_accumulate(name, crc);
    crc = crc_accumulate(uint8_t{' '}, crc);
    if (S::count > 0) crc = crc_accumulate(static_cast<uint8_t>(S::count), crc);
  });
  return static_cast<uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

/// Payload length without (min) and with (max) the extension fields.
template <class M>
constexpr size_t payload_length(bool with_extensions) {
  M m{};
  size_t n = 0;
  detail::in_wire_order(m, [&](auto& field, std::string_view, bool extension) {
    if (!extension || with_extensions)
      n += detail::field_size<std::remove_reference_t<decltype(field)>>();
  });
  return n;
}

/// The full payload (extensions included, nothing truncated) of `m`.
template <class M>
std::array<uint8_t, payload_length<M>(true)> encode_payload(const M& m) {
  std::array<uint8_t, payload_length<M>(true)> out{};
  size_t at = 0;
  const auto put = [&](auto element) {
    using E = decltype(element);
    if constexpr (std::is_same_v<E, float>) {
      put_le(std::bit_cast<uint32_t>(element), out, at);
    } else if constexpr (std::is_same_v<E, double>) {
      put_le(std::bit_cast<uint64_t>(element), out, at);
    } else {
      put_le(static_cast<std::make_unsigned_t<E>>(element), out, at);
    }
  };
  detail::in_wire_order(m, [&](const auto& field, std::string_view, bool) {
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (detail::Shape<T>::count == 0) {
      put(field);
    } else {
      for (const auto& e : field) put(e);
    }
  });
  return out;
}

/// `m` from a payload of any length: bytes beyond its end read as zero (the
/// MAVLink 2 truncation of trailing zeros, and a sender with fewer
/// extensions); bytes beyond the message's maximum length are ignored (a
/// sender with more).
template <class M>
M decode_payload(std::span<const uint8_t> payload) {
  M m{};
  size_t at = 0;
  const auto get = [&](auto& element) {
    using E = std::remove_reference_t<decltype(element)>;
    if constexpr (std::is_same_v<E, float>) {
      element = std::bit_cast<float>(get_le<uint32_t>(payload, at));
    } else if constexpr (std::is_same_v<E, double>) {
      element = std::bit_cast<double>(get_le<uint64_t>(payload, at));
    } else {
      element = static_cast<E>(get_le<std::make_unsigned_t<E>>(payload, at));
    }
  };
  detail::in_wire_order(m, [&](auto& field, std::string_view, bool) {
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (detail::Shape<T>::count == 0) {
      get(field);
    } else {
      for (auto& e : field) get(e);
    }
  });
  return m;
}

}  // namespace aerie::mavlink
