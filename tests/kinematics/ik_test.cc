#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tactus/core/se3.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/subproblems.h"
#include "test_util.h"

namespace tactus::kinematics {
namespace {

using testing::Model;
using testing::RandomJoints;

constexpr double kPi = std::numbers::pi;
constexpr unsigned kSeed = 511;
// Away from the singular sets: every branch indicator (a sine) at least this.
constexpr double kSingularMargin = 0.05;  // ≈ 2.9°

double AngleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

double JointDistanceMod2Pi(const JointVector& a, const JointVector& b) {
  double d = 0.0;
  for (int i = 0; i < 6; ++i) d = std::max(d, AngleDiff(a[i], b[i]));
  return d;
}

TEST(SubproblemTest, Subproblem1RecoversTheRotation) {
  const Vector3 w = Vector3(1, -2, 0.5).normalized(), r(0.1, 0.2, 0.3), p(0.5, -0.4, 1.0);
  const double theta = 2.1;
  const Vector3 q = ExpSE3(RevoluteTwist(w, r), theta) * p;
  const auto s = pk::Subproblem1(w, r, p, q);
  EXPECT_FALSE(s.degenerate);
  EXPECT_NEAR(s.theta, theta, 1e-13);
  EXPECT_TRUE(pk::Subproblem1(w, r, r + 0.3 * w, r + 0.3 * w).degenerate);
}

TEST(SubproblemTest, Subproblem2FindsBothSolutions) {
  const Vector3 w1(0, 0, 1), w2(0, 1, 0), r(0.0, 0.0, 0.5), p(0.7, 0.2, 0.1);
  const double t1 = 0.4, t2 = -1.1;
  const Vector3 q = ExpSE3(RevoluteTwist(w1, r), t1) * (ExpSE3(RevoluteTwist(w2, r), t2) * p);
  const auto s = pk::Subproblem2(w1, w2, r, p, q);
  ASSERT_EQ(s.count, 2);
  int matches = 0;
  for (int k = 0; k < 2; ++k) {
    const auto& th = s.theta[static_cast<std::size_t>(k)];
    const Vector3 qk =
        ExpSE3(RevoluteTwist(w1, r), th[0]) * (ExpSE3(RevoluteTwist(w2, r), th[1]) * p);
    EXPECT_LT((qk - q).norm(), 1e-12);
    if (AngleDiff(th[0], t1) < 1e-12 && AngleDiff(th[1], t2) < 1e-12) ++matches;
  }
  EXPECT_EQ(matches, 1);
}

TEST(SubproblemTest, WrapPiEqualsTheRemainderBitForBit) {
  // The one-addition path against std::remainder, over and past its range
  // and at the ties.
  auto reference = [](double a) {
    a = std::remainder(a, 2 * kPi);
    return a <= -kPi ? a + 2 * kPi : a;
  };
  std::mt19937 rng(kSeed + 8);
  SCOPED_TRACE("seed " + std::to_string(kSeed + 8));
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const double a = u(rng);
    EXPECT_EQ(pk::WrapPi(a), reference(a)) << a;
  }
  for (double a : {0.0, kPi, -kPi, 2 * kPi, -2 * kPi, 3 * kPi, -3 * kPi, 4 * kPi,
                   std::nextafter(kPi, 4.0), std::nextafter(-kPi, -4.0),
                   std::nextafter(3 * kPi, 0.0)})
    EXPECT_EQ(pk::WrapPi(a), reference(a)) << a;
}

TEST(SubproblemTest, Subproblem2InTwoStepsEqualsTheOneCallWhenRandom) {
  // Points, then the angles of each solution (how the IK solves only the
  // branches it keeps), bit for bit against Subproblem2.
  std::mt19937 rng(kSeed + 9);
  SCOPED_TRACE("seed " + std::to_string(kSeed + 9));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vector3(u(rng), u(rng), u(rng)); };
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3 w1 = vec().normalized(), w2 = vec().normalized(), r = vec(), p = vec();
    // Half the targets reachable (p turned about both axes), half arbitrary.
    const Vector3 q = trial % 2 == 0 ? ExpSE3(RevoluteTwist(w1, r), 3 * u(rng)) *
                                           (ExpSE3(RevoluteTwist(w2, r), 3 * u(rng)) * p)
                                     : vec();
    const pk::Sp2Result one = pk::Subproblem2(w1, w2, r, p, q, 0.3);
    pk::Sp2Result two = pk::Subproblem2Points(w1, w2, r, p, q);
    ASSERT_EQ(two.count, one.count);
    for (int k = 0; k < one.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      pk::Subproblem2Angles(w1, w2, r, p, q, k, &two, 0.3);
      EXPECT_EQ(two.c[i], one.c[i]);
      EXPECT_EQ(two.theta[i], one.theta[i]);
      EXPECT_EQ(two.cos_theta[i], one.cos_theta[i]);
      EXPECT_EQ(two.sin_theta[i], one.sin_theta[i]);
      EXPECT_EQ(two.degenerate1[i], one.degenerate1[i]);
      ++solved;
    }
  }
  EXPECT_GT(solved, 200);
}

