#include "tactus/kinematics/zero_offset_calibration.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "test_util.h"

namespace tactus::kinematics {
namespace {

using testing::Bench;
using units::DegreesToRadians;
using units::InchesToMetres;

TEST(ApplyJointZeroOffsetsTest, TheSameCountsReadTheOffsetFurtherAlong) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    ArmDrive drive = Bench().drive[static_cast<std::size_t>(trial % 4)];
    drive.encoders.sign[2] = -1;  // a reversed encoder too
    Vector6 counts, delta;
    for (int j = 0; j < 6; ++j) {
      counts[j] = 20000.0 * u(rng);
      delta[j] = 0.01 * u(rng);
    }
    const JointVector before = drive.JointsFromCounts(counts);
    ApplyJointZeroOffsets(&drive, delta);
    EXPECT_LT((drive.JointsFromCounts(counts) - (before + delta)).cwiseAbs().maxCoeff(), 1e-12)
        << "trial " << trial;
  }
}

// The bench's touches (config/tactusd.yaml calibration.touches_deg), synthesised
// from known offsets: each finger centre truly at distance ρ from the true
// centre, aimed at it; the controller records the believed joints q − δ.
struct Synthetic {
  std::vector<SphereTouch> touches;
  BenchZeroOffsets truth{};
  Vector3 centre = Vector3(InchesToMetres(47), InchesToMetres(47), InchesToMetres(8.5));
  double rho = InchesToMetres(4.25 + 1.375) - 0.0003;  // less a 0.3 mm squeeze at first feel
};

Synthetic MakeTouches(std::uint32_t seed, double noise_m) {
  const BenchKinematics& b = Bench();
  Synthetic s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  for (auto& q : s.truth)
    for (int j = 0; j < 6; ++j) q[j] = DegreesToRadians(0.5) * u(rng);
  s.centre += Vector3(0.002, -0.0015, 0.001);  // the ball is not quite where the drawing says
  const double touches_deg[][3] = {{0, 0, 0},     {0, 30, 0},   {-30, 25, 30},
                                   {-35, 0, 0},   {-30, -10, -30}, {0, -15, 0},
                                   {30, -10, 30}, {35, 0, 0},   {30, 25, -30}};
  for (int a = 0; a < kNumFingers; ++a) {
    JointVector previous = JointVector::Zero();
    for (const auto& t : touches_deg) {
      const Matrix3 R = (Eigen::AngleAxisd(DegreesToRadians(t[0]), Vector3::UnitZ()) *
                         Eigen::AngleAxisd(DegreesToRadians(t[1]), Vector3::UnitY()) *
                         Eigen::AngleAxisd(DegreesToRadians(t[2]), Vector3::UnitX()))
                            .toRotationMatrix();
      const auto ai = static_cast<std::size_t>(a);
      const Vector3 c_S = b.X_PS[ai].inverse() * s.centre;
      const double r_f = b.tip_radius_m[ai];
      Pose X_Sf = Pose::Identity();
      X_Sf.linear() = R;
      X_Sf.translation() = c_S - (s.rho + noise_m * n(rng)) * R.col(0) + r_f * R.col(0);
      JointVector q_true;
      IkOptions ik = b.ik;
      ik.theta4_if_singular = previous[3];
      if (!NearestSolution(b.model, SolveIk(b.model, X_Sf, ik), previous, {}, &q_true)) {
        ADD_FAILURE() << "arm " << a + 1 << ": a touch pose is unreachable";
        continue;
      }
      previous = q_true;
      s.touches.push_back({a, q_true - s.truth[ai]});
    }
  }
  return s;
}

ZeroOffsetPrior NominalPrior() {
  ZeroOffsetPrior p;
  p.offset_sigma_rad = DegreesToRadians(0.5);
  p.centre_P = Vector3(InchesToMetres(47), InchesToMetres(47), InchesToMetres(8.5));
  p.centre_sigma_m = 0.005;
  p.distance_m = InchesToMetres(4.25 + 1.375);
  p.distance_sigma_m = 0.0025;
  p.touch_sigma_m = 1e-4;
  return p;
}

// The finger centres at the acquisition pose: where they truly are against
// where the controller believes them with offsets `est`, less the rigid
// motion of the whole hand that fits these errors best (GraspShapeErrors):
// touching a sphere cannot see that motion, and it does not change the grasp.
std::array<double, kNumFingers> FingertipErrors(const BenchZeroOffsets& truth,
                                                const BenchZeroOffsets& est) {
  const BenchKinematics& b = Bench();
  JointVector q;
  NearestSolution(b.model, SolveIk(b.model, b.Acquisition("ball").X_Sf, b.ik), JointVector::Zero(),
                  {}, &q);
  std::array<Vector3, kNumFingers> p, e;
  for (int a = 0; a < kNumFingers; ++a) {
    const auto ai = static_cast<std::size_t>(a);
    p[ai] = FingerCentreInPalm(b, a, q + truth[ai]);
    e[ai] = p[ai] - FingerCentreInPalm(b, a, q + est[ai]);
  }
  return GraspShapeErrors(p, e);
}

