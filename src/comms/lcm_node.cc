#include "tactus/comms/lcm_node.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <thread>

#include "tactus/comms/udpm_receiver.h"
#include "tactus/core/error.h"

namespace tactus::comms {

Channels Channels::WithPrefix(const std::string& prefix) {
  return {prefix + "TACTUS_COMMAND", prefix + "TACTUS_COMMAND_ACK", prefix + "TACTUS_STATUS",
          prefix + "TACTUS_TRAJECTORY", prefix + "TACTUS_EVENT",     prefix + "TACTUS_OBJECT",
          prefix + "TACTUS_SKILL",      prefix + "TACTUS_SIM_TRUTH"};
}

struct LcmNode::Subscription {
  LcmNode* node;
  std::string channel;
  RawHandler handler;
  void Dispatch(const void* data, std::size_t size) {
    if (size > node->max_bytes_) {
      ++node->dropped_oversize_;
      return;
    }
    try {
      handler(data, size);
    } catch (...) {
      ++node->handler_exceptions_;  // never into LCM's C dispatch
    }
  }
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& /*channel*/) {
    Dispatch(rbuf->data, rbuf->data_size);
  }
};

LcmNode::LcmNode(const std::string& url, std::size_t max_message_bytes)
    : lcm_(std::make_unique<lcm::LCM>(url)),
      url_(url),
      own_receiver_(url.rfind("udpm://", 0) == 0),
      max_bytes_(max_message_bytes) {
  if (!lcm_->good()) throw Error("cannot start LCM on '" + url + "'");
  if (own_receiver_) ParseUdpmUrl(url);  // a bad group or option fails here, not later
}

LcmNode::~LcmNode() = default;

void LcmNode::Subscribe(const std::string& channel, RawHandler handler) {
  auto sub = std::make_unique<Subscription>(Subscription{this, channel, std::move(handler)});
  if (!own_receiver_) {
    lcm_->subscribe(channel, &Subscription::OnMessage, sub.get());
  } else if (!receiver_) {
    // Exact channel names (LCM's are regular expressions); the handlers run on this thread.
    receiver_ = std::make_unique<UdpmReceiver>(
        url_, max_bytes_,
        [this](std::string_view ch) {
          for (const auto& s : subscriptions_)
            if (s->channel == ch) return true;
          return false;
        },
        [this](std::string_view ch, const unsigned char* data, std::size_t size) {
          for (const auto& s : subscriptions_)
            if (s->channel == ch) s->Dispatch(data, size);
        });
  }
  subscriptions_.push_back(std::move(sub));
}

int LcmNode::Handle(int timeout_ms) {
  if (!own_receiver_) return lcm_->handleTimeout(timeout_ms);
  if (receiver_) return receiver_->Handle(timeout_ms);
  // Nothing subscribed: never let LCM open its receive socket (handleTimeout would).
  std::this_thread::sleep_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
  return 0;
}

std::uint64_t LcmNode::dropped_datagrams() const {
  if (!receiver_) return 0;
  const UdpmAssembler& a = receiver_->assembler();
  return a.count(DatagramVerdict::kMalformed) + a.count(DatagramVerdict::kOversize) +
         a.count(DatagramVerdict::kOrphan);
}

bool LcmNode::PublishBytes(const std::string& channel, const void* data, std::size_t size) {
  return lcm_->publish(channel, data, static_cast<unsigned int>(size)) == 0;
}

}  // namespace tactus::comms
