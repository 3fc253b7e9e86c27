// The pad patch model, the sensor curve, the ADC and the noise source.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "sim_test_util.h"
#include "tactus/core/error.h"
#include "tactus/sim/pads.h"

namespace tactus::sim {
namespace {

constexpr int kPad1 = 0, kPad2 = 1, kPad3 = 2, kPad4 = 3, kPad5 = 4, kPad6 = 5;

class PadPatchTest : public ::testing::Test {
 protected:
  const SimModel& m_ = testing::Model();
  double r_f_ = m_.bench.tip_radius_m[0];
  PadPatch patch_{m_.pads, r_f_};

  // Fingertip ball centred at the origin, finger along +x (R = I), pressed
  // `depth` into a wall x = r_f − depth whose top edge is at height z_top.
  PadForces PressWall(double depth, double z_top) const {
    ObjectGeometry wall;
    wall.shape = ObjectShape::kBox;
    wall.half_extents_m = Vector3(0.05, 0.2, 0.2);
    wall.X_PO.translation() = Vector3(r_f_ - depth + 0.05, 0.0, z_top - 0.2);
    const Vector3 contact(r_f_ - 0.5 * depth, 0.0, std::min(0.0, z_top - 0.001));
    return patch_.Split(Pose::Identity(), wall, contact, 10.0);
  }
};

TEST_F(PadPatchTest, PadGeometryIsTheSeedsC9Layout) {
  // Pads 1, 2, 6 are the top row (u = +3/16 in, towards the finger's z).
  for (int k : {kPad1, kPad2, kPad6}) EXPECT_GT(patch_.pad_centre_F(k).z(), 0.0) << "pad " << k + 1;
  for (int k : {kPad3, kPad4, kPad5}) EXPECT_LT(patch_.pad_centre_F(k).z(), 0.0) << "pad " << k + 1;
  // v = 0 for pads 1 and 4; −3/8 in for 2, 3; +3/8 in for 5, 6 (arc length on the ball).
  const double v = units::InchesToMetres(0.375) / r_f_;
  EXPECT_NEAR(std::atan2(patch_.pad_centre_F(kPad2).y(), patch_.pad_centre_F(kPad2).x()), -v,
              1e-12);
  EXPECT_NEAR(std::atan2(patch_.pad_centre_F(kPad6).y(), patch_.pad_centre_F(kPad6).x()), v, 1e-12);
  EXPECT_NEAR(patch_.pad_centre_F(kPad1).y(), 0.0, 1e-15);
}

TEST_F(PadPatchTest, CentredFlatContactLoadsSymmetricallyAndNeverExceedsNormalForce) {
  const PadForces f = PressWall(0.002, 0.1);
  EXPECT_NEAR(f[kPad1], f[kPad4], 1e-9);
  EXPECT_NEAR(f[kPad2], f[kPad6], 1e-9);
  EXPECT_NEAR(f[kPad2], f[kPad3], 1e-9);
  EXPECT_GT(f[kPad1], f[kPad2]);
  EXPECT_GT(f[kPad2], 0.0);  // several pads load at once
  EXPECT_LE(std::accumulate(f.begin(), f.end(), 0.0), 10.0 + 1e-9);
}

TEST_F(PadPatchTest, DeeperContactSpreadsLoadToMorePads) {
  const PadForces shallow = PressWall(0.0002, 0.1);
  const PadForces deep = PressWall(0.004, 0.1);
  EXPECT_EQ(shallow[kPad2], 0.0);
  EXPECT_GT(deep[kPad2], 0.0);
}

TEST_F(PadPatchTest, EdgeUnloadsTheTopRow) {
  // Seed 6.3.2: near a cube edge the top sensors 1, 2, 6 lose contact.
  const PadForces f = PressWall(0.002, 0.001);  // the edge 1 mm above the ball's centre
  for (int k : {kPad1, kPad2, kPad6}) EXPECT_EQ(f[k], 0.0) << "pad " << k + 1;
  for (int k : {kPad3, kPad4, kPad5}) EXPECT_GT(f[k], 0.0) << "pad " << k + 1;
}

TEST_F(PadPatchTest, ContactOffThePadsLoadsNone) {
  // Pressed on the ball's side (+y), far from the pad array at +x.
  ObjectGeometry wall;
  wall.shape = ObjectShape::kBox;
  wall.half_extents_m = Vector3(0.2, 0.05, 0.2);
  wall.X_PO.translation() = Vector3(0.0, r_f_ - 0.002 + 0.05, 0.0);
  const PadForces f = patch_.Split(Pose::Identity(), wall, Vector3(0.0, r_f_, 0.0), 10.0);
  for (double x : f) EXPECT_EQ(x, 0.0);
}

TEST(PadCurveTest, VoltsRiseWithForceAndSaturate) {
  const PadModel& p = testing::Model().pads;
  EXPECT_EQ(PadVolts(p, 0.0), 0.0);
  EXPECT_EQ(PadVolts(p, -1.0), 0.0);
  EXPECT_NEAR(PadVolts(p, 1.0), p.sensitivity_v, 1e-12);
  double last = 0.0;
  for (double f = 0.1; f < 1000.0; f *= 1.5) {
    const double v = PadVolts(p, f);
    EXPECT_GE(v, last);
    EXPECT_LE(v, p.saturation_v);
    last = v;
  }
  EXPECT_EQ(last, p.saturation_v);
}

TEST(AdcTest, SixteenBitsOverTenVolts) {
  const PadModel& p = testing::Model().pads;
  const double lsb = 10.0 / 32768.0;
  EXPECT_EQ(AdcCode(p, 0.0), 0);
  EXPECT_EQ(AdcCode(p, lsb * 1000.4), 1000);
  EXPECT_EQ(AdcCode(p, 12.0), 32767);
  EXPECT_EQ(AdcCode(p, -12.0), -32768);
  EXPECT_DOUBLE_EQ(AdcVolts(p, 1000), 1000 * lsb);
}

TEST(NoiseSourceTest, SameSeedSameSequenceOtherSeedOther) {
  NoiseSource a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Gaussian();
    EXPECT_EQ(x, b.Gaussian());
    differs = differs || x != c.Gaussian();
  }
  EXPECT_TRUE(differs);
}

TEST(NoiseSourceTest, IsStandardNormal) {
  NoiseSource n(7);
  double sum = 0.0, sum2 = 0.0;
  const int count = 20000;
  for (int i = 0; i < count; ++i) {
    const double x = n.Gaussian();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / count, 0.0, 0.03);
  EXPECT_NEAR(sum2 / count, 1.0, 0.04);
}

}  // namespace
}  // namespace tactus::sim

