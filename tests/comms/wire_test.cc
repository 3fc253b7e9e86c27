#include "tactus/comms/wire.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tactus_lcm/command_ack_t.hpp>
#include <tactus_lcm/command_t.hpp>

#include "alloc_counter.h"

namespace tactus::comms {
namespace {

template <typename T>
std::vector<unsigned char> Encode(const T& m) {
  std::vector<unsigned char> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

TEST(WireTest, FixedSizeCommandRoundTrips) {
  tactus_lcm::command_t c{};
  c.client_id = 7;
  c.seq = 3;
  c.kind = 6;
  c.angle = 0.5;
  const auto bytes = Encode(c);
  tactus_lcm::command_t out{};
  ASSERT_EQ(DecodeFixed(bytes.data(), bytes.size(), &out), DecodeStatus::kOk);
  EXPECT_EQ(out.client_id, 7);
  EXPECT_EQ(out.angle, 0.5);
}

TEST(WireTest, RejectsWrongSizesAndOtherTypes) {
  const auto bytes = Encode(tactus_lcm::command_t{});
  tactus_lcm::command_t out{};
  EXPECT_EQ(DecodeFixed(bytes.data(), bytes.size() - 1, &out), DecodeStatus::kWrongSize);
  std::vector<unsigned char> longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(DecodeFixed(longer.data(), longer.size(), &out), DecodeStatus::kWrongSize);
  EXPECT_EQ(DecodeFixed(nullptr, 0, &out), DecodeStatus::kWrongSize);
  std::vector<unsigned char> other = bytes;
  other[0] ^= 0xFF;  // another fingerprint
  EXPECT_EQ(DecodeFixed(other.data(), other.size(), &out), DecodeStatus::kWrongFingerprint);
}

TEST(WireTest, RandomGarbageNeverThrowsOrDecodes) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 600);
  tactus_lcm::command_t out{};
  tactus_lcm::trajectory_t traj;
  for (int k = 0; k < 20000; ++k) {
    std::vector<unsigned char> b(static_cast<std::size_t>(len(rng)));
    for (auto& x : b) x = static_cast<unsigned char>(byte(rng));
    EXPECT_NE(DecodeFixed(b.data(), b.size(), &out), DecodeStatus::kOk);
    EXPECT_NE(DecodeTrajectory(b.data(), b.size(), 10000, &traj), DecodeStatus::kOk);
  }
}

// The hostile case of docs/interfaces.md "Hostile input": a length field claiming −1 or 5·10⁷
// samples must be refused before the generated decoder allocates.
TEST(WireTest, CraftedTrajectoryLengthsAreRefusedWithoutAllocating) {
  tactus_lcm::trajectory_t t;
  t.num_samples = 2;
  t.time = {0.0, 0.1};
  t.joints.assign(2, std::vector<double>(24, 0.0));
  auto bytes = Encode(t);
  tactus_lcm::trajectory_t out;
  ASSERT_EQ(DecodeTrajectory(bytes.data(), bytes.size(), 100, &out), DecodeStatus::kOk);
  EXPECT_EQ(out.num_samples, 2);
  const std::size_t n_offset = kTrajectoryHeaderBytes - 4;
  for (std::int32_t claim : {-1, 50'000'000, 3}) {
    auto evil = bytes;
    for (int i = 0; i < 4; ++i)
      evil[n_offset + static_cast<std::size_t>(i)] =
          static_cast<unsigned char>(static_cast<std::uint32_t>(claim) >> (24 - 8 * i));
    tactus::testing::AllocationCounter counter;
    EXPECT_EQ(DecodeTrajectory(evil.data(), evil.size(), 100, &out), DecodeStatus::kBadLength)
        << claim;
    EXPECT_EQ(counter.count(), 0u) << claim;
  }
  EXPECT_EQ(DecodeTrajectory(bytes.data(), bytes.size(), 1, &out),
            DecodeStatus::kBadLength);  // over the cap
}

// A released plan goes out in chunks of at most 60 KiB (one datagram each), every sample kept
// in order: a plan of 3,000 samples (600 KB, a 30 deg step's size class) is ten messages that
// reassemble to it, each of them decodable under a cap a client would set.
TEST(WireTest, APlanComesInChunksUnderTheCapThatReassembleToIt) {
  control::BenchTrajectory plan;
  plan.segment_time_s = 0.008;
  for (int k = 0; k < 3000; ++k) {
    plan.time_s.push_back(0.008 * k);
    control::BenchJoints q;
    for (std::size_t f = 0; f < 4; ++f)
      for (int j = 0; j < 6; ++j) q[f][j] = 1e-4 * k + 0.01 * static_cast<double>(f * 6 + j);
    plan.q.push_back(q);
  }
  const auto chunks = TrajectoryChunks(42, "rotate", plan, 1234);
  ASSERT_EQ(chunks.size(), 10u);  // 306 samples of 200 B in each 60 KiB
  std::vector<double> time;
  std::vector<std::vector<double>> joints;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    const auto bytes = Encode(chunks[c]);
    EXPECT_LE(bytes.size(), kMaxTrajectoryMessageBytes);
    tactus_lcm::trajectory_t out;
    ASSERT_EQ(DecodeTrajectory(bytes.data(), bytes.size(), 400, &out), DecodeStatus::kOk);
    EXPECT_EQ(out.plan_id, 42);
    EXPECT_EQ(out.chunk, static_cast<std::int32_t>(c));
    EXPECT_EQ(out.chunks, 10);
    EXPECT_EQ(out.total_samples, 3000);
    EXPECT_EQ(out.first_sample, static_cast<std::int32_t>(time.size()));
    EXPECT_EQ(out.segment_time, 0.008);
    EXPECT_STREQ(reinterpret_cast<const char*>(out.kind), "rotate");
    time.insert(time.end(), out.time.begin(), out.time.end());
    joints.insert(joints.end(), out.joints.begin(), out.joints.end());
  }
  ASSERT_EQ(time, plan.time_s);
  for (std::size_t k = 0; k < plan.q.size(); k += 997)
    for (std::size_t f = 0; f < 4; ++f)
      for (int j = 0; j < 6; ++j) EXPECT_EQ(joints[k][f * 6 + static_cast<std::size_t>(j)], plan.q[k][f][j]);
  // A plan of one sample, and none, are one message each.
  plan.time_s.resize(1);
  plan.q.resize(1);
  EXPECT_EQ(TrajectoryChunks(1, "move", plan, 0).size(), 1u);
  plan.time_s.clear();
  plan.q.clear();
  EXPECT_EQ(TrajectoryChunks(1, "move", plan, 0).at(0).num_samples, 0);
}

TEST(WireTest, SetTextPadsAndTruncates) {
  std::int8_t field[6];
  SetText(field, "abcdefgh");
  EXPECT_EQ(field[4], 'e');
  EXPECT_EQ(field[5], 0);
  SetText(field, "ab");
  EXPECT_EQ(field[2], 0);
  EXPECT_EQ(field[5], 0);
}

}  // namespace
}  // namespace tactus::comms
