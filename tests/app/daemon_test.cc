// End to end in one process: a client and tactusd share a memq:// LCM; the
// daemon runs in lockstep; everything goes through the real command path.
#include "tactus/app/daemon.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <tactus_lcm/command_ack_t.hpp>
#include <tactus_lcm/event_t.hpp>
#include <tactus_lcm/object_estimate_t.hpp>
#include <tactus_lcm/sim_truth_t.hpp>
#include <tactus_lcm/skill_t.hpp>
#include <tactus_lcm/status_t.hpp>

#include "command_sender.h"
#include "tactus/comms/command_codec.h"
#include "tactus/comms/wire.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/bench.h"

namespace tactus::app {
namespace {

using control::CommandKind;
using control::SupervisorState;

std::string Source(const std::string& rel) { return std::string(TACTUS_SOURCE_DIR) + "/" + rel; }

class DaemonE2E : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = LoadDaemonConfig(Source("config/tactusd.yaml"));
    config_.mode = RunMode::kLockstep;
    node_ = std::make_shared<comms::LcmNode>("memq://");
    daemon_ = std::make_unique<Daemon>(config_, node_);
    const auto& ch = daemon_->channels();
    node_->Subscribe(ch.ack, [this](const void* d, std::size_t n) {
      tactus_lcm::command_ack_t a{};
      ASSERT_EQ(comms::DecodeFixed(d, n, &a), comms::DecodeStatus::kOk);
      acks_.push_back(a);
    });
    node_->Subscribe(ch.status, [this](const void* d, std::size_t n) {
      tactus_lcm::status_t s{};
      ASSERT_EQ(comms::DecodeFixed(d, n, &s), comms::DecodeStatus::kOk);
      status_ = s;
      ++statuses_;
    });
    node_->Subscribe(ch.object, [this](const void* d, std::size_t n) {
      ASSERT_EQ(comms::DecodeFixed(d, n, &object_), comms::DecodeStatus::kOk);
      ++objects_;
    });
    node_->Subscribe(ch.skill, [this](const void* d, std::size_t n) {
      ASSERT_EQ(comms::DecodeFixed(d, n, &skill_), comms::DecodeStatus::kOk);
      ++skills_;
      phases_.insert({reinterpret_cast<const char*>(skill_.skill),
                      reinterpret_cast<const char*>(skill_.phase)});
    });
    node_->Subscribe(ch.sim_truth, [this](const void* d, std::size_t n) {
      ASSERT_EQ(comms::DecodeFixed(d, n, &truth_), comms::DecodeStatus::kOk);
      ++truths_;
    });
    node_->Subscribe(ch.event, [this](const void* d, std::size_t n) {
      tactus_lcm::event_t e{};
      ASSERT_EQ(comms::DecodeFixed(d, n, &e), comms::DecodeStatus::kOk);
      events_.emplace_back(reinterpret_cast<const char*>(e.text));
    });
  }

  void Send(CommandKind kind, std::int64_t client = 11) {
    control::Command c;
    c.kind = kind;
    c.client_id = client;
    c.seq = ++seq_;
    node_->Publish(daemon_->channels().command, comms::ToWire(c, 0));
  }

  // Lockstep steps; the client heart-beats every 100 ticks if asked.
  void Run(int ticks, bool heartbeat = false) {
    for (int k = 0; k < ticks; ++k) {
      if (heartbeat && k % 100 == 0) Send(CommandKind::kHeartbeat);
      daemon_->StepLockstep();
    }
  }

  // Lockstep, heart-beating, while the supervisor is moving (at most max_ticks).
  void RunWhileMoving(int max_ticks) {
    for (int k = 0; k < max_ticks && daemon_->state() == SupervisorState::kMoving; k += 100)
      Run(100, true);
  }

  // enable + acquire, until the ball is held.
  void AcquireBall() {
    Send(CommandKind::kEnable);
    Send(CommandKind::kAcquire);
    Run(100, true);
    RunWhileMoving(60000);
  }

  // A CF rotation about palm z of `deg` in steps of at most `step_deg`.
  void SendRotateZ(double deg, double step_deg) {
    control::Command c;
    c.kind = CommandKind::kRotate;
    c.client_id = 11;
    c.seq = ++seq_;
    c.rotate.axis_unit = Vector3::UnitZ();
    c.rotate.angle_rad = units::DegreesToRadians(deg);
    c.rotate.max_step_rad = units::DegreesToRadians(step_deg);
    c.rotate.finger_model = control::FingerModelCode::kCf;
    node_->Publish(daemon_->channels().command, comms::ToWire(c, 0));
  }

