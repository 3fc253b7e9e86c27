#include "tactus/comms/udpm_receiver.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "tactus/core/error.h"

namespace tactus::comms {
namespace {

using Bytes = std::vector<unsigned char>;

void Put32(Bytes& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<unsigned char>(v >> s));
}
void Put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<unsigned char>(v >> 8));
  b.push_back(static_cast<unsigned char>(v));
}
void PutText(Bytes& b, const std::string& s, bool terminate = true) {
  b.insert(b.end(), s.begin(), s.end());
  if (terminate) b.push_back(0);
}

// LCM's wire format, written independently of the parser under test.
Bytes Whole(std::uint32_t seqno, const std::string& channel, const std::string& payload) {
  Bytes b;
  Put32(b, 0x4c433032);
  Put32(b, seqno);
  PutText(b, channel);
  PutText(b, payload, false);
  return b;
}
Bytes Fragment(std::uint32_t seqno, std::uint32_t size, std::uint32_t offset, std::uint16_t no,
               std::uint16_t count, const std::string& channel, const std::string& data) {
  Bytes b;
  Put32(b, 0x4c433033);
  Put32(b, seqno);
  Put32(b, size);
  Put32(b, offset);
  Put16(b, no);
  Put16(b, count);
  if (no == 0) PutText(b, channel);
  PutText(b, data, false);
  return b;
}

struct Received {
  std::string channel, payload;
};

class UdpmAssemblerTest : public ::testing::Test {
 protected:
  static constexpr std::size_t kCap = 4096;
  UdpmAssembler a_{kCap, [](std::string_view ch) { return ch == "CMD" || ch == "BIG"; },
                   [this](std::string_view ch, const unsigned char* d, std::size_t n) {
                     got_.push_back({std::string(ch), std::string(d, d + n)});
                   }};
  std::vector<Received> got_;
  DatagramVerdict Feed(const Bytes& b, std::uint64_t sender = 1) {
    return a_.Feed(sender, b.data(), b.size());
  }
};

TEST_F(UdpmAssemblerTest, AWholeMessageIsDeliveredOnItsChannel) {
  EXPECT_EQ(Feed(Whole(7, "CMD", "hello")), DatagramVerdict::kDelivered);
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_[0].channel, "CMD");
  EXPECT_EQ(got_[0].payload, "hello");
  EXPECT_EQ(Feed(Whole(8, "OTHER", "x")), DatagramVerdict::kNotSubscribed);
  // Exact names: LCM would read "CM." as a regular expression.
  EXPECT_EQ(Feed(Whole(9, "CM.", "x")), DatagramVerdict::kNotSubscribed);
  EXPECT_EQ(got_.size(), 1u);
}

TEST_F(UdpmAssemblerTest, AFragmentClaiming256MBIsDroppedAtItsHeaderAndCostsNothing) {
  // The packet that locked 256 MB in LCM 1.3.1: 1 KB claiming a 2^28-byte message.
  EXPECT_EQ(Feed(Fragment(1, 1u << 28, 0, 0, 4096, "CMD", std::string(1000, 'x'))),
            DatagramVerdict::kOversize);
  EXPECT_EQ(a_.buffered_bytes(), 0u);
  EXPECT_EQ(Feed(Whole(2, "CMD", std::string(kCap + 1, 'x'))), DatagramVerdict::kOversize);
  EXPECT_TRUE(got_.empty());
  EXPECT_EQ(a_.count(DatagramVerdict::kOversize), 2u);
}

TEST_F(UdpmAssemblerTest, FragmentsReassembleInAnyOrderAfterTheFirstAndDuplicatesDoNotCount) {
  const std::string msg = "abcdefghij";  // three fragments: abc, def, ghij
  EXPECT_EQ(Feed(Fragment(5, 10, 0, 0, 3, "BIG", "abc")), DatagramVerdict::kFragmentKept);
  EXPECT_EQ(Feed(Fragment(5, 10, 6, 2, 3, "", "ghij")), DatagramVerdict::kFragmentKept);
  EXPECT_EQ(Feed(Fragment(5, 10, 6, 2, 3, "", "ghij")), DatagramVerdict::kFragmentKept);
  EXPECT_TRUE(got_.empty());
  EXPECT_EQ(Feed(Fragment(5, 10, 3, 1, 3, "", "def")), DatagramVerdict::kDelivered);
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_[0].channel, "BIG");
  EXPECT_EQ(got_[0].payload, msg);
}