// ---------------------------------------------------------------------------
// Pad truth profiles (docs/sim.md "Pad truth profiles"), on synthetic loads.

namespace tactus::sim {
namespace {

PadTruthModel Only(void (*set)(PadTruthModel&)) {
  PadTruthModel t;
  t.name = "test";
  set(t);
  return t;
}

TEST(PadTruthTest, TheConfigsProfilesLoadAndNominalIsTheSensorCurve) {
  const SimModel& m = testing::Model();
  EXPECT_EQ(m.pad_truth.name, "nominal");
  SimModel r = m;
  SelectPadProfile(r, "realistic");
  EXPECT_DOUBLE_EQ(r.pad_truth.gain_spread, 0.13);
  EXPECT_DOUBLE_EQ(r.pad_truth.hysteresis, 0.045);
  SelectPadProfile(r, "realistic_dead_pad");
  ASSERT_EQ(r.pad_truth.dead_pads.size(), 1u);
  EXPECT_EQ(r.pad_truth.dead_pads[0].finger, 1);
  EXPECT_EQ(r.pad_truth.dead_pads[0].pad, 3);
  EXPECT_THROW(SelectPadProfile(r, "perfect"), InvalidArgument);
  PadTruth nominal(m.pad_truth, m.pads, m.sample_time_s, 1);
  PadForces f{0.0, 0.5, 2.0, 4.0, 8.0, 30.0};
  for (int k = 0; k < kPadsPerFinger; ++k)
    EXPECT_EQ(nominal.Volts(0, k, f), PadVolts(m.pads, f[static_cast<std::size_t>(k)]));
}

TEST(PadTruthTest, GainsAndOffsetsSpreadAsConfiguredAndFollowTheSeed) {
  const SimModel& m = testing::Model();
  const PadTruthModel t = Only([](PadTruthModel& p) {
    p.gain_spread = 0.13;
    p.offset_spread_v = 0.01;
  });
  PadTruth a(t, m.pads, m.sample_time_s, 7), b(t, m.pads, m.sample_time_s, 7),
      c(t, m.pads, m.sample_time_s, 8);
  double sum = 0.0, sum2 = 0.0, osum2 = 0.0;
  bool other_seed_differs = false;
  const PadForces zero{}, two{2.0, 2.0, 2.0, 2.0, 2.0, 2.0};
  for (int f = 0; f < kNumArms; ++f)
    for (int k = 0; k < kPadsPerFinger; ++k) {
      EXPECT_EQ(a.gain(f, k), b.gain(f, k));
      other_seed_differs |= a.gain(f, k) != c.gain(f, k);
      sum += a.gain(f, k);
      sum2 += a.gain(f, k) * a.gain(f, k);
      osum2 += a.offset_v(f, k) * a.offset_v(f, k);
      // At zero load a pad reads its offset; loaded, gain × curve + offset.
      EXPECT_DOUBLE_EQ(a.Volts(f, k, zero), a.offset_v(f, k));
      EXPECT_NEAR(a.Volts(f, k, two), a.gain(f, k) * PadVolts(m.pads, 2.0) + a.offset_v(f, k),
                  1e-12);
    }
  EXPECT_TRUE(other_seed_differs);
  const double n = kNumArms * kPadsPerFinger, mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.1);
  EXPECT_GT(sd, 0.06);  // 24 draws of σ = 0.13
  EXPECT_LT(sd, 0.22);
  EXPECT_GT(std::sqrt(osum2 / n), 0.004);
  EXPECT_LT(std::sqrt(osum2 / n), 0.018);
}

TEST(PadTruthTest, CrossTalkReachesTheGridNeighboursOnly) {
  const SimModel& m = testing::Model();
  PadTruth t(Only([](PadTruthModel& p) { p.crosstalk = 0.05; }), m.pads, m.sample_time_s, 1);
  // Pad 1 (u +3/16, v 0) neighbours pad 2 and 6 (same row, v ∓3/8) and pad 4 (below it).
  EXPECT_EQ(t.neighbours(0), (1u << 1) | (1u << 5) | (1u << 3));
  PadForces f{};
  f[0] = 10.0;
  EXPECT_DOUBLE_EQ(t.Volts(0, 0, f), PadVolts(m.pads, 10.0));
  EXPECT_DOUBLE_EQ(t.Volts(0, 1, f), PadVolts(m.pads, 0.5));
  EXPECT_DOUBLE_EQ(t.Volts(0, 3, f), PadVolts(m.pads, 0.5));
  EXPECT_DOUBLE_EQ(t.Volts(0, 2, f), 0.0);  // diagonal
  EXPECT_DOUBLE_EQ(t.Volts(0, 4, f), 0.0);
}

TEST(PadTruthTest, UnloadingReadsHighAndASteadyLoadCreepsUpPerDecade) {
  const SimModel& m = testing::Model();
  const double dt = m.sample_time_s;
  {
    PadTruth t(Only([](PadTruthModel& p) { p.hysteresis = 0.045; }), m.pads, dt, 1);
    PadForces f{};
    f[0] = 5.0;
    const double loading = t.Volts(0, 0, f);
    EXPECT_DOUBLE_EQ(loading, PadVolts(m.pads, 5.0));
    f[0] = 10.0;
    (void)t.Volts(0, 0, f);
    f[0] = 5.0;
    const double unloading = t.Volts(0, 0, f);
    EXPECT_NEAR(unloading, PadVolts(m.pads, 5.0 + 0.045 * 5.0), 1e-3);
    EXPECT_GT(unloading, loading);
    for (int i = 0; i < 60000; ++i) (void)t.Volts(0, 0, f);  // 60 s: the peak is forgotten
    EXPECT_NEAR(t.Volts(0, 0, f), loading, 1e-6);
  }
  {
    PadTruth t(Only([](PadTruthModel& p) { p.creep_per_decade = 0.05; }), m.pads, dt, 1);
    PadForces f{};
    f[0] = 4.0;
    const double first = t.Volts(0, 0, f);
    for (int i = 1; i < 10000; ++i) (void)t.Volts(0, 0, f);  // 10 s under 4 N
    const double later = t.Volts(0, 0, f);
    EXPECT_NEAR(later / first, 1.0 + 0.05 * std::log10(1.0 + 10.0), 1e-3);
    f[0] = 0.0;
    (void)t.Volts(0, 0, f);  // unloaded: the creep starts again
    f[0] = 4.0;
    EXPECT_NEAR(t.Volts(0, 0, f), first, 1e-6);
  }
}

TEST(PadTruthTest, ADeadPadReadsItsOffsetAndASaturatedOneTheRail) {
  const SimModel& m = testing::Model();
  PadTruthModel d = Only([](PadTruthModel& p) { p.offset_spread_v = 0.01; });
  d.dead_pads = {{1, 3}};
  d.saturated_pads = {{2, 0}};
  PadTruth t(d, m.pads, m.sample_time_s, 3);
  const PadForces f{3.0, 3.0, 3.0, 3.0, 3.0, 3.0};
  EXPECT_DOUBLE_EQ(t.Volts(1, 3, f), t.offset_v(1, 3));
  EXPECT_DOUBLE_EQ(t.Volts(2, 0, PadForces{}), m.pads.saturation_v);
  EXPECT_NEAR(t.Volts(1, 2, f), PadVolts(m.pads, 3.0) + t.offset_v(1, 2), 1e-12);
}

}  // namespace
}  // namespace tactus::sim