TEST(SubproblemTest, Subproblem3ReportsNoSolutionOutOfReach) {
  const Vector3 w(0, 0, 1), r(0, 0, 0), p(1, 0, 0), q(3, 0, 0);
  // The rotated p stays on the unit circle: its distance to q spans [2, 4].
  const auto s = pk::Subproblem3(w, r, p, q, 3.0);
  ASSERT_EQ(s.count, 2);
  for (double theta : s.theta)
    EXPECT_NEAR((ExpSE3(RevoluteTwist(w, r), theta) * p - q).norm(), 3.0, 1e-13);
  EXPECT_EQ(pk::Subproblem3(w, r, p, q, 1.5).count, 0);
  EXPECT_EQ(pk::Subproblem3(w, r, p, q, 4.5).count, 0);  // farthest is 4
}

TEST(InverseKinematicsTest, ZeroConfigurationIsBranchZero) {
  const IkSolutions s = SolveIk(Model(), Model().X_Sf_zero());
  ASSERT_EQ(s.status, IkStatus::kOk);
  ASSERT_EQ(s.count, 8);
  EXPECT_EQ(s.solutions[0].branch, 0);
  EXPECT_LT(s.solutions[0].q.norm(), 1e-12);
  EXPECT_STREQ(BranchName(0), "front-up-noflip");
}

// The main property: on 10,000 seeded random configurations, every returned
// solution reproduces the pose, and away from singular sets the generating
// configuration is among them (modulo 2π) with its own branch label.
TEST(InverseKinematicsTest, FkOfEveryIkSolutionReproducesRandomPoses) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  std::mt19937 rng(kSeed);
  int checked_recovery = 0;
  double worst_position = 0.0, worst_rotation = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const JointVector q = RandomJoints(rng);
    const Pose X = ForwardKinematics(Model(), q);
    const IkSolutions s = SolveIk(Model(), X);
    ASSERT_EQ(s.status, IkStatus::kOk) << "k " << k << " q " << q.transpose();
    for (int i = 0; i < s.count; ++i) {
      const IkSolution& sol = s.solutions[static_cast<std::size_t>(i)];
      ASSERT_TRUE(sol.q.allFinite());
      const PoseDistance d = Distance(ForwardKinematics(Model(), sol.q), X);
      worst_position = std::max(worst_position, d.position_m);
      worst_rotation = std::max(worst_rotation, d.rotation_rad);
      EXPECT_LE(d.position_m, 1e-9) << "k " << k << " branch " << BranchName(sol.branch);
      EXPECT_LE(d.rotation_rad, 1e-9) << "k " << k << " branch " << BranchName(sol.branch);
      // The cosines and sines handed out are those of the angles (flipped
      // wrists included).
      for (int j = 0; j < kNumJoints; ++j) {
        EXPECT_NEAR(sol.cos_q[j], std::cos(sol.q[j]), 1e-12) << "k " << k << " joint " << j + 1;
        EXPECT_NEAR(sol.sin_q[j], std::sin(sol.q[j]), 1e-12) << "k " << k << " joint " << j + 1;
      }
    }
    const BranchIndicators ind = ComputeBranchIndicators(Model(), q);
    if (std::abs(ind.shoulder) < kSingularMargin || std::abs(ind.elbow) < kSingularMargin ||
        std::abs(ind.wrist) < kSingularMargin)
      continue;
    ++checked_recovery;
    ASSERT_EQ(s.count, 8) << "k " << k;
    double best = 1e9;
    for (int i = 0; i < s.count; ++i)
      best = std::min(best, JointDistanceMod2Pi(s.solutions[static_cast<std::size_t>(i)].q, q));
    EXPECT_LT(best, 1e-7) << "k " << k << " q " << q.transpose();
    // Eight distinct branches.
    std::uint8_t seen = 0;
    for (int i = 0; i < 8; ++i)
      seen =
          static_cast<std::uint8_t>(seen | (1u << s.solutions[static_cast<std::size_t>(i)].branch));
    EXPECT_EQ(seen, 0xFF) << "k " << k;
  }
  RecordProperty("worst_position_m", std::to_string(worst_position));
  RecordProperty("worst_rotation_rad", std::to_string(worst_rotation));
  EXPECT_GT(checked_recovery, 5000);  // the margin must not exclude most samples
}