  const tactus_lcm::command_ack_t* AckFor(std::int64_t seq) const {
    for (const auto& a : acks_)
      if (a.seq == seq) return &a;
    return nullptr;
  }

  std::string StateName() const { return reinterpret_cast<const char*>(status_.state_name); }

  DaemonConfig config_;
  std::shared_ptr<comms::LcmNode> node_;
  std::unique_ptr<Daemon> daemon_;
  std::vector<tactus_lcm::command_ack_t> acks_;
  std::vector<std::string> events_;
  tactus_lcm::status_t status_{};
  int statuses_ = 0;
  tactus_lcm::object_estimate_t object_{};
  tactus_lcm::skill_t skill_{};
  tactus_lcm::sim_truth_t truth_{};
  int objects_ = 0, skills_ = 0, truths_ = 0;
  std::set<std::pair<std::string, std::string>> phases_;  // (skill, phase) seen on TACTUS_SKILL
  std::int64_t seq_ = 0;
};

TEST_F(DaemonE2E, EnableAcquireAndHomeCompleteThroughLcm) {
  Send(CommandKind::kEnable);
  Run(5);
  ASSERT_NE(AckFor(1), nullptr);
  EXPECT_TRUE(AckFor(1)->accepted);
  EXPECT_EQ(daemon_->state(), SupervisorState::kIdle);
  Send(CommandKind::kAcquire);
  Run(100, true);
  EXPECT_EQ(daemon_->state(), SupervisorState::kMoving);
  EXPECT_EQ(StateName(), "moving");
  RunWhileMoving(20000);
  EXPECT_EQ(daemon_->state(), SupervisorState::kIdle);
  Run(100);
  EXPECT_EQ(StateName(), "idle");
  EXPECT_NE(status_.motor_counts[0][0], 0);  // the arms moved
  EXPECT_GT(status_.loop_ticks, 0);
  Send(CommandKind::kHome);
  Run(100, true);
  RunWhileMoving(20000);
  Run(100);
  EXPECT_EQ(StateName(), "idle");
  EXPECT_EQ(status_.motor_counts[0][0], 0);
  EXPECT_GT(statuses_, 10);
  int complete = 0, acquired = 0;
  for (const auto& e : events_) {
    complete += e.find("motion complete") != std::string::npos;
    acquired += e.find("acquired: closed and lifted") != std::string::npos;
  }
  EXPECT_EQ(acquired, 1);  // acquire: approach, close, lift
  EXPECT_EQ(complete, 1);  // home
}

// On the default backend the commands drive the ODE bench: acquire approaches
// (seed C.8: fingertips 0.75 in outside the ball), closes each finger under the
// seed's slip controller until every |delta| < 0.05 in, then lifts 5 in — and
// the simulated ball comes off its stand with the fingers and stays held.
TEST_F(DaemonE2E, AcquireClosesUnderTheSlipControllerAndLiftsTheBall) {
  ASSERT_NE(daemon_->sim(), nullptr) << "the shipped config uses the sim backend";
  const double z0 = daemon_->sim()->bench().truth().X_PO.translation().z();
  AcquireBall();
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle)
      << "faults " << daemon_->supervisor().faults();
  Run(1000);  // hold it for a second
  const auto& truth = daemon_->sim()->bench().truth();
  EXPECT_NEAR(truth.X_PO.translation().z() - z0, units::InchesToMetres(5), 0.01);  // lifted ~5 in
  EXPECT_EQ(truth.support_contacts, 0);                                            // off the stand
  int touching = 0;
  for (int f = 0; f < 4; ++f) touching += status_.in_contact[f] ? 1 : 0;
  EXPECT_EQ(touching, 4);  // every pad array reports contact
  bool closed = false;
  for (const auto& e : events_) closed |= e.find("below tolerance") != std::string::npos;
  EXPECT_TRUE(closed) << "the slip controller converged";
}

