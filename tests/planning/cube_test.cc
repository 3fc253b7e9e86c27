// The unfolded cube with face switching (seed 5.9, 6.3.2): face numbering and
// charts, edge maps checked through the contact layer's geometry, execution
// with edge detection, and SUPCI from face 2 to face 5.
#include "tactus/planning/cube.h"

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/planning/systems.h"

namespace tactus::planning {
namespace {

using contact::ContactVector;

constexpr double kA = 2.875 * 0.0254;   // seed C.1: half-width of the cube
constexpr double kRf = 1.375 * 0.0254;  // seed 5.1: 2.75 in fingertip ball
constexpr double kHalfPi = std::numbers::pi / 2;

std::unique_ptr<DriftlessSystem> Plane() {
  return MakeSystem("sphere-plane", {{"finger_radius_m", kRf}});
}

// A random contact on the edge of face `a` that borders face `b`.
ContactVector<double> RandomOnEdge(const CubeGeometry& cube, int a, int b, std::mt19937& rng) {
  std::uniform_real_distribution<double> along(-kA, kA), ang(-1.2, 1.2), psi(-3.0, 3.0);
  ContactVector<double> x;
  x << ang(rng), ang(rng), along(rng), along(rng), psi(rng);
  switch (cube.Edge(a, b).side_on_from) {
    case FaceSide::kXPlus:
      x[2] = kA;
      break;
    case FaceSide::kXMinus:
      x[2] = -kA;
      break;
    case FaceSide::kYPlus:
      x[3] = kA;
      break;
    case FaceSide::kYMinus:
      x[3] = -kA;
      break;
  }
  return x;
}

// Distance from a point to the solid cube (0 inside).
double DistanceToCube(const Vector3& p) {
  const Vector3 d = (p.cwiseAbs() - Vector3::Constant(kA)).cwiseMax(0.0);
  return d.norm();
}

TEST(CubeGeometryTest, EveryFaceHasFourNeighboursAndOppositeFacesAreNeverAdjacent) {
  const CubeGeometry cube(kA);
  int edges = 0;
  for (int f = 1; f <= 6; ++f) {
    const std::array<int, 4> n = cube.Neighbours(f);
    const std::set<int> unique(n.begin(), n.end());
    EXPECT_EQ(unique.size(), 4u) << "face " << f;
    EXPECT_FALSE(unique.count(f)) << "face " << f;
    EXPECT_FALSE(unique.count(cube.Opposite(f))) << "face " << f;
    EXPECT_FALSE(cube.Adjacent(f, cube.Opposite(f)));
    EXPECT_EQ(cube.Opposite(cube.Opposite(f)), f);
    for (int g : n) {
      EXPECT_TRUE(cube.Adjacent(g, f)) << f << "-" << g;
      if (g > f) ++edges;
    }
  }
  EXPECT_EQ(edges, 12);
  // The numbering of cube.h: the vertical ring 1..4, 5 on top, 6 below; the
  // seed's 6.3.2 crosses from the vertical face 2 to the top face 5.
  EXPECT_TRUE(cube.Adjacent(2, 5));
  EXPECT_EQ(cube.Opposite(1), 3);
  EXPECT_EQ(cube.Opposite(2), 4);
  EXPECT_EQ(cube.Opposite(5), 6);
  EXPECT_TRUE(cube.face(2).normal_out_O.isApprox(Vector3::UnitX()));
  EXPECT_TRUE(cube.face(5).normal_out_O.isApprox(Vector3::UnitZ()));
}

TEST(CubeGeometryTest, ChartsAreRightHandedFramesOnTheFacesWithZIntoTheCube) {
  const CubeGeometry cube(kA);
  for (int f = 1; f <= 6; ++f) {
    const CubeFace& face = cube.face(f);
    const Matrix3 R = face.X_OC.linear();
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-15)) << f;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15) << f;
    EXPECT_TRUE(R.col(2).isApprox(-face.normal_out_O)) << f;
    EXPECT_TRUE(face.X_OC.translation().isApprox(kA * face.normal_out_O)) << f;
    // Every point of the chart square is on the cube's surface.
    const Vector3 corner = cube.PointOnFace(f, kA, -kA);
    EXPECT_NEAR(corner.cwiseAbs().maxCoeff(), kA, 1e-15);
    EXPECT_NEAR(corner.cwiseAbs().minCoeff(), kA, 1e-15);
  }
}