TEST(GraspShapeErrorsTest, ARigidMotionOfTheHandIsNoError) {
  std::array<Vector3, kNumFingers> p = {Vector3(0.1, 0, 0), Vector3(-0.1, 0, 0),
                                        Vector3(0, 0.1, 0.02), Vector3(0, -0.1, -0.01)};
  const Vector3 t(0.002, -0.001, 0.003), w(1e-3, -2e-3, 5e-4);
  std::array<Vector3, kNumFingers> e;
  for (std::size_t i = 0; i < 4; ++i) e[i] = t + w.cross(p[i]);
  for (double r : GraspShapeErrors(p, e)) EXPECT_LT(r, 1e-12);
  e[0] += Vector3(0.001, 0, 0);  // one finger off: a deformation
  double sum = 0.0;
  for (double r : GraspShapeErrors(p, e)) sum += r;
  EXPECT_GT(sum, 1e-3);
}

BenchZeroOffsets Zero() {
  BenchZeroOffsets z;
  for (auto& q : z) q.setZero();
  return z;
}

TEST(EstimateZeroOffsetsTest, RecoversKnownOffsetsFromExactTouches) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const Synthetic s = MakeTouches(seed, 0.0);
    const ZeroOffsetEstimate est = EstimateZeroOffsets(Bench(), s.touches, NominalPrior());
    EXPECT_TRUE(est.converged) << "seed " << seed;
    EXPECT_GT(est.rms_residual_before_m, 1e-3) << "seed " << seed;  // mm before
    EXPECT_LT(est.rms_residual_m, 2e-5) << "seed " << seed;
    const auto before = FingertipErrors(s.truth, Zero());
    const auto after = FingertipErrors(s.truth, est.offsets_rad);
    double sum_before = 0.0, sum_after = 0.0;
    for (std::size_t a = 0; a < 4; ++a) {
      // Exact touches still leave what the prior pulls back in the directions
      // the touches see weakly (joints 2, 3 and 5 move the fingertip alike
      // over a ball this small): a few tenths of a millimetre.
      EXPECT_LT(after[a], 6e-4) << "seed " << seed << " arm " << a + 1;
      sum_before += before[a];
      sum_after += after[a];
    }
    EXPECT_LT(sum_after, 0.25 * sum_before) << "seed " << seed;
    EXPECT_LT((est.centre_P - s.centre).norm(), 3e-3) << "seed " << seed;
  }
}

TEST(EstimateZeroOffsetsTest, TheToolRollIsLeftToItsPrior) {
  // Joint 6 turns the finger about its own axis, which carries the finger
  // centre: no touch sees it, so its estimate stays at the prior's 0 and its
  // posterior σ is the prior's.
  const Synthetic s = MakeTouches(4, 0.0);
  const ZeroOffsetPrior prior = NominalPrior();
  const ZeroOffsetEstimate est = EstimateZeroOffsets(Bench(), s.touches, prior);
  for (std::size_t a = 0; a < 4; ++a) {
    EXPECT_NEAR(est.offsets_rad[a][5], 0.0, 1e-9) << "arm " << a + 1;
    EXPECT_NEAR(est.sigma_rad[a][5], prior.offset_sigma_rad, 1e-6 * prior.offset_sigma_rad);
    // Joint 1 is seen well: its σ is a small part of the prior's.
    EXPECT_LT(est.sigma_rad[a][0], 0.2 * prior.offset_sigma_rad) << "arm " << a + 1;
  }
}

TEST(EstimateZeroOffsetsTest, NoisyTouchesStillBeatTheUncalibratedModel) {
  // 0.1 mm of distance noise per touch (the fine step's quantisation is 0.06 mm σ).
  for (std::uint32_t seed : {5u, 6u, 7u, 8u}) {
    const Synthetic s = MakeTouches(seed, 1e-4);
    const ZeroOffsetEstimate est = EstimateZeroOffsets(Bench(), s.touches, NominalPrior());
    EXPECT_TRUE(est.converged);
    double before = 0.0, after = 0.0;
    for (double e : FingertipErrors(s.truth, Zero())) before += e;
    for (double e : FingertipErrors(s.truth, est.offsets_rad)) after += e;
    EXPECT_LT(after, 0.4 * before) << "seed " << seed << ": mean fingertip error " << after / 4
                                    << " m against " << before / 4 << " m uncalibrated";
  }
}

TEST(EstimateZeroOffsetsTest, ArmsWithoutTouchesKeepTheirPrior) {
  Synthetic s = MakeTouches(9, 0.0);
  std::erase_if(s.touches, [](const SphereTouch& t) { return t.arm == 2; });
  const ZeroOffsetEstimate est = EstimateZeroOffsets(Bench(), s.touches, NominalPrior());
  EXPECT_LT(est.offsets_rad[2].cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(est.rms_residual_m, 2e-5);
}

TEST(EstimateZeroOffsetsTest, BadInputThrows) {
  const Synthetic s = MakeTouches(10, 0.0);
  ZeroOffsetPrior p = NominalPrior();
  EXPECT_THROW(EstimateZeroOffsets(Bench(), {}, p), InvalidArgument);
  std::vector<SphereTouch> bad = s.touches;
  bad[0].arm = 4;
  EXPECT_THROW(EstimateZeroOffsets(Bench(), bad, p), InvalidArgument);
  p.offset_sigma_rad = 0.0;
  EXPECT_THROW(EstimateZeroOffsets(Bench(), s.touches, p), InvalidArgument);
}

}  // namespace
}  // namespace tactus::kinematics
