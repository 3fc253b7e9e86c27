// The checks a manipulation plan passes before release (plan_check.h: joint
// limits and speed, clearances, reach, bad grasps) and the manipulation
// config's loading (errors naming the file, the field and the value).
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "manipulation_fixtures.h"
#include "tactus/core/error.h"
#include "tactus/core/se3.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/planning/manipulation.h"

namespace tactus::planning {
namespace {

using contact::FingerModel;
using namespace testing;  // manipulation_fixtures.h

TEST(ManipulationConfigTest, ThrowsNamingFileFieldAndValueForBadReconfigurationSampling) {
  // Each bad value in a copy of the shipped file: the message names the file,
  // the field and the value.
  std::string shipped;
  {
    std::ifstream in(std::string(TACTUS_SOURCE_DIR) + "/config/manipulation.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    shipped = ss.str();
  }
  const struct {
    const char* from;
    const char* to;
    const char* field;
    const char* value;
  } cases[] = {
      {"intermediate_passes: 1", "intermediate_passes: -2", "intermediate_passes", "-2"},
      {"sample_period_s: 0.256", "sample_period_s: 20", "sample_period_s", "20"},
      {"max_interpolation_error_in: 0.02", "max_interpolation_error_in: -0.5",
       "max_interpolation_error", "-0.0127"},
      {"max_joint_accel_rad_s2: 3.6", "max_joint_accel_rad_s2: -3", "max_joint_accel_rad_s2", "-3"},
      {"retry_chart_turns_deg: [45, -45, 90, -90, 135, -135, 180]",
       "retry_chart_turns_deg: [45, 270]", "retry_chart_turns_deg", "270"},
      {"retry_chart_turns_deg: [45, -45, 90, -90, 135, -135, 180]", "retry_chart_turns_deg: 45",
       "retry_chart_turns_deg", "list"},
      {"edge_radius_in: 0.02", "edge_radius_in: 0", "edge_radius", "0"},
      {"edge_planner: straight", "edge_planner: bent", "edge_planner", "bent"},
      {"edge_face_margin_deg: 20", "edge_face_margin_deg: 50", "edge_face_margin_deg", "50"},
      {"edge_end_margin_in: 0.5", "edge_end_margin_in: 10", "edge_end_margin", "0.254"},
  };
  for (const auto& c : cases) {
    std::string text = shipped;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    const std::string path = ::testing::TempDir() + "/manipulation_bad.yaml";
    {
      std::ofstream f(path);
      f << text;
    }
    try {
      LoadManipulationConfig(path);
      ADD_FAILURE() << "no throw for " << c.to;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("manipulation_bad.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(c.field), std::string::npos) << what;
      EXPECT_NE(what.find(c.value), std::string::npos) << what;
    }
    std::remove(path.c_str());
  }
}

TEST(ManipulationConfigTest, EdgeRollingIsReadInSiUnits) {
  const ReconfigurationOptions& ro = Options().reconfiguration;
  EXPECT_NEAR(ro.edge_radius_m, units::InchesToMetres(0.02), 1e-15);
  EXPECT_NEAR(ro.edge_face_margin_rad, 20 * kDeg, 1e-12);
  EXPECT_NEAR(ro.edge_end_margin_m, units::InchesToMetres(0.5), 1e-15);
  EXPECT_FALSE(ro.edge_supci);
}

TEST(ManipulationConfigTest, RetryChartTurnsAreReadInRadians) {
  const ManipulationOptions o = Options();
  const double shipped_deg[] = {45, -45, 90, -90, 135, -135, 180};
  ASSERT_EQ(o.reconfiguration.retry_chart_turns_rad.size(), std::size(shipped_deg));
  for (std::size_t i = 0; i < std::size(shipped_deg); ++i)
    EXPECT_NEAR(o.reconfiguration.retry_chart_turns_rad[i], shipped_deg[i] * kDeg, 1e-12) << i;
}

TEST(PlanCheckTest, NamesTheFingerAndSampleThatLeavesItsJointLimits) {
  // Narrow joint 1 to ±5° about its grasp angle: a 30° rotation about z must swing it past.
  ManipulationOptions o = Options();
  o.sample_period_s = 0.01;
  const Grasp g = Ball({0, 1, 2, 3}, FingerModel::kCompliantFinger, o);
  const double th1 = (*GraspJoints(Bench(), g, g.contacts[0]))[0];
  for (const GraspContact& c : g.contacts) ASSERT_NEAR((*GraspJoints(Bench(), g, c))[0], th1, 1e-9);
  kinematics::BenchKinematics bench = Bench();
  std::vector<kinematics::RevoluteJoint> joints(bench.model.joints().begin(),
                                                bench.model.joints().end());
  joints[0].lower_rad = th1 - 5 * kDeg;
  joints[0].upper_rad = th1 + 5 * kDeg;
  bench.model = kinematics::Puma560Model::FromJoints(joints, bench.model.X_Sf_zero(), "narrowed");
  const ManipulationPlan p =
      PlanFixedPoint(bench, g, {Vector3::UnitZ(), 30 * kDeg, Vector3::Zero()}, o);
  const PlanCheck c = CheckPlan(bench, g, p, o.checks);
  ASSERT_EQ(c.status, PlanStatus::kJointLimit) << PlanStatusName(c.status) << " " << c.detail;
  EXPECT_GT(c.sample, 0);
  const auto& tr = *std::find_if(p.fingers.begin(), p.fingers.end(),
                                 [&](const FingerTrajectory& t) { return t.finger == c.finger; });
  // The IK has no in-limit solution for the next sample, so building stops
  // there: the plan ends at the last sample inside the narrowed limit.
  EXPECT_EQ(c.sample, p.samples());
  EXPECT_EQ(p.build.status, PlanStatus::kJointLimit);
  EXPECT_LE(std::abs(tr.q.back()[0] - th1), 5 * kDeg);
  EXPECT_GT(std::abs(tr.q.back()[0] - th1), 4.5 * kDeg);
  EXPECT_LT(RotationAngle(p.X_PO.front(), p.X_PO.back()), 30 * kDeg);
}

TEST(PlanCheckTest, FailsOnJointSpeedClearanceAndReachAndNeverThrows) {
  ManipulationOptions o = Options();
  o.sample_period_s = 0.01;
  const Grasp g = Ball({0, 1, 2, 3}, FingerModel::kPointWithFriction, o);
  const ObjectMotion rot{Vector3::UnitZ(), 10 * kDeg, Vector3::Zero()};
  const ManipulationPlan p = PlanFixedPoint(Bench(), g, rot, o);
  ASSERT_TRUE(CheckPlan(Bench(), g, p, o.checks).ok());
  {
    PlanCheckOptions c = o.checks;
    c.max_joint_speed_rad_s = 1e-3;
    const PlanCheck r = CheckPlan(Bench(), g, p, c);
    EXPECT_EQ(r.status, PlanStatus::kJointSpeed);
    EXPECT_EQ(r.sample, 1);
  }
  {
    PlanCheckOptions c = o.checks;
    c.arm.forearm_radius_m = 0.3;  // fat forearms touch at the start
    const PlanCheck r = CheckPlan(Bench(), g, p, c);
    EXPECT_EQ(r.status, PlanStatus::kArmCollision);
    EXPECT_NE(r.detail.find("forearm of finger"), std::string::npos) << r.detail;
    EXPECT_EQ(r.sample, 0);
    EXPECT_NE(r.finger, r.other);
    EXPECT_GE(r.other, 0);
  }
  {
    PlanCheckOptions c = o.checks;
    c.arm.finger_radius_m =
        0.02;  // a 1.6 in rod pokes into the ball behind a 1.375 in tip pressed 0.75 in
    EXPECT_EQ(CheckPlan(Bench(), g, p, c).status, PlanStatus::kObjectCollision);
  }
  {
    PlanCheckOptions c = o.checks;
    c.elbow_margin_sine = 0.99;
    EXPECT_EQ(CheckPlan(Bench(), g, p, c).status, PlanStatus::kNearSingular);
  }
  {
    Grasp far = g;
    far.X_PO.translation().z() += 2.0;  // 2 m up: out of reach
    const ManipulationPlan pf = PlanFixedPoint(Bench(), far, rot, o);
    EXPECT_EQ(pf.build.status, PlanStatus::kUnreachable);
    EXPECT_EQ(pf.build.sample, 0);
    EXPECT_EQ(CheckPlan(Bench(), far, pf, o.checks).status, PlanStatus::kUnreachable);
  }
}

TEST(PlanCheckTest, ALinkInTheBenchsFurnitureOrUnderThePlatformIsRefusedByName) {
  ManipulationOptions o = Options();
  o.sample_period_s = 0.01;
  // The bench's own furniture (config/manipulation.yaml) is loaded and clear.
  ASSERT_EQ(o.checks.fixtures.size(), 2u);
  EXPECT_EQ(o.checks.fixtures[0].name, "ball stand");
  EXPECT_EQ(o.checks.fixtures[1].under, FixtureBox::Under::kCube);
  EXPECT_NEAR(o.checks.min_fixture_clearance_m, 0.25 * 0.0254, 1e-12);
  const Grasp g = Ball({0, 1, 2, 3}, FingerModel::kPointWithFriction, o);
  const ObjectMotion rot{Vector3::UnitZ(), 10 * kDeg, Vector3::Zero()};
  const ManipulationPlan p = PlanFixedPoint(Bench(), g, rot, o);
  ASSERT_TRUE(CheckPlan(Bench(), g, p, o.checks).ok()) << CheckPlan(Bench(), g, p, o.checks).detail;
  // A block at finger 1's wrist centre at the start (through FK).
  const auto& m = Bench().model;
  const JointVector& q = p.fingers[0].q.front();
  const Pose g123 = kinematics::JointMotion(m, 0, q[0]) * kinematics::JointMotion(m, 1, q[1]) *
                    kinematics::JointMotion(m, 2, q[2]);
  const Vector3 wrist_P = Bench().X_PS[static_cast<std::size_t>(p.fingers[0].finger)] * (g123 * m.p_wrist_S());
  {
    PlanCheckOptions c = o.checks;
    c.fixtures.push_back({"test block", FixtureBox::Under::kAny, wrist_P, Vector3::Constant(0.01)});
    const PlanCheck r = CheckPlan(Bench(), g, p, c);
    EXPECT_EQ(r.status, PlanStatus::kFixtureCollision);
    EXPECT_EQ(r.sample, 0);
    EXPECT_EQ(r.finger, p.fingers[0].finger);
    EXPECT_LT(r.value, 0.0);
    EXPECT_NE(r.detail.find("of finger " + std::to_string(p.fingers[0].finger + 1)),
              std::string::npos)
        << r.detail;
    EXPECT_NE(r.detail.find("test block"), std::string::npos) << r.detail;
    // Under the cube only: not on the bench with the ball.
    c.fixtures.back().under = FixtureBox::Under::kCube;
    EXPECT_TRUE(CheckPlan(Bench(), g, p, c).ok());
    // Just clear of the block by less than the clearance: refused; by more: fine.
    c.fixtures.back().under = FixtureBox::Under::kAny;
    c.fixtures.back().centre_P = wrist_P + Vector3(0.0, 0.0, 0.5);
    c.min_fixture_clearance_m = 0.0;
    EXPECT_TRUE(CheckPlan(Bench(), g, p, c).ok()) << CheckPlan(Bench(), g, p, c).detail;
    c.min_fixture_clearance_m = 0.5;
    EXPECT_EQ(CheckPlan(Bench(), g, p, c).status, PlanStatus::kFixtureCollision);
  }
  {
    PlanCheckOptions c = o.checks;
    c.platform_z_m = wrist_P.z();  // the platform raised to the wrists
    const PlanCheck r = CheckPlan(Bench(), g, p, c);
    EXPECT_EQ(r.status, PlanStatus::kFixtureCollision);
    EXPECT_NE(r.detail.find("platform"), std::string::npos) << r.detail;
  }
  EXPECT_STREQ(PlanStatusName(PlanStatus::kFixtureCollision), "fixture_collision");
}

TEST(PlanCheckTest, ArmClearanceOfCoincidentArmsIsMinusTheWidestDiameter) {
  kinematics::BenchKinematics bench = Bench();
  bench.X_PS[1] = bench.X_PS[0];
  const ArmGeometry geo;
  const JointVector q = (JointVector() << 0.1, -0.3, 0.4, 0.2, 0.5, -0.1).finished();
  EXPECT_NEAR(ArmClearance(bench, geo, 0, q, 1, q), -2 * geo.column_radius_m, 1e-12);
  // Symmetric, and the real neighbours at the grasp are apart.
  const ManipulationOptions o = Options();
  const Grasp g = Ball({0, 2}, FingerModel::kPointWithFriction, o);
  const JointVector q0 = *GraspJoints(Bench(), g, g.contacts[0]),
                    q2 = *GraspJoints(Bench(), g, g.contacts[1]);
  const double c02 = ArmClearance(Bench(), o.checks.arm, 0, q0, 2, q2);
  EXPECT_DOUBLE_EQ(c02, ArmClearance(Bench(), o.checks.arm, 2, q2, 0, q0));
  EXPECT_GT(c02, o.checks.min_arm_clearance_m);
}

TEST(PlanCheckTest, RejectsBadGraspsAtSetUp) {
  const ManipulationOptions o = Options();
  Grasp g = Ball({0, 1}, FingerModel::kPointWithFriction, o);
  Grasp twice = g;
  twice.contacts[1].finger = 0;
  EXPECT_THROW(PlanFixedPoint(Bench(), twice, {}, o), InvalidArgument);
  Grasp deep = g;
  deep.squeeze_m = 0.05;  // deeper than r_f
  EXPECT_THROW(PlanFixedPoint(Bench(), deep, {}, o), InvalidArgument);
  Grasp fpc = Ball({0}, FingerModel::kFrictionlessPoint, o);
  EXPECT_THROW(PlanFixedPoint(Bench(), fpc, {Vector3::UnitZ(), 0.1, Vector3::Zero()}, o),
               InvalidArgument);
  ContactCoords pole = ContactCoords::Zero();
  pole[0] = 2.0;
  EXPECT_THROW(PlanReconfiguration(Bench(), g, 0, pole, o), InvalidArgument);
  EXPECT_THROW(PlanReconfiguration(Bench(), g, 5, g.contacts[0].x, o), InvalidArgument);
}

// --- charts ---------------------------------------------------------------------------

}  // namespace
}  // namespace tactus::planning
