#include "tactus/contact/grasp.h"

#include <random>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "tactus/core/se3.h"
#include "test_fixtures.h"

namespace tactus::contact {
namespace {

using Vec5 = ContactVector<double>;

TEST(GraspTest, WrenchBasesHaveTheSeedsColumns) {
  EXPECT_EQ(BasisSize(FingerModel::kFrictionlessPoint), 1);
  EXPECT_EQ(BasisSize(FingerModel::kPointWithFriction), 3);
  EXPECT_EQ(BasisSize(FingerModel::kSoftFinger), 4);
  EXPECT_EQ(BasisSize(FingerModel::kCompliantFinger), 6);
  const WrenchBasis sf = Basis(FingerModel::kSoftFinger);
  EXPECT_EQ(sf(5, 3), 1.0);  // τ_z about the normal
  EXPECT_EQ(sf.col(3).sum(), 1.0);
  EXPECT_EQ(Basis(FingerModel::kFrictionlessPoint)(2, 0), 1.0);
  FingerModel m;
  ASSERT_TRUE(ParseFingerModel("PCwF", &m));
  EXPECT_EQ(m, FingerModel::kPointWithFriction);
  EXPECT_FALSE(ParseFingerModel("rubbery", &m));
}

// Two opposed frictional point contacts pressing equally: an internal force,
// so the net wrench G f on the object vanishes; pushing with one only does not.
TEST(GraspTest, OpposedEqualSqueezeIsInTheNullSpaceOfTheGraspMap) {
  const double r = 0.1;
  Pose C[2] = {Pose::Identity(), Pose::Identity()};
  // Contact frames with z pointing into the object (the normal the finger pushes along).
  C[0].translation() = Vector3(r, 0, 0);
  C[0].linear() = ExpSO3(Vector3(0, -std::numbers::pi / 2, 0));  // z → −x
  C[1].translation() = Vector3(-r, 0, 0);
  C[1].linear() = ExpSO3(Vector3(0, std::numbers::pi / 2, 0));  // z → +x
  const FingerModel models[2] = {FingerModel::kPointWithFriction, FingerModel::kPointWithFriction};
  const GraspMap G = GraspMatrix(C, models, 2);
  ASSERT_EQ(G.cols(), 6);
  Eigen::Matrix<double, 6, 1> f;
  f << 0, 0, 5, 0, 0, 5;  // 5 N normal each
  EXPECT_LT((G * f).norm(), 1e-12);
  f << 0, 0, 5, 0, 0, 0;
  const Vector6 w = G * f;
  EXPECT_NEAR(w[0], -5.0, 1e-12);               // pushes the object toward −x
  EXPECT_NEAR(w.tail<3>().norm(), 0.0, 1e-12);  // through the centre: no torque
}

// Finger 1 on the ball at a contact off the equator: its spatial Jacobian,
// station pose and contact frame.
struct FingerOnBall {
  Jacobian6 Js;
  Pose X_PS;
  Pose X_SC;
};
bool PlaceFingerOnBall(FingerOnBall* out) {
  const auto& b = testing::Bench();
  const int finger = 0;
  const double rf = b.tip_radius_m[finger];
  const Vec5 x = (Vec5() << 0.05, 0.1, -0.05, -std::numbers::pi / 2 + 0.1, -0.1).finished();
  JointVector q;
  if (!testing::FingerJoints(finger, x, &q)) return false;
  out->Js = kinematics::SpatialJacobian(b.model, q);
  out->X_PS = b.X_PS[finger];
  out->X_SC = kinematics::ForwardKinematics(b.model, q) * testing::TipToCentre(rf) *
              LocalFrame(SphereChart(rf, x[0], x[1]));
  return true;
}

TEST(GraspTest, ConstraintRowsHoldForEveryFingerModel) {
  FingerOnBall fb;
  ASSERT_TRUE(PlaceFingerOnBall(&fb));
  const Jacobian6& Js = fb.Js;
  const Pose& X_PS = fb.X_PS;
  const Pose& X_SC = fb.X_SC;
  const Vector3 w(0.0, 0.0, 0.5);
  Twist V_PO;
  V_PO << -w.cross(testing::BallPose().translation()), w;
  for (FingerModel m : {FingerModel::kFrictionlessPoint, FingerModel::kPointWithFriction,
                        FingerModel::kSoftFinger, FingerModel::kCompliantFinger}) {
    const JointRates r = FixedContactRates(Js, X_PS, X_SC, V_PO, m, /*hold_theta6=*/true);
    ASSERT_EQ(r.status, RateStatus::kOk) << FingerModelName(m);
    // J_f θ̇ = G_iᵀ V^b_PO, with V^b_PC = Ad_{X_PC}⁻¹ V^s_PO.
    const auto Jf = FingerJacobian(X_SC, Js, m);
    const Twist V_b_C = AdjointInverse(X_PS * X_SC) * V_PO;
    EXPECT_LT((Jf * r.qdot - Basis(m).transpose() * V_b_C).norm(), 1e-9) << FingerModelName(m);
    if (m != FingerModel::kCompliantFinger) {
      EXPECT_NEAR(r.qdot[5], 0.0, 1e-12) << FingerModelName(m);
    }
  }
  // PCwF: the finger's material point at the contact moves with the object's.
  const JointRates r =
      FixedContactRates(Js, X_PS, X_SC, V_PO, FingerModel::kPointWithFriction, true);
  const Vector3 p_S = X_SC.translation();
  const Twist V_S = Js * r.qdot;  // spatial twist of the finger, in S
  const Twist V_obj_S = AdjointInverse(X_PS) * V_PO;
  const Vector3 v_finger = V_S.head<3>() + V_S.tail<3>().cross(p_S);
  const Vector3 v_object = V_obj_S.head<3>() + V_obj_S.tail<3>().cross(p_S);
  EXPECT_LT((v_finger - v_object).norm(), 1e-9);
}

TEST(GraspTest, NoRollingTurnsTheFingerWithTheObjectAtTheContact) {
  FingerOnBall fb;
  ASSERT_TRUE(PlaceFingerOnBall(&fb));
  const Jacobian6& Js = fb.Js;
  const Pose& X_PS = fb.X_PS;
  const Pose& X_SC = fb.X_SC;
  const Vector3 w = Vector3(0.3, -0.2, 0.5);  // tangential and normal parts at the contact
  Twist V_PO;
  V_PO << -w.cross(testing::BallPose().translation()), w;
  // The finger's body twist relative to the object's, in the contact frame.
  auto relative = [&](const JointVector& qdot) -> Twist {
    return AdjointInverse(X_SC) * (Js * qdot) - AdjointInverse(X_PS * X_SC) * V_PO;
  };
  const JointRates seed = FixedContactRates(Js, X_PS, X_SC, V_PO, FingerModel::kPointWithFriction,
                                            /*hold_theta6=*/true, /*no_rolling=*/false);
  const JointRates pcwf = FixedContactRates(Js, X_PS, X_SC, V_PO, FingerModel::kPointWithFriction,
                                            /*hold_theta6=*/true, /*no_rolling=*/true);
  const JointRates sf = FixedContactRates(Js, X_PS, X_SC, V_PO, FingerModel::kSoftFinger,
                                          /*hold_theta6=*/true, /*no_rolling=*/true);
  const JointRates cf = FixedContactRates(Js, X_PS, X_SC, V_PO, FingerModel::kCompliantFinger,
                                          /*hold_theta6=*/true);
  ASSERT_EQ(seed.status, RateStatus::kOk);
  ASSERT_EQ(pcwf.status, RateStatus::kOk);
  ASSERT_EQ(sf.status, RateStatus::kOk);
  // The seed's least-norm rates roll the finger on the object; no_rolling does not.
  EXPECT_GT(relative(seed.qdot).segment<2>(3).norm(), 1e-3);
  const Twist rel = relative(pcwf.qdot);
  EXPECT_LT(rel.head<3>().norm(), 1e-9);        // the contact points move together
  EXPECT_LT(rel.segment<2>(3).norm(), 1e-9);    // no rolling
  EXPECT_NEAR(pcwf.qdot[5], 0.0, 1e-12);        // the free spin holds joint 6
  EXPECT_GT(std::abs(rel[5]), 1e-4);            // ... and is used
  // SF without rolling is the rigid hold: CF's rates, joint 6 free.
  EXPECT_LT((sf.qdot - cf.qdot).norm(), 1e-9);
  EXPECT_LT(relative(sf.qdot).norm(), 1e-9);
}

TEST(GraspTest, SingularArmIsReportedNotInverted) {
  Jacobian6 J = Jacobian6::Identity();
  J.col(5) = J.col(3);  // two equal columns
  const JointRates r =
      ModifiedConstraintRates(J, Pose::Identity(), Twist::Zero(), Pose::Identity(), Twist::Zero());
  EXPECT_EQ(r.status, RateStatus::kSingular);
  EXPECT_TRUE(r.qdot.isZero());
}

TEST(GraspTest, RateFunctionsDoNotAllocate) {
  const auto& b = testing::Bench();
  JointVector q;
  q << 0.25, 0.1, 0.35, -0.25, 0.25, 0.05;
  const Jacobian6 Js = kinematics::SpatialJacobian(b.model, q);
  const Pose X_SC = kinematics::ForwardKinematics(b.model, q);
  Twist V;
  V << 0.01, 0.02, 0, 0, 0, 0.3;
  double sink = 0.0;
  Pose C[4] = {X_SC, X_SC, X_SC, X_SC};
  const FingerModel models[4] = {FingerModel::kSoftFinger, FingerModel::kSoftFinger,
                                 FingerModel::kCompliantFinger, FingerModel::kPointWithFriction};
  tactus::testing::AllocationCounter counter;
  for (FingerModel m : models)
    sink += FixedContactRates(Js, b.X_PS[0], X_SC, V, m, true).qdot.sum();
  sink += ModifiedConstraintRates(Js, b.X_PS[0], V, X_SC, V).qdot.sum();
  sink += GraspMatrix(C, models, 4).sum();
  sink += FingerJacobian(X_SC, Js, FingerModel::kSoftFinger).sum();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace tactus::contact