TEST(CubeGeometryTest, EachSideOfAFaceLeadsToTheNeighbourSharingThatEdge) {
  const CubeGeometry cube(kA);
  for (int f = 1; f <= 6; ++f) {
    std::set<int> seen;
    for (FaceSide side :
         {FaceSide::kXPlus, FaceSide::kXMinus, FaceSide::kYPlus, FaceSide::kYMinus}) {
      const int g = cube.NeighbourAcross(f, side);
      seen.insert(g);
      const CubeEdge e = cube.Edge(f, g);
      EXPECT_EQ(e.side_on_from, side);
      const double sx = side == FaceSide::kXPlus ? kA : side == FaceSide::kXMinus ? -kA : 0.0;
      const double sy = side == FaceSide::kYPlus ? kA : side == FaceSide::kYMinus ? -kA : 0.0;
      EXPECT_TRUE(cube.PointOnFace(f, sx, sy).isApprox(e.point_O)) << f << "->" << g;
      EXPECT_TRUE(e.axis_O.isApprox(-cube.Edge(g, f).axis_O));
      EXPECT_EQ(e.beta, -cube.Edge(g, f).beta);
    }
    EXPECT_EQ(seen.size(), 4u);
  }
  // Along the net's glued-flat edges the charts continue by a translation.
  for (auto [a, b] : {std::pair{1, 2}, {2, 3}, {3, 4}, {2, 5}, {2, 6}})
    EXPECT_NEAR(cube.Edge(a, b).beta, 0.0, 1e-15) << a << "-" << b;
}

TEST(CubeGeometryTest, EdgeFramesPutTheFacesAtPlusAndMinusFortyFiveDegrees) {
  const CubeGeometry cube(kA);
  const contact::ObjectSurface sharp = contact::ObjectSurface::Edge(1e-9);
  int edges = 0;
  for (int a = 1; a <= kCubeFaceCount; ++a)
    for (int b = a + 1; b <= kCubeFaceCount; ++b) {
      if (!cube.Adjacent(a, b)) continue;
      ++edges;
      const Pose X_OE = cube.EdgeFrame(a, b);
      EXPECT_TRUE((X_OE.linear().transpose() * X_OE.linear()).isIdentity(1e-12));
      EXPECT_NEAR(X_OE.linear().determinant(), 1.0, 1e-12);
      // The edge's midpoint, its direction n_a × n_b; the outward normal at
      // φ = ±π/4 is face a's, face b's (the chart's z points inside).
      EXPECT_NEAR(X_OE.translation().norm(), kA * std::sqrt(2.0), 1e-12);
      const auto normal_out = [&](double phi) {
        return Vector3(-(X_OE.linear() * sharp.Geometry(phi, 0.0).gauss.col(2)));
      };
      EXPECT_TRUE(normal_out(kHalfPi / 2).isApprox(cube.face(a).normal_out_O, 1e-12)) << a << b;
      EXPECT_TRUE(normal_out(-kHalfPi / 2).isApprox(cube.face(b).normal_out_O, 1e-12)) << a << b;
      EXPECT_TRUE(X_OE.linear().col(1).isApprox(cube.Edge(a, b).axis_O, 1e-12));
    }
  EXPECT_EQ(edges, 12);
  EXPECT_THROW(cube.EdgeFrame(2, 4), InvalidArgument);
}

TEST(CubeEdgeMapTest, CrossingThereAndBackIsTheIdentity) {
  const CubeGeometry cube(kA);
  std::mt19937 rng(20261214);
  for (int a = 1; a <= 6; ++a)
    for (int b : cube.Neighbours(a))
      for (int trial = 0; trial < 20; ++trial) {
        const ContactVector<double> x = RandomOnEdge(cube, a, b, rng);
        const ContactVector<double> back = cube.ChangeChart(b, a, cube.ChangeChart(a, b, x));
        EXPECT_LT((back - x).cwiseAbs().maxCoeff(), 1e-14) << a << "->" << b << "->" << a;
        // The switch lands on the edge of the new face.
        EXPECT_TRUE(cube.OnFace(cube.ChangeChart(a, b, x), 1e-14));
      }
}