// With every status come the controller's object estimate, the active skill and, on the
// simulator, the ground truth: same tick; contact points only where the pads feel contact,
// near the true ones; the skill's phases and progress as the acquire and a rotation run.
TEST_F(DaemonE2E, StatusComesWithTheObjectEstimateTheSkillAndTheSimulatorsTruth) {
  Send(CommandKind::kEnable);
  Send(CommandKind::kAcquire);
  Run(100, true);
  RunWhileMoving(60000);
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle);
  Run(500);
  EXPECT_GT(statuses_, 100);
  EXPECT_EQ(objects_, statuses_);
  EXPECT_EQ(skills_, statuses_);
  EXPECT_EQ(truths_, statuses_);
  EXPECT_EQ(object_.tick, status_.tick);
  EXPECT_EQ(truth_.tick, status_.tick);
  for (const char* phase : {"approach", "close", "lift"})
    EXPECT_EQ(phases_.count({"acquire", phase}), 1u) << phase;
  EXPECT_STREQ(reinterpret_cast<const char*>(skill_.skill), "");  // idle: no skill
  EXPECT_STREQ(reinterpret_cast<const char*>(object_.object), "ball");
  ASSERT_TRUE(object_.holding);
  const Vector3 c_est(object_.position[0], object_.position[1], object_.position[2]);
  const Vector3 c_true(truth_.position[0], truth_.position[1], truth_.position[2]);
  EXPECT_LT((c_est - c_true).norm(), 0.01) << "the hand's centre estimate, 1 cm";
  for (int f = 0; f < 4; ++f) {
    ASSERT_TRUE(object_.in_contact[f]) << f;
    ASSERT_TRUE(truth_.touching[f]) << f;
    const Vector3 p(object_.contact_point[f][0], object_.contact_point[f][1],
                    object_.contact_point[f][2]);
    const Vector3 p_true(truth_.contact_point[f][0], truth_.contact_point[f][1],
                         truth_.contact_point[f][2]);
    EXPECT_LT((p - p_true).norm(), 0.01) << "finger " << f + 1;
    EXPECT_NEAR((p - c_est).norm(), object_.size, 0.01) << "on the ball, finger " << f + 1;
    const Vector3 n(object_.contact_normal[f][0], object_.contact_normal[f][1],
                    object_.contact_normal[f][2]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
    EXPECT_GT(n.dot((p - c_est).normalized()), 0.999) << "outward, finger " << f + 1;
    EXPECT_GT(truth_.normal_force[f], 0.0);
  }

  // A 20-degree rotation in two steps: progress through 0.5 to 1, the plan's own progress
  // within [0, 1], and the dead-reckoned orientation the turn.
  phases_.clear();
  double max_progress = -1.0, max_plan = -1.0, min_plan = 2.0;
  SendRotateZ(20, 10);
  Run(100, true);
  ASSERT_EQ(daemon_->state(), SupervisorState::kMoving);
  std::set<double> progress;
  for (int k = 0; k < 200000 && daemon_->state() == SupervisorState::kMoving; k += 10) {
    Run(10, k % 100 == 0);
    if (std::string(reinterpret_cast<const char*>(skill_.skill)) != "rotate") continue;
    progress.insert(skill_.progress);
    max_progress = std::max(max_progress, skill_.progress);
    if (skill_.plan_progress >= 0.0) {
      max_plan = std::max(max_plan, skill_.plan_progress);
      min_plan = std::min(min_plan, skill_.plan_progress);
    }
  }
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle);
  EXPECT_EQ(phases_.count({"rotate", "step"}), 1u);
  EXPECT_EQ(phases_.count({"rotate", "regrasp back-off"}), 1u);
  EXPECT_EQ(progress.count(0.0), 1u);
  EXPECT_EQ(progress.count(0.5), 1u) << "one step of two done";
  EXPECT_LE(max_progress, 1.0);
  EXPECT_GE(min_plan, 0.0);
  EXPECT_LE(max_plan, 1.0);
  EXPECT_GT(max_plan, 0.9) << "a plan streamed to its end";
  Run(100);
  const Eigen::Quaterniond q(object_.orientation[0], object_.orientation[1],
                             object_.orientation[2], object_.orientation[3]);
  const Eigen::AngleAxisd turned(q);
  EXPECT_NEAR(units::RadiansToDegrees(turned.angle() * turned.axis().z()), 20.0, 1e-6)
      << "dead reckoning: the steps as planned";
  EXPECT_EQ(skill_.steps, 2);
  EXPECT_NEAR(units::RadiansToDegrees(skill_.rotated), 20.0, 1e-9);
}