TEST_F(UdpmAssemblerTest, InconsistentFragmentsAreMalformedOrOrphansAndNeverWriteOutOfBounds) {
  EXPECT_EQ(Feed(Fragment(1, 10, 0, 1, 3, "", "abc")), DatagramVerdict::kOrphan);
  EXPECT_EQ(Feed(Fragment(1, 10, 0, 3, 3, "", "abc")), DatagramVerdict::kMalformed);  // no ≥ count
  EXPECT_EQ(Feed(Fragment(1, 10, 0, 0, 0, "CMD", "abc")), DatagramVerdict::kMalformed);
  EXPECT_EQ(Feed(Fragment(1, 10, 8, 0, 2, "CMD", "abc")), DatagramVerdict::kMalformed);  // past end
  EXPECT_EQ(Feed(Fragment(1, 10, 0xFFFFFFF0u, 0, 2, "CMD", "abc")), DatagramVerdict::kMalformed);
  ASSERT_EQ(Feed(Fragment(2, 10, 0, 0, 2, "CMD", "abcde")), DatagramVerdict::kFragmentKept);
  EXPECT_EQ(Feed(Fragment(2, 10, 5, 1, 3, "", "fghij")), DatagramVerdict::kMalformed);  // count
  EXPECT_EQ(Feed(Fragment(2, 10, 7, 1, 2, "", "fghij")), DatagramVerdict::kMalformed);  // overrun
  Bytes no_nul;
  Put32(no_nul, 0x4c433032);
  Put32(no_nul, 1);
  PutText(no_nul, std::string(200, 'C'), false);
  EXPECT_EQ(Feed(no_nul), DatagramVerdict::kMalformed);
  EXPECT_EQ(Feed(Bytes{0x4c, 0x43, 0x30}), DatagramVerdict::kMalformed);
  EXPECT_EQ(Feed(Whole(1, std::string(64, 'C'), "x")), DatagramVerdict::kMalformed);  // > 63
  EXPECT_TRUE(got_.empty());
}

TEST_F(UdpmAssemblerTest, AnUnwantedChannelGetsNoBuffer) {
  EXPECT_EQ(Feed(Fragment(1, kCap, 0, 0, 4, "OTHER", "abc")), DatagramVerdict::kNotSubscribed);
  EXPECT_EQ(a_.buffered_bytes(), 0u);
}

