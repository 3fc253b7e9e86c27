#include "tactus/contact/compliance.h"

#include <gtest/gtest.h>

#include <vector>

namespace tactus::contact {
namespace {

TEST(SharedSpaceTest, FlatCapFollowsEquation329) {
  const double rf = 0.035;
  EXPECT_EQ(SharedSpaceFlat(0.0, rf), 0.0);
  EXPECT_NEAR(SharedSpaceFlat(2 * rf, rf), 1.0, 1e-15);  // fully enveloped
  EXPECT_NEAR(SharedSpaceFlat(rf, rf), 0.5, 1e-15);      // half the ball
  EXPECT_EQ(SharedSpaceFlat(-0.01, rf), 0.0);            // not touching
  const double h = 0.004;
  EXPECT_NEAR(SharedSpaceFlat(h, rf), h * h * (3 * rf - h) / (4 * rf * rf * rf), 1e-15);
}

TEST(SharedSpaceTest, SphereLensHasTheRightLimits) {
  const double rf = 0.035, ro = 0.108;
  EXPECT_EQ(SharedSpaceSphere(ro + rf, rf, ro), 0.0);
  EXPECT_EQ(SharedSpaceSphere(ro - rf, rf, ro), 1.0);
  // A huge object is locally flat: the lens tends to the cap of eq. 3.29.
  const double big = 1e4, h = 0.005;
  EXPECT_NEAR(SharedSpaceSphere(big + rf - h, rf, big), SharedSpaceFlat(h, rf), 1e-6);
  // A curved object shares less than a flat one at the same cap height.
  EXPECT_LT(SharedSpaceSphere(ro + rf - h, rf, ro), SharedSpaceFlat(h, rf));
  // Monotone in squeeze.
  double prev = 0.0;
  for (double d = ro + rf; d > ro - rf; d -= 1e-3) {
    const double ss = SharedSpaceSphere(d, rf, ro);
    EXPECT_GE(ss, prev - 1e-15);
    prev = ss;
  }
}

TEST(ComplianceIndexTest, IsTheSlopeOfSharedSpaceAgainstForce) {
  const double f[] = {0.5, 1.0, 1.5, 2.0, 2.5};
  double ss[5];
  for (int i = 0; i < 5; ++i) ss[i] = 0.01 + 0.08 * f[i];  // the seed's rubber ball: 0.08
  EXPECT_NEAR(ComplianceIndex(f, ss, 5), 0.08, 1e-12);
  const double flat[] = {1.0, 1.0, 1.0};
  EXPECT_EQ(ComplianceIndex(flat, ss, 3), 0.0);
  EXPECT_EQ(ComplianceIndex(f, ss, 1), 0.0);
}

// The grasp fit recovers the compliance from widths that close by c per volt
// on each side, whatever the pairs' own widths (object place, zero offsets).
TEST(GraspComplianceFitTest, RecoversTheSlopeWhateverEachPairsWidth) {
  const double c = 7.0e-3;  // 7 mm/V
  GraspComplianceFit fit;
  EXPECT_FALSE(fit.valid());
  EXPECT_EQ(fit.compliance_m_per_v(), 0.0);
  for (int i = 0; i < 6; ++i) {
    const double va = 0.3 * i, vb = 0.25 * i + 0.05;
    fit.Add(0, 0.290 - c * (va + vb), va, vb, 0.0);
    fit.Add(1, 0.284 - c * (vb + vb), vb, vb, 0.0);  // another width, same compliance
  }
  ASSERT_TRUE(fit.valid());
  EXPECT_NEAR(fit.compliance_m_per_v(), c, 1e-12);
  EXPECT_EQ(fit.samples(), 12);
  fit.Reset();
  EXPECT_FALSE(fit.valid());
}

TEST(GraspComplianceFitTest, NeedsSamplesOverASpanOfVoltage) {
  GraspComplianceFit fit;
  fit.Add(0, 0.29, 1.0, 1.0, 0.0);
  fit.Add(0, 0.28, 1.2, 1.1, 0.0);
  EXPECT_FALSE(fit.valid());  // two samples
  fit.Add(0, 0.27, 1.1, 1.1, 0.0);
  EXPECT_FALSE(fit.valid());  // three, but over 0.3 V of sum
  fit.Add(0, 0.26, 1.4, 1.4, 0.0);
  EXPECT_TRUE(fit.valid());
  fit.Add(5, 0.0, 9.0, 9.0, 0.0);  // no such pair: ignored
  EXPECT_EQ(fit.samples(), 4);
}

// The seed's index: shared space against the voltage of one finger.
TEST(GraspComplianceFitTest, SeedIndexIsSharedSpacePerFingerVolt) {
  const double rf = 0.034925, ro = 0.10795;
  GraspComplianceFit fit;
  std::vector<double> volts, ss;
  for (int i = 0; i < 5; ++i) {
    const double v = 0.5 * i, d = ro + rf - 0.001 * i;  // 1 mm deeper per half volt
    const double s = SharedSpaceSphere(d, rf, ro);
    fit.Add(0, 2.0 * d, v, v, s);
    volts.push_back(v);
    ss.push_back(s);
  }
  EXPECT_NEAR(fit.seed_index_per_v(), ComplianceIndex(volts.data(), ss.data(), volts.size()),
              1e-12);
  EXPECT_NEAR(fit.compliance_m_per_v(), 0.002, 1e-12);  // 1 mm per 0.5 V on each side
}

}  // namespace
}  // namespace tactus::contact
