// Face switching on the held cube (seed 6.3.2): the legs of PlanFaceSwitchLeg
// from the seed's face grasp, run through FK — place, roll to the edge,
// pivot, roll on the new face — and their expected contacts.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/planning/face_switch.h"

namespace tactus::planning {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInch = 0.0254;

const kinematics::BenchKinematics& Bench() {
  static const kinematics::BenchKinematics b =
      kinematics::LoadBenchKinematics(std::string(TACTUS_SOURCE_DIR) + "/config/testbed.yaml");
  return b;
}

std::string ManipulationFile() {
  return std::string(TACTUS_SOURCE_DIR) + "/config/manipulation.yaml";
}

// The cube held on its faces after the lift (centre 13.5 in up at the
// platform centre, seed C.8), every finger on a face centre, squeezed 2 mm.
struct CubeCase {
  CubeHold hold;
  FaceSwitchRequest request;
  FaceSwitchOptions options;
  ManipulationOptions manipulation;
};

CubeCase CubeGrasp() {
  CubeCase s;
  double a = 0.0;
  s.options = LoadFaceSwitchConfig(ManipulationFile(), &a);
  s.manipulation = LoadManipulationConfig(ManipulationFile());
  s.manipulation.sample_period_s = 0.008;  // the streamer's DT 3
  s.hold.half_width_m = a;
  s.hold.X_PO.translation() = Vector3(47, 47, 13.5) * kInch;
  s.hold.squeeze_m = 0.002;
  // Table 6.3's v_o on the inscribed sphere put each finger on its face centre.
  const Grasp g = SeedBallGrasp({0, 1, 2, 3}, a, s.hold.X_PO.translation(), s.hold.squeeze_m,
                                contact::FingerModel::kPointWithFriction);
  for (const GraspContact& c : g.contacts) {
    const auto q = GraspJoints(Bench(), g, c);
    EXPECT_TRUE(q.has_value()) << "finger " << c.finger + 1;
    if (q) s.request.q[static_cast<std::size_t>(c.finger)] = *q;
  }
  s.request.finger = 2;  // finger 3 holds face 2 (+x)
  s.request.from_face = 2;
  s.request.to_face = 5;
  return s;
}

Pose FingerCentre(int finger, const JointVector& q) {
  return Bench().X_PS[static_cast<std::size_t>(finger)] *
         kinematics::ForwardKinematics(Bench().model, q, Bench().X_fF(finger));
}

ManipulationPlan Leg(CubeCase& s, FaceSwitchLeg leg) {
  s.request.leg = leg;
  const ManipulationPlan p =
      PlanFaceSwitchLeg(Bench(), s.hold, s.request, s.options, s.manipulation);
  EXPECT_TRUE(p.build.ok()) << FaceSwitchLegName(leg) << ": " << p.build.detail;
  Grasp g;
  g.object = contact::ObjectSurface::Plane();
  const PlanCheck c = CheckPlan(Bench(), g, p, s.manipulation.checks);
  EXPECT_TRUE(c.ok()) << FaceSwitchLegName(leg) << ": " << PlanStatusName(c.status) << " at "
                      << c.sample << ": " << c.detail;
  // The next leg starts where this one ends.
  for (const FingerTrajectory& tr : p.fingers)
    s.request.q[static_cast<std::size_t>(tr.finger)] = tr.q.back();
  return p;
}

TEST(FaceSwitchTest, FingerThreeGoesFromFaceTwoOverTheEdgeOntoFaceFiveAndPassesTheChecks) {
  CubeCase s = CubeGrasp();
  const double a = s.hold.half_width_m;
  const double r_f = Bench().tip_radius_m[2];
  const double rho = r_f - s.hold.squeeze_m;
  const Vector3 c = s.hold.X_PO.translation();

  // Place: on face 2, start_from_edge below the edge, at the squeeze.
  const ManipulationPlan place = Leg(s, FaceSwitchLeg::kPlace);
  const Pose F_placed = FingerCentre(2, s.request.q[2]);
  EXPECT_NEAR(F_placed.translation().x() - c.x(), a + rho, 1e-9);
  EXPECT_NEAR(F_placed.translation().z() - c.z(), a - s.options.start_from_edge_m, 1e-9);
  EXPECT_EQ(place.fingers[2].face.back(), 2);
  // The holders do not move.
  for (const FingerTrajectory& tr : place.fingers) {
    if (!tr.moving) {
      EXPECT_EQ(tr.q.front(), tr.q.back());
    }
  }

  // To the edge (slide, the default): the centre rises at rho from the face
  // with the orientation held, to the overshoot past the nominal edge.
  const ManipulationPlan slide = Leg(s, FaceSwitchLeg::kToEdge);
  double worst_x = 0.0, worst_turn = 0.0;
  for (const JointVector& q : slide.fingers[2].q) {
    const Pose F = FingerCentre(2, q);
    worst_x = std::max(worst_x, std::abs(F.translation().x() - c.x() - (a + rho)));
    worst_turn = std::max(
        worst_turn, Eigen::AngleAxisd(F.linear() * F_placed.linear().transpose()).angle());
  }
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_turn, 1e-9);
  const Pose F_edge = FingerCentre(2, s.request.q[2]);
  EXPECT_NEAR(F_edge.translation().z() - c.z(), a + s.options.overshoot_m, 1e-9);
  EXPECT_GT(slide.fingers[2].contact.back()[2], a);  // x_o (= +z) past the edge: the unfolded face
  EXPECT_EQ(slide.fingers[2].face.back(), 2);
  const Vector3 e(0, -1, 0);

