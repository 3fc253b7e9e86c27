#include "tactus/control/supervisor.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "rig_util.h"
#include "tactus/board/fake_board.h"
#include "tactus/control/move_planner.h"
#include "tactus/kinematics/bench.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/fuzzy/load.h"

namespace tactus::control {
namespace {

using testing::Source;
using testing::Zeros;

// The daemon's control path in lockstep, on three FakeBoards: read records,
// supervisor tick, serve plans synchronously, one servo sample.
class Rig {
 public:
  Rig() : map_(board::AxisMap::LoadFile(Source("config/boards.yaml"))) {
    drives_ = kinematics::LoadBenchKinematics(Source("config/testbed.yaml")).drive;
    limits_.dt_exponent = 3;
    limits_.max_velocity_counts_s.fill(60000.0);
    limits_.max_accel_counts_s2.fill(300000.0);
    limits_.stop_time_s = 0.2;
    streamer_ = std::make_unique<ContourStreamer>(limits_, map_, drives_);
    planner_ = std::make_unique<MovePlanner>(MovePlannerConfig{}, *streamer_, limits_, drives_);
    for (std::size_t b = 0; b < 3; ++b) boards_[b] = &fake_[b];
    config_.lease_timeout_s = 0.25;
    config_.home = Zeros();
    config_.acquire = Zeros();
    for (auto& q : config_.acquire) q << 0.25, 0.09, 0.35, -0.26, 0.25, 0.07;
    sup_ = std::make_unique<Supervisor>(config_, streamer_.get(), &map_, &drives_, boards_);
    Tick();  // first records
  }

  RejectCode Send(CommandKind kind, std::int64_t client = 1, const BenchJoints* joints = nullptr) {
    Command c;
    c.kind = kind;
    c.client_id = client;
    c.seq = ++seq_;
    if (joints != nullptr) c.joints = *joints;
    return sup_->OnCommand(c, t_);
  }

  RejectCode SetParameter(const std::string& name, double value) {
    Command c;
    c.kind = CommandKind::kSetParameter;
    c.client_id = 1;
    c.seq = ++seq_;
    std::copy(name.begin(), name.end(), c.name.begin());
    c.value = value;
    return sup_->OnCommand(c, t_);
  }

  void Tick() {
    ContourStreamer::Records r{};
    for (std::size_t b = 0; b < 3; ++b) {
      const board::BoardResult read = fake_[b].ReadRecord(r[b]);
      if (!read.ok()) {
        sup_->ReportBoardLost(t_, static_cast<int>(b), read.status);
        break;
      }
    }
    sup_->Tick(t_, r);
    sup_->ObservePads(pad_volts_);
    sup_->ObservePadHealth(pad_conditions_, t_);
    PlanRequest req;
    while (!planner_stalled_ && sup_->plan_requests().TryPop(&req)) {
      std::string why;
      plans_.push_back(planner_->Plan(req, &why));
      sup_->OnPlan({req.id, plans_.back().get()});
    }
    const BenchTrajectory* done = nullptr;
    while (sup_->retired_plans().TryPop(&done)) ++retired_;
    SupervisorEvent e;
    while (sup_->events().TryPop(&e)) events_.emplace_back(e.text.data());
    for (auto& b : fake_) b.Step(1);
    t_ += 1e-3;
  }

  // One pad as the daemon's read would give it from now on.
  void SetPad(int finger, int pad, PadCondition condition, double volts) {
    pad_conditions_[static_cast<std::size_t>(finger)][static_cast<std::size_t>(pad)] = condition;
    pad_volts_[static_cast<std::size_t>(finger)][static_cast<std::size_t>(pad)] = volts;
  }

  // Ticks until `state` (true) or `max` ticks pass (false); heartbeats every 100 ms if asked.
  bool RunUntil(SupervisorState state, int max, bool heartbeat = false) {
    for (int k = 0; k < max; ++k) {
      if (sup_->state() == state) return true;
      if (heartbeat && k % 100 == 0) Send(CommandKind::kHeartbeat);
      Tick();
    }
    return sup_->state() == state;
  }

  board::BenchCounts CountsOf(const BenchJoints& q) const { return testing::CountsOf(drives_, q); }

