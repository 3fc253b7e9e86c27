#pragma once
/// @file
/// Receiving LCM's UDP-multicast wire format on a socket of our own, with memory bounded before
/// a byte is believed. LCM 1.3.1 allocates whatever size a fragment header claims (up to
/// 256 MB) and, under mlockall, commits it at once; one 1 KB packet grew tactusd's locked
/// memory by 256 MB. Here a message larger than the cap is dropped at its header, at most
/// `kSlots` messages are reassembled at once, and all buffers together never exceed
/// kSlots × cap. LCM still publishes (lcm-logger and lcm-spy see every channel, ours
/// included); it only never receives. Why and what it costs: docs/interfaces.md, "LCM
/// channels" ("Hostile input").

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace tactus::comms {

/// What `UdpmAssembler` did with one datagram (counted by kind).
enum class DatagramVerdict : std::uint8_t {
  kDelivered,      ///< a whole message, handed on
  kFragmentKept,   ///< part of a message being reassembled
  kMalformed,      ///< too short, bad magic, no channel terminator, fields inconsistent
  kOversize,       ///< claims a message larger than the cap: dropped at its header
  kNotSubscribed,  ///< a channel nobody here listens to
  kOrphan,         ///< a later fragment of a message whose first was not seen (or evicted)
  kCount,
};

const char* DatagramVerdictName(DatagramVerdict v);

/// LCM's udpm packet format (LC02 whole, LC03 fragment) to messages, without sockets, so that
/// it can be tested with crafted bytes. Not thread-safe; one per receiving thread.
class UdpmAssembler {
 public:
  using Deliver = std::function<void(std::string_view channel, const unsigned char* data,
                                     std::size_t size)>;
  using Accept = std::function<bool(std::string_view channel)>;
  static constexpr std::size_t kSlots = 4;         ///< messages reassembled at once
  static constexpr std::size_t kMaxChannel = 63;   ///< LCM's longest channel name

  /// `max_message_bytes`: the largest payload accepted; `accept` says whether a channel is
  /// wanted (checked at the first fragment, so an unwanted message costs no buffer).
  UdpmAssembler(std::size_t max_message_bytes, Accept accept, Deliver deliver);

  /// One datagram from `sender` (any stable key for the sending socket, e.g. address and
  /// port). Never throws on hostile bytes; a throwing `deliver` propagates.
  DatagramVerdict Feed(std::uint64_t sender, const unsigned char* data, std::size_t size);

  /// Bytes held by the reassembly buffers now (capacity, not size): ≤ kSlots × cap.
  std::size_t buffered_bytes() const;
  std::uint64_t count(DatagramVerdict v) const { return counts_[static_cast<std::size_t>(v)]; }

 private:
  struct Slot {
    bool used = false;
    std::uint64_t sender = 0;
    std::uint32_t seqno = 0;
    std::uint32_t size = 0;
    std::uint16_t fragments = 0;
    std::uint16_t received = 0;
    std::uint64_t last_touch = 0;
    std::string channel;
    std::vector<unsigned char> data;
    std::vector<bool> have;
  };
  DatagramVerdict FeedFragment(std::uint64_t sender, const unsigned char* data, std::size_t size);
  DatagramVerdict Count(DatagramVerdict v);
  Slot* Find(std::uint64_t sender, std::uint32_t seqno, std::uint32_t size);
  Slot& Claim(std::uint64_t sender);

  std::size_t max_bytes_;
  Accept accept_;
  Deliver deliver_;
  std::array<Slot, kSlots> slots_{};
  std::uint64_t clock_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(DatagramVerdict::kCount)> counts_{};
};

/// The group and port of a `udpm://GROUP:PORT?...` URL, and its `recv_buf_size` if given.
struct UdpmAddress {
  std::string group;
  std::uint16_t port = 0;
  int recv_buf_size = 0;  ///< 0: the kernel's default
};
/// @throws tactus::Error naming the URL if it is not a udpm URL with an IPv4 multicast group.
UdpmAddress ParseUdpmUrl(const std::string& url);

/// A socket joined to the group (shared with every other LCM process on the port, as LCM's own
/// receivers do), feeding an `UdpmAssembler`. Not real-time: the comms thread's.
class UdpmReceiver {
 public:
  /// @throws tactus::Error naming the URL and the system error if the socket cannot be set up.
  UdpmReceiver(const std::string& url, std::size_t max_message_bytes,
               UdpmAssembler::Accept accept, UdpmAssembler::Deliver deliver);
  ~UdpmReceiver();
  UdpmReceiver(const UdpmReceiver&) = delete;
  UdpmReceiver& operator=(const UdpmReceiver&) = delete;

  /// Waits at most `timeout_ms` for a datagram, then reads every one waiting (at most 64).
  /// Returns how many were read (0 on timeout), or −1 on a socket error.
  int Handle(int timeout_ms);
  const UdpmAssembler& assembler() const { return assembler_; }

 private:
  int fd_ = -1;
  UdpmAssembler assembler_;
  std::vector<unsigned char> packet_;
};

}  // namespace tactus::comms