  // Pivot: π/2 about the edge line through the contact; the centre stays at
  // rho from it and ends above the top face; the contact goes to face 5.
  const Vector3 p_c = F_edge.translation() - rho * Vector3::UnitX();
  const ManipulationPlan pivot = Leg(s, FaceSwitchLeg::kPivot);
  for (const JointVector& q : pivot.fingers[2].q)
    EXPECT_NEAR((FingerCentre(2, q).translation() - p_c).norm(), rho, 1e-9);
  const Pose F_top = FingerCentre(2, s.request.q[2]);
  EXPECT_NEAR((F_top.translation() - (p_c + rho * Vector3::UnitZ())).norm(), 0.0, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(F_top.linear() * F_edge.linear().transpose()).angle(), kPi / 2,
              1e-9);
  EXPECT_NEAR((Eigen::AngleAxisd(F_top.linear() * F_edge.linear().transpose()).axis() - e).norm(),
              0.0, 1e-9);
  EXPECT_EQ(pivot.fingers[2].face.front(), 2);
  EXPECT_EQ(pivot.fingers[2].face.back(), 5);

  // On face 5 the same flow now moves the contact along -x (seed 6.3.2's
  // "increasing z in the net ... decreasing x on the actual face").
  const ManipulationPlan on = Leg(s, FaceSwitchLeg::kRollOnFace);
  const Pose F_end = FingerCentre(2, s.request.q[2]);
  EXPECT_NEAR(F_end.translation().x() - F_top.translation().x(), -s.options.roll_on_new_face_m,
              1e-9);
  EXPECT_NEAR(F_end.translation().z(), F_top.translation().z(), 1e-9);
  EXPECT_EQ(on.fingers[2].face.back(), 5);
  // In face 5's chart x_o = -x_O: the contact's x_o grows by the roll.
  EXPECT_NEAR(on.fingers[2].contact.back()[2] - on.fingers[2].contact.front()[2],
              s.options.roll_on_new_face_m, 1e-9);
}