  board::AxisMap map_;
  std::array<kinematics::ArmDrive, 4> drives_{};
  StreamerConfig limits_;
  SupervisorConfig config_;
  std::unique_ptr<ContourStreamer> streamer_;
  std::unique_ptr<MovePlanner> planner_;
  std::array<board::FakeBoard, 3> fake_;
  Supervisor::Boards boards_{};
  std::unique_ptr<Supervisor> sup_;
  std::vector<std::unique_ptr<BenchTrajectory>> plans_;
  std::vector<std::string> events_;
  BenchPadConditions pad_conditions_{};
  bool planner_stalled_ = false;  // the planner thread stuck: requests wait in the queue
  board::BenchPadVolts pad_volts_{};
  int retired_ = 0;
  std::int64_t seq_ = 0;
  double t_ = 0.0;
};

TEST(SupervisorTest, EnableThenAcquireApproachCompletesAtTheTarget) {
  Rig rig;
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kDisabled);
  EXPECT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
  EXPECT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kIdle, 10000, /*heartbeat=*/true));
  EXPECT_EQ(rig.sup_->counts(), rig.CountsOf(rig.config_.acquire));
  EXPECT_EQ(rig.retired_, 1);  // the plan went back to the planner
  EXPECT_EQ(rig.sup_->lease_client(), 0);
  ASSERT_GE(rig.events_.size(), 3u);
  EXPECT_NE(rig.events_.back().find("motion complete"), std::string::npos);
  // Home brings it back.
  EXPECT_EQ(rig.Send(CommandKind::kHome), RejectCode::kNone);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kIdle, 10000, true));
  EXPECT_EQ(rig.sup_->counts(), rig.CountsOf(Zeros()));
}

TEST(SupervisorTest, IllegalCommandsAreRejectedAndMoveNothing) {
  Rig rig;
  const auto before = rig.sup_->counts();
  BenchJoints q = rig.config_.acquire;
  EXPECT_EQ(rig.Send(CommandKind::kMove, 1, &q), RejectCode::kIllegalInState);  // not enabled
  EXPECT_EQ(rig.Send(CommandKind::kHold), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.Send(CommandKind::kReset), RejectCode::kIllegalInState);
  ASSERT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kNone);
  EXPECT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.Send(CommandKind::kResume), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.Send(CommandKind::kRotate), RejectCode::kIllegalInState);  // nothing is held
  EXPECT_EQ(rig.Send(CommandKind::kSwitchFace), RejectCode::kIllegalInState);  // no cube held
  EXPECT_EQ(rig.Send(CommandKind::kRelease), RejectCode::kIllegalInState);  // nothing is held
  for (int k = 0; k < 200; ++k) rig.Tick();
  EXPECT_EQ(rig.sup_->counts(), before);
  EXPECT_TRUE(rig.plans_.empty());
}

// set-parameter object_mass_kg tells the slip controller's weight input the
// object's mass (seed 6.4.2), 0..50 kg; outside, nothing changes.
TEST(SupervisorTest, ObjectMassParameterSetsTheWeightInput) {
  Rig rig;
  EXPECT_EQ(rig.SetParameter("object_mass_kg", 3.0), RejectCode::kNone);
  EXPECT_NEAR(rig.sup_->object_weight_n(), 3.0 * 9.80665, 1e-12);
  EXPECT_EQ(rig.SetParameter("object_mass_kg", -1.0), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.SetParameter("object_mass_kg", 60.0), RejectCode::kOutOfRange);
  EXPECT_NEAR(rig.sup_->object_weight_n(), 3.0 * 9.80665, 1e-12);
}

// set-parameter object_compliance_mm_per_v tells the compliance input
// (decision 58), 0..1000 mm/V, until an acquire measures it;
// measure_compliance is 0 or 1. Outside, nothing changes.
TEST(SupervisorTest, ComplianceParametersSetTheToldValueAndTheMeasuring) {
  Rig rig;
  EXPECT_EQ(rig.SetParameter("object_compliance_mm_per_v", 20.0), RejectCode::kNone);
  EXPECT_NEAR(rig.sup_->object_compliance_m_per_v(), 0.020, 1e-15);
  EXPECT_EQ(rig.SetParameter("object_compliance_mm_per_v", -1.0), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.SetParameter("object_compliance_mm_per_v", 2000.0), RejectCode::kOutOfRange);
  EXPECT_NEAR(rig.sup_->object_compliance_m_per_v(), 0.020, 1e-15);
  EXPECT_EQ(rig.SetParameter("measure_compliance", 0.0), RejectCode::kNone);
  EXPECT_EQ(rig.SetParameter("measure_compliance", 1.0), RejectCode::kNone);
  EXPECT_EQ(rig.SetParameter("measure_compliance", 0.5), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.SetParameter("measure_compliance", 2.0), RejectCode::kOutOfRange);
  EXPECT_FALSE(rig.sup_->compliance_fit().valid());  // nothing acquired
}

