// FNV-1a, 64 bit, applied to 8-byte little-endian words (then to the remaining bytes one by
// one): eight times fewer multiplies than byte-wise FNV for the large messages (scans, images).
// Used for per-frame channel hashes, the run hash and log record digests: fast, stable across
// builds and platforms, no dependency. Not cryptographic; it detects divergence and corruption,
// not tampering.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>

namespace toponav::exec {

class Hasher {
 public:
  static constexpr uint64_t kOffsetBasis = 14695981039346656037ULL;
  static constexpr uint64_t kPrime = 1099511628211ULL;

  void AddBytes(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
      uint64_t word = 0;
      std::memcpy(&word, bytes + i, 8);
      state_ = (state_ ^ word) * kPrime;
      state_ ^= state_ >> 29;  // FNV's low bits mix poorly across whole words
    }
    for (; i < size; ++i) {
      state_ = (state_ ^ bytes[i]) * kPrime;
    }
  }

  // Arithmetic values and enums by their object bytes (no padding in these types).
  template <typename T>
  requires(std::is_arithmetic_v<T> || std::is_enum_v<T>) void Add(T value) {
    AddBytes(&value, sizeof(value));
  }

  template <typename T, size_t N>
  requires(std::is_arithmetic_v<T>) void Add(const std::array<T, N>& values) {
    AddBytes(values.data(), sizeof(T) * N);
  }

  void Add(std::string_view text) {
    Add(static_cast<uint64_t>(text.size()));
    AddBytes(text.data(), text.size());
  }

  uint64_t digest() const { return state_; }

 private:
  uint64_t state_ = kOffsetBasis;
};

// Message types hash field by field (padding bytes are indeterminate, so a struct's object
// representation is never hashed whole). A message type provides
//   void HashInto(Hasher& h) const;
template <typename T>
concept Hashable = requires(const T& value, Hasher& h) {
  value.HashInto(h);
};

}  // namespace toponav::exec
