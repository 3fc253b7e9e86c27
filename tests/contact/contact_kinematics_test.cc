#include "tactus/contact/contact_kinematics.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tactus/contact/grasp.h"
#include "tactus/core/error.h"
#include "test_fixtures.h"

namespace tactus::contact {
namespace {

using Vec5 = ContactVector<double>;
constexpr unsigned kSeed = 393;

double Wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

Vec5 Difference(const Vec5& a, const Vec5& b) {
  Vec5 d = a - b;
  d[1] = Wrap(d[1]);
  d[3] = Wrap(d[3]);
  d[4] = Wrap(d[4]);
  return d;
}

Vec5 RandomContact(std::mt19937& rng, bool plane) {
  std::uniform_real_distribution<double> u(-0.8, 0.8), v(-2.5, 2.5), psi(-3.0, 3.0), xy(-0.1, 0.1);
  Vec5 x;
  x << u(rng), v(rng), plane ? xy(rng) : u(rng), plane ? xy(rng) : v(rng), psi(rng);
  return x;
}

Twist Column(int i) { return Twist::Unit(i); }

// Eq. 4.4: the unit sphere on a plane, every input column.
TEST(ContactRatesTest, ReproducesTheSeedsSphereOnPlaneEquation44) {
  std::mt19937 rng(kSeed);
  for (int k = 0; k < 50; ++k) {
    const Vec5 x = RandomContact(rng, true);
    const double uf = x[0], c = std::cos(x[4]), s = std::sin(x[4]);
    const auto gf = SphereChart(1.0, x[0], x[1]);
    const auto go = PlaneChart(x[2], x[3]);
    // Columns in the order of eq. 4.4: v_x, v_y, ω_x, ω_y, ω_z.
    const std::pair<int, Vec5> cols[] = {
        {0, (Vec5() << 0, 0, c, -s, 0).finished()},
        {1, (Vec5() << 0, 0, -s, -c, 0).finished()},
        {3, (Vec5() << 0, -1 / std::cos(uf), s, c, std::tan(uf)).finished()},
        {4, (Vec5() << 1, 0, c, -s, 0).finished()},
        {5, (Vec5() << 0, 0, 0, 0, 1).finished()},
    };
    for (const auto& [i, expected] : cols)
      EXPECT_LT((ContactRates(gf, go, x[4], Column(i)) - expected).norm(), 1e-13) << "input " << i;
  }
}

// Eqs. 5.2 and 5.3: the rolling fields g1 (ω_x) and g2 (ω_y) for a finger of
// radius r_f on a plane and on a sphere of radius r_o.
TEST(ContactRatesTest, ReproducesTheRollingFieldsOfEquations52And53) {
  std::mt19937 rng(kSeed + 1);
  const double rf = units::InchesToMetres(1.375), ro = testing::kBallRadius;
  for (int k = 0; k < 50; ++k) {
    const Vec5 x = RandomContact(rng, false);
    const double uf = x[0], uo = x[2], c = std::cos(x[4]), s = std::sin(x[4]);
    const double sec_f = 1 / std::cos(uf), sec_o = 1 / std::cos(uo);
    // 5.2: plane.
    const auto gf = SphereChart(rf, x[0], x[1]);
    const auto gp = PlaneChart(x[2], x[3]);
    const Vec5 g1_plane = (Vec5() << 0, -sec_f, rf * s, rf * c, std::tan(uf)).finished();
    const Vec5 g2_plane = (Vec5() << 1, 0, rf * c, -rf * s, 0).finished();
    EXPECT_LT((ContactRates(gf, gp, x[4], Column(3)) - g1_plane).norm(), 1e-12);
    EXPECT_LT((ContactRates(gf, gp, x[4], Column(4)) - g2_plane).norm(), 1e-12);
    // 5.3: sphere.
    const auto go = SphereChart(ro, x[2], x[3]);
    const double k1 = 1 / (ro + rf);
    const Vec5 g1 = k1 * (Vec5() << 0, -ro * sec_f, rf * s, rf * c * sec_o,
                          ro * std::tan(uf) - rf * c * std::tan(uo))
                             .finished();
    const Vec5 g2 =
        k1 * (Vec5() << ro, 0, rf * c, -rf * sec_o * s, rf * s * std::tan(uo)).finished();
    EXPECT_LT((ContactRates(gf, go, x[4], Column(3)) - g1).norm(), 1e-10);
    EXPECT_LT((ContactRates(gf, go, x[4], Column(4)) - g2).norm(), 1e-10);
  }
}

TEST(ContactRatesTest, SphereRollingRatesIsTheGeneralFormOnTwoSpheres) {
  std::mt19937 rng(kSeed + 5);
  std::uniform_real_distribution<double> w(-2.0, 2.0), r(0.01, 0.2);
  for (int k = 0; k < 200; ++k) {
    const Vec5 x = RandomContact(rng, false);
    const double rf = r(rng), ro = r(rng), wx = w(rng), wy = w(rng);
    Eigen::Matrix<double, 6, 1> V;
    V << 0, 0, 0, wx, wy, 0;
    const Vec5 general = ContactRates(SphereChart(rf, x[0], x[1]), SphereChart(ro, x[2], x[3]),
                                      x[4], V);
    const Vec5 fast = SphereRollingRates(x, rf, ro, wx, wy);
    EXPECT_LT((fast - general).norm(), 1e-12 * (1.0 + general.norm())) << "sample " << k;
    // From the contact's trigonometry: the same arithmetic, bit for bit.
    EXPECT_EQ(SphereRollingRates(TrigOf(x), rf, ro, wx, wy), fast) << "sample " << k;
  }
}

// The closed-form flow against a fine RK4 of the rates it solves, for each
// input alone, both signs, over rolls up to 0.6 rad (a sampler's are ≤ 0.13).
TEST(ContactRatesTest, SphereRollOneInputIsTheFlowOfSphereRollingRates) {
  std::mt19937 rng(kSeed + 12);
  std::uniform_real_distribution<double> w(-1.5, 1.5), r(0.02, 0.15), t(0.0, 0.6);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Vec5 x0 = RandomContact(rng, false);
    const double rf = r(rng), ro = r(rng), w_in = w(rng), time = t(rng);
    const bool about_x = k % 2 == 0;
    const double wx = about_x ? w_in : 0.0, wy = about_x ? 0.0 : w_in;
    Vec5 x = x0;
    const int steps = 2000;
    const double h = time / steps;
    for (int i = 0; i < steps; ++i) {
      const Vec5 k1 = SphereRollingRates(x, rf, ro, wx, wy);
      const Vec5 k2 = SphereRollingRates(Vec5(x + 0.5 * h * k1), rf, ro, wx, wy);
      const Vec5 k3 = SphereRollingRates(Vec5(x + 0.5 * h * k2), rf, ro, wx, wy);
      const Vec5 k4 = SphereRollingRates(Vec5(x + h * k3), rf, ro, wx, wy);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    if (std::abs(x[0]) > 1.4 || std::abs(x[2]) > 1.4) continue;  // near a pole: skip
    const Vec5 exact = SphereRollOneInput(x0, rf, ro, wx, wy, time);
    worst = std::max(worst, (exact - x).cwiseAbs().maxCoeff());
    // The trigonometric form: the same roll, and the end's cos and sin.
    ContactTrig end;
    const Vec5 same = SphereRollOneInput(x0, TrigOf(x0), rf, ro, wx, wy, time, &end);
    EXPECT_EQ(same, exact);
    const ContactTrig want = TrigOf(same);
    EXPECT_LT((end.cos - want.cos).cwiseAbs().maxCoeff(), 1e-14) << "sample " << k;
    EXPECT_LT((end.sin - want.sin).cwiseAbs().maxCoeff(), 1e-14) << "sample " << k;
    EXPECT_LT((exact - x).cwiseAbs().maxCoeff(), 1e-9)
        << "sample " << k << (about_x ? " omega_x " : " omega_y ") << w_in << " t " << time
        << "\n  exact " << exact.transpose() << "\n  rk4   " << x.transpose();
  }
  std::printf("closed-form roll vs RK4 (2000 steps): worst %.1e\n", worst);
  // Over the pole of the object's chart: u_o is read back inside (−π/2,
  // π/2) and v_o turns by π (what the sampler takes for leaving the chart).
  {
    const double rf = 0.03, ro = 0.1, k = rf * ro / (rf + ro);
    Vec5 x;
    x << 0.0, 0.0, 1.45, 0.3, 0.0;  // ψ = 0, ω_y: along the meridian, north
    const double time = 0.3 * ro / k;  // 0.3 rad on the object: to u_o = 1.75
    const Vec5 over = SphereRollOneInput(x, rf, ro, 0.0, 1.0, time);
    EXPECT_NEAR(over[2], std::numbers::pi - 1.75, 1e-12);
    EXPECT_NEAR(std::abs(over[3] - x[3]), std::numbers::pi, 1e-12);
  }
  const Vec5 start = RandomContact(rng, false);
  EXPECT_LT((SphereRollOneInput(start, 0.03, 0.1, 0.4, 0.0, 0.0) - start).cwiseAbs().maxCoeff(),
            1e-14);  // no time, no motion
  EXPECT_THROW(SphereRollOneInput(Vec5::Zero(), 0.03, 0.1, 0.4, 0.2, 0.1), InvalidArgument);
}

TEST(ContactGeometryTest, FingerFromContactFromTrigIsBitIdentical) {
  std::mt19937 rng(kSeed + 9);
  const double rf = 0.035;
  for (bool plane : {false, true}) {
    const ObjectSurface obj = plane ? ObjectSurface::Plane() : ObjectSurface::Sphere(0.108);
    for (int k = 0; k < 200; ++k) {
      const Vec5 x = RandomContact(rng, plane);
      const Pose a = FingerFromContact(x, rf, obj);
      const Pose b = FingerFromContact(x, TrigOf(x), rf, obj);
      EXPECT_EQ(a.matrix(), b.matrix()) << (plane ? "plane " : "sphere ") << x.transpose();
    }
  }
}

TEST(ContactGeometryTest, FingerFromContactInvertsContactFromPoses) {
  std::mt19937 rng(kSeed + 2);
  const double rf = 0.035;
  for (bool plane : {false, true}) {
    const ObjectSurface obj = plane ? ObjectSurface::Plane() : ObjectSurface::Sphere(0.108);
    for (int k = 0; k < 100; ++k) {
      const Vec5 x = RandomContact(rng, plane);
      const Pose X_OF = FingerFromContact(x, rf, obj);
      EXPECT_NEAR(X_OF.linear().determinant(), 1.0, 1e-12);
      EXPECT_LT(Difference(ContactFromPoses(X_OF, rf, obj), x).norm(), 1e-10) << x.transpose();
      // Touching, not overlapping: centre distance r_o + r_f (or r_f below a plane).
      const double d = plane ? -X_OF.translation().z() : X_OF.translation().norm();
      EXPECT_NEAR(d, plane ? rf : 0.108 + rf, 1e-12);
    }
  }
}

// Montana's equations against geometry: move the finger's local contact frame
// by the relative twist V (object still), recompute the contact from the poses,
// and compare the central difference with ContactRates.
TEST(ContactGeometryTest, ContactRatesMatchTheGeometryOfRollingAndSliding) {
  std::mt19937 rng(kSeed + 3);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  const double rf = 0.035, h = 1e-6;
  for (bool plane : {false, true}) {
    const ObjectSurface obj = plane ? ObjectSurface::Plane() : ObjectSurface::Sphere(0.108);
    for (int k = 0; k < 50; ++k) {
      const Vec5 x = RandomContact(rng, plane);
      const Pose X_OF = FingerFromContact(x, rf, obj);
      const Pose X_Flf = LocalFrame(SphereChart(rf, x[0], x[1]));
      Twist V;
      V << 0.05 * w(rng), 0.05 * w(rng), 0.0, w(rng), w(rng), w(rng);
      auto at = [&](double t) {
        const Pose X_Olf = X_OF * X_Flf * ExpSE3(V, t);
        return ContactFromPoses(X_Olf * X_Flf.inverse(Eigen::Isometry), rf, obj);
      };
      const Vec5 numeric = Difference(at(h), at(-h)) / (2 * h);
      const Vec5 montana =
          ContactRates(SphereChart(rf, x[0], x[1]), obj.Geometry(x[2], x[3]), x[4], V);
      EXPECT_LT((numeric - montana).norm(), 1e-5 * (1 + montana.norm()))
          << (plane ? "plane" : "sphere") << " x " << x.transpose() << "\nnumeric "
          << numeric.transpose() << "\nmontana " << montana.transpose();
    }
  }
}

// A cube's edge rounded to ρ (EdgeChart): state (u_f, v_f, φ, s, ψ).
Vec5 RandomEdgeContact(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.8, 0.8), v(-2.5, 2.5), phi(-0.7, 0.7),
      s(-0.05, 0.05), psi(-3.0, 3.0);
  Vec5 x;
  x << u(rng), v(rng), phi(rng), s(rng), psi(rng);
  return x;
}

TEST(ContactGeometryTest, OnAnEdgeFingerFromContactInvertsContactFromPosesAndMeasurement) {
  std::mt19937 rng(kSeed + 20);
  const double rf = 0.035;
  for (double rho : {0.0005, 0.005}) {
    const ObjectSurface edge = ObjectSurface::Edge(rho);
    for (int k = 0; k < 100; ++k) {
      const Vec5 x = RandomEdgeContact(rng);
      const Pose X_OF = FingerFromContact(x, rf, edge);
      EXPECT_EQ(X_OF.matrix(), FingerFromContact(x, TrigOf(x), rf, edge).matrix());
      EXPECT_LT(Difference(ContactFromPoses(X_OF, rf, edge), x).norm(), 1e-10) << x.transpose();
      // Touching: the centre is ρ + r_f from the rounding's axis (0, s, ρ).
      const Vector3 p = X_OF.translation();
      EXPECT_NEAR(Vector3(p.x(), 0.0, p.z() - rho).norm(), rho + rf, 1e-12);
      EXPECT_NEAR(p.y(), x[3], 1e-12);
      // The pads' centroid at the true contact gives the true coordinates.
      const Pose X_Sf = FingerFromContact(x, rf, edge) * testing::TipToCentre(rf).inverse(Eigen::Isometry);
      EXPECT_LT(Difference(ContactFromMeasurement(x[0], x[1], X_Sf, rf, Pose::Identity(), edge), x)
                    .norm(),
                1e-10);
    }
  }
}

// Montana's equations on the edge against geometry, as for the sphere and
// the plane above (ContactRatesMatchTheGeometryOfRollingAndSliding).
TEST(ContactGeometryTest, OnAnEdgeContactRatesMatchTheGeometryOfRolling) {
  std::mt19937 rng(kSeed + 21);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  const double rf = 0.035, h = 1e-7;
  for (double rho : {0.0005, 0.005}) {
    const ObjectSurface edge = ObjectSurface::Edge(rho);
    for (int k = 0; k < 50; ++k) {
      const Vec5 x = RandomEdgeContact(rng);
      const Pose X_OF = FingerFromContact(x, rf, edge);
      const Pose X_Flf = LocalFrame(SphereChart(rf, x[0], x[1]));
      Twist V;
      V << 0.0, 0.0, 0.0, w(rng), w(rng), w(rng);
      auto at = [&](double t) {
        const Pose X_Olf = X_OF * X_Flf * ExpSE3(V, t);
        return ContactFromPoses(X_Olf * X_Flf.inverse(Eigen::Isometry), rf, edge);
      };
      const Vec5 numeric = Difference(at(h), at(-h)) / (2 * h);
      const Vec5 montana =
          ContactRates(SphereChart(rf, x[0], x[1]), edge.Geometry(x[2], x[3]), x[4], V);
      EXPECT_LT((numeric - montana).norm(), 1e-4 * (1 + montana.norm()))
          << "rho " << rho << " x " << x.transpose() << "\nnumeric " << numeric.transpose()
          << "\nmontana " << montana.transpose();
    }
  }
}

// As the edge sharpens, rolling about the edge's direction becomes the pure
// hinge: φ turns at the input's rate and the finger's contact point stays
// (it is on the axis of rotation); the error is ρ/(r_f + ρ).
TEST(ContactRatesTest, OnASharpEdgeRollingAboutItIsTheHinge) {
  std::mt19937 rng(kSeed + 22);
  const double rf = 0.035;
  for (double rho : {1e-3, 1e-4, 1e-6}) {
    for (int k = 0; k < 20; ++k) {
      const Vec5 x = RandomEdgeContact(rng);
      const auto gf = SphereChart(rf, x[0], x[1]);
      const auto go = EdgeChart(rho, x[2], x[3]);
      // The unit rotation about the edge's direction (the object's y), in l_f.
      const double c = std::cos(x[4]), sn = std::sin(x[4]);
      const Eigen::Vector2d y_in_lf(-sn, -c);  // y_o = −s x_F − c y_F (R_ψ)
      Twist V;
      V << 0, 0, 0, y_in_lf.x(), y_in_lf.y(), 0;
      const Vec5 rates = ContactRates(gf, go, x[4], V);
      const double tol = 1.01 * rho / (rf + rho);
      EXPECT_NEAR(std::abs(rates[2]), 1.0, tol) << "rho " << rho;
      EXPECT_LT(std::abs(rates[0]) + std::abs(rates[1] * std::cos(x[0])), 2.0 * tol)
          << "rho " << rho;
      EXPECT_LT(std::abs(rates[3]), rf * tol) << "rho " << rho;
    }
  }
}

TEST(ContactGeometryTest, MeasuredCentroidAtTheTrueContactGivesTheTrueCoordinates) {
  std::mt19937 rng(kSeed + 4);
  const double rf = 0.035;
  const ObjectSurface ball = ObjectSurface::Sphere(0.108);
  Pose X_So = Pose::Identity();
  X_So.linear() = ExpSO3(Vector3(0.2, -0.4, 0.9));
  X_So.translation() = Vector3(0.8, 0.1, 0.3);
  for (int k = 0; k < 50; ++k) {
    const Vec5 x = RandomContact(rng, false);
    const Pose X_Sf =
        X_So * FingerFromContact(x, rf, ball) * testing::TipToCentre(rf).inverse(Eigen::Isometry);
    EXPECT_LT(Difference(ContactFromMeasurement(x[0], x[1], X_Sf, rf, X_So, ball), x).norm(),
              1e-10);
  }
}

TEST(ContactGeometryTest, TheSeedsStartingContactsGiveTheAcquisitionOrientation) {
  // Table 6.3: u_f = v_f = u_o = ψ = 0; v_o = −π/2, π/2, 0, −π for fingers 1–4.
  // In each station frame the fingertip must come out with R = I, on the
  // station's x axis at 33 in − r_o from the station (the ball is 33 in away).
  const double v_o[4] = {-std::numbers::pi / 2, std::numbers::pi / 2, 0.0, -std::numbers::pi};
  const auto& b = testing::Bench();
  for (int i = 0; i < 4; ++i) {
    const double rf = b.tip_radius_m[static_cast<std::size_t>(i)];
    const Vec5 x = (Vec5() << 0, 0, 0, v_o[i], 0).finished();
    const Pose X_Sf = b.X_PS[static_cast<std::size_t>(i)].inverse(Eigen::Isometry) *
                      testing::BallPose() *
                      FingerFromContact(x, rf, ObjectSurface::Sphere(testing::kBallRadius)) *
                      testing::TipToCentre(rf).inverse(Eigen::Isometry);
    EXPECT_TRUE(X_Sf.linear().isIdentity(1e-12)) << "finger " << i + 1 << "\n" << X_Sf.linear();
    EXPECT_NEAR(units::MetresToInches(X_Sf.translation().x()), 33.0 - 4.25, 1e-9);
    EXPECT_NEAR(X_Sf.translation().y(), 0.0, 1e-12);
  }
}

// The modified constraint equation on the real arm: joint rates from eq. 3.28
// roll the finger on the ball exactly as Montana's equations predict, and with
// ξ = 0 carry it along with the ball without changing the contact.
TEST(ModifiedConstraintTest, JointRatesRollTheFingerAsMontanaPredicts) {
  const auto& b = testing::Bench();
  const int finger = 2;
  const double rf = b.tip_radius_m[finger];
  const ObjectSurface ball = ObjectSurface::Sphere(testing::kBallRadius);
  const Vec5 x = (Vec5() << 0.1, -0.2, 0.05, 0.1, 0.15).finished();
  JointVector q;
  ASSERT_TRUE(testing::FingerJoints(finger, x, &q));
  const Pose& X_PS = b.X_PS[finger];
  const Pose X_PO = testing::BallPose();
  const Pose X_SO = X_PS.inverse(Eigen::Isometry) * X_PO;
  const Pose X_fF = testing::TipToCentre(rf);
  const Pose X_Slf =
      kinematics::ForwardKinematics(b.model, q) * X_fF * LocalFrame(SphereChart(rf, x[0], x[1]));

  const double h = 1e-6;
  auto contact_after = [&](const JointVector& qdot, const Twist& V_PO, double t) {
    const Pose X_PO_t = ExpSE3(V_PO, t) * X_PO;
    const Pose X_SO_t = X_PS.inverse(Eigen::Isometry) * X_PO_t;
    const Pose X_OF = X_SO_t.inverse(Eigen::Isometry) *
                      kinematics::ForwardKinematics(b.model, q + t * qdot) * X_fF;
    return ContactFromPoses(X_OF, rf, ball);
  };
  {
    Twist xi;
    xi << 0, 0, 0, 0.7, -0.4, 0;
    const JointRates r = ModifiedConstraintRates(kinematics::SpatialJacobian(b.model, q), X_PS,
                                                 Twist::Zero(), X_Slf, xi);
    ASSERT_EQ(r.status, RateStatus::kOk);
    const Vec5 numeric = Difference(contact_after(r.qdot, Twist::Zero(), h),
                                    contact_after(r.qdot, Twist::Zero(), -h)) /
                         (2 * h);
    const Vec5 montana =
        ContactRates(SphereChart(rf, x[0], x[1]), ball.Geometry(x[2], x[3]), x[4], xi);
    EXPECT_LT((numeric - montana).norm(), 1e-5) << numeric.transpose() << "\n"
                                                << montana.transpose();
  }
  {
    // Rotate the ball about a tilted axis through its centre: V^s = [−ω × p; ω].
    const Vector3 w = Vector3(0.2, -0.5, 1.0);
    Twist V_PO;
    V_PO << -w.cross(X_PO.translation()), w;
    const JointRates r = ModifiedConstraintRates(kinematics::SpatialJacobian(b.model, q), X_PS,
                                                 V_PO, X_Slf, Twist::Zero());
    ASSERT_EQ(r.status, RateStatus::kOk);
    const Vec5 numeric =
        Difference(contact_after(r.qdot, V_PO, h), contact_after(r.qdot, V_PO, -h)) / (2 * h);
    EXPECT_LT(numeric.norm(), 1e-6) << numeric.transpose();
    // The compliant-finger fixed-contact rates are the same joint rates.
    const JointRates cf = FixedContactRates(kinematics::SpatialJacobian(b.model, q), X_PS, X_Slf,
                                            V_PO, FingerModel::kCompliantFinger, true);
    ASSERT_EQ(cf.status, RateStatus::kOk);
    EXPECT_LT((cf.qdot - r.qdot).norm(), 1e-9);
    (void)X_SO;
  }
}

}  // namespace
}  // namespace tactus::contact