// set-parameter reconfigure: 0 none, 1 regrasp, 2 rolling; anything else is
// out of range and changes nothing.
TEST(SupervisorTest, ReconfigureParameterTakesTheThreeModes) {
  Rig rig;
  const auto set = [&](double value) { return rig.SetParameter("reconfigure", value); };
  using R = ManipulateConfig::Reconfigure;
  EXPECT_EQ(rig.sup_->reconfigure_mode(), R::kRegrasp);
  EXPECT_EQ(set(2.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->reconfigure_mode(), R::kRolling);
  EXPECT_STREQ(ReconfigureName(rig.sup_->reconfigure_mode()), "rolling");
  EXPECT_EQ(set(0.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->reconfigure_mode(), R::kNone);
  EXPECT_EQ(set(3.0), RejectCode::kOutOfRange);
  EXPECT_EQ(set(1.5), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.sup_->reconfigure_mode(), R::kNone);
  EXPECT_EQ(set(1.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->reconfigure_mode(), R::kRegrasp);
}

TEST(SupervisorTest, RollTogetherParameterTakesTheThreeGroups) {
  Rig rig;
  const auto set = [&](double value) { return rig.SetParameter("roll_together", value); };
  using G = ManipulateConfig::RollGroup;
  EXPECT_EQ(rig.sup_->roll_group(), G::kOne);
  EXPECT_EQ(set(1.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->roll_group(), G::kOppositePair);
  EXPECT_EQ(set(2.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->roll_group(), G::kHand);
  EXPECT_EQ(set(-1.0), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.sup_->roll_group(), G::kHand);
  EXPECT_EQ(set(0.0), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->roll_group(), G::kOne);
}

TEST(SupervisorTest, EStopIsActedOnAtOnceRampsToRestAndLatches) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  for (int k = 0; k < 300; ++k) {
    if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat);
    rig.Tick();
  }
  ASSERT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  // E-stop from another client, with any sequence number: honoured.
  EXPECT_EQ(rig.Send(CommandKind::kEStop, 99), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kStopping);  // before the next tick
  EXPECT_EQ(rig.streamer_->state(), StreamState::kStopping);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kFault, 1000));
  EXPECT_NE(rig.sup_->faults() & kFaultEStop, 0u);
  EXPECT_NE(std::string(rig.sup_->fault_text()).find("e-stop"), std::string::npos)
      << rig.sup_->fault_text();  // status fault_text says why
  EXPECT_NE(rig.sup_->counts(), rig.CountsOf(rig.config_.acquire));  // stopped short
  EXPECT_EQ(rig.Send(CommandKind::kHome), RejectCode::kFaultLatched);
  EXPECT_EQ(rig.Send(CommandKind::kReset), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
  EXPECT_EQ(rig.sup_->faults(), 0u);
  EXPECT_STREQ(rig.sup_->fault_text(), "");
}

// The daemon's own holds (the loop overran, the daemon is stopping) say why in the event.
TEST(SupervisorTest, TheDaemonsOwnHoldSaysWhy) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  EXPECT_EQ(rig.sup_->Hold(rig.t_, "hold: control ticks overran their deadlines"),
            RejectCode::kIllegalInState);  // nothing to hold in idle
  rig.Send(CommandKind::kAcquire);
  ASSERT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  EXPECT_EQ(rig.sup_->Hold(rig.t_, "hold: control ticks overran their deadlines"),
            RejectCode::kNone);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kHolding, 2000, true));
  EXPECT_TRUE(std::any_of(rig.events_.begin(), rig.events_.end(), [](const std::string& e) {
    return e.find("hold: control ticks overran their deadlines") != std::string::npos;
  }));
}