TEST(CubeEdgeMapTest, SwitchKeepsContactPointAndFingerPoseAsThePivotLeavesThem) {
  const CubeGeometry cube(kA);
  std::mt19937 rng(7);
  for (int a = 1; a <= 6; ++a)
    for (int b : cube.Neighbours(a))
      for (int trial = 0; trial < 10; ++trial) {
        const CubeState s{a, RandomOnEdge(cube, a, b, rng)};
        const CubeState t{b, cube.ChangeChart(a, b, s.x)};
        // The object's contact point is the same point of the edge.
        EXPECT_LT(
            (cube.PointOnFace(a, s.x[2], s.x[3]) - cube.PointOnFace(b, t.x[2], t.x[3])).norm(),
            1e-15);
        // Before the pivot the finger sits on face a; after turning π/2 about
        // the edge it is exactly where the new chart's state puts it on face b.
        EXPECT_TRUE(cube.PivotPose(s, b, 0.0, kRf).isApprox(cube.FingerPose(s, kRf), 1e-14));
        const Pose X_end = cube.PivotPose(s, b, kHalfPi, kRf);
        const Pose X_new = cube.FingerPose(t, kRf);
        EXPECT_LT((X_end.translation() - X_new.translation()).norm(), 1e-14);
        EXPECT_LT((X_end.linear() - X_new.linear()).norm(), 1e-13);
        // Cross-check with the contact layer's inverse: the pivoted finger's
        // contact coordinates against face b's plane are the mapped state.
        const ContactVector<double> measured =
            contact::ContactFromPoses(cube.face(b).X_OC.inverse(Eigen::Isometry) * X_end, kRf,
                                      contact::ObjectSurface::Plane());
        EXPECT_LT((measured.head<4>() - t.x.head<4>()).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_NEAR(std::remainder(measured[4] - t.x[4], 2 * std::numbers::pi), 0.0, 1e-12);
        // During the pivot the finger centre swings on a circle about the
        // edge, touching the cube and never entering it.
        const Vector3 p = cube.PointOnFace(a, s.x[2], s.x[3]);
        for (double theta = 0.0; theta <= kHalfPi + 1e-12; theta += kHalfPi / 8) {
          const Vector3 c = cube.PivotPose(s, b, theta, kRf).translation();
          EXPECT_NEAR((c - p).norm(), kRf, 1e-14);
          EXPECT_NEAR(DistanceToCube(c), kRf, 1e-12) << a << "->" << b << " at " << theta;
        }
      }
}

// Direction in O in which the contact point moves along field i at state s.
Vector3 ContactDirection(const CubeGeometry& cube, const DriftlessSystem& plane, const CubeState& s,
                         int i) {
  const StateVector g = plane.Field(i, StateVector(s.x));
  return (cube.face(s.face).X_OC.linear() * Vector3(g[2], g[3], 0.0)).normalized();
}

TEST(CubeEdgeMapTest, ReproducesTheSeedsFlowDirectionsOnFace5) {
  // Seed 6.3.2: "Flowing along g1 and g2 with face 5 in this configuration
  // [unfolded] equates to flowing in the increasing y- and increasing
  // z-direction ... on the actual face, ... increasing y and decreasing x."
  const CubeGeometry cube(kA);
  const auto plane = Plane();
  const CubeState on5{5, ContactVector<double>::Zero()};
  const CubeState unfolded{2, cube.ChangeChart(5, 2, on5.x)};  // face 5 laid in face 2's plane
  EXPECT_NEAR(unfolded.x[2], 2 * kA, 1e-15);                   // above face 2 in the net
  EXPECT_TRUE(ContactDirection(cube, *plane, unfolded, 0).isApprox(Vector3::UnitY()));
  EXPECT_TRUE(ContactDirection(cube, *plane, unfolded, 1).isApprox(Vector3::UnitZ()));
  EXPECT_TRUE(ContactDirection(cube, *plane, on5, 0).isApprox(Vector3::UnitY()));
  EXPECT_TRUE(ContactDirection(cube, *plane, on5, 1).isApprox(-Vector3::UnitX()));
}

TEST(CubeSystemTest, OnFaceFieldsAndBracketsEqualSphereOnPlane) {
  const auto cube = MakeSystem("cube", {{"half_width_m", kA}, {"finger_radius_m", kRf}});
  const auto plane = Plane();
  EXPECT_EQ(cube->name(), "cube");
  EXPECT_EQ(cube->state_dim(), 5);
  const PhilipHallBasis basis(2, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-1.2, 1.2), pos(-kA, kA);
  for (int trial = 0; trial < 20; ++trial) {
    StateVector x(5);
    x << ang(rng), ang(rng), pos(rng), pos(rng), 2.5 * ang(rng);
    ASSERT_TRUE(cube->InDomain(x));
    for (int j = 0; j < basis.size(); ++j)
      EXPECT_LT((cube->Evaluate(basis.word(j), x) - plane->Evaluate(basis.word(j), x))
                    .cwiseAbs()
                    .maxCoeff(),
                1e-15)
          << basis.word(j).ToString();
  }
  StateVector off(5);
  off << 0, 0, 1.01 * kA, 0, 0;
  EXPECT_FALSE(cube->InDomain(off));
  EXPECT_TRUE(plane->InDomain(off));
  EXPECT_THROW(MakeSystem("cube", {{"finger_radius_m", kRf}}), InvalidArgument);
  EXPECT_THROW(MakeSystem("cube", {{"half_width_m", -1.0}, {"finger_radius_m", kRf}}),
               InvalidArgument);
}

TEST(CubeExecutionTest, RollingOverAnEdgeSwitchesFaceAndAgreesWithTheUnfoldedPlane) {
  const CubeGeometry cube(kA);
  const auto plane = Plane();
  const CubeOptions options;
  // Face 2 → 5 (a net edge, β = 0) and face 3 → 5 (a glued edge, β ≠ 0).
  for (int a : {2, 3}) {
    ContactVector<double> x0;
    x0 << 0.1, -0.2, kA - 0.01, 0.02, 0.3;
    const CubeState s0{a, x0};
    // Roll mostly "up" (x_o) with a little sideways, 1.2 rad in all.
    const std::vector<Segment> segs{{1, 1.0, 0.5}, {0, 1.0, 0.2}, {1, 1.0, 0.5}};
    const CubeExecution run = ExecuteOnCube(cube, *plane, s0, segs, 1e-3, options);
    ASSERT_EQ(run.switches.size(), 1u) << a;
    EXPECT_EQ(run.switches[0].from_face, a);
    EXPECT_EQ(run.switches[0].to_face, 5);
    EXPECT_EQ(run.end.face, 5);
    EXPECT_TRUE(cube.OnFace(run.end.x));
    // In face a's unfolded chart the pivot is invisible: the path is the
    // plane's, to integration accuracy.
    const StateVector flat = Simulate(*plane, StateVector(x0), segs, 1e-3);
    const ContactVector<double> unfolded = cube.ChangeChart(5, a, run.end.x);
    EXPECT_LT((StateVector(unfolded) - flat).cwiseAbs().maxCoeff(), 1e-9) << a;
    // Pieces: rolls on face a, one pivot, rolls on face 5; durations add up.
    double total = 0.0;
    int pivots = 0;
    for (const CubePiece& p : run.pieces) {
      total += p.duration_s;
      if (p.kind == CubePiece::Kind::kPivot) {
        ++pivots;
        EXPECT_NEAR(std::hypot(p.omega_x, p.omega_y), options.pivot_rate_rad_per_s, 1e-12);
        EXPECT_NEAR(p.duration_s, kHalfPi / options.pivot_rate_rad_per_s, 1e-15);
      }
    }
    EXPECT_EQ(pivots, 1);
    EXPECT_NEAR(total, run.duration_s, 1e-12);
    EXPECT_NEAR(run.duration_s, 1.2 + kHalfPi, 1e-12);
    // The finger centre is continuous through the switch.
    const CubeSwitch& sw = run.switches[0];
    EXPECT_LT((cube.PivotPose(sw.before, 5, kHalfPi, kRf).translation() -
               cube.FingerPose(sw.after, kRf).translation())
                  .norm(),
              1e-14);
  }
}

TEST(CubeSteeringTest, Face2ToFace5ReachesTheTargetAndItsContactPoint) {
  const CubeGeometry cube(kA);
  const auto plane = Plane();
  ContactVector<double> from, to;
  from << 0.0, 0.0, 0.02, -0.01, 0.0;  // on the vertical face 2, below its top edge
  to << 0.1, -0.1, -0.03, 0.01, 0.2;   // on the top face 5, past its edge with 2
  SteeringOptions steering;
  steering.flow_step_s = 2e-3;
  IterativeOptions iterative;
  iterative.tolerance = 1e-6;
  iterative.critical_distance = 0.05;
  iterative.max_iterations = 30;
  const CubeSteeringResult r =
      SteerOnCube(cube, *plane, {2, from}, {5, to}, steering, iterative, CubeOptions{});
  std::printf("cube 2->5: %d passes, error %.3g, switches:", r.iterations(), r.error);
  int switches = 0;
  for (const CubePass& p : r.passes)
    for (const CubeSwitch& s : p.execution.switches) {
      ++switches;
      std::printf(" %d->%d", s.from_face, s.to_face);
    }
  std::printf("\n");
  ASSERT_TRUE(r.converged) << "error " << r.error;
  EXPECT_EQ(r.final_state.face, 5);
  EXPECT_GE(switches, 1);
  EXPECT_EQ(r.passes.front().from.face, 2);
  EXPECT_LE(r.error, 1e-6);
  const Vector3 p_end = cube.PointOnFace(5, r.final_state.x[2], r.final_state.x[3]);
  EXPECT_LT((p_end - cube.PointOnFace(5, to[2], to[3])).norm(), 1e-6);
  EXPECT_LT((cube.FingerPose(r.final_state, kRf).translation() -
             cube.FingerPose({5, to}, kRf).translation())
                .norm(),
            1e-5);
}

TEST(CubeSteeringTest, OppositeFacesAreReachedThroughANeighbour) {
  const CubeGeometry cube(kA);
  ContactVector<double> goal;
  goal << 0.0, 0.0, 0.0, 0.0, 0.0;
  ContactVector<double> here = goal;
  here[2] = 0.03;  // face 2, towards its top edge (face 5)
  const ContactVector<double> g = GoalInChart(cube, {4, goal}, 2, here);
  // Through face 5 the centre of face 4 unfolds to 4a up the net.
  EXPECT_NEAR(g[2], 4 * kA, 1e-14);
  EXPECT_NEAR(g[3], 0.0, 1e-14);
}

TEST(CubeErrorTest, BadFacesAndStatesAreRejectedWithTheirValues) {
  const CubeGeometry cube(kA);
  const auto plane = Plane();
  const auto message = [&](const CubeState& s) {
    try {
      cube.Check(s, "start");
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ContactVector<double> ok = ContactVector<double>::Zero();
  EXPECT_NE(message({0, ok}).find("face 0 outside 1..6"), std::string::npos);
  EXPECT_NE(message({7, ok}).find("face 7"), std::string::npos);
  ContactVector<double> off = ok;
  off[3] = 0.1;
  EXPECT_NE(message({2, off}).find("y_o = 0.1"), std::string::npos) << message({2, off});
  ContactVector<double> pole = ok;
  pole[0] = kHalfPi;
  EXPECT_NE(message({2, pole}).find("u_f"), std::string::npos);
  EXPECT_EQ(message({2, ok}), "no error");
  EXPECT_THROW(cube.ChangeChart(2, 4, ok), InvalidArgument);
  EXPECT_THROW(cube.face(9), InvalidArgument);
  EXPECT_THROW(CubeGeometry(0.0), InvalidArgument);
  EXPECT_THROW(ExecuteOnCube(cube, *plane, {2, ok}, {{2, 1.0, 1.0}}, 1e-3, CubeOptions{}),
               InvalidArgument);
}

}  // namespace
}  // namespace tactus::planning
