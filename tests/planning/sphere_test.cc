// The seed's rolling examples: the 4.2 sphere-on-plane z-twist by one
// bracket, and the same twist on the sphere-on-sphere system of eq. 5.3.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "tactus/planning/lie_word.h"
#include "tactus/planning/steering.h"
#include "tactus/planning/systems.h"

namespace tactus::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

StateVector Twist(double psi) {
  StateVector x = StateVector::Zero(5);
  x[4] = psi;
  return x;
}

TEST(SphereOnPlaneTest, FiveDegreeTwistByBracketHasTheSeedsErrors) {
  // Seed 4.2 (unit sphere): goal (0,0,0,0,5°); "3 % error in the final angle, and
  // position errors of 0.013 and 0.03 for the sphere and plane".
  const auto sys = MakeSystem("sphere-plane", {{"finger_radius_m", 1.0}});
  const Plan plan = PlanPass(*sys, Twist(0), Twist(5 * kDeg), SteeringOptions{});
  // Only [g1,g2] is used (its ψ entry is −sec²u_f = −1, so h3 = −5°): the
  // negative coordinate is realised as [g2,g1], four flows of √(5°) rad.
  ASSERT_EQ(plan.segments.size(), 4u);
  EXPECT_EQ(plan.segments[0].input, 1);
  EXPECT_NEAR(plan.segments[0].duration_s, std::sqrt(5 * kDeg), 1e-12);
  const StateVector end = Simulate(*sys, Twist(0), plan.segments, 1e-4);
  const double angle_error = std::abs(end[4] - 5 * kDeg) / (5 * kDeg);
  const double sphere_error = std::hypot(end[0], end[1]);
  const double plane_error = std::hypot(end[2], end[3]);
  std::printf(
      "5 deg twist: angle error %.2f %%, sphere %.4f, plane %.4f (seed 3 %%, 0.013, 0.03)\n",
      100 * angle_error, sphere_error, plane_error);
  EXPECT_NEAR(angle_error, 0.03, 0.002);
  EXPECT_NEAR(sphere_error, 0.013, 0.001);
  EXPECT_NEAR(plane_error, 0.03, 0.001);
}

TEST(SphereOnPlaneTest, IterativeMethodRemovesTheTwistError) {
  const auto sys = MakeSystem("sphere-plane", {{"finger_radius_m", 1.0}});
  IterativeOptions it;
  it.tolerance = 1e-6;
  const SteeringResult r = Steer(*sys, Twist(0), Twist(5 * kDeg), SteeringOptions{}, it);
  std::printf("sphere-plane 5 deg twist to 1e-6: %d iterations, error %.2e\n", r.iterations(),
              r.error);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations(), 8);
}

TEST(SphereOnSphereTest, TwistsTheFingerOnTheBall) {
  // Seed bench: ball r_o = 4.25 in, fingertip r_f = 1.1 in (2.2 in ball).
  const double ro = 4.25 * 0.0254, rf = 1.1 * 0.0254;
  const auto sys = MakeSystem("sphere-sphere", {{"object_radius_m", ro}, {"finger_radius_m", rf}});
  const PhilipHallBasis basis(2, 3);
  EXPECT_EQ(NumericalRank(EvaluateBasis(*sys, basis, Twist(0)), 1e-9), 5);
  IterativeOptions it;
  it.tolerance = 1e-6;
  const SteeringResult r = Steer(*sys, Twist(0), Twist(-5 * kDeg), SteeringOptions{}, it);
  std::printf("sphere-sphere -5 deg twist: first pass error %.2e, %d iterations to %.2e\n",
              r.passes.front().error, r.iterations(), r.error);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.passes.front().error, 0.05);
}

// Rolling on a cube's edge rounded to ρ: the fields and their brackets up
// to length 3 span the contact space, but less and less as ρ shrinks (the
// hinge about a sharp edge commutes with the roll along it), so a sharp
// edge leaves two reachable directions and the planner takes its targets
// from straight rolls (EdgeRollTarget).
TEST(SphereOnEdgeTest, TheBracketsVanishAsTheEdgeSharpens) {
  const double rf = 0.034925;  // 1.375 in
  StateVector x(5);
  x << 0.1, -0.2, 0.15, 0.01, 0.3;
  const std::vector<LieWord> words = {LieWord::Parse("1"), LieWord::Parse("2"),
                                      LieWord::Parse("[1,2]"), LieWord::Parse("[1,[1,2]]"),
                                      LieWord::Parse("[2,[1,2]]")};
  std::vector<double> smallest;
  for (double rho : {1e-2, 1e-3, 1e-4}) {
    const auto sys = MakeSystem("sphere-edge", {{"edge_radius_m", rho}, {"finger_radius_m", rf}});
    Eigen::Matrix<double, 5, 5> span;
    for (int j = 0; j < 5; ++j) span.col(j) = sys->Evaluate(words[static_cast<std::size_t>(j)], x);
    // Scale-free: the state's metres in units of r_f.
    span.row(3) /= rf;
    smallest.push_back(Eigen::JacobiSVD<Eigen::Matrix<double, 5, 5>>(span).singularValues()[4]);
    std::printf("rho %.0e m: smallest singular value of the span %.2e\n", rho, smallest.back());
  }
  EXPECT_GT(smallest[0], 1e-2);  // controllable on a rounded edge
  for (std::size_t k = 1; k < smallest.size(); ++k)
    EXPECT_LT(smallest[k], 0.1 * smallest[k - 1]);  // faster than ∝ ρ
}

}  // namespace
}  // namespace tactus::planning