TEST_F(UdpmAssemblerTest, AHostileStreamNeverHoldsMoreThanTheSlotsAndAMessageStillGetsThrough) {
  // 200,000 crafted datagrams from 10,000 senders: sizes, offsets, counts and magic at random.
  std::mt19937_64 rng(21);
  const std::size_t bound = UdpmAssembler::kSlots * (kCap + 65536 / 8);
  for (int i = 0; i < 200'000; ++i) {
    const auto r = [&](std::uint64_t n) { return static_cast<std::uint32_t>(rng() % n); };
    const std::uint32_t size = r(4) == 0 ? static_cast<std::uint32_t>(rng()) : r(kCap + 1);
    const auto count = static_cast<std::uint16_t>(r(4) == 0 ? r(65536) : 1 + r(8));
    const auto no = static_cast<std::uint16_t>(r(3) == 0 ? 0 : r(count + 2u));
    Bytes b = r(5) == 0 ? Whole(r(8), r(2) ? "CMD" : "X", std::string(r(64), 'w'))
                        : Fragment(r(8), size, r(std::uint64_t{size} + 2), no, count, r(2) ? "BIG" : "Y",
                                   std::string(r(1200), 'f'));
    if (r(10) == 0) b.resize(r(static_cast<std::uint32_t>(b.size()) + 1));  // truncated
    if (r(10) == 0 && !b.empty()) b[r(static_cast<std::uint32_t>(b.size()))] ^= 0xFF;
    a_.Feed(r(10'000), b.data(), b.size());
    ASSERT_LE(a_.buffered_bytes(), bound) << "after datagram " << i;
  }
  got_.clear();
  EXPECT_EQ(Feed(Whole(1, "CMD", "reset"), 99'999), DatagramVerdict::kDelivered);
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_[0].payload, "reset");
}

TEST(UdpmUrlTest, ParsesGroupPortAndReceiveBufferAndNamesWhatIsWrong) {
  const UdpmAddress d = ParseUdpmUrl("udpm://");
  EXPECT_EQ(d.group, "239.255.76.67");
  EXPECT_EQ(d.port, 7667);
  const UdpmAddress a = ParseUdpmUrl("udpm://239.1.2.3:9000?ttl=0&recv_buf_size=262144");
  EXPECT_EQ(a.group, "239.1.2.3");
  EXPECT_EQ(a.port, 9000);
  EXPECT_EQ(a.recv_buf_size, 262144);
  for (const char* bad : {"memq://", "udpm://10.0.0.1:7667", "udpm://239.1.2.3:0",
                          "udpm://239.1.2.3:70000", "udpm://239.1.2.3:76x",
                          "udpm://239.1.2.3:7667?recv_buf_size=-1", "udpm://nonsense:1"}) {
    EXPECT_THROW(ParseUdpmUrl(bad), tactus::Error) << bad;
  }
  try {
    ParseUdpmUrl("udpm://10.0.0.1:7667");
  } catch (const tactus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'10.0.0.1' is not an IPv4 multicast group"),
              std::string::npos)
        << e.what();
  }
}

// LCM's own sender against our receiver, whole and fragmented. Needs multicast on loopback:
// run inside the namespace of tests/apps/daemon_lcm_flood_test.sh, which sets
// TACTUS_MULTICAST_OK=1 (and then a skip would be a failure of the script).
TEST(UdpmReceiverTest, ReceivesWhatLcmItselfSendsWholeAndFragmented) {
  if (std::getenv("TACTUS_MULTICAST_OK") == nullptr)
    GTEST_SKIP() << "needs multicast on loopback: run by tests/apps/daemon_lcm_flood_test.sh";
  const std::string url = "udpm://239.255.76.67:7671?ttl=0";
  std::vector<Received> got;
  UdpmReceiver rx(url, 1 << 20, [](std::string_view ch) { return ch == "BIG" || ch == "SMALL"; },
                  [&](std::string_view ch, const unsigned char* d, std::size_t n) {
                    got.push_back({std::string(ch), std::string(d, d + n)});
                  });
  lcm::LCM tx(url);
  ASSERT_TRUE(tx.good());
  std::string big(100'000, '\0');  // 2 fragments (LCM sends up to ~64 KB whole)
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 251);
  ASSERT_EQ(tx.publish("SMALL", "hi", 2), 0);
  ASSERT_EQ(tx.publish("BIG", big.data(), static_cast<unsigned>(big.size())), 0);
  ASSERT_EQ(tx.publish("NOBODY", "x", 1), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) rx.Handle(50);
  const auto n = [&](DatagramVerdict v) { return rx.assembler().count(v); };
  ASSERT_EQ(got.size(), 2u) << "kept " << n(DatagramVerdict::kFragmentKept) << ", malformed "
                            << n(DatagramVerdict::kMalformed) << ", orphans "
                            << n(DatagramVerdict::kOrphan);
  EXPECT_EQ(got[0].channel, "SMALL");
  EXPECT_EQ(got[0].payload, "hi");
  EXPECT_EQ(got[1].channel, "BIG");
  EXPECT_TRUE(got[1].payload == big) << "reassembled " << got[1].payload.size() << " bytes";
  EXPECT_GT(rx.assembler().count(DatagramVerdict::kFragmentKept), 0u);  // it was fragmented
}

}  // namespace
}  // namespace tactus::comms