// Lie-bracket motions beside the switch (seed Figs. 6.16-6.17): on face 2
// before it and on face 5 after it, finger 3's contact moves 0.25 in along
// the edge (toward +y), checked through FK of the plan's last sample: the
// finger centre moves by that and turns back to where it was, its own
// contact point and spin kept; every sample within the limits and the face.
TEST(FaceSwitchTest, BracketsBesideTheSwitchMoveTheContactAlongTheEdgeOnBothFaces) {
  CubeCase s = CubeGrasp();
  // Toward +y (against e = n2 x n5 = -y): toward -y the roll on face 5
  // stalls at the wrist within 7-24 samples for every placement yaw tried.
  const double d = -0.25 * kInch;
  const double clearance = 0.001;
  const Vector3 e(0, -1, 0);
  const auto bracket = [&](FaceSwitchLeg leg, int face) {
    s.request.leg = leg;
    const Pose F0 = FingerCentre(2, s.request.q[2]);
    const ManipulationPlan p =
        PlanFaceBracket(Bench(), s.hold, s.request, d * e, clearance, s.manipulation);
    EXPECT_TRUE(p.build.ok()) << FaceSwitchLegName(leg) << ": " << p.build.detail;
    ASSERT_EQ(p.fingers.size(), 1u);
    EXPECT_EQ(p.fingers[0].finger, 2);
    EXPECT_EQ(p.fingers[0].face.front(), face);
    EXPECT_EQ(p.fingers[0].face.size(), p.fingers[0].q.size());
    Grasp g;
    g.object = contact::ObjectSurface::Plane();
    const PlanCheck c = CheckPlan(Bench(), g, p, s.manipulation.checks);
    EXPECT_TRUE(c.ok()) << PlanStatusName(c.status) << " at " << c.sample << ": " << c.detail;
    const Pose F1 = FingerCentre(2, p.fingers[0].q.back());
    const Vector3 moved = F1.translation() - F0.translation();
    std::printf("%s: %d samples, %.0f s, %d passes, moved (%.2f, %.2f, %.2f) mm, turned %.3f deg\n",
                FaceSwitchLegName(leg), p.samples(), p.duration_s(), p.steering_iterations,
                moved.x() * 1e3, moved.y() * 1e3, moved.z() * 1e3,
                Eigen::AngleAxisd(F1.linear() * F0.linear().transpose()).angle() * 180 / kPi);
    EXPECT_NEAR((moved - d * e).norm(), 0.0, 2e-4);
    EXPECT_LT(Eigen::AngleAxisd(F1.linear() * F0.linear().transpose()).angle(), 0.01);
    s.request.q[2] = p.fingers[0].q.back();
  };
  bracket(FaceSwitchLeg::kBracketBefore, 2);
  // In the simulation the pads stop the approach near the edge; here,
  // without pads, it ends at the nominal edge (no overshoot), so that finger
  // 3 is on face 5 at the squeeze after the pivot.
  s.options.overshoot_m = 0.0;
  // The default placement yaw (-25 deg) leaves finger 3's wrist room on face
  // 5: at -11.5 deg the roll there stalls at joint 4's limit (-170 deg).
  EXPECT_NEAR(s.options.placement_yaw_rad, -25.0 * kPi / 180, 1e-4);
  Leg(s, FaceSwitchLeg::kPlace);
  Leg(s, FaceSwitchLeg::kToEdge);
  Leg(s, FaceSwitchLeg::kPivot);
  Leg(s, FaceSwitchLeg::kRollOnFace);
  bracket(FaceSwitchLeg::kBracketAfter, 5);
  s.request.leg = FaceSwitchLeg::kPivot;
  EXPECT_THROW(PlanFaceBracket(Bench(), s.hold, s.request, d * e, clearance, s.manipulation),
               InvalidArgument);
  s.request.leg = FaceSwitchLeg::kBracketAfter;
  EXPECT_THROW(PlanFaceSwitchLeg(Bench(), s.hold, s.request, s.options, s.manipulation),
               InvalidArgument);
  // A bracket 1 mm across the edge's direction is refused, naming it.
  try {
    PlanFaceBracket(Bench(), s.hold, s.request, d * e + Vector3(0.001, 0, 0), clearance,
                    s.manipulation);
    ADD_FAILURE() << "an off-edge bracket was planned";
  } catch (const InvalidArgument& x) {
    EXPECT_NE(std::string(x.what()).find("1.0 mm off the edge of faces 2 and 5"),
              std::string::npos)
        << x.what();
  }
}

