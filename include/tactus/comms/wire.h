#pragma once
/// @file
/// Guarded decoding of LCM messages: the size (or a size cap) and the fingerprint are checked
/// before lcm-gen's decoder runs, inside try/catch; no exception leaves these functions. Why:
/// docs/interfaces.md, "LCM channels" ("Hostile input").

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <tactus_lcm/trajectory_t.hpp>

#include "tactus/control/trajectory.h"

namespace tactus::comms {

enum class DecodeStatus : std::uint8_t {
  kOk,
  kWrongSize,         ///< not the type's exact size (or over the cap)
  kWrongFingerprint,  ///< another type, or another version of it
  kBadLength,         ///< a length field out of bounds or inconsistent
  kDecodeFailed,      ///< the generated decoder refused or threw
};

const char* DecodeStatusName(DecodeStatus s);

namespace detail {
inline std::int64_t ReadBigEndian64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<std::int64_t>(v);
}
// Runs lcm-gen's decoder on bytes already checked; no exception escapes.
template <typename T>
DecodeStatus DecodeChecked(const void* data, std::size_t size, T* out) noexcept {
  try {
    if (out->decode(data, 0, static_cast<int>(size)) != static_cast<int>(size))
      return DecodeStatus::kDecodeFailed;
  } catch (...) {
    return DecodeStatus::kDecodeFailed;
  }
  return DecodeStatus::kOk;
}
inline std::int32_t ReadBigEndian32(const unsigned char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
  return static_cast<std::int32_t>(v);
}
}  // namespace detail

/// Decodes a message of a fixed-size LCM type T (no variable-length arrays or
/// strings), checking the exact size and the fingerprint first.
template <typename T>
DecodeStatus DecodeFixed(const void* data, std::size_t size, T* out) noexcept {
  static const auto expected = static_cast<std::size_t>(T().getEncodedSize());
  if (data == nullptr || size != expected) return DecodeStatus::kWrongSize;
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (detail::ReadBigEndian64(bytes) != T::getHash()) return DecodeStatus::kWrongFingerprint;
  return detail::DecodeChecked(data, size, out);
}

/// Decodes a trajectory with at most `max_samples` samples.
DecodeStatus DecodeTrajectory(const void* data, std::size_t size, int max_samples,
                              tactus_lcm::trajectory_t* out) noexcept;

/// A trajectory_t message's fixed part and one sample's share of it [bytes].
inline constexpr std::size_t kTrajectoryHeaderBytes = 8 + 8 + 8 + 24 + 4 * 4 + 8 + 4;
inline constexpr std::size_t kTrajectorySampleBytes = 8 * 25;
/// The cap of one TACTUS_TRAJECTORY message: under LCM's largest unfragmented message, so
/// each chunk is one UDP datagram (a 2 MB plan in 256 KiB messages lost its later chunks to
/// a receiver's default 208 KiB socket buffer; paced datagrams do not).
inline constexpr std::size_t kMaxTrajectoryMessageBytes = 60 * 1024;

/// A released plan as trajectory_t messages of at most `max_bytes` each: consecutive
/// samples, every one kept, in order (chunk 0..chunks-1). Allocates: the planner thread's.
std::vector<tactus_lcm::trajectory_t> TrajectoryChunks(
    std::int64_t plan_id, const char* kind, const control::BenchTrajectory& plan,
    std::int64_t utime, std::size_t max_bytes = kMaxTrajectoryMessageBytes);

/// Copies a NUL-padded int8 text field into a std::string-free buffer.
template <std::size_t N>
void SetText(std::int8_t (&field)[N], const char* text) noexcept {
  std::size_t i = 0;
  for (; i + 1 < N && text[i] != '\0'; ++i) field[i] = static_cast<std::int8_t>(text[i]);
  for (; i < N; ++i) field[i] = 0;
}

}  // namespace tactus::comms