// Two clients contending for the hand: anyone may stop it (hold), only the motion's client
// may move it while heard (resume, a new motion), and the other is told why.
TEST(SupervisorTest, TwoClientsContendAndOnlyTheHolderMovesTheHandWhileItIsHeard) {
  Rig rig;
  rig.Send(CommandKind::kEnable, 7);
  ASSERT_EQ(rig.Send(CommandKind::kAcquire, 7), RejectCode::kNone);
  const auto run = [&](int ticks) {
    for (int k = 0; k < ticks; ++k) {
      if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat, 7);
      rig.Tick();
    }
  };
  run(200);
  EXPECT_EQ(rig.Send(CommandKind::kAcquire, 8), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.Send(CommandKind::kHome, 8), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  EXPECT_EQ(rig.Send(CommandKind::kHold, 8), RejectCode::kNone);  // anyone may stop it
  for (int k = 0; k < 2000 && rig.sup_->state() != SupervisorState::kHolding; ++k) run(1);
  ASSERT_EQ(rig.sup_->state(), SupervisorState::kHolding);
  run(500);
  EXPECT_EQ(rig.Send(CommandKind::kResume, 8), RejectCode::kLeaseHeld);
  EXPECT_EQ(rig.Send(CommandKind::kHome, 8), RejectCode::kLeaseHeld);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kHolding);
  EXPECT_EQ(rig.Send(CommandKind::kResume, 7), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);
}

// A holder killed mid-motion locks no one out: after holding_lease_s of its silence any
// client may resume (before that only the holder may).
TEST(SupervisorTest, AHoldingLeaseWhoseHolderIsSilentPassesToAnotherClient) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire, 7);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kHolding, 2000));  // client 7 fell silent
  EXPECT_EQ(rig.Send(CommandKind::kResume, 8), RejectCode::kLeaseHeld);
  const int ticks_past = static_cast<int>(rig.config_.holding_lease_s * 1000.0) + 10;
  for (int k = 0; k < ticks_past; ++k) rig.Tick();
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kHolding);  // nothing moved meanwhile
  EXPECT_EQ(rig.Send(CommandKind::kResume, 8), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  EXPECT_EQ(rig.Send(CommandKind::kResume, 7), RejectCode::kIllegalInState);  // 8 holds it now
}

TEST(SupervisorTest, LostHeartbeatStopsAndHoldsThenResumeFinishes) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire, 7);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kHolding, 2000));  // no heartbeats
  bool lease_event = false;
  for (const auto& e : rig.events_) lease_event |= e.find("lease lost") != std::string::npos;
  EXPECT_TRUE(lease_event);
  EXPECT_EQ(rig.Send(CommandKind::kResume, 8), RejectCode::kLeaseHeld);  // not the lease holder
  EXPECT_EQ(rig.Send(CommandKind::kResume, 7), RejectCode::kNone);
  bool done = false;
  for (int k = 0; k < 10000 && !done; ++k) {
    if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat, 7);
    rig.Tick();
    done = rig.sup_->state() == SupervisorState::kIdle;
  }
  ASSERT_TRUE(done);
  EXPECT_EQ(rig.sup_->counts(), rig.CountsOf(rig.config_.acquire));
}

TEST(SupervisorTest, AbortTurnsEveryMotorOffAndNeedsResetAndEnable) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  for (int k = 0; k < 100; ++k) rig.Tick();
  EXPECT_EQ(rig.Send(CommandKind::kAbort, 3), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kAborted);
  board::DataRecord r;
  for (auto& b : rig.fake_) {
    b.ReadRecord(r);
    for (const auto& a : r.axes) EXPECT_TRUE(a.motor_off());
  }
  EXPECT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kIllegalInState);
  EXPECT_EQ(rig.Send(CommandKind::kReset), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kDisabled);
  EXPECT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kNone);
}

TEST(SupervisorTest, ALostBoardStopsEveryFingerAndLatches) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  for (int k = 0; k < 200; ++k) rig.Tick();
  rig.fake_[1].DropLink();
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kFault, 100));
  EXPECT_NE(rig.sup_->faults() & kFaultBoardLost, 0u);
  // The fault names the board and why (it said only "a board stopped answering").
  EXPECT_STREQ(rig.sup_->fault_text(), "board 2 stopped answering (disconnected): every finger stops");
  EXPECT_EQ(rig.Send(CommandKind::kReset), RejectCode::kFaultLatched);  // still not answering
  // The link comes back: AsyncBoard's I/O thread stops the board's axes (the halt at
  // the latch never reached it) before it says so; here, by hand.
  rig.fake_[1].RestoreLink();
  ASSERT_TRUE(rig.fake_[1].Stop(board::AxisSet::All()).ok());
  for (int k = 0; k < 500; ++k) rig.Tick();
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kFault);  // nothing clears it by itself
  EXPECT_EQ(rig.Send(CommandKind::kReset), RejectCode::kNone);  // every board answers
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
}

