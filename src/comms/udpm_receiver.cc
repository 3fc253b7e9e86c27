#include "tactus/comms/udpm_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "tactus/core/error.h"

namespace tactus::comms {
namespace {

constexpr std::uint32_t kMagicShort = 0x4c433032;  // "LC02": a whole message
constexpr std::uint32_t kMagicLong = 0x4c433033;   // "LC03": one fragment of a message
constexpr std::size_t kShortHeader = 8;            // magic, sequence number
constexpr std::size_t kLongHeader = 20;            // + size, offset, fragment number, count
constexpr std::size_t kMaxDatagram = 65536;
constexpr int kMaxDatagramsPerHandle = 64;

std::uint32_t Be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
std::uint16_t Be16(const unsigned char* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

// The NUL-terminated channel name at the start of `data`, or an empty view if there is none
// within LCM's longest name.
std::string_view ChannelAt(const unsigned char* data, std::size_t size) {
  const std::size_t limit = std::min(size, UdpmAssembler::kMaxChannel + 1);
  const auto* end = static_cast<const unsigned char*>(std::memchr(data, 0, limit));
  if (end == nullptr || end == data) return {};
  return {reinterpret_cast<const char*>(data), static_cast<std::size_t>(end - data)};
}

}  // namespace

const char* DatagramVerdictName(DatagramVerdict v) {
  switch (v) {
    case DatagramVerdict::kDelivered: return "delivered";
    case DatagramVerdict::kFragmentKept: return "fragment kept";
    case DatagramVerdict::kMalformed: return "malformed";
    case DatagramVerdict::kOversize: return "oversize";
    case DatagramVerdict::kNotSubscribed: return "not subscribed";
    case DatagramVerdict::kOrphan: return "orphan fragment";
    case DatagramVerdict::kCount: break;
  }
  return "?";
}

UdpmAssembler::UdpmAssembler(std::size_t max_message_bytes, Accept accept, Deliver deliver)
    : max_bytes_(max_message_bytes), accept_(std::move(accept)), deliver_(std::move(deliver)) {}

DatagramVerdict UdpmAssembler::Count(DatagramVerdict v) {
  ++counts_[static_cast<std::size_t>(v)];
  return v;
}

DatagramVerdict UdpmAssembler::Feed(std::uint64_t sender, const unsigned char* data,
                                    std::size_t size) {
  if (size < kShortHeader) return Count(DatagramVerdict::kMalformed);
  const std::uint32_t magic = Be32(data);
  if (magic == kMagicLong) return FeedFragment(sender, data, size);
  if (magic != kMagicShort) return Count(DatagramVerdict::kMalformed);
  const std::string_view channel = ChannelAt(data + kShortHeader, size - kShortHeader);
  if (channel.empty()) return Count(DatagramVerdict::kMalformed);
  const std::size_t offset = kShortHeader + channel.size() + 1;
  const std::size_t payload = size - offset;
  if (payload > max_bytes_) return Count(DatagramVerdict::kOversize);
  if (!accept_(channel)) return Count(DatagramVerdict::kNotSubscribed);
  Count(DatagramVerdict::kDelivered);
  deliver_(channel, data + offset, payload);
  return DatagramVerdict::kDelivered;
}

DatagramVerdict UdpmAssembler::FeedFragment(std::uint64_t sender, const unsigned char* data,
                                            std::size_t size) {
  if (size < kLongHeader) return Count(DatagramVerdict::kMalformed);
  const std::uint32_t seqno = Be32(data + 4);
  const std::uint32_t msg_size = Be32(data + 8);
  const std::uint32_t frag_offset = Be32(data + 12);
  const std::uint16_t frag_no = Be16(data + 16);
  const std::uint16_t frags = Be16(data + 18);
  // The claimed size is checked before anything is allocated for it: the one check LCM lacks.
  if (msg_size > max_bytes_) return Count(DatagramVerdict::kOversize);
  if (frags == 0 || frag_no >= frags) return Count(DatagramVerdict::kMalformed);
  std::size_t body = kLongHeader;
  std::string_view channel;
  if (frag_no == 0) {
    channel = ChannelAt(data + body, size - body);
    if (channel.empty()) return Count(DatagramVerdict::kMalformed);
    body += channel.size() + 1;
  }
  const std::size_t length = size - body;
  if (frag_offset > msg_size || length > msg_size - frag_offset)
    return Count(DatagramVerdict::kMalformed);

  Slot* slot = Find(sender, seqno, msg_size);
  if (slot != nullptr && slot->fragments != frags) return Count(DatagramVerdict::kMalformed);
  if (slot == nullptr) {
    if (frag_no != 0) return Count(DatagramVerdict::kOrphan);  // LCM also needs the first
    if (!accept_(channel)) return Count(DatagramVerdict::kNotSubscribed);
    slot = &Claim(sender);
    slot->used = true;
    slot->sender = sender;
    slot->seqno = seqno;
    slot->size = msg_size;
    slot->fragments = frags;
    slot->received = 0;
    slot->channel.assign(channel);
    slot->data.assign(msg_size, 0);  // ≤ max_bytes_, and the capacity never grows past it
    slot->have.assign(frags, false);
  }
  slot->last_touch = ++clock_;
  std::memcpy(slot->data.data() + frag_offset, data + body, length);
  if (!slot->have[frag_no]) {
    slot->have[frag_no] = true;
    ++slot->received;
  }
  if (slot->received < slot->fragments) return Count(DatagramVerdict::kFragmentKept);
  slot->used = false;
  Count(DatagramVerdict::kDelivered);
  deliver_(slot->channel, slot->data.data(), slot->size);
  return DatagramVerdict::kDelivered;
}

UdpmAssembler::Slot* UdpmAssembler::Find(std::uint64_t sender, std::uint32_t seqno,
                                         std::uint32_t size) {
  for (Slot& s : slots_)
    if (s.used && s.sender == sender && s.seqno == seqno && s.size == size) return &s;
  return nullptr;
}

// A sender reassembles one message at a time (a new one supersedes its unfinished one, as in
// LCM); otherwise a free slot, else the one left untouched longest.
UdpmAssembler::Slot& UdpmAssembler::Claim(std::uint64_t sender) {
  for (Slot& s : slots_)
    if (s.used && s.sender == sender) return s;
  for (Slot& s : slots_)
    if (!s.used) return s;
  return *std::min_element(slots_.begin(), slots_.end(), [](const Slot& a, const Slot& b) {
    return a.last_touch < b.last_touch;
  });
}

std::size_t UdpmAssembler::buffered_bytes() const {
  std::size_t total = 0;
  for (const Slot& s : slots_) total += s.data.capacity() + s.have.capacity() / 8;
  return total;
}

UdpmAddress ParseUdpmUrl(const std::string& url) {
  constexpr std::string_view kScheme = "udpm://";
  if (url.rfind(kScheme, 0) != 0) throw Error("not a udpm URL: '" + url + "'");
  std::string rest = url.substr(kScheme.size());
  std::string options;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    options = rest.substr(q + 1);
    rest.resize(q);
  }
  UdpmAddress a{"239.255.76.67", 7667, 0};  // LCM's defaults
  if (!rest.empty()) {
    const auto colon = rest.find(':');
    a.group = rest.substr(0, colon);
    if (colon != std::string::npos) {
      const std::string port = rest.substr(colon + 1);
      char* end = nullptr;
      const long p = std::strtol(port.c_str(), &end, 10);
      if (port.empty() || *end != '\0' || p < 1 || p > 65535)
        throw Error("udpm URL '" + url + "': port '" + port + "' is not 1..65535");
      a.port = static_cast<std::uint16_t>(p);
    }
  }
  in_addr group{};
  if (inet_pton(AF_INET, a.group.c_str(), &group) != 1 || !IN_MULTICAST(ntohl(group.s_addr)))
    throw Error("udpm URL '" + url + "': '" + a.group + "' is not an IPv4 multicast group");
  std::size_t start = 0;
  while (start < options.size()) {
    const std::size_t amp = std::min(options.find('&', start), options.size());
    const std::string option = options.substr(start, amp - start);
    constexpr std::string_view kRecv = "recv_buf_size=";
    if (option.rfind(kRecv, 0) == 0) {
      const std::string value = option.substr(kRecv.size());
      char* end = nullptr;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || v <= 0 || v > (1 << 30))
        throw Error("udpm URL '" + url + "': recv_buf_size '" + value + "' is not 1..2^30");
      a.recv_buf_size = static_cast<int>(v);
    }
    start = amp + 1;
  }
  return a;
}