// approach: roll. Pure rolling from the tilted start: the centre rises at rho
// from the face, the finger turns about e = n2 × n5 = −y by the distance over
// r_f, and the tip's material point at the contact stays put on the face.
TEST(FaceSwitchTest, RollingApproachRollsWithoutSlipToTheEdge) {
  CubeCase s = CubeGrasp();
  s.options.approach = FaceSwitchOptions::Approach::kRoll;
  const double a = s.hold.half_width_m;
  const double r_f = Bench().tip_radius_m[2];
  const double rho = r_f - s.hold.squeeze_m;
  const Vector3 c = s.hold.X_PO.translation();
  Leg(s, FaceSwitchLeg::kPlace);
  const Pose F_placed = FingerCentre(2, s.request.q[2]);
  const ManipulationPlan roll = Leg(s, FaceSwitchLeg::kToEdge);
  const FingerTrajectory& rt = roll.fingers[2];
  double worst_x = 0.0, worst_slip = 0.0;
  for (std::size_t k = 1; k < rt.q.size(); ++k) {
    const Pose F0 = FingerCentre(2, rt.q[k - 1]), F1 = FingerCentre(2, rt.q[k]);
    worst_x = std::max(worst_x, std::abs(F1.translation().x() - c.x() - (a + rho)));
    // The finger's point at the contact (r_f along -x in the palm) before and after.
    const Vector3 body = F0.linear().transpose() * Vector3(-r_f, 0, 0);
    const Vector3 moved = F1 * body - F0 * body;
    const double travel = std::max(1e-12, (F1.translation() - F0.translation()).norm());
    worst_slip = std::max(worst_slip, moved.norm() / travel);
  }
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_slip, 0.02);  // second order in the step: a fraction of the centre's travel
  const Pose F_edge = FingerCentre(2, rt.q.back());
  const double rolled = F_edge.translation().z() - F_placed.translation().z();
  EXPECT_NEAR(rolled, s.options.start_from_edge_m + s.options.overshoot_m, 1e-9);
  const Eigen::AngleAxisd turn(F_edge.linear() * F_placed.linear().transpose());
  EXPECT_NEAR(turn.angle(), rolled / r_f, 1e-9);
  EXPECT_NEAR((turn.axis() - Vector3(0, -1, 0)).norm(), 0.0, 1e-9);
}

TEST(FaceSwitchTest, RefusesFacesWithoutACommonEdgeAndFingersOutsideTheHand) {
  CubeCase s = CubeGrasp();
  s.request.to_face = 4;  // opposite face 2
  EXPECT_THROW(PlanFaceSwitchLeg(Bench(), s.hold, s.request, s.options, s.manipulation),
               InvalidArgument);
  s.request.to_face = 5;
  s.request.hand = 0x0B;  // fingers 1, 2, 4
  EXPECT_THROW(PlanFaceSwitchLeg(Bench(), s.hold, s.request, s.options, s.manipulation),
               InvalidArgument);
}

TEST(FaceSwitchTest, FaceUnderFingerNamesTheFaceAFingerCentreIsOver) {
  const CubeGeometry cube(0.073);
  Pose X_PO = Pose::Identity();
  X_PO.translation() = Vector3(1, 1, 0.3);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(0.1, 0.01, 0.02)), 2);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(-0.1, 0.01, 0.02)), 4);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(0.01, -0.1, 0.02)), 1);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(0.01, 0.1, 0.02)), 3);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(0.07, 0.01, 0.1)), 5);
  EXPECT_EQ(FaceUnderFinger(cube, X_PO, X_PO * Vector3(0.01, 0.01, -0.1)), 6);
}