// The fault matrix at the supervisor (docs/reliability.md): each fault injected on the fake
// boards; the state, the bit and a text that names the source; nothing moves while it is
// latched (the boards' own position records); reset from a client never seen clears it once the
// cause has, and that client is then served.
struct FaultRow {
  const char* name;
  int ticks_into_acquire;               // injected this long into an acquire (−1: in idle)
  std::function<void(Rig&)> inject;
  std::function<void(Rig&)> clear;      // the cause removed before reset
  std::uint32_t bit;
  const char* text;                     // in fault_text and the event
};

std::vector<std::int32_t> BoardPositions(Rig& rig) {
  std::vector<std::int32_t> out;
  for (auto& b : rig.fake_) {
    board::DataRecord r{};
    EXPECT_TRUE(b.ReadRecord(r).ok());
    for (const auto& a : r.axes) out.push_back(a.position_counts);
  }
  return out;
}

class FaultMatrixTest : public ::testing::TestWithParam<FaultRow> {};

TEST_P(FaultMatrixTest, NamesTheSourceMovesNothingAndResetFromANewClientRecovers) {
  const FaultRow& row = GetParam();
  Rig rig;
  ASSERT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kNone);
  if (row.ticks_into_acquire >= 0) {
    ASSERT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
    for (int k = 0; k < row.ticks_into_acquire; ++k) {  // the client heart-beating
      if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat);
      rig.Tick();
    }
    ASSERT_EQ(rig.sup_->state(), SupervisorState::kMoving);
  }
  row.inject(rig);
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kFault, 5000, true)) << row.name;
  EXPECT_NE(rig.sup_->faults() & row.bit, 0u);
  EXPECT_NE(std::string(rig.sup_->fault_text()).find(row.text), std::string::npos)
      << rig.sup_->fault_text();
  for (int k = 0; k < 500; ++k) rig.Tick();  // the halt's deceleration done
  EXPECT_TRUE(std::any_of(rig.events_.begin(), rig.events_.end(), [&](const std::string& e) {
    return e.find(row.text) != std::string::npos;
  }));
  const std::vector<std::int32_t> halted = BoardPositions(rig);
  for (int k = 0; k < 1000; ++k) rig.Tick();
  EXPECT_EQ(BoardPositions(rig), halted) << "an axis moved while the fault was latched";
  EXPECT_EQ(rig.Send(CommandKind::kAcquire, 42), RejectCode::kFaultLatched);
  row.clear(rig);
  rig.Tick();  // the cause's removal observed
  const std::vector<std::int32_t> before_reset = BoardPositions(rig);
  EXPECT_EQ(rig.Send(CommandKind::kReset, 42), RejectCode::kNone);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
  EXPECT_STREQ(rig.sup_->fault_text(), "");
  for (int k = 0; k < 1000; ++k) rig.Tick();
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle) << rig.sup_->fault_text();
  EXPECT_EQ(BoardPositions(rig), before_reset) << "reset moved an axis";
  EXPECT_EQ(rig.Send(CommandKind::kHome, 42), RejectCode::kNone);  // the new client is served
}

const auto kNothing = [](Rig&) {};
INSTANTIATE_TEST_SUITE_P(
    SupervisorTest, FaultMatrixTest,
    ::testing::Values(
        FaultRow{"following_error", 0,
                 [](Rig& r) { r.fake_[0].BlockAxis(board::Axis::kA, true); },
                 [](Rig& r) { r.fake_[0].BlockAxis(board::Axis::kA, false); },
                 kFaultPositionError, "position error over the limit: board 1 axis A"},
        // The fake's encoder keeps the offset until told: the encoder repaired, then reset.
        FaultRow{"encoder_jump", -1,
                 [](Rig& r) { r.fake_[1].InjectPositionError(board::Axis::kC, 20'000); },
                 [](Rig& r) { r.fake_[1].InjectPositionError(board::Axis::kC, -20'000); },
                 kFaultPositionError,
                 "position error over the limit: board 2 axis C, -20000 counts"},
        FaultRow{"contour_underrun", 300, [](Rig& r) { r.fake_[2].DryBuffer(); }, kNothing,
                 kFaultStreamer, "contour streaming failed: board 3 ran dry (buffer underrun)"},
        FaultRow{"fingertip_force", 100,
                 [](Rig& r) {
                   r.sup_->ObserveForces({1.0, r.config_.max_fingertip_force_n + 5.0, 0.0, 0.0},
                                         r.t_);
                 },
                 kNothing, kFaultForce, "fingertip force over the limit: finger 2"},
        // A wire off the converter: the pad reads far below zero (or at the rail).
        FaultRow{"pad_implausible", -1,
                 [](Rig& r) { r.SetPad(3, 5, PadCondition::kImplausible, -3.0); },
                 [](Rig& r) { r.SetPad(3, 5, PadCondition::kUnloaded, 0.0); }, kFaultPad,
                 "pad fault: finger 4 pad 6 reads -3.00 V"},
        // A frozen channel: loaded, not one count of change while the finger approaches.
        FaultRow{"pad_stuck", 0, [](Rig& r) { r.SetPad(0, 2, PadCondition::kLoaded, 2.0); },
                 [](Rig& r) { r.SetPad(0, 2, PadCondition::kUnloaded, 0.0); }, kFaultPad,
                 "pad stuck: finger 1 pad 3 at 2.000 V"}),
    [](const auto& row) { return std::string(row.param.name); });

// A pad fault's cause must clear before reset: the pad still reading implausible keeps it.
TEST(SupervisorTest, APadStillImplausibleKeepsTheFault) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.SetPad(1, 0, PadCondition::kImplausible, 9.999);
  for (int k = 0; k < 9; ++k) rig.Tick();
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);  // 9 ms: not yet (confirm 10 ms)
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kFault, 5));
  EXPECT_EQ(rig.Send(CommandKind::kReset, 42), RejectCode::kFaultLatched);
  EXPECT_STREQ(rig.sup_->fault_text(), "pad fault: finger 2 pad 1 reads 10.00 V, not a force");
  rig.SetPad(1, 0, PadCondition::kUnloaded, 0.0);
  rig.Tick();
  EXPECT_EQ(rig.Send(CommandKind::kReset, 42), RejectCode::kNone);
}