TEST(InverseKinematicsTest, BranchOfTheGeneratingConfigurationIsItsLabel) {
  std::mt19937 rng(kSeed + 7);
  for (int k = 0; k < 2000; ++k) {
    const JointVector q = RandomJoints(rng);
    const BranchIndicators ind = ComputeBranchIndicators(Model(), q);
    if (std::abs(ind.shoulder) < kSingularMargin || std::abs(ind.elbow) < kSingularMargin ||
        std::abs(ind.wrist) < kSingularMargin)
      continue;
    const IkSolutions s = SolveIk(Model(), ForwardKinematics(Model(), q));
    for (int i = 0; i < s.count; ++i) {
      const IkSolution& sol = s.solutions[static_cast<std::size_t>(i)];
      if (JointDistanceMod2Pi(sol.q, q) < 1e-7) {
        const BranchIndicators zi = Model().zero_branch_indicators();
        const std::uint8_t expected =
            static_cast<std::uint8_t>(((ind.shoulder < 0) != (zi.shoulder < 0) ? 1 : 0) |
                                      ((ind.elbow < 0) != (zi.elbow < 0) ? 2 : 0) |
                                      ((ind.wrist < 0) != (zi.wrist < 0) ? 4 : 0));
        EXPECT_EQ(sol.branch, expected);
      }
    }
  }
}