// Fixed-point rotation of the held ball (Table 6.1's experiment, one step):
// planned from the measured grasp, every finger keeps its contact, and the
// simulated ball turns about palm z with the hand.
TEST_F(DaemonE2E, RotateTurnsTheHeldBallAboutTheCommandedAxis) {
  AcquireBall();
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle);
  ASSERT_TRUE(daemon_->supervisor().holding_object());
  const Matrix3 R0 = daemon_->sim()->bench().truth().X_PO.linear();
  SendRotateZ(20, 20);
  Run(100, true);
  ASSERT_EQ(daemon_->state(), SupervisorState::kMoving)
      << (acks_.empty() ? "" : reinterpret_cast<const char*>(acks_.back().reason));
  RunWhileMoving(60000);
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle)
      << "faults " << daemon_->supervisor().faults();
  Run(500);
  const Matrix3 dR = daemon_->sim()->bench().truth().X_PO.linear() * R0.transpose();
  const Eigen::AngleAxisd turned(dR);
  const double about_z = turned.angle() * turned.axis().z();
  std::printf("rotate: commanded 20 deg, ball turned %.2f deg about palm z (%.2f deg in all)\n",
              units::RadiansToDegrees(about_z), units::RadiansToDegrees(turned.angle()));
  EXPECT_NEAR(units::RadiansToDegrees(about_z), 20.0, 3.0);
  EXPECT_EQ(daemon_->sim()->bench().truth().support_contacts, 0);  // still held
}

// Beyond one step: 60 degrees in two 30-degree fixed-point steps,
// every finger regrasped in between, then release puts the ball back on its
// seat and opens the hand.
TEST_F(DaemonE2E, RotationInStepsWithRegraspsThenReleasePutsTheBallDown) {
  AcquireBall();
  ASSERT_TRUE(daemon_->supervisor().holding_object());
  const Matrix3 R0 = daemon_->sim()->bench().truth().X_PO.linear();
  SendRotateZ(-60, 30);
  Run(100, true);
  ASSERT_EQ(daemon_->state(), SupervisorState::kMoving);
  RunWhileMoving(200000);
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle)
      << "faults " << daemon_->supervisor().faults();
  EXPECT_EQ(daemon_->supervisor().rotation_steps(), 2);
  EXPECT_EQ(daemon_->supervisor().regrasps(), 4);  // between the steps only
  EXPECT_NEAR(units::RadiansToDegrees(daemon_->supervisor().rotated_rad()), -60.0, 1e-9);
  const Eigen::AngleAxisd turned(daemon_->sim()->bench().truth().X_PO.linear() * R0.transpose());
  const double about_z = turned.angle() * turned.axis().z();
  std::printf("rotate -60 in 30-degree steps: ball turned %.2f deg about palm z\n",
              units::RadiansToDegrees(about_z));
  EXPECT_NEAR(units::RadiansToDegrees(about_z), -60.0, 3.0);
  EXPECT_EQ(daemon_->sim()->bench().truth().support_contacts, 0);  // held throughout
  int regrasp_events = 0;
  for (const auto& e : events_) regrasp_events += e.find("regrasp finger") != std::string::npos;
  EXPECT_EQ(regrasp_events, 8);  // back off + closed, per finger

  // A resume after an object motion is refused; release is legal now.
  Send(CommandKind::kResume);
  const std::int64_t resume = seq_;
  Send(CommandKind::kRelease);
  const std::int64_t release = seq_;
  Run(100, true);
  EXPECT_EQ(AckFor(resume)->code, static_cast<std::int16_t>(control::RejectCode::kIllegalInState));
  ASSERT_TRUE(AckFor(release)->accepted);
  RunWhileMoving(60000);
  ASSERT_EQ(daemon_->state(), SupervisorState::kIdle);
  EXPECT_FALSE(daemon_->supervisor().holding_object());
  Run(1000);
  EXPECT_GT(daemon_->sim()->bench().truth().support_contacts, 0) << "back on its seat";
  EXPECT_FALSE(status_.in_contact[0] || status_.in_contact[1] || status_.in_contact[2] ||
               status_.in_contact[3])
      << "the hand is open";
  // Not holding any more: a rotation is illegal.
  Send(CommandKind::kRelease);
  Run(5);
  EXPECT_EQ(AckFor(seq_)->code, static_cast<std::int16_t>(control::RejectCode::kIllegalInState));
}