// A planner stuck in a search never hangs a motion: after plan_timeout_s the motion gives up
// as if refused (idle, the lease free, an event naming the wait), the late plan is stale when
// it comes, and the next motion is served.
TEST(SupervisorTest, AMotionWhosePlanNeverComesGivesUpAfterThePlanTimeout) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.planner_stalled_ = true;
  ASSERT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
  const int timeout_ticks = static_cast<int>(rig.config_.plan_timeout_s * 1000.0);
  for (int k = 0; k < timeout_ticks - 10; ++k) {
    if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat);
    rig.Tick();
  }
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);  // still waiting at 4.99 s
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kIdle, 50, true));
  EXPECT_EQ(rig.sup_->lease_client(), 0);
  EXPECT_TRUE(std::any_of(rig.events_.begin(), rig.events_.end(), [](const std::string& e) {
    return e.find("planner: no plan 1 within 5.0 s: the motion gives up") != std::string::npos;
  }));
  const std::size_t plans_before = rig.plans_.size();
  rig.planner_stalled_ = false;  // the late plan comes: stale, retired, nothing streams
  rig.Tick();
  EXPECT_EQ(rig.plans_.size(), plans_before + 1);
  EXPECT_EQ(rig.retired_, 1);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
  ASSERT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
  EXPECT_TRUE(rig.RunUntil(SupervisorState::kIdle, 5000, true));
  EXPECT_EQ(rig.sup_->faults(), 0u);
}

// What is not a stuck pad: a loaded pad that never changes while its finger rests, one whose
// reading moves while the finger moves, and a saturated pad (it reads its rail by design; one
// event per episode, no fault).
TEST(SupervisorTest, RestingLiveAndSaturatedPadsAreNotStuck) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.SetPad(2, 3, PadCondition::kLoaded, 1.5);
  for (int k = 0; k < 3000; ++k) rig.Tick();  // idle: nothing commanded moves
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle) << rig.sup_->fault_text();
  rig.SetPad(0, 0, PadCondition::kSaturated, 9.0);
  ASSERT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
  for (int k = 0; k < 3000 && rig.sup_->state() == SupervisorState::kMoving; ++k) {
    if (k % 100 == 0) rig.Send(CommandKind::kHeartbeat);
    rig.SetPad(2, 3, PadCondition::kLoaded, 1.5 + 0.001 * (k % 7));  // a live contact
    rig.Tick();
  }
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle) << rig.sup_->fault_text();
  const auto saturations = std::count_if(rig.events_.begin(), rig.events_.end(), [](auto& e) {
    return e.find("pad saturated: finger 1 pad 1 at 9.00 V") != std::string::npos;
  });
  EXPECT_EQ(saturations, 1);
}

TEST(SupervisorTest, ABlockedJointTripsThePositionErrorFault) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  rig.fake_[0].BlockAxis(board::Axis::kA, true);  // arm 1, joint 1
  ASSERT_TRUE(rig.RunUntil(SupervisorState::kFault, 5000, true));
  EXPECT_NE(rig.sup_->faults() & kFaultPositionError, 0u);
}