TEST(FaceSwitchTest, EdgeUnderFingerNamesTheTwoFacesOfTheEdgeAFingerCentreIsOver) {
  const CubeGeometry cube(0.073);
  Pose X_PO = Pose::Identity();
  X_PO.linear() = Eigen::AngleAxisd(std::numbers::pi / 4, Vector3::UnitZ()).toRotationMatrix();
  X_PO.translation() = Vector3(1, 1, 0.3);
  // The cube turned 45° about z: the palm's +x looks at the edge of +x and −y.
  EXPECT_EQ(EdgeUnderFinger(cube, X_PO, X_PO.translation() + Vector3(0.15, 0.0, 0.01)),
            std::make_pair(1, 2));
  EXPECT_EQ(EdgeUnderFinger(cube, X_PO, X_PO.translation() + Vector3(0.0, 0.15, 0.01)),
            std::make_pair(2, 3));
  EXPECT_EQ(EdgeUnderFinger(cube, X_PO, X_PO.translation() + Vector3(-0.15, 0.0, 0.01)),
            std::make_pair(3, 4));
  EXPECT_EQ(EdgeUnderFinger(cube, X_PO, X_PO.translation() + Vector3(0.0, -0.15, 0.01)),
            std::make_pair(1, 4));
}

// The cube's orientation from the face normals the fingertips feel: seeded
// random turns within 15° of the prior, four fingers on the vertical ring
// (faces 1-4) with 0.3° of measurement noise each.
TEST(FaceSwitchTest, CubeOrientationFromTouchRecoversTheTurnFromTheFaceNormals) {
  const CubeGeometry cube(0.073);
  const CubeOrientationOptions options;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3 * kPi / 180.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto random_axis = [&] { return Vector3(unit(rng), unit(rng), unit(rng)).normalized(); };
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix3 R_prior = Eigen::AngleAxisd(unit(rng), Vector3::UnitZ()).toRotationMatrix();
    const Matrix3 R_true =
        Eigen::AngleAxisd(15.0 * kPi / 180.0 * std::abs(unit(rng)), random_axis()) * R_prior;
    std::vector<TouchedFace> touches;
    for (int f = 0; f < 4; ++f) {
      const Vector3 n = -(R_true * cube.face(f + 1).normal_out_O);  // into the cube
      touches.push_back({f, (Eigen::AngleAxisd(noise(rng), random_axis()) * n).normalized()});
    }
    const TouchedOrientation t = CubeOrientationFromTouch(cube, R_prior, touches, options);
    ASSERT_TRUE(t.ok) << t.why;
    EXPECT_EQ(t.fingers_used, 4);
    for (int f = 0; f < 4; ++f) EXPECT_EQ(t.face[static_cast<std::size_t>(f)], f + 1);
    const double e = Eigen::AngleAxisd(t.R_PO * R_true.transpose()).angle();
    worst = std::max(worst, e);
  }
  EXPECT_LT(worst, 0.6 * kPi / 180.0);
}

TEST(FaceSwitchTest, CubeOrientationFromTouchRefusesWhatItCannotSee) {
  const CubeGeometry cube(0.073);
  const CubeOrientationOptions options;
  const Matrix3 I = Matrix3::Identity();
  // Two opposite fingers (faces 2 and 4): the turn about x is not seen.
  const std::vector<TouchedFace> pair = {{0, -Vector3::UnitX()}, {1, Vector3::UnitX()}};
  const TouchedOrientation t = CubeOrientationFromTouch(cube, I, pair, options);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.why.find("cannot be seen"), std::string::npos) << t.why;
  // A contact 30° from every face (an edge) is left out; two faces remain.
  const Vector3 edge = -Vector3(1.0, 0.6, 0.0).normalized();
  const std::vector<TouchedFace> three = {
      {0, -Vector3::UnitX()}, {1, edge}, {2, -Vector3::UnitY()}};
  const TouchedOrientation u = CubeOrientationFromTouch(cube, I, three, options);
  ASSERT_TRUE(u.ok) << u.why;
  EXPECT_EQ(u.fingers_used, 2);
  EXPECT_EQ(u.face[1], 0);
  EXPECT_LT(Eigen::AngleAxisd(u.R_PO).angle(), 1e-9);
}

}  // namespace
}  // namespace tactus::planning