TEST(InverseKinematicsTest, SingleBranchIkEqualsThatBranchOfTheFullIk) {
  SCOPED_TRACE("seed " + std::to_string(kSeed + 11));
  std::mt19937 rng(kSeed + 11);
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const JointVector q = RandomJoints(rng);
    const Pose X = ForwardKinematics(Model(), q);
    const IkSolutions all = SolveIk(Model(), X);
    for (std::uint8_t b = 0; b < 8; ++b) {
      const std::optional<IkSolution> one = SolveIkBranch(Model(), X, b);
      int match = -1;
      for (int i = 0; i < all.count; ++i)
        if (all.solutions[static_cast<std::size_t>(i)].branch == b) match = i;
      if (match < 0) {
        EXPECT_FALSE(one.has_value()) << "k " << k << " branch " << int(b);
        continue;
      }
      ASSERT_TRUE(one.has_value()) << "k " << k << " branch " << int(b);
      const IkSolution& x = *one;
      const IkSolution& y = all.solutions[static_cast<std::size_t>(match)];
      EXPECT_EQ(x.q, y.q) << "k " << k << " branch " << int(b);  // bit-identical
      EXPECT_EQ(x.flags, y.flags);
      EXPECT_EQ(x.limit_mask, y.limit_mask);
      EXPECT_EQ(x.wrist_sine, y.wrist_sine);
      EXPECT_EQ(x.cos_q, y.cos_q);
      EXPECT_EQ(x.sin_q, y.sin_q);
      // The nearest representative of the one is the all's nearest of that branch.
      JointVector q_one, q_all;
      double step_one = 0.0, step_all = 0.0;
      const bool ok = RepresentativeNear(Model(), x, q, {}, &q_one, &step_one);
      ASSERT_EQ(ok, RepresentativeNear(Model(), y, q, {}, &q_all, &step_all));
      if (ok) {
        EXPECT_EQ(q_one, q_all);
        EXPECT_EQ(step_one, step_all);
      }
      ++compared;
    }
    // The generating configuration's label, from its indicators.
    const std::uint8_t b = BranchOf(Model(), q);
    const std::optional<IkSolution> own = SolveIkBranch(Model(), X, b);
    const BranchIndicators ind = ComputeBranchIndicators(Model(), q);
    if (std::abs(ind.shoulder) > kSingularMargin && std::abs(ind.elbow) > kSingularMargin &&
        std::abs(ind.wrist) > kSingularMargin) {
      ASSERT_TRUE(own.has_value());
      EXPECT_LT(JointDistanceMod2Pi(own->q, q), 1e-7) << "k " << k;
      // Its representative near the generating configuration is that configuration.
      JointVector q_near;
      double step = 1.0;
      ASSERT_TRUE(RepresentativeNear(Model(), *own, q, {}, &q_near, &step));
      EXPECT_LT(step, 1e-7) << "k " << k;
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(InverseKinematicsTest, WristSingularityIsFlaggedAndStillSolved) {
  // θ5 = +90°: the straight wrist, axes 4 and 6 aligned.
  JointVector q;
  q << 0.3, -0.2, 0.5, 0.4, kPi / 2, 0.2;
  const Pose X = ForwardKinematics(Model(), q);
  IkOptions options;
  options.theta4_if_singular = 0.4;
  const IkSolutions s = SolveIk(Model(), X, options);
  ASSERT_EQ(s.status, IkStatus::kOk);
  bool flagged = false;
  for (int i = 0; i < s.count; ++i) {
    const IkSolution& sol = s.solutions[static_cast<std::size_t>(i)];
    EXPECT_TRUE(sol.q.allFinite());
    const PoseDistance d = Distance(ForwardKinematics(Model(), sol.q), X);
    EXPECT_LT(d.position_m, 1e-6);
    EXPECT_LT(d.rotation_rad, 1e-6);
    if ((sol.flags & kIkWristSingular) != 0u) flagged = true;
  }
  EXPECT_TRUE(flagged);
}

TEST(InverseKinematicsTest, UnreachablePoseReturnsAStatusNotNaN) {
  Pose X = Pose::Identity();
  X.translation() = Vector3(3.0, 0.0, 0.5);  // 3 m: far beyond l2 + l4 + l5
  const IkSolutions s = SolveIk(Model(), X);
  EXPECT_EQ(s.status, IkStatus::kUnreachable);
  EXPECT_EQ(s.count, 0);
  // Wrist centre at the shoulder point itself: closer than the arm can fold.
  X.translation() = Vector3(0.0, 0.0, 0.672) + X.linear().col(0) * Model().finger_length();
  EXPECT_EQ(SolveIk(Model(), X).status, IkStatus::kUnreachable);
  X.translation().x() = std::nan("");
  EXPECT_EQ(SolveIk(Model(), X).status, IkStatus::kInvalidPose);
}

TEST(InverseKinematicsTest, JointLimitViolationsAreFlaggedPerJoint) {
  // A pose that only the back-shoulder branches reach with θ2 inside limits
  // is not needed: check the flag logic on the zero pose's branches instead.
  const IkSolutions s = SolveIk(Model(), Model().X_Sf_zero());
  for (int i = 0; i < s.count; ++i) {
    const IkSolution& sol = s.solutions[static_cast<std::size_t>(i)];
    EXPECT_EQ(Model().WithinLimits(sol.q), sol.WithinLimits()) << BranchName(sol.branch);
    EXPECT_EQ(sol.limit_mask != 0, !sol.WithinLimits());
  }
}

TEST(InverseKinematicsTest, NearestSolutionFollowsAContinuousPath) {
  // A smooth fingertip path; the nearest solution at each step must be the
  // configuration that generated it, and never a flip.
  JointVector q0;
  q0 << 0.25, 0.1, 0.35, -0.25, 0.25, 0.05;
  JointVector q = q0;
  NearestOptions options;
  options.max_joint_step_rad = units::DegreesToRadians(5);
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    JointVector q_true = q0;
    q_true[0] += 0.4 * std::sin(t);
    q_true[3] += 0.8 * t;
    q_true[5] -= 1.5 * t;
    const IkSolutions s = SolveIk(Model(), ForwardKinematics(Model(), q_true));
    JointVector next;
    ASSERT_TRUE(NearestSolution(Model(), s, q, options, &next)) << "step " << k;
    EXPECT_LT((next - q_true).cwiseAbs().maxCoeff(), 1e-8) << "step " << k;
    q = next;
  }
}

TEST(InverseKinematicsTest, NearestSolutionRefusesAJumpBeyondTheStepLimit) {
  JointVector q_ref;
  q_ref << 0.2, 0.1, 0.3, 0.0, 0.3, 0.0;
  JointVector q_far = q_ref;
  q_far[0] += 0.5;
  const IkSolutions s = SolveIk(Model(), ForwardKinematics(Model(), q_far));
  NearestOptions options;
  options.max_joint_step_rad = 0.1;
  JointVector out;
  EXPECT_FALSE(NearestSolution(Model(), s, q_ref, options, &out));
  options.max_joint_step_rad = 0.6;
  EXPECT_TRUE(NearestSolution(Model(), s, q_ref, options, &out));
}

TEST(InverseKinematicsTest, NearestSolutionUsesTheWideRangeOfJoint6) {
  // θ6 has ±266°: near 250°, the solution must come back as 250°, not −110°.
  JointVector q;
  q << 0.2, 0.1, 0.3, 0.1, 0.3, units::DegreesToRadians(250);
  const IkSolutions s = SolveIk(Model(), ForwardKinematics(Model(), q));
  JointVector out;
  ASSERT_TRUE(NearestSolution(Model(), s, q, {}, &out));
  EXPECT_NEAR(out[5], q[5], 1e-9);
}

TEST(InverseKinematicsTest, SeedRuleChoosesTheSmallerTheta3OnTheFrontShoulder) {
  const auto& target = testing::Bench().Acquisition("ball");
  const IkSolutions s = SolveIk(Model(), target.X_Sf);
  const auto idx = SeedRuleSolution(s);
  ASSERT_TRUE(idx);
  const IkSolution& chosen = s.solutions[static_cast<std::size_t>(*idx)];
  EXPECT_EQ(chosen.branch & 1u, 0u);
  for (int i = 0; i < s.count; ++i) {
    const IkSolution& o = s.solutions[static_cast<std::size_t>(i)];
    if ((o.branch & 1u) == 0u) {
      EXPECT_LE(chosen.q[2], o.q[2] + 1e-12);
    }
  }
  // From the zero pose, the seed's rule and continuity agree on the branch.
  JointVector q;
  const auto nearest = NearestSolution(Model(), s, JointVector::Zero(), {}, &q);
  ASSERT_TRUE(nearest);
  EXPECT_EQ(s.solutions[static_cast<std::size_t>(*nearest)].branch, chosen.branch);
}

// The fingertip poses the seed printed (5.12 and 6.2.1, three decimals, in
// inches in the station frame) must be reachable: projected onto SE(3) they
// solve with a residual at rounding level.
struct PrintedPose {
  const char* where;
  double m[12];
};

const PrintedPose kPrintedPoses[] = {
    {"5.12 start",
     {0.997, -0.008, 0.074, 29.5, 0.004, 0.999, 0.047, 0.036, -0.074, -0.047, 0.996, 12.6}},
    {"5.12 pure rotation",
     {0.997, -0.014, 0.073, 29.5, 0.004, 0.991, 0.136, 0.036, -0.074, -0.136, 0.988, 12.6}},
    {"5.12 measured",
     {0.997, -0.045, 0.069, 29.5, 0.036, 0.990, 0.136, -0.102, -0.074, -0.133, 0.988, 12.51}},
    {"6.2.1 before",
     {0.998, -0.011, 0.065, 30.0, 0.005, 0.995, 0.100, 0.034, -0.066, -0.099, 0.993, 12.8}},
    // As printed, (3,2) = −0.072 makes columns 2 and 3 meet at 98° (max|RᵀR − I|
    // = 0.14, det 0.990): a sign typo. With +0.072 the matrix is orthonormal
    // to print precision (8e-4, det 1.00004), so that is what is tested.
    {"6.2.1 after",
     {0.991, -0.075, 0.108, 28.8, 0.082, 0.995, -0.064, 0.354, -0.103, 0.072, 0.992, 13.0}},
};

TEST(InverseKinematicsTest, TheSeedsPrintedPosesAreReachable) {
  for (const PrintedPose& p : kPrintedPoses) {
    Matrix4 T = Matrix4::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) T(r, c) = p.m[4 * r + c];
    T.topRightCorner<3, 1>() *= units::kMetresPerInch;
    // Three printed decimals: the rotation is orthonormal only to ~1e-3.
    const Pose X = PoseFromMatrix(T, 5e-3, /*project=*/true);
    EXPECT_LT((X.linear() - T.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 2e-3) << p.where;
    const IkSolutions s = SolveIk(Model(), X);
    ASSERT_EQ(s.status, IkStatus::kOk) << p.where;
    JointVector q;
    const auto idx = NearestSolution(Model(), s, JointVector::Zero(), {}, &q);
    ASSERT_TRUE(idx) << p.where << ": no solution within joint limits";
    const PoseDistance d = Distance(ForwardKinematics(Model(), q), X);
    EXPECT_LT(d.position_m, 1e-9) << p.where;
    EXPECT_LT(d.rotation_rad, 1e-9) << p.where;
    EXPECT_FALSE(s.solutions[static_cast<std::size_t>(*idx)].NearSingular()) << p.where;
  }
}

}  // namespace
}  // namespace tactus::kinematics
