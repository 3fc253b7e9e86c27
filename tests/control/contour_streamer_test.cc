#include "tactus/control/contour_streamer.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "rig_util.h"
#include "tactus/board/fake_board.h"
#include "tactus/kinematics/bench.h"

namespace tactus::control {
namespace {

using testing::Source;
using testing::Zeros;

// Three fake boards, the seed's wiring, the bench's drives, and a loop that
// alternates "one control tick" and "one servo sample" as lockstep does.
class StreamerBench {
 public:
  StreamerBench() : map_(board::AxisMap::LoadFile(Source("config/boards.yaml"))) {
    const auto bench = kinematics::LoadBenchKinematics(Source("config/testbed.yaml"));
    drives_ = bench.drive;
    config_.dt_exponent = 3;  // 8 ms segments
    config_.max_velocity_counts_s.fill(60000.0);
    config_.max_accel_counts_s2.fill(300000.0);
    config_.stop_time_s = 0.2;
    streamer_ = std::make_unique<ContourStreamer>(config_, map_, drives_);
    for (std::size_t b = 0; b < 3; ++b) boards_[b] = &fake_[b];
  }

  ContourStreamer::Records Read() {
    ContourStreamer::Records r{};
    for (std::size_t b = 0; b < 3; ++b) fake_[b].ReadRecord(r[b]);
    return r;
  }

  // Reference counts of every motor, [arm][joint].
  board::BenchCounts Reference() {
    const auto r = Read();
    board::BoardCounts per_board{};
    for (std::size_t b = 0; b < 3; ++b)
      for (std::size_t a = 0; a < 8; ++a) per_board[b][a] = r[b].axes[a].reference_counts();
    board::BenchCounts bench{};
    map_.Gather(per_board, bench);
    return bench;
  }

  board::BenchCounts CountsOf(const BenchJoints& q) const { return testing::CountsOf(drives_, q); }

  // Runs until Done/Fault or `max_samples`; calls `each(sample)` after every sample.
  template <typename F>
  StreamState Run(int max_samples, F each) {
    for (int k = 0; k < max_samples; ++k) {
      const StreamState s = streamer_->Tick(Read());
      if (s == StreamState::kDone || s == StreamState::kFault) return s;
      for (auto& b : fake_) b.Step(1);
      each(k);
    }
    return streamer_->state();
  }

  StreamerConfig config_;
  board::AxisMap map_;
  std::array<kinematics::ArmDrive, kFingers> drives_{};
  std::unique_ptr<ContourStreamer> streamer_;
  std::array<board::FakeBoard, 3> fake_;
  ContourStreamer::Boards boards_{};
};

BenchJoints Target() {
  BenchJoints q;
  for (std::size_t f = 0; f < 4; ++f) q[f] << 0.25, 0.09, 0.35, -0.26, 0.25, 0.07;
  q[2][0] = -0.2;
  return q;
}

TEST(ContourStreamerTest, StreamsAMoveToItsExactEndCountsWithoutUnderrun) {
  StreamerBench bench;
  const BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 2.0, 0.001);
  const board::BenchCounts start = bench.Reference();
  ASSERT_EQ(bench.streamer_->Validate(traj, start), "");
  ASSERT_EQ(bench.streamer_->Start(&traj, start, bench.boards_), StreamState::kStreaming);
  // Tracking: the board's reference follows the trajectory within the chord
  // error of 8 ms linear segments plus rounding.
  double worst = 0.0;
  int max_queued = 0;
  std::size_t cursor = 0;
  const StreamState end = bench.Run(5000, [&](int k) {
    const double t = (k + 1) * 1e-3;
    BenchJoints q;
    traj.Sample(t, &cursor, &q);
    const board::BenchCounts want = bench.CountsOf(q), have = bench.Reference();
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 6; ++j)
        worst = std::max(worst, std::abs(double(want[f][j] - have[f][j])));
    for (const auto& b : bench.fake_) max_queued = std::max(max_queued, b.queued_segments());
  });
  ASSERT_EQ(end, StreamState::kDone) << int(bench.streamer_->fault());
  EXPECT_EQ(bench.streamer_->fault(), StreamFault::kNone);
  EXPECT_EQ(bench.Reference(), bench.CountsOf(Target()));  // exact, no drift
  EXPECT_LE(worst, 12.0);                                  // ≈ a·T²/8 + 1 count for this move
  EXPECT_LE(max_queued, bench.config_.buffer_target_segments);
  for (const auto& r : bench.Read()) {
    EXPECT_FALSE(r.contour_underrun);
    EXPECT_EQ(r.contour_state, board::ContourState::kOff);
  }
}

