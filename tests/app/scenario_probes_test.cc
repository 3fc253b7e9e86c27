// The scenario runner's ground-truth probes fed synthetic samples (no ODE, no
// daemon): rotation about an axis, the three drop cues, peak forces, the
// calibrate displacement, the face-switch brackets and the contact faces.
#include "tactus/app/scenario_probes.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tactus/planning/cube.h"

namespace tactus::app {
namespace {

using control::CommandKind;

constexpr double kTick_s = 0.001;

ScenarioStep RotateStep(const Vector3& axis_unit, double angle_rad) {
  ScenarioStep s;
  s.name = "rotate";
  s.command.kind = CommandKind::kRotate;
  s.command.rotate.axis_unit = axis_unit;
  s.command.rotate.angle_rad = angle_rad;
  return s;
}

ScenarioStep SwitchFaceStep(int finger, int to_face, const Vector3& bracket_P) {
  ScenarioStep s;
  s.name = "switch-face";
  s.command.kind = CommandKind::kSwitchFace;
  s.command.finger_mask = static_cast<std::uint8_t>(1u << (finger - 1));
  s.command.to_face = static_cast<std::uint8_t>(to_face);
  s.command.displacement_m = bracket_P;
  return s;
}

// The object at height z; `touching` fingers on it; on its support or not.
sim::GroundTruth Truth(double z, int touching, bool on_support) {
  sim::GroundTruth t;
  t.X_PO.translation() = Vector3(0.0, 0.0, z);
  for (int f = 0; f < touching; ++f) t.fingers[static_cast<std::size_t>(f)].touching_object = true;
  t.support_contacts = on_support ? 3 : 0;
  return t;
}

TEST(MeasurementAxisTest, ReportAxisWinsAndTheCommandIsProjectedOnIt) {
  Scenario sc;
  sc.rotation_axis_P = Vector3::UnitZ();
  sc.steps = {RotateStep(Vector3::UnitZ(), 0.5), RotateStep(Vector3(1, 0, 1).normalized(), 0.2)};
  const MeasurementAxis m = ChooseMeasurementAxis(sc);
  ASSERT_TRUE(m.axis_P);
  EXPECT_EQ(*m.axis_P, Vector3::UnitZ());
  EXPECT_STREQ(m.source, "report");
  ASSERT_TRUE(m.commanded_rad);
  EXPECT_NEAR(*m.commanded_rad, 0.5 + 0.2 / std::sqrt(2.0), 1e-15);
}

TEST(MeasurementAxisTest, RotateStepsSharingAnAxisGiveItAndTheirSum) {
  Scenario sc;
  sc.steps = {RotateStep(Vector3::UnitX(), 0.3), ScenarioStep{},
              RotateStep(Vector3::UnitX(), -0.1)};
  const MeasurementAxis m = ChooseMeasurementAxis(sc);
  ASSERT_TRUE(m.axis_P);
  EXPECT_EQ(*m.axis_P, Vector3::UnitX());
  EXPECT_STREQ(m.source, "command");
  EXPECT_NEAR(m.commanded_rad.value_or(0.0), 0.2, 1e-15);
}

TEST(MeasurementAxisTest, NoAxisWhenTheStepsDifferOrNothingRotates) {
  Scenario differ;
  differ.steps = {RotateStep(Vector3::UnitX(), 0.3), RotateStep(Vector3::UnitY(), 0.3)};
  Scenario still;
  still.steps = {ScenarioStep{}};
  for (const Scenario& sc : {differ, still}) {
    const MeasurementAxis m = ChooseMeasurementAxis(sc);
    EXPECT_FALSE(m.axis_P);
    EXPECT_EQ(m.source, nullptr);
    EXPECT_FALSE(m.commanded_rad);
  }
}

TEST(RotationProbeTest, ConstantAngularVelocityIntegratesUnwrappedPastAFullTurn) {
  const double w = 2.0;  // rad/s about z, for 5 s: 10 rad, more than 2π
  RotationProbe probe(Vector3::UnitZ(), kTick_s, Vector3(0, 0, w));
  const int ticks = 5000;
  for (int k = 0; k < ticks; ++k) probe.Observe(Vector3(0, 0, w));
  EXPECT_NEAR(probe.about_axis_rad(), w * ticks * kTick_s, 1e-9);
  EXPECT_GT(probe.about_axis_rad(), 2 * std::numbers::pi);
  EXPECT_EQ(probe.off_axis_rad(), 0.0);
}

TEST(RotationProbeTest, NegativeRotationAndThePerpendicularPartAreSeparated) {
  // ω = (0.3, 0, −1) rad/s for 1 s about z: −1 rad about it, 0.3 rad off it.
  RotationProbe probe(Vector3::UnitZ(), kTick_s, Vector3(0.3, 0, -1));
  for (int k = 0; k < 1000; ++k) probe.Observe(Vector3(0.3, 0, -1));
  EXPECT_NEAR(probe.about_axis_rad(), -1.0, 1e-12);
  EXPECT_NEAR(probe.off_axis_rad(), 0.3, 1e-12);
}

TEST(RotationProbeTest, TrapezoidIsExactForALinearRamp) {
  // ω = α t from rest: ∫ = α T² / 2.
  const double alpha = 3.0;
  RotationProbe probe(Vector3::UnitY(), kTick_s, Vector3::Zero());
  for (int k = 1; k <= 2000; ++k) probe.Observe(Vector3(0, alpha * k * kTick_s, 0));
  EXPECT_NEAR(probe.about_axis_rad(), alpha * 2.0 * 2.0 / 2, 1e-9);
}

DropCriteria Criteria() {
  return {.below_seat_m = 0.05, .below_lifted_m = 0.05, .min_fingers = 2, .grace_s = 0.1};
}

TEST(DropProbeTest, OffItsSupportWithTooFewFingersLongerThanTheGraceIsDropped) {
  DropProbe probe(Criteria());
  int drops = 0;
  for (int k = 0; k <= 200; ++k)  // 1 finger, off the support, from t = 1.0 s for 0.2 s
    drops += probe.Observe(1.0 + k * kTick_s, Truth(0.2, 1, false), false) ? 1 : 0;
  const DropProbe::Result& r = probe.result();
  EXPECT_EQ(drops, 1);  // reported once, on the tick it drops
  ASSERT_TRUE(r.dropped);
  EXPECT_EQ(r.cause, "fingers-lost");
  EXPECT_DOUBLE_EQ(r.at_s, 1.0);  // when the fingers were lost, not when the grace ran out
  EXPECT_EQ(r.reason, "off its support with 1 finger(s) touching for 0.100000 s");
}

TEST(DropProbeTest, LosingTheFingersForLessThanTheGraceIsNotADrop) {
  DropProbe probe(Criteria());
  double t = 0.0;
  for (int round = 0; round < 5; ++round) {  // 50 ms off, then held again: the count restarts
    for (int k = 0; k < 50; ++k) probe.Observe(t += kTick_s, Truth(0.2, 0, false), false);
    probe.Observe(t += kTick_s, Truth(0.2, 3, false), false);
  }
  EXPECT_FALSE(probe.result().dropped);
  EXPECT_TRUE(probe.result().cause.empty());
  EXPECT_EQ(probe.result().at_s, -1.0);
}

TEST(DropProbeTest, RestingOnItsSupportWithoutFingersIsNotADrop) {
  DropProbe probe(Criteria());
  for (int k = 0; k < 1000; ++k) probe.Observe(k * kTick_s, Truth(0.1, 0, true), false);
  EXPECT_FALSE(probe.result().dropped);
  EXPECT_FALSE(probe.result().lifted_height_m);  // never held off its support
}

TEST(DropProbeTest, CentreBelowTheSeatIsDroppedAtOnce) {
  DropProbe probe(Criteria());
  EXPECT_FALSE(probe.Observe(0.5, Truth(0.1, 0, true), false));
  EXPECT_TRUE(probe.Observe(0.501, Truth(0.04, 0, true), false));
  EXPECT_EQ(probe.result().cause, "below-seat");
  EXPECT_DOUBLE_EQ(probe.result().at_s, 0.501);
  // Nothing changes once dropped.
  EXPECT_FALSE(probe.Observe(0.6, Truth(0.3, 4, false), false));
  EXPECT_FALSE(probe.result().lifted_height_m);
}

TEST(DropProbeTest, FallingUnderTheHighestHeldHeightIsDroppedUnlessReleasing) {
  for (const bool releasing : {false, true}) {
    DropProbe probe(Criteria());
    probe.Observe(0.0, Truth(0.10, 3, false), false);
    probe.Observe(0.1, Truth(0.20, 3, false), false);  // lifted to 0.2 m
    probe.Observe(0.2, Truth(0.16, 3, false), releasing);
    EXPECT_FALSE(probe.result().dropped);                 // 4 cm under: within 5 cm
    probe.Observe(0.3, Truth(0.14, 3, true), releasing);  // 6 cm under, set down
    EXPECT_EQ(probe.result().dropped, !releasing);
    EXPECT_EQ(probe.result().cause, releasing ? "" : "below-lifted");
    EXPECT_DOUBLE_EQ(probe.result().lifted_height_m.value_or(0.0), 0.20);
  }
}

TEST(PeakForceProbeTest, KeepsTheLargestPadLoadAndTipNormalForce) {
  PeakForceProbe probe;
  sim::GroundTruth t;
  t.fingers[1].normal_force_n = 4.0;
  t.fingers[2].pad_forces_n[3] = 1.5;
  probe.Observe(t);
  t.fingers[1].normal_force_n = 2.0;
  t.fingers[0].pad_forces_n[0] = 0.5;
  probe.Observe(t);
  EXPECT_EQ(probe.max_finger_normal_force_n(), 4.0);
  EXPECT_EQ(probe.max_pad_force_n(), 1.5);
}

TEST(LinkContactProbeTest, NamesEachPairWithItsFirstAndLastTickAndDeepestPoint) {
  const sim::SimModel model = sim::LoadSimModel(std::string(TACTUS_SOURCE_DIR) +
                                                "/config/testbed.yaml");
  LinkContactProbe probe;
  sim::GroundTruth t;
  probe.Observe(0.0, model, t);  // nothing touching
  EXPECT_EQ(probe.ticks(), 0);
  t.link_contact_count = 2;
  t.link_contacts[0] = {.arm = 1, .link = 3, .with = sim::LinkContactWith::kObject,
                        .depth_m = 0.002};
  t.link_contacts[1] = {.arm = 0, .link = 6, .with = sim::LinkContactWith::kLink,
                        .other_arm = 2, .other = 2, .depth_m = 0.001};
  probe.Observe(0.5, model, t);
  t.link_contact_count = 1;
  t.link_contacts[0].depth_m = 0.004;
  probe.Observe(0.6, model, t);
  t.link_contact_count = 0;
  probe.Observe(0.7, model, t);
  ASSERT_EQ(probe.pairs().size(), 2u);
  EXPECT_EQ(probe.ticks(), 2);
  const auto& a = probe.pairs()[0];
  EXPECT_EQ(a.what, "arm 2 link3 - object");
  EXPECT_DOUBLE_EQ(a.first_s, 0.5);
  EXPECT_DOUBLE_EQ(a.last_s, 0.6);
  EXPECT_EQ(a.ticks, 2);
  EXPECT_DOUBLE_EQ(a.max_depth_m, 0.004);
  EXPECT_EQ(probe.pairs()[1].what, "arm 1 finger - arm 3 link2");
  EXPECT_EQ(probe.pairs()[1].ticks, 1);
}

TEST(CalibrationDisplacementProbeTest, MeasuresFromTheSendUntilTheStepEnds) {
  CalibrationDisplacementProbe probe;
  probe.Observe(Vector3(1, 0, 0), true);  // not started: nothing
  EXPECT_EQ(probe.max_displacement_m(), 0.0);
  probe.Start(Vector3(0, 0, 0.1));
  probe.Observe(Vector3(0.003, 0, 0.1), true);
  probe.Observe(Vector3(0, 0.002, 0.1), false);  // the step ended after this tick
  probe.Observe(Vector3(0, 0, 0.5), false);      // not counted
  EXPECT_NEAR(probe.max_displacement_m(), 0.003, 1e-15);
}

// A cube turned by 30° about z, so that object and palm frames differ.
Pose CubePose() {
  Pose X_PO = Pose::Identity();
  X_PO.linear() = Eigen::AngleAxisd(std::numbers::pi / 6, Vector3::UnitZ()).toRotationMatrix();
  X_PO.translation() = Vector3(0.01, -0.02, 0.15);
  return X_PO;
}

TEST(ContactFacesTest, EachTouchingTipIsOnTheFaceUnderItsContactPoint) {
  const double a = 0.03;
  const planning::CubeGeometry cube(a);
  for (int face = 1; face <= 6; ++face) {
    sim::GroundTruth t;
    t.X_PO = CubePose();
    t.fingers[0].touching_object = true;
    t.fingers[0].p_contact_P = t.X_PO * (a * cube.face(face).normal_out_O);
    t.fingers[1].p_contact_P = t.fingers[0].p_contact_P;  // not touching: 0
    const std::array<int, 4> faces = ContactFaces(t, a);
    EXPECT_EQ(faces[0], face);
    EXPECT_EQ(faces[1], 0);
  }
}

TEST(BracketProbeTest, MeasuresTheContactsMotionAlongAndOffTheEdge) {
  const double a = 0.03;
  const planning::CubeGeometry cube(a);
  const int from = 2, to = cube.Neighbours(from)[0];
  const Vector3 e_O = cube.face(from).normal_out_O.cross(cube.face(to).normal_out_O);
  const Vector3 off_O = cube.face(from).normal_out_O.cross(e_O);  // on the face, across the edge
  sim::GroundTruth t;
  t.X_PO = CubePose();
  Scenario sc;
  sc.steps = {ScenarioStep{}, SwitchFaceStep(2, to, t.X_PO.linear() * (0.004 * e_O))};
  auto touch = [&](const Vector3& p_O, bool touching) {
    t.fingers[1].touching_object = touching;
    t.fingers[1].p_contact_P = t.X_PO * p_O;
  };
  BracketProbe probe(a);
  const Vector3 start_O = a * cube.face(from).normal_out_O;
  touch(start_O, true);
  probe.Observe(1, 1, sc, t);  // the first bracket begins, on face `from`
  touch(start_O + 0.003 * e_O + 0.001 * off_O, true);
  probe.Observe(1, 1, sc, t);  // same phase: nothing yet
  probe.Observe(0, 1, sc, t);  // it ends
  touch(a * cube.face(to).normal_out_O, true);
  probe.Observe(2, 1, sc, t);  // the second begins, on face `to`
  touch(a * cube.face(to).normal_out_O, false);
  probe.Observe(0, 1, sc, t);  // and ends off the cube

  EXPECT_TRUE(probe.Of(0).empty());
  const std::vector<BracketProbe::Bracket> b = probe.Of(1);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].face, from);
  EXPECT_NEAR(b[0].commanded_m, 0.004, 1e-15);
  EXPECT_TRUE(b[0].touching_at_end);
  EXPECT_NEAR(b[0].along_edge_m, 0.003, 1e-12);
  EXPECT_NEAR(b[0].off_edge_m, 0.001, 1e-12);
  EXPECT_EQ(b[1].face, to);
  EXPECT_FALSE(b[1].touching_at_end);
  EXPECT_EQ(b[1].along_edge_m, 0.0);
  EXPECT_EQ(b[1].off_edge_m, 0.0);
}

TEST(FaceSwitchOutcomesTest, CompletedWhenTheFingerEndsOnItsFaceAndTheCubeIsHeld) {
  Scenario sc;
  sc.steps = {ScenarioStep{}, SwitchFaceStep(3, 5, Vector3::Zero())};
  const BracketProbe none(0.03);
  const std::array<int, 4> faces = {1, 2, 5, 4};
  const auto held = FaceSwitchOutcomes(sc, faces, false, true, 2, none);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].finger, 3);
  EXPECT_EQ(held[0].to_face, 5);
  EXPECT_EQ(held[0].final_face, 5);
  EXPECT_TRUE(held[0].completed);
  EXPECT_TRUE(held[0].edge_felt);
  EXPECT_EQ(held[0].approach_retries, 2);
  EXPECT_FALSE(FaceSwitchOutcomes(sc, faces, true, true, 2, none)[0].completed);  // dropped
  EXPECT_FALSE(FaceSwitchOutcomes(sc, {1, 2, 3, 4}, false, true, 2, none)[0].completed);
}

}  // namespace
}  // namespace tactus::app