TEST(SupervisorTest, AMoveTargetOutsideTheJointLimitsIsRefused) {
  Rig rig;
  rig.config_.lower_rad = JointVector::Constant(-1.0);
  rig.config_.upper_rad = JointVector::Constant(1.0);
  rig.sup_ = std::make_unique<Supervisor>(rig.config_, rig.streamer_.get(), &rig.map_, &rig.drives_,
                                          rig.boards_);
  rig.Tick();
  rig.Send(CommandKind::kEnable);
  BenchJoints q = Zeros();
  q[2][4] = 1.5;  // finger 3, joint 5 beyond +1 rad
  EXPECT_EQ(rig.Send(CommandKind::kMove, 1, &q), RejectCode::kOutOfRange);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kIdle);
  q[2][4] = 0.5;
  EXPECT_EQ(rig.Send(CommandKind::kMove, 1, &q), RejectCode::kNone);
}

TEST(SupervisorTest, AFingertipForceOverTheLimitHaltsAndLatches) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  for (int k = 0; k < 100; ++k) rig.Tick();
  rig.sup_->ObserveForces({1.0, 2.0, 3.0, 4.0}, rig.t_);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kMoving);  // under the limit
  rig.sup_->ObserveForces({1.0, rig.config_.max_fingertip_force_n + 1.0, 0.0, 0.0}, rig.t_);
  EXPECT_EQ(rig.sup_->state(), SupervisorState::kFault);
  EXPECT_NE(rig.sup_->faults() & kFaultForce, 0u);
}

// An acquire on the fake bench: the ball's acquisition pose, the depth-input
// controller (decision 52), every tick and heartbeat counted for allocations;
// plans are served, and allocate, outside the counted ticks, as on the
// daemon's planner thread. `pad_volts(k)` is what every finger's largest pad
// reads at tick k (the fake boards have no pads).
struct AcquireRun {
  std::size_t allocations = 0;
  int closings = 0;
  bool travel_limit = false;
  bool lifted = false;
  double seconds = 0.0;
};

template <typename PadVolts>
AcquireRun RunAcquire(Rig& rig, PadVolts pad_volts, int max_ticks) {
  const kinematics::BenchKinematics bench =
      kinematics::LoadBenchKinematics(Source("config/testbed.yaml"));
  const kinematics::FingertipTarget& ball = bench.Acquisition("ball");
  JointVector q;
  EXPECT_TRUE(kinematics::NearestSolution(
      bench.model, kinematics::SolveIk(bench.model, ball.X_Sf, bench.ik), JointVector::Zero(), {},
      &q));
  for (auto& f : rig.config_.acquire) f = q;
  rig.sup_ = std::make_unique<Supervisor>(rig.config_, rig.streamer_.get(), &rig.map_,
                                          &rig.drives_, rig.boards_);
  const fuzzy::Controller controller =
      fuzzy::LoadController(Source("config/fuzzy/slip_ball_depth.yaml"));
  fuzzy::Workspace workspace(controller);
  AcquireConfig acq;
  acq.model = &bench.model;
  acq.controller = &controller;
  acq.workspace = &workspace;
  acq.ik = bench.ik;
  acq.gain = 0.3;
  acq.position_input = AcquireConfig::PositionInput::kDepth;
  acq.centre_P = ball.p_PoOo_P;
  acq.object_radius_m = ball.surface_distance_m;
  for (std::size_t f = 0; f < 4; ++f) {
    acq.tip_radius_m[f] = bench.tip_radius_m[f];
    acq.touch_distance_m[f] = ball.surface_distance_m + bench.tip_radius_m[f];
    acq.X_PS[f] = bench.X_PS[f];
  }
  rig.sup_->SetAcquisition(acq);
  Supervisor& sup = *rig.sup_;
  rig.Tick();
  EXPECT_EQ(rig.Send(CommandKind::kEnable), RejectCode::kNone);
  rig.Tick();
  EXPECT_EQ(rig.Send(CommandKind::kAcquire), RejectCode::kNone);
  AcquireRun run;
  for (int k = 0; k < max_ticks && sup.state() != SupervisorState::kFault && !run.lifted; ++k) {
    ContourStreamer::Records r{};
    for (std::size_t b = 0; b < 3; ++b) rig.fake_[b].ReadRecord(r[b]);
    const double v = pad_volts(k);
    {
      tactus::testing::AllocationCounter counter;
      sup.ObservePadVolts({v, v, v, v});
      sup.Tick(rig.t_, r);
      Command hb;
      hb.kind = CommandKind::kHeartbeat;
      hb.client_id = 1;
      sup.OnCommand(hb, rig.t_);
      run.allocations += counter.count();
    }
    PlanRequest req;
    while (sup.plan_requests().TryPop(&req)) {
      std::string why;
      rig.plans_.push_back(rig.planner_->Plan(req, &why));
      sup.OnPlan({req.id, rig.plans_.back().get()});
    }
    const BenchTrajectory* done = nullptr;
    while (sup.retired_plans().TryPop(&done)) {
    }
    SupervisorEvent e;
    while (sup.events().TryPop(&e)) {
      const std::string text = e.text.data();
      run.closings += text.find("closing under the slip controller") != std::string::npos;
      run.travel_limit |= text.find("travel limit reached with nothing touched") != std::string::npos;
      run.lifted |= text.find("acquired: closed and lifted") != std::string::npos;
    }
    for (auto& b : rig.fake_) b.Step(1);
    rig.t_ += 1e-3;
  }
  run.seconds = rig.t_;
  return run;
}