TEST(ContourStreamerTest, StreamsATrajectoryAtTheSegmentTimeItWasPlannedFor) {
  // Configured DT 3; a trajectory planned for 256 ms segments (DT 8, as slow
  // reconfiguration plans are) is streamed with DT 8 and ends exactly.
  StreamerBench bench;
  BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 2.048, 0.256);
  traj.segment_time_s = 0.256;
  EXPECT_EQ(bench.streamer_->DtExponentFor(traj), 8);
  const board::BenchCounts start = bench.Reference();
  ASSERT_EQ(bench.streamer_->Validate(traj, start), "");
  ASSERT_EQ(bench.streamer_->Start(&traj, start, bench.boards_), StreamState::kStreaming);
  for (auto& b : bench.fake_) {
    int dt = 0;
    ASSERT_TRUE(b.GetContourTime(dt).ok());
    EXPECT_EQ(dt, 8);
  }
  EXPECT_DOUBLE_EQ(bench.streamer_->segment_time_s(), 0.256);
  ASSERT_EQ(bench.Run(10000, [](int) {}), StreamState::kDone) << int(bench.streamer_->fault());
  EXPECT_EQ(bench.Reference(), bench.CountsOf(Target()));
  // Not a DT spacing: refused by Validate, and by Start if it was not validated.
  traj.segment_time_s = 0.1;
  EXPECT_EQ(bench.streamer_->DtExponentFor(traj), -1);
  EXPECT_NE(bench.streamer_->Validate(traj, start).find("not 2^n servo samples"),
            std::string::npos);
  traj.segment_time_s = 0.0;  // the configured DT
  EXPECT_EQ(bench.streamer_->DtExponentFor(traj), 3);
}

TEST(ContourStreamerTest, StopRampsToRestWithinTheStopTimeAndNeverJumps) {
  StreamerBench bench;
  const BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 2.0, 0.001);
  ASSERT_EQ(bench.streamer_->Start(&traj, bench.Reference(), bench.boards_),
            StreamState::kStreaming);
  board::BenchCounts prev = bench.Reference();
  double max_step = 0.0;
  int stop_at = -1, done_at = -1;
  const StreamState end = bench.Run(5000, [&](int k) {
    if (k == 900) {  // mid-move, near peak speed
      bench.streamer_->RequestStop();
      stop_at = k;
    }
    const board::BenchCounts now = bench.Reference();
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 6; ++j)
        max_step = std::max(max_step, std::abs(double(now[f][j] - prev[f][j])));
    prev = now;
    done_at = k;
  });
  ASSERT_EQ(end, StreamState::kDone);
  // Rest within the buffered segments plus the stop time.
  const double horizon_s = bench.config_.buffer_target_segments * bench.config_.segment_time_s();
  EXPECT_LE((done_at - stop_at) * 1e-3, bench.config_.stop_time_s + horizon_s + 0.02);
  // Per-sample motion stays within the velocity limit (no jump at the stop).
  EXPECT_LE(max_step, 60000.0 * 1e-3 + 1.0);
  // It stopped short of the target: the stop was real.
  EXPECT_NE(bench.Reference(), bench.CountsOf(Target()));
}

TEST(ContourStreamerTest, ValidateNamesTheLimitArmAndJoint) {
  StreamerBench bench;
  const board::BenchCounts start = bench.Reference();
  const BenchTrajectory fast = BenchTrajectory::MinimumJerk(Zeros(), Target(), 0.2, 0.001);
  const std::string why = bench.streamer_->Validate(fast, start);
  EXPECT_NE(why.find("(limit "), std::string::npos) << why;  // velocity or acceleration
  EXPECT_NE(why.find("arm "), std::string::npos) << why;
  EXPECT_NE(why.find("joint "), std::string::npos) << why;
  const BenchTrajectory away = BenchTrajectory::MinimumJerk(Target(), Zeros(), 2.0, 0.001);
  EXPECT_NE(bench.streamer_->Validate(away, start).find("starts away from the arms"),
            std::string::npos);
}

TEST(ContourStreamerTest, ALostBoardIsAFaultNotAHang) {
  StreamerBench bench;
  const BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 2.0, 0.001);
  ASSERT_EQ(bench.streamer_->Start(&traj, bench.Reference(), bench.boards_),
            StreamState::kStreaming);
  const StreamState end = bench.Run(5000, [&](int k) {
    if (k == 300) bench.fake_[1].DropLink();
  });
  EXPECT_EQ(end, StreamState::kFault);
  EXPECT_EQ(bench.streamer_->fault(), StreamFault::kBoardRejected);
}

TEST(ContourStreamerTest, ADryBufferIsReportedAsUnderrun) {
  StreamerBench bench;
  const BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 2.0, 0.001);
  ASSERT_EQ(bench.streamer_->Start(&traj, bench.Reference(), bench.boards_),
            StreamState::kStreaming);
  // Starve board 3: drop its queue and stop feeding it for a while.
  const StreamState end = bench.Run(5000, [&](int k) {
    if (k >= 300 && k < 400) bench.fake_[2].DryBuffer();
  });
  EXPECT_EQ(end, StreamState::kFault);
  EXPECT_EQ(bench.streamer_->fault(), StreamFault::kUnderrun);
}

TEST(ContourStreamerTest, TickDoesNotAllocate) {
  StreamerBench bench;
  const BenchTrajectory traj = BenchTrajectory::MinimumJerk(Zeros(), Target(), 1.0, 0.001);
  tactus::testing::AllocationCounter counter;
  bench.streamer_->Start(&traj, bench.Reference(), bench.boards_);
  const StreamState end = bench.Run(3000, [](int) {});
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(end, StreamState::kDone);
}

}  // namespace
}  // namespace tactus::control
