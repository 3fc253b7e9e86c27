#include "tactus/contact/chart.h"

#include <random>

#include <gtest/gtest.h>

namespace tactus::contact {
namespace {

constexpr unsigned kSeed = 3921;

void ExpectSameGeometry(const ChartGeometry<double>& a, const ChartGeometry<double>& b) {
  EXPECT_TRUE(a.point.isApprox(b.point, 1e-12));
  EXPECT_TRUE(a.gauss.isApprox(b.gauss, 1e-12)) << a.gauss << "\n vs \n" << b.gauss;
  EXPECT_TRUE(a.M.isApprox(b.M, 1e-12));
  EXPECT_LT((a.K - b.K).norm(), 1e-10) << a.K << "\n vs \n" << b.K;
  EXPECT_LT((a.T - b.T).norm(), 1e-10) << a.T << " vs " << b.T;
}

// The closed forms must equal eqs. 3.21–3.24 applied to the parameterization.
TEST(ChartTest, SphereClosedFormMatchesTheDefinitionsByAutodiff) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.4, 1.4), v(-3.1, 3.1), r(0.01, 0.2);
  for (int k = 0; k < 200; ++k) {
    const double radius = r(rng), uu = u(rng), vv = v(rng);
    const auto sphere = [radius](const auto& a, const auto& b) {
      using std::cos;
      using std::sin;
      using S = std::decay_t<decltype(a)>;
      return Vec3<S>(radius * cos(a) * cos(b), radius * cos(a) * sin(b), radius * sin(a));
    };
    ExpectSameGeometry(SphereChart(radius, uu, vv), GeometryOf(sphere, uu, vv));
  }
}

TEST(ChartTest, PlaneClosedFormMatchesTheDefinitionsByAutodiff) {
  const auto plane = [](const auto& a, const auto& b) {
    using S = std::decay_t<decltype(a)>;
    return Vec3<S>(a, b, S(0.0));
  };
  ExpectSameGeometry(PlaneChart(0.3, -0.2), GeometryOf(plane, 0.3, -0.2));
}

// The rounded edge: its closed form against the parameterization, for
// radii from a sharp-ish 0.1 mm to 1 cm, across the whole wedge.
TEST(ChartTest, EdgeClosedFormMatchesTheDefinitionsByAutodiff) {
  std::mt19937 rng(kSeed + 1);
  std::uniform_real_distribution<double> phi(-1.2, 1.2), s(-0.07, 0.07), r(1e-4, 0.01);
  for (int k = 0; k < 100; ++k) {
    const double rho = r(rng), p = phi(rng), ss = s(rng);
    const auto edge = [rho](const auto& a, const auto& b) {
      using std::cos;
      using std::sin;
      using S = std::decay_t<decltype(a)>;
      return Vec3<S>(rho * sin(a), b, rho * (S(1.0) - cos(a)));
    };
    const ChartGeometry<double> g = EdgeChart(rho, p, ss);
    ExpectSameGeometry(g, GeometryOf(edge, p, ss));
    // The normal points into the cube, toward the rounding's axis (0, s, ρ).
    EXPECT_NEAR(g.gauss.col(2).dot((Vec3<double>(0.0, ss, rho) - g.point).normalized()), 1.0, 1e-12);
    EXPECT_NEAR(g.gauss.determinant(), 1.0, 1e-14);
  }
}

TEST(ChartTest, UnitSphereHasTheSeedsParameters) {
  // Seed 4.2: M = diag(1, cos u), K = −I, T = [0, −tan u]; G_f(0,0) printed.
  const ChartGeometry<double> g = SphereChart(1.0, 0.4, 0.0);
  EXPECT_NEAR(g.M(1, 1), std::cos(0.4), 1e-15);
  EXPECT_TRUE(g.K.isApprox(-Eigen::Matrix2d::Identity()));
  EXPECT_NEAR(g.T(1), -std::tan(0.4), 1e-15);
  Eigen::Matrix3d G0;
  G0 << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  EXPECT_TRUE(SphereChart(1.0, 0.0, 0.0).gauss.isApprox(G0));
}

TEST(ChartTest, SphereNormalPointsInward) {
  const ChartGeometry<double> g = SphereChart(0.1, 0.3, 1.2);
  EXPECT_NEAR(g.gauss.col(2).dot(g.point.normalized()), -1.0, 1e-14);
  EXPECT_NEAR(g.gauss.determinant(), 1.0, 1e-14);
}

}  // namespace
}  // namespace tactus::contact