// The acquire's closing under the slip controller runs in the tick: with the
// depth input (decision 52) it neither allocates nor throws. With the pads at
// 0 V the fingers squeeze step after step until the travel limit latches a
// fault (that path is counted too).
TEST(SupervisorTest, ClosingWithTheDepthInputDoesNotAllocate) {
  Rig rig;
  const AcquireRun run = RunAcquire(rig, [](int) { return 0.0; }, 60000);
  const Supervisor& sup = *rig.sup_;
  EXPECT_GE(run.closings, 3);  // nothing to touch: step after step of squeezing
  EXPECT_EQ(sup.state(), SupervisorState::kFault);
  EXPECT_TRUE(run.travel_limit);  // then the travel limit, not some other fault
  EXPECT_NE(sup.faults() & kFaultAcquire, 0u);
  EXPECT_EQ(run.allocations, 0u);
  EXPECT_FALSE(sup.compliance_fit().valid());  // no pad ever loaded
  std::printf("closing steps %d, %.1f s simulated\n", run.closings, run.seconds);
}

// The compliance fit (decision 58) runs in the acquire's closing on the
// control thread, so it must not allocate either: with the pads loading as
// the fingers close (0.1 V more every 0.1 s, up to 3 V) the closing measures
// the grasp's compliance (the widths of the pairs 1-2 and 3-4 against their
// volts) in the counted ticks.
TEST(SupervisorTest, ClosingOnLoadedPadsMeasuresTheComplianceWithoutAllocating) {
  Rig rig;
  const AcquireRun run =
      RunAcquire(rig, [](int k) { return std::min(3.0, 0.001 * k); }, 20000);
  const Supervisor& sup = *rig.sup_;
  EXPECT_EQ(run.allocations, 0u);
  EXPECT_GE(run.closings, 3);
  ASSERT_TRUE(sup.compliance_fit().valid());
  EXPECT_GE(sup.compliance_fit().samples(), contact::GraspComplianceFit::kMinSamples);
  // The fingers closed as the volts rose: a positive compliance, what the
  // compliance input now has (measure_compliance defaults on).
  EXPECT_GT(sup.compliance_fit().compliance_m_per_v(), 0.0);
  EXPECT_EQ(sup.object_compliance_m_per_v(), sup.compliance_fit().compliance_m_per_v());
  std::printf("closing steps %d, compliance %.2f mm/V from %d samples, %.1f s simulated\n",
              run.closings, sup.compliance_fit().compliance_m_per_v() * 1e3,
              sup.compliance_fit().samples(), run.seconds);
}

TEST(SupervisorTest, TickAndCommandsDoNotAllocate) {
  Rig rig;
  rig.Send(CommandKind::kEnable);
  rig.Send(CommandKind::kAcquire);
  rig.Tick();  // the plan is built (allocates, off the control path in the daemon)
  Supervisor& sup = *rig.sup_;
  ContourStreamer::Records r{};
  tactus::testing::AllocationCounter counter;
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t b = 0; b < 3; ++b) rig.fake_[b].ReadRecord(r[b]);
    sup.Tick(k * 1e-3, r);
    Command hb;
    hb.kind = CommandKind::kHeartbeat;
    hb.client_id = 1;
    sup.OnCommand(hb, k * 1e-3);
    for (auto& b : rig.fake_) b.Step(1);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace tactus::control
