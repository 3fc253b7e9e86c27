#include "tactus/control/async_board.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "snapshot_test_access.h"
#include "tactus/board/fake_board.h"

namespace tactus::control {

struct AsyncBoardTestAccess {
  static void HoldRecordWrite(AsyncBoard& b, bool hold) {
    using Access = SnapshotTestAccess<AsyncBoard::Observed>;
    hold ? Access::BeginWrite(b.record_) : Access::EndWrite(b.record_);
  }
};

namespace {

using namespace std::chrono_literals;

// Waits until the I/O thread has executed `n` commands (or 2 s pass).
bool WaitExecuted(const AsyncBoard& b, std::uint64_t n) {
  for (int i = 0; i < 2000 && b.commands_executed() < n; ++i) std::this_thread::sleep_for(1ms);
  return b.commands_executed() >= n;
}

TEST(AsyncBoardTest, ExecutesCommandsInOrderAndServesTheLatestRecord) {
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  board::PerAxis<std::int32_t> target{};
  target[0] = 400;
  ASSERT_TRUE(async.PositionAbsolute(board::AxisSet::Of(board::Axis::kA), target).ok());
  ASSERT_TRUE(async.Begin(board::AxisSet::Of(board::Axis::kA)).ok());
  ASSERT_TRUE(WaitExecuted(async, 2));
  for (int k = 0; k < 2000; ++k) fake.Step(1);  // the "hardware" runs the move
  std::this_thread::sleep_for(20ms);            // a few I/O periods
  board::DataRecord r;
  ASSERT_TRUE(async.ReadRecord(r).ok());
  EXPECT_EQ(r.axes[0].position_counts, 400);
  async.Stop();
}

TEST(AsyncBoardTest, QueuedContourCommandsShowInTheRecordBeforeTheyRun) {
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  async.Stop();  // no I/O thread: nothing queued reaches the board
  ASSERT_TRUE(async.ContourMode(board::AxisSet::All()).ok());
  ASSERT_TRUE(async.SetContourTime(-1).ok());
  board::PerAxis<std::int32_t> inc{};
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(async.ContourData(inc).ok());
  board::DataRecord r;
  ASSERT_TRUE(async.ReadRecord(r).ok());
  EXPECT_EQ(r.contour_buffer_space, board::kContourBufferSegments - 5);
  EXPECT_NE(r.contour_state, board::ContourState::kOff);
  ASSERT_TRUE(async.EndContour().ok());
  ASSERT_TRUE(async.ReadRecord(r).ok());
  EXPECT_NE(r.contour_state, board::ContourState::kOff);  // the end marker has not run
}

TEST(AsyncBoardTest, ARejectedCommandLatchesAFaultButSafetyCommandsStillGo) {
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  board::PerAxis<std::int32_t> inc{};
  ASSERT_TRUE(async.ContourData(inc).ok());  // not in contour mode: the board refuses it
  ASSERT_TRUE(WaitExecuted(async, 1));
  for (int i = 0; i < 100 && !async.faulted(); ++i) std::this_thread::sleep_for(1ms);
  EXPECT_TRUE(async.faulted());
  board::DataRecord r;
  EXPECT_FALSE(async.ReadRecord(r).ok());  // the supervisor sees a lost board
  EXPECT_FALSE(async.Begin(board::AxisSet::All()).ok());
  EXPECT_TRUE(async.Stop(board::AxisSet::All()).ok());  // ST still reaches the board
  EXPECT_TRUE(async.MotorOff(board::AxisSet::All()).ok());
  ASSERT_TRUE(WaitExecuted(async, 3));
  async.Stop();
  fake.ReadRecord(r);
  EXPECT_TRUE(r.axes[0].motor_off());
}

TEST(AsyncBoardTest, ADeadLinkIsAFaultAndCallsNeverBlockOrAllocate) {
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  fake.StallLink();
  for (int i = 0; i < 200 && !async.faulted(); ++i) std::this_thread::sleep_for(1ms);
  EXPECT_TRUE(async.faulted());
  tactus::testing::AllocationCounter counter;
  const auto start = std::chrono::steady_clock::now();
  board::DataRecord r;
  for (int i = 0; i < 1000; ++i) {
    async.ReadRecord(r);
    async.Stop(board::AxisSet::All());
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 50ms);
  EXPECT_EQ(counter.count(), 0u);
  async.Stop();
}

// Issue: one reply later than the reply timeout closed the board's link for good, and
// reset answered "a fault is latched" until the daemon was restarted.
TEST(AsyncBoardTest, ALostLinkComesBackStoppedAndOnlyServoHereClearsTheFault) {
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  fake.DropLink();
  for (int i = 0; i < 500 && async.link() != AsyncBoard::Link::kDown; ++i)
    std::this_thread::sleep_for(1ms);
  ASSERT_EQ(async.link(), AsyncBoard::Link::kDown);
  EXPECT_TRUE(async.faulted());
  EXPECT_EQ(async.link_error(), board::BoardStatus::kDisconnected);
  board::DataRecord r;
  EXPECT_EQ(async.ReadRecord(r).status, board::BoardStatus::kDisconnected);
  EXPECT_FALSE(async.ServoHere(board::AxisSet::All()).ok());  // not while it is down
  EXPECT_TRUE(async.MotorOff(board::AxisSet::All()).ok());    // asked for meanwhile
  std::this_thread::sleep_for(300ms);                          // tries, backing off
  fake.RestoreLink();
  for (int i = 0; i < 3000 && async.link() != AsyncBoard::Link::kBack; ++i)
    std::this_thread::sleep_for(1ms);
  ASSERT_EQ(async.link(), AsyncBoard::Link::kBack);
  EXPECT_EQ(async.reconnects(), 1u);
  EXPECT_TRUE(async.faulted());  // back, but nothing moves until an explicit command
  EXPECT_FALSE(async.Begin(board::AxisSet::All()).ok());
  EXPECT_TRUE(async.ServoHere(board::AxisSet::All()).ok());
  EXPECT_FALSE(async.faulted());
  EXPECT_EQ(async.link(), AsyncBoard::Link::kUp);
  for (int i = 0; i < 200 && !async.ReadRecord(r).ok(); ++i) std::this_thread::sleep_for(1ms);
  EXPECT_TRUE(async.ReadRecord(r).ok());
  async.Stop();
  // A handful of tries over 300 ms (50, 100, 200 ms apart), not a busy loop.
  EXPECT_GE(fake.reconnects(), 2);
  EXPECT_LE(fake.reconnects(), 6);
}

TEST(AsyncBoardTest, AReadTheIoThreadContendsServesTheLastRecordNotALostBoard) {
  // A writer preempted mid-publish on a loaded machine used to fail the read,
  // and the daemon took it for a board that stopped answering.
  board::FakeBoard fake;
  AsyncBoard async(&fake);
  ASSERT_TRUE(async.Start().ok());
  board::PerAxis<std::int32_t> target{};
  target[0] = 250;
  ASSERT_TRUE(async.PositionAbsolute(board::AxisSet::Of(board::Axis::kA), target).ok());
  ASSERT_TRUE(async.Begin(board::AxisSet::Of(board::Axis::kA)).ok());
  ASSERT_TRUE(WaitExecuted(async, 2));
  for (int k = 0; k < 2000; ++k) fake.Step(1);
  std::this_thread::sleep_for(20ms);
  async.Stop();  // no writer from here: the test holds the write open itself
  board::DataRecord r;
  ASSERT_TRUE(async.ReadRecord(r).ok());
  ASSERT_EQ(r.axes[0].position_counts, 250);
  AsyncBoardTestAccess::HoldRecordWrite(async, true);
  board::DataRecord during;
  ASSERT_TRUE(async.ReadRecord(during).ok());
  EXPECT_EQ(during.axes[0].position_counts, 250);  // the last record
  EXPECT_EQ(async.contended_reads(), 1u);
  AsyncBoardTestAccess::HoldRecordWrite(async, false);
  ASSERT_TRUE(async.ReadRecord(r).ok());
  EXPECT_EQ(async.contended_reads(), 1u);
}

}  // namespace
}  // namespace tactus::control