UdpmReceiver::UdpmReceiver(const std::string& url, std::size_t max_message_bytes,
                           UdpmAssembler::Accept accept, UdpmAssembler::Deliver deliver)
    : assembler_(max_message_bytes, std::move(accept), std::move(deliver)),
      packet_(kMaxDatagram) {
  const UdpmAddress a = ParseUdpmUrl(url);
  const auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw Error("LCM receive socket for '" + url + "': " + what + ": " + why);
  };
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket");
  const int one = 1;
  // Every LCM process on the host binds the same port; each gets a copy of each datagram.
  if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) fail("SO_REUSEADDR");
  if (a.recv_buf_size > 0 &&
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &a.recv_buf_size, sizeof a.recv_buf_size) != 0)
    fail("SO_RCVBUF");
  sockaddr_in bind_to{};
  bind_to.sin_family = AF_INET;
  bind_to.sin_addr.s_addr = htonl(INADDR_ANY);
  bind_to.sin_port = htons(a.port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&bind_to), sizeof bind_to) != 0) fail("bind");
  ip_mreq join{};
  inet_pton(AF_INET, a.group.c_str(), &join.imr_multiaddr);
  join.imr_interface.s_addr = htonl(INADDR_ANY);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0)
    fail("joining the multicast group");
}

UdpmReceiver::~UdpmReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

int UdpmReceiver::Handle(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, std::max(timeout_ms, 0));
  if (ready < 0) return errno == EINTR ? 0 : -1;
  if (ready == 0) return 0;
  int read = 0;
  while (read < kMaxDatagramsPerHandle) {
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, packet_.data(), packet_.size(), MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) break;
      return read > 0 ? read : -1;
    }
    ++read;
    const std::uint64_t sender =
        (std::uint64_t{ntohl(from.sin_addr.s_addr)} << 16) | ntohs(from.sin_port);
    assembler_.Feed(sender, packet_.data(), static_cast<std::size_t>(n));
  }
  return read;
}

}  // namespace tactus::comms
