#pragma once
/// @file
/// One LCM endpoint for the comms thread (or a client): raw subscriptions whose handlers never let
/// an exception reach LCM, a size cap, typed publishing. Not real-time. On a udpm URL the node
/// receives on its own bounded socket (`UdpmReceiver`) and LCM only publishes, so that no packet
/// can make the process allocate more than the cap. Keep the multicast TTL at 0:
/// docs/interfaces.md, "LCM channels" ("Security", "Hostile input").

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lcm {
class LCM;
}

namespace tactus::comms {

/// Channel names with the configured prefix (several daemons can share a network).
struct Channels {
  std::string command, ack, status, trajectory, event;
  /// With every status: the object estimate, the skill, and (simulator only) the ground truth.
  std::string object, skill, sim_truth;
  static Channels WithPrefix(const std::string& prefix);
};

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

class UdpmReceiver;

class LcmNode {
 public:
  using RawHandler = std::function<void(const void* data, std::size_t size)>;

  /// @throws tactus::Error naming the URL if LCM cannot start.
  explicit LcmNode(const std::string& url, std::size_t max_message_bytes = 1 << 20);
  ~LcmNode();
  LcmNode(const LcmNode&) = delete;
  LcmNode& operator=(const LcmNode&) = delete;

  /// Raw subscription: messages larger than the cap are dropped and counted;
  /// an exception thrown by the handler is caught and counted.
  void Subscribe(const std::string& channel, RawHandler handler);

  /// Dispatches pending messages, waiting at most `timeout_ms`. Returns the
  /// number handled (0 on timeout), or −1 on an LCM error.
  int Handle(int timeout_ms);

  /// Publishes an lcm-gen message. Returns false if LCM refused it.
  template <typename T>
  bool Publish(const std::string& channel, const T& message) {
    const int size = message.getEncodedSize();
    buffer_.resize(static_cast<std::size_t>(size));
    if (message.encode(buffer_.data(), 0, size) != size) return false;
    return PublishBytes(channel, buffer_.data(), buffer_.size());
  }
  bool PublishBytes(const std::string& channel, const void* data, std::size_t size);

  std::uint64_t dropped_oversize() const { return dropped_oversize_; }
  std::uint64_t handler_exceptions() const { return handler_exceptions_; }
  /// Datagrams refused before any handler (malformed, claiming more than the cap, orphan
  /// fragments); udpm only, 0 otherwise.
  std::uint64_t dropped_datagrams() const;

 private:
  struct Subscription;
  std::unique_ptr<lcm::LCM> lcm_;
  std::string url_;
  bool own_receiver_;
  std::unique_ptr<UdpmReceiver> receiver_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::vector<unsigned char> buffer_;
  std::size_t max_bytes_;
  std::uint64_t dropped_oversize_ = 0;
  std::uint64_t handler_exceptions_ = 0;
};

}  // namespace tactus::comms