TEST_F(DaemonE2E, RejectedCommandsAreAnsweredWithAReasonAndMoveNothing) {
  Send(CommandKind::kAcquire);  // not enabled
  Run(5);
  ASSERT_NE(AckFor(1), nullptr);
  EXPECT_FALSE(AckFor(1)->accepted);
  EXPECT_EQ(AckFor(1)->code, static_cast<std::int16_t>(control::RejectCode::kIllegalInState));
  // The same sequence number again: a duplicate.
  control::Command c;
  c.kind = CommandKind::kEnable;
  c.client_id = 11;
  c.seq = 1;
  node_->Publish(daemon_->channels().command, comms::ToWire(c, 0));
  Run(5);
  EXPECT_EQ(acks_.back().code, static_cast<std::int16_t>(control::RejectCode::kDuplicate));
  // A NaN rotation axis.
  tactus_lcm::command_t w = comms::ToWire(c, 0);
  w.seq = 10;
  w.kind = static_cast<std::int8_t>(CommandKind::kRotate);
  w.vector[0] = std::nan("");
  w.max_step = 0.1;
  node_->Publish(daemon_->channels().command, w);
  // Garbage on the command channel: counted, not answered, nothing breaks.
  const char junk[] = "\xff\xff\xff\xffnot a command";
  node_->PublishBytes(daemon_->channels().command, junk, sizeof junk);
  Run(5);
  EXPECT_EQ(acks_.back().code, static_cast<std::int16_t>(control::RejectCode::kNotFinite));
  EXPECT_EQ(daemon_->decode_failures(), 1u);
  EXPECT_EQ(daemon_->state(), SupervisorState::kDisabled);
  Run(100);
  EXPECT_EQ(status_.motor_counts[2][3], 0);
}

TEST_F(DaemonE2E, EStopFromAnyClientIsActedOnAtTheNextTick) {
  Send(CommandKind::kEnable);
  Send(CommandKind::kAcquire);
  Run(300, true);
  ASSERT_EQ(daemon_->state(), SupervisorState::kMoving);
  const std::int64_t k = daemon_->tick();
  control::Command stop;
  stop.kind = CommandKind::kEStop;
  stop.client_id = 999;  // a client never seen, sequence 0
  node_->Publish(daemon_->channels().command, comms::ToWire(stop, 0));
  daemon_->StepLockstep();  // tick k+1: the message is read before the tick
  EXPECT_EQ(daemon_->tick(), k + 1);
  EXPECT_EQ(daemon_->state(), SupervisorState::kStopping);
  Run(1000);
  EXPECT_EQ(daemon_->state(), SupervisorState::kFault);
}

// Issue: after about 32 one-shot clients (a `tactus send` per call) every new client was
// refused (code 12), `reset` included, and the daemon needed a restart.
TEST_F(DaemonE2E, ManyOneShotClientsNeverLockOutAResetFromANewOne) {
  Send(CommandKind::kEnable);
  Run(5);
  control::Command stop;
  stop.kind = CommandKind::kEStop;
  stop.client_id = 999;
  node_->Publish(daemon_->channels().command, comms::ToWire(stop, 0));
  Run(5);
  ASSERT_EQ(daemon_->state(), SupervisorState::kFault);
  for (int i = 0; i < 3 * comms::SequenceTracker::kMaxClients; ++i) {
    Send(CommandKind::kHeartbeat, 20000 + i);
    Run(1);
  }
  for (const auto& a : acks_)
    EXPECT_NE(a.code, static_cast<std::int16_t>(control::RejectCode::kBadClient)) << a.client_id;
  Send(CommandKind::kReset, 777777);  // a client never seen
  const std::int64_t reset_seq = seq_;
  Run(5);
  ASSERT_NE(AckFor(reset_seq), nullptr);
  EXPECT_TRUE(AckFor(reset_seq)->accepted) << reinterpret_cast<const char*>(AckFor(reset_seq)->reason);
  EXPECT_EQ(daemon_->state(), SupervisorState::kIdle);
}

TEST_F(DaemonE2E, AClientThatStopsHeartBeatingGetsAControlledStopAndHold) {
  Send(CommandKind::kEnable);
  Send(CommandKind::kAcquire);
  Run(100, true);
  Run(1000, false);  // silence
  EXPECT_EQ(daemon_->state(), SupervisorState::kHolding);
  bool lease = false;
  for (const auto& e : events_) lease |= e.find("lease lost") != std::string::npos;
  EXPECT_TRUE(lease);
}

TEST_F(DaemonE2E, LockstepRunsAreBitReproducible) {
  auto run = [&] {
    auto node = std::make_shared<comms::LcmNode>("memq://");
    Daemon d(config_, node);
    std::vector<std::int32_t> log;
    testing::CommandSender send(*node, d.channels().command, 5);
    send(CommandKind::kEnable);
    send(CommandKind::kAcquire);
    for (int k = 0; k < 1500; ++k) {
      if (k % 100 == 0) send(CommandKind::kHeartbeat);
      d.StepLockstep();
      log.push_back(d.supervisor().counts()[1][2]);
    }
    return log;
  };
  const auto a = run();
  EXPECT_EQ(a, run());
  EXPECT_NE(a.front(), a.back());  // it did move
}

}  // namespace
}  // namespace tactus::app
