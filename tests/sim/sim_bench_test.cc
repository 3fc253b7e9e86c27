// The simulated bench: servo tracking, the wrist coupling, contour-style
// increments, off-on-error at a blocked joint, grasping, lifting and
// dropping the ball, determinism, and real-time guards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "alloc_counter.h"
#include "sim_test_util.h"

namespace tactus::sim {
namespace {

using testing::AcquisitionJoints;
using testing::CommandJoints;
using testing::IkFor;
using testing::MinJerk;

// Every bench test fails on any ODE warning.
class SimBenchTest : public ::testing::Test {
 protected:
  void Expect(const SimBench& b) {
    EXPECT_EQ(b.ode_message_count(), 0) << b.last_ode_message();
    EXPECT_EQ(b.dropped_contacts(), 0);
  }
};

// Moves every fingertip along a straight line in its station frame (R = I),
// IK per sample, the way a Cartesian streamer would.
void MoveTips(SimBench& b, const Vector3& from, const Vector3& to, double seconds,
              std::array<JointVector, kNumArms>& q) {
  const int n = static_cast<int>(seconds / b.model().sample_time_s);
  for (int k = 1; k <= n; ++k) {
    const Vector3 p = from + (to - from) * MinJerk(static_cast<double>(k) / n);
    for (int a = 0; a < kNumArms; ++a) {
      q[static_cast<std::size_t>(a)] = IkFor(b.model(), p, q[static_cast<std::size_t>(a)]);
      CommandJoints(b, a, q[static_cast<std::size_t>(a)]);
    }
    b.StepSample();
  }
}

// The largest of a finger's six pad readings, found through the wiring.
double MaxPadVolts(const SimBench& b, int finger) {
  double v = -10.0;
  for (int board = 0; board < kNumBoards; ++board)
    for (int c = 0; c < kAnalogPerBoard; ++c)
      if (b.model()
              .wiring.analog[static_cast<std::size_t>(board)][static_cast<std::size_t>(c)]
              .finger == finger)
        v = std::max(v, b.analog_volts(board, c));
  return v;
}

// ---------------------------------------------------------------------------

// Stated tracking error of the servo on a minimum-jerk joint move of every
// joint of arm 1 (0.3–0.5 rad in 1.5 s, ~0.6 rad/s peak): |θ − θ_cmd| ≤
// 2 mrad while moving (Coulomb friction and the velocity lag of a PD loop;
// measured ~1 mrad) and ≤ 0.2 mrad 0.5 s after the end (the integrators;
// measured 0.07–0.13 mrad).
constexpr double kMovingErrorRad = 2e-3;
constexpr double kSettledErrorRad = 2e-4;

struct TrackingResult {
  double max_moving = 0.0;
  double max_settled = 0.0;
  std::vector<JointVector> log;
};

TrackingResult TrackJointMove(SimBench& b, int arm) {
  const JointVector q0 = b.joints(arm);
  JointVector dq;
  dq << 0.3, -0.3, 0.3, 0.4, 0.3, 0.5;
  TrackingResult r;
  const int n = 1500;
  for (int k = 1; k <= n + 500; ++k) {
    const JointVector q_cmd = q0 + dq * MinJerk(static_cast<double>(k) / n);
    CommandJoints(b, arm, q_cmd);
    b.StepSample();
    const double e = (b.joints(arm) - q_cmd).cwiseAbs().maxCoeff();
    if (k <= n)
      r.max_moving = std::max(r.max_moving, e);
    else if (k > n + 450)
      r.max_settled = std::max(r.max_settled, e);
    r.log.push_back(b.joints(arm));
  }
  return r;
}

TEST_F(SimBenchTest, TracksCommandedJointTrajectoryWithinStatedError) {
  SimBench b(testing::Model(), 1);
  b.ResetArms(AcquisitionJoints(b.model(), "ball", -0.05));
  const TrackingResult r = TrackJointMove(b, 0);
  std::printf("tracking: moving %.3g rad, settled %.3g rad\n", r.max_moving, r.max_settled);
  EXPECT_LT(r.max_moving, kMovingErrorRad);
  EXPECT_LT(r.max_settled, kSettledErrorRad);
  Expect(b);
}

TEST_F(SimBenchTest, Joint6MovesWithMotor5WhileEncoder6IsUnchanged) {
  // Seed 5.1.1: with joint 4 held, turning motor 5 turns joint 6 by c56 per
  // radian while motor 6's encoder does not change.
  SimBench b(testing::Model(), 1);
  b.ResetArms(AcquisitionJoints(b.model(), "ball", -0.05));
  const JointVector q0 = b.joints(1);
  const std::int32_t enc6_0 = b.motor(1, 5).position_counts();
  const double counts_per_rad_5 = b.model().bench.drive[1].encoders.counts_per_rad[4];
  const double dm5 = 30.0 * std::numbers::pi / 180.0;
  const double c5_0 = b.motor(1, 4).command_counts();
  for (int k = 1; k <= 1000; ++k) {
    b.motor(1, 4).SetCommand(c5_0 + counts_per_rad_5 * dm5 * MinJerk(k / 1000.0));
    b.StepSample();
  }
  b.StepSamples(500);
  const JointVector dq = b.joints(1) - q0;
  const double c56 = b.model().bench.drive[1].coupling.c56;
  std::printf("coupling: dq5 %.5f dq6 %.5f (c56 dq5 = %.5f), enc6 moved %d\n", dq[4], dq[5],
              c56 * dq[4], b.motor(1, 5).position_counts() - enc6_0);
  EXPECT_NEAR(dq[4], dm5, 1e-3);
  EXPECT_NEAR(dq[5], c56 * dm5, 1e-3);  // −5.4°: joint 6 moves
  EXPECT_LT(std::abs(dq[5]), 0.2 * dm5);
  EXPECT_LE(std::abs(b.motor(1, 5).position_counts() - enc6_0), 3);  // encoder 6 does not
  EXPECT_NEAR(dq[3], 0.0, 1e-3);
  Expect(b);
}

TEST_F(SimBenchTest, ContourStyleIncrementsPerSampleAreTrackedOnEveryAxis) {
  // What a contour buffer feeds the axes: per segment of 2^8 samples (DT 8,
  // as the seed streamed), increment/256 per sample. Four segments on all
  // 24 axes through the board/axis view; each axis ends within a few counts
  // of the sum of its increments. (The 511-segment buffer, DT −1 preload and
  // the dry-buffer halt belong to the SimBoard adapter; docs/sim.md.)
  SimBench b(testing::Model(), 1);
  b.ResetArms(AcquisitionJoints(b.model(), "ball", -0.05));
  const std::array<int, 4> increments{300, 500, 500, 200};
  std::array<std::array<double, kAxesPerBoard>, kNumBoards> start{};
  for (int board = 0; board < kNumBoards; ++board)
    for (int ax = 0; ax < kAxesPerBoard; ++ax)
      start[static_cast<std::size_t>(board)][static_cast<std::size_t>(ax)] =
          b.axis(board, ax).command_counts();
  for (int inc : increments) {
    for (int s = 0; s < 256; ++s) {
      for (int board = 0; board < kNumBoards; ++board)
        for (int ax = 0; ax < kAxesPerBoard; ++ax) {
          const int sign = (ax % 2 == 0) ? 1 : -1;
          b.axis(board, ax).AdvanceCommand(sign * inc / 256.0);
        }
      b.StepSample();
    }
  }
  b.StepSamples(500);
  double worst = 0.0;
  for (int board = 0; board < kNumBoards; ++board)
    for (int ax = 0; ax < kAxesPerBoard; ++ax) {
      const int sign = (ax % 2 == 0) ? 1 : -1;
      const double target =
          start[static_cast<std::size_t>(board)][static_cast<std::size_t>(ax)] + sign * 1500.0;
      EXPECT_EQ(b.axis(board, ax).command_counts(), target);
      worst = std::max(worst, std::abs(b.axis(board, ax).position_counts() - target));
    }
  std::printf("contour: worst final error %.0f counts\n", worst);
  EXPECT_LE(worst, 5.0);
  Expect(b);
}

TEST_F(SimBenchTest, OffOnErrorTripsWhenTheFingerIsPushedIntoARigidWall) {
  // A rigid wall (a fixture) 0.5 in in front of arm 4's rigid fingertip at
  // the zero pose. The fingertip is commanded 2.5 in forward: it stops at
  // the wall, the joints fall behind their commands (position is lost, seed
  // 6.1.2) until |TE| > ER and OE switches those motors off. Arm 3 makes the
  // same move in free air and tracks it.
  SimModel m = testing::Model();
  SelectFingerType(m, "rigid");
  for (auto& s : m.servo) s.error_limit_counts = 500;
  const int blocked = 3, free = 2;
  const Pose X_Pf0 = m.bench.X_PS[blocked] * m.bench.model.X_Sf_zero();
  FixtureModel wall;
  wall.half_extents_m = units::InchesToMetres(1.0) * Vector3(0.5, 3.0, 3.0);
  wall.p_PoBo_P =
      X_Pf0.translation() + Vector3(units::InchesToMetres(1.0), 0.0, 0.0);  // station 4 x = palm x
  wall.mu = 0.5;
  m.fixtures.push_back(wall);
  SimBench b(m, 1);
  std::array<JointVector, kNumArms> q{};
  const Vector3 from = m.bench.model.X_Sf_zero().translation();
  const Vector3 to = from + Vector3(units::InchesToMetres(2.5), 0.0, 0.0);
  int first_trip = -1;
  for (int k = 1; k <= 1500; ++k) {
    const Vector3 p = from + (to - from) * MinJerk(k / 1000.0);
    for (int a : {blocked, free}) {
      q[static_cast<std::size_t>(a)] = IkFor(m, p, q[static_cast<std::size_t>(a)]);
      CommandJoints(b, a, q[static_cast<std::size_t>(a)]);
    }
    b.StepSample();
    for (int j = 0; j < kJointsPerArm && first_trip < 0; ++j)
      if (b.motor(blocked, j).off_on_error_tripped()) first_trip = k;
  }
  int tripped = 0;
  for (int j = 0; j < kJointsPerArm; ++j) {
    const ServoAxis& ax = b.motor(blocked, j);
    if (ax.off_on_error_tripped()) {
      ++tripped;
      EXPECT_FALSE(ax.motor_on());
      EXPECT_EQ(ax.torque_volts(), 0.0);
    }
    EXPECT_FALSE(b.motor(free, j).off_on_error_tripped()) << "joint " << j + 1;
  }
  const double x_blocked = (m.bench.X_PS[blocked].inverse() * b.X_Pf(blocked)).translation().x();
  std::printf(
      "blocked: first trip at sample %d, %d axes off, fingertip x %.4f (wall %.4f, command %.4f)\n",
      first_trip, tripped, x_blocked, from.x() + units::InchesToMetres(0.5), to.x());
  EXPECT_GT(first_trip, 0);
  EXPECT_GE(tripped, 1);
  EXPECT_LT(x_blocked, from.x() + units::InchesToMetres(1.0));  // held back near the wall
  const double x_free = (m.bench.X_PS[free].inverse() * b.X_Pf(free)).translation().x();
  EXPECT_NEAR(x_free, to.x(), 1e-3);
  // The same motor through the board view: arm 4 joint 2 is board 2 (index
  // 1) axis G (index 6).
  EXPECT_EQ(&b.axis(1, 6), &b.motor(blocked, 1));
  Expect(b);
}

// ---------------------------------------------------------------------------
// Grasping the ball (seed C.8): from the acquisition pose, 0.75 in outside
// the ball, the four fingers close along their station x.

class GraspTest : public SimBenchTest {
 protected:
  GraspTest() : b_(testing::Model(), 1), q_(AcquisitionJoints(b_.model(), "ball")) {
    b_.ResetArms(q_);
    p_ = b_.model().bench.Acquisition("ball").X_Sf.translation();
    b_.StepSamples(200);
  }
  // Closes to `squeeze` metres past first touch and settles.
  void CloseTo(double squeeze) {
    const Vector3 to = b_.model().bench.Acquisition("ball").X_Sf.translation() +
                       Vector3(units::InchesToMetres(0.75) + squeeze, 0.0, 0.0);
    MoveTips(b_, p_, to, 0.4, q_);
    p_ = to;
    b_.StepSamples(300);
  }
  // Mean over `n` samples of each finger's largest pad reading.
  std::array<double, kNumArms> MeanMaxPadVolts(int n) {
    std::array<double, kNumArms> v{};
    for (int k = 0; k < n; ++k) {
      b_.StepSample();
      for (int f = 0; f < kNumArms; ++f) v[static_cast<std::size_t>(f)] += MaxPadVolts(b_, f) / n;
    }
    return v;
  }
  SimBench b_;
  std::array<JointVector, kNumArms> q_;
  Vector3 p_;
};

TEST_F(GraspTest, PadVoltsRiseMonotonicallyWithSqueeze) {
  std::array<double, kNumArms> last = MeanMaxPadVolts(50);
  for (double v : last) EXPECT_LT(v, 0.02);  // open: noise only
  for (double squeeze : {0.0005, 0.0015, 0.0025, 0.0035, 0.0045}) {
    CloseTo(squeeze);
    const auto v = MeanMaxPadVolts(50);
    std::printf("squeeze %.4f m: max pad V %.3f %.3f %.3f %.3f, F_N %.2f N\n", squeeze, v[0], v[1],
                v[2], v[3], b_.truth().fingers[0].normal_force_n);
    for (int f = 0; f < kNumArms; ++f) {
      EXPECT_GT(v[static_cast<std::size_t>(f)], last[static_cast<std::size_t>(f)] + 0.05)
          << "finger " << f + 1 << " at squeeze " << squeeze;
      EXPECT_TRUE(b_.truth().fingers[static_cast<std::size_t>(f)].touching_object);
    }
    last = v;
  }
  // Several pads of a finger load at once.
  int loaded = 0;
  for (double f : b_.truth().fingers[0].pad_forces_n) loaded += f > 0.1 ? 1 : 0;
  EXPECT_GE(loaded, 4);
  Expect(b_);
}

TEST_F(GraspTest, SqueezedBallIsLiftedOffItsStandHeldAndDroppedWhenOpened) {
  const double z_rest = b_.truth().X_PO.translation().z();
  EXPECT_GT(b_.truth().support_contacts, 0);
  CloseTo(0.004);
  const double lift = units::InchesToMetres(5.0);  // seed C.8
  const Vector3 up = p_ + Vector3(0.0, 0.0, lift);
  MoveTips(b_, p_, up, 2.0, q_);
  p_ = up;
  b_.StepSamples(1000);  // hold 1 s
  const double z_held = b_.truth().X_PO.translation().z();
  std::printf("lift: rest %.4f held %.4f (target %.4f), support contacts %d\n", z_rest, z_held,
              z_rest + lift, b_.truth().support_contacts);
  EXPECT_EQ(b_.truth().support_contacts, 0);
  EXPECT_NEAR(z_held, z_rest + lift, 0.005);
  EXPECT_LT(b_.truth().V_PO.head<3>().norm(), 1e-3);

  const Vector3 open = p_ - Vector3(units::InchesToMetres(1.0), 0.0, 0.0);
  MoveTips(b_, p_, open, 0.3, q_);
  b_.StepSamples(1500);
  std::printf("drop: z %.4f, support contacts %d\n", b_.truth().X_PO.translation().z(),
              b_.truth().support_contacts);
  for (const auto& f : b_.truth().fingers) EXPECT_FALSE(f.touching_object);
  EXPECT_GT(b_.truth().support_contacts, 0);
  EXPECT_NEAR(b_.truth().X_PO.translation().z(), z_rest, 0.005);  // back in its stand
  Expect(b_);
}

// ---------------------------------------------------------------------------

struct RunLog {
  std::vector<std::int32_t> encoders;
  std::vector<std::int16_t> analog;
  std::vector<double> object;
};

RunLog GraspRun(std::uint64_t seed) {
  SimBench b(testing::Model(), seed);
  auto q = AcquisitionJoints(b.model(), "ball");
  b.ResetArms(q);
  const Vector3 p0 = b.model().bench.Acquisition("ball").X_Sf.translation();
  RunLog log;
  const Vector3 to = p0 + Vector3(units::InchesToMetres(0.75) + 0.003, 0.0, 0.0);
  const int n = 800;
  for (int k = 1; k <= n; ++k) {
    const Vector3 p = p0 + (to - p0) * MinJerk(static_cast<double>(k) / 600);
    for (int a = 0; a < kNumArms; ++a) {
      q[static_cast<std::size_t>(a)] = IkFor(b.model(), p, q[static_cast<std::size_t>(a)]);
      CommandJoints(b, a, q[static_cast<std::size_t>(a)]);
    }
    b.StepSample();
    for (int board = 0; board < kNumBoards; ++board)
      for (int i = 0; i < 8; ++i) {
        log.encoders.push_back(b.axis(board, i).position_counts());
        log.analog.push_back(b.analog_code(board, i));
      }
    const Vector3 p_o = b.truth().X_PO.translation();
    log.object.insert(log.object.end(), {p_o.x(), p_o.y(), p_o.z()});
  }
  return log;
}

// The cube turned 45° on its pedestal (scenarios' sim.object_yaw_deg) rests
// so, and puts an edge where the cube_edge acquisition expects it: the
// fingertips closing from there feel it 2 mm past the edge's touch, at a
// station x where the unturned cube's face (1.19 in further in) is not yet.
TEST_F(SimBenchTest, ATurnedCubeRestsTurnedWithItsEdgesToTheFingers) {
  for (const double yaw : {0.0, units::kRadiansPerDegree * 45.0}) {
    SimModel m = testing::Model();
    SelectObject(m, "cube");
    m.object.yaw_rad = yaw;
    SimBench b(m, 1);
    const Matrix3 R0 = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    EXPECT_TRUE(b.truth().X_PO.linear().isApprox(R0, 1e-12)) << "yaw " << yaw;
    auto q = AcquisitionJoints(m, "cube_edge");
    b.ResetArms(q);
    b.StepSamples(300);
    EXPECT_LT(Eigen::AngleAxisd(R0.transpose() * b.truth().X_PO.linear()).angle(), 1e-3);
    const Vector3 from = m.bench.Acquisition("cube_edge").X_Sf.translation();
    const double touch_x = units::InchesToMetres(33.0 - 4.066);  // stations 33 in out
    MoveTips(b, from, Vector3(touch_x + 0.002, from.y(), from.z()), 0.5, q);
    b.StepSamples(200);
    for (int f = 0; f < kNumArms; ++f) {
      if (yaw != 0.0)
        EXPECT_GT(MaxPadVolts(b, f), 0.1) << "finger " << f + 1 << " on the edge";
      else
        EXPECT_LT(MaxPadVolts(b, f), 0.01) << "finger " << f + 1 << " short of the face";
    }
    Expect(b);
  }
}

TEST_F(SimBenchTest, SameSeedGivesBitIdenticalRunsAndOtherSeedOtherNoise) {
  const RunLog a = GraspRun(7);
  const RunLog b = GraspRun(7);
  EXPECT_EQ(a.encoders, b.encoders);
  EXPECT_EQ(a.analog, b.analog);
  EXPECT_EQ(a.object, b.object);  // bitwise: doubles compared with ==
  const RunLog c = GraspRun(8);
  EXPECT_NE(a.analog, c.analog);
}

TEST_F(SimBenchTest, InterleavedInstancesDoNotDisturbEachOther) {
  // ODE's random generator is process-wide; the bench saves and restores its
  // own seed around each step, so stepping another bench in between changes
  // nothing.
  const RunLog alone = GraspRun(3);
  SimBench other(testing::Model(), 99);
  SimBench b(testing::Model(), 3);
  auto q = AcquisitionJoints(b.model(), "ball");
  b.ResetArms(q);
  other.ResetArms(q);
  const Vector3 p0 = b.model().bench.Acquisition("ball").X_Sf.translation();
  const Vector3 to = p0 + Vector3(units::InchesToMetres(0.75) + 0.003, 0.0, 0.0);
  std::vector<double> object;
  for (int k = 1; k <= 800; ++k) {
    const Vector3 p = p0 + (to - p0) * MinJerk(static_cast<double>(k) / 600);
    for (int a = 0; a < kNumArms; ++a) {
      q[static_cast<std::size_t>(a)] = IkFor(b.model(), p, q[static_cast<std::size_t>(a)]);
      CommandJoints(b, a, q[static_cast<std::size_t>(a)]);
      CommandJoints(other, a, q[static_cast<std::size_t>(a)]);
    }
    b.StepSample();
    other.StepSample();
    const Vector3 p_o = b.truth().X_PO.translation();
    object.insert(object.end(), {p_o.x(), p_o.y(), p_o.z()});
  }
  EXPECT_EQ(object, alone.object);
}

TEST_F(SimBenchTest, StepDoesNotAllocateWhileGrasping) {
  SimBench b(testing::Model(), 1);
  auto q = AcquisitionJoints(b.model(), "ball", units::InchesToMetres(0.75) + 0.003);
  b.ResetArms(AcquisitionJoints(b.model(), "ball", units::InchesToMetres(0.75) - 0.001));
  for (int a = 0; a < kNumArms; ++a) CommandJoints(b, a, q[static_cast<std::size_t>(a)]);
  b.StepSamples(300);  // contacts made, ODE's arenas sized
  ASSERT_TRUE(b.truth().fingers[0].touching_object);
  tactus::testing::AllocationCounter counter;
  b.StepSamples(200);
  EXPECT_EQ(counter.count(), 0u);
  Expect(b);
}

TEST_F(SimBenchTest, WiringIsTheSeedsBoardMap) {
  // Seed 5.1: board b drives joints b and b+3 of every arm; axes A,B arm 1 …
  // G,H arm 4. Channels per C.9: inputs 2k, 2k+1 of board b = pads 2b, 2b+1
  // of finger k.
  SimBench b(testing::Model(), 1);
  for (int board = 0; board < kNumBoards; ++board)
    for (int ax = 0; ax < kAxesPerBoard; ++ax) {
      EXPECT_EQ(&b.axis(board, ax), &b.motor(ax / 2, board + 3 * (ax % 2)));
      const auto& w =
          b.model().wiring.analog[static_cast<std::size_t>(board)][static_cast<std::size_t>(ax)];
      EXPECT_EQ(w.finger, ax / 2);
      EXPECT_EQ(w.pad, 2 * board + ax % 2);
    }
}

// ---------------------------------------------------------------------------
// Full rigid-body arms: the validated alternative to the reduced model.

SimModel FullModel() {
  SimModel m = testing::Model();
  m.dynamics = ArmDynamics::kFull;
  return m;
}

TEST_F(SimBenchTest, FullDynamicsArmsStartWhereToldAndAgreeWithKinematics) {
  SimModel m = FullModel();
  m.initial_joints = AcquisitionJoints(m, "ball", -0.05);
  SimBench b(m, 1);
  b.StepSamples(200);
  for (int a = 0; a < kNumArms; ++a) {
    // Hinge angles read back (sign and zero of ODE's hinges), servo holding.
    EXPECT_LT((b.joints(a) - m.initial_joints[static_cast<std::size_t>(a)]).cwiseAbs().maxCoeff(),
              1e-3);
    // ODE's tip ball (on link 6 of the hinged chain) is where FK of those
    // angles puts it, and turned the same way.
    const Pose X_fk = b.X_Pf(a) * Eigen::Translation3d(-m.bench.tip_radius_m[0], 0.0, 0.0);
    const Pose& X_ode = b.truth().fingers[static_cast<std::size_t>(a)].X_PF_ball;
    EXPECT_LT((X_fk.translation() - X_ode.translation()).norm(), 1e-4) << "arm " << a + 1;
    EXPECT_LT((X_fk.linear() - X_ode.linear()).cwiseAbs().maxCoeff(), 1e-4) << "arm " << a + 1;
  }
  Expect(b);
}

TEST_F(SimBenchTest, FullDynamicsTracksFreeSpaceMovesLikeReducedModel) {
  // Validation of the reduced model (docs/sim.md): the same joint move,
  // same gains, in both modes. Both meet the stated tracking error, and the
  // two joint trajectories stay within 0.6 mrad of each other (the reduced
  // model drops inertial coupling and Coriolis terms, which the servo
  // rejects).
  SimModel reduced = testing::Model();
  reduced.initial_joints = AcquisitionJoints(reduced, "ball", -0.05);
  SimModel full = reduced;
  full.dynamics = ArmDynamics::kFull;
  SimBench br(reduced, 1);
  SimBench bf(full, 1);
  const TrackingResult rr = TrackJointMove(br, 0);
  const TrackingResult rf = TrackJointMove(bf, 0);
  double worst = 0.0;
  for (std::size_t k = 0; k < rr.log.size(); ++k)
    worst = std::max(worst, (rr.log[k] - rf.log[k]).cwiseAbs().maxCoeff());
  std::printf("full vs reduced: full moving %.3g settled %.3g rad; max difference %.3g rad\n",
              rf.max_moving, rf.max_settled, worst);
  EXPECT_LT(rf.max_moving, kMovingErrorRad);
  EXPECT_LT(rf.max_settled, kSettledErrorRad);
  EXPECT_LT(worst, 6e-4);  // measured 0.21 mrad
  Expect(br);
  Expect(bf);
}

TEST_F(SimBenchTest, FullDynamicsLiftsAndHoldsTheBall) {
  SimBench b(FullModel(), 1);
  auto q = AcquisitionJoints(b.model(), "ball");
  b.ResetArms(q);
  const Vector3 p0 = b.model().bench.Acquisition("ball").X_Sf.translation();
  const Vector3 grip = p0 + Vector3(units::InchesToMetres(0.75) + 0.004, 0.0, 0.0);
  MoveTips(b, p0, grip, 0.5, q);
  b.StepSamples(300);
  const double z_rest = b.truth().X_PO.translation().z();
  const Vector3 up = grip + Vector3(0.0, 0.0, units::InchesToMetres(5.0));
  MoveTips(b, grip, up, 2.0, q);
  b.StepSamples(500);
  EXPECT_EQ(b.truth().support_contacts, 0);
  EXPECT_NEAR(b.truth().X_PO.translation().z(), z_rest + units::InchesToMetres(5.0), 0.005);
  for (const auto& f : b.truth().fingers) EXPECT_GT(f.normal_force_n, 5.0);
  Expect(b);
}

}  // namespace
}  // namespace tactus::sim
