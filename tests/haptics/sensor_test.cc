#include "tactus/haptics/sensor.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/core/units.h"
#include "tactus/haptics/load.h"

namespace tactus::haptics {
namespace {

constexpr double kR = 3.0 / 16.0 * units::kMetresPerInch;  // seed C.9 sensor_radius

HapticsConfig Loaded() {
  return LoadHapticsConfig(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml");
}

TEST(AdcTest, QuantisesAndSaturatesWhenReadingVolts) {
  const AdcConfig adc = Loaded().adc;
  EXPECT_EQ(adc.LsbVolts(), 20.0 / 65536.0);  // 305.18 uV, exact in binary
  struct Case {
    double volts;
    std::int32_t counts;
  };
  const std::vector<Case> cases = {{0.0, 0},        {1.0, 3277},      {-1.0, -3277},
                                   {0.00016, 1},    {0.00014, 0},     {9.9996, 32767},
                                   {10.0, 32767},   {-10.0, -32768},  {25.0, 32767},
                                   {-25.0, -32768}, {std::nan(""), 0}};
  for (const Case& c : cases)
    EXPECT_EQ(AdcCountsFromVolts(adc, c.volts), c.counts) << c.volts << " V";
  EXPECT_NEAR(QuantiseVolts(adc, 1.0), 3277 * 20.0 / 65536.0, 1e-15);

  const std::uint32_t seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(-9.99, 9.99);
  for (int i = 0; i < 1000; ++i) {
    const double x = v(rng);
    EXPECT_LE(std::abs(QuantiseVolts(adc, x) - x), 0.5 * adc.LsbVolts() + 1e-15)
        << "seed " << seed << " x " << x;
  }
}

TEST(CalibrationTest, InvertsAndSaturatesWhenAnyModel) {
  const Calibration power = Loaded().fingers[0].calibration;
  EXPECT_EQ(power.model, Calibration::Model::kPower);
  EXPECT_EQ(power.SaturationVolts(), 9.0);
  EXPECT_NEAR(power.NewtonsFromVolts(4.0), std::pow(4.0, 1.0 / 0.85), 1e-12);  // 5.11 N
  EXPECT_NEAR(power.VoltsFromNewtons(1.0), 1.0, 1e-15);
  Calibration linear;
  linear.model = Calibration::Model::kLinear;
  linear.gain_v_per_n = 0.05;
  linear.saturation_v = 5.0;
  Calibration divider;
  divider.model = Calibration::Model::kDivider;
  divider.supply_v = 8.0;
  divider.half_force_n = 30.0;
  divider.saturation_v = divider.VoltsFromNewtons(111.2);
  EXPECT_NEAR(divider.NewtonsFromVolts(4.0), 30.0, 1e-12);  // V = supply/2 at the half force
  for (const Calibration* c : {&power, static_cast<const Calibration*>(&linear),
                               static_cast<const Calibration*>(&divider)}) {
    const double f_sat = c->NewtonsFromVolts(c->SaturationVolts());
    double last = -1.0;
    for (double f = 0.0; f <= f_sat; f += f_sat / 97.0) {
      const double v = c->VoltsFromNewtons(f);
      EXPECT_GT(v, last);
      EXPECT_NEAR(c->NewtonsFromVolts(v), f, 1e-9 * (1.0 + f));
      last = v;
    }
    EXPECT_NEAR(c->NewtonsFromVolts(c->SaturationVolts() + 1.0), f_sat, 1e-12);
    EXPECT_EQ(c->NewtonsFromVolts(-1.0), 0.0);
  }
}

// A sensor with the seed's layout and a linear calibration (1 V = 10 N), so
// forces are proportional to volts as in the seed's centroid, which weighted
// by volts.
FingertipSensorConfig LinearSensor() {
  FingertipSensorConfig s = Loaded().fingers[0];
  s.calibration.model = Calibration::Model::kLinear;
  s.calibration.gain_v_per_n = 0.1;
  s.calibration.saturation_v = 8.0;  // 80 N
  return s;
}

struct CentroidCase {
  const char* what;
  PadVolts volts;
  double u_over_r;
  double v_over_r;
};

TEST(FingertipReadingTest, ComputesForceWeightedCentroidWhenPadsLoaded) {
  const FingertipSensorConfig s = LinearSensor();
  const std::vector<CentroidCase> cases = {
      {"pad 1 alone", {1, 0, 0, 0, 0, 0}, 1.0, 0.0},
      {"pad 2 alone", {0, 2, 0, 0, 0, 0}, 1.0, -2.0},
      {"pads 1 and 4 equal", {1, 0, 0, 1, 0, 0}, 0.0, 0.0},
      {"pads 1 and 2, 1:3", {1, 3, 0, 0, 0, 0}, 1.0, -1.5},
      {"all equal", {1, 1, 1, 1, 1, 1}, 0.0, 0.0},
      {"bottom row, 5 heavy", {0, 0, 1, 1, 2, 0}, -1.0, 0.5},
      {"below threshold ignored", {0.04, 0, 0, 0, 0, 2}, 1.0, 2.0},
  };
  for (const CentroidCase& c : cases) {
    FingertipReading r;
    ASSERT_EQ(ReadFingertip(s, c.volts, &r), ReadStatus::kOk) << c.what;
    ASSERT_TRUE(r.in_contact) << c.what;
    EXPECT_NEAR(r.centroid_m.x(), c.u_over_r * kR, 1e-15) << c.what;
    EXPECT_NEAR(r.centroid_m.y(), c.v_over_r * kR, 1e-15) << c.what;
  }
}

TEST(FingertipReadingTest, ReportsMaximumOfCurrentReadWhenForcesDrop) {
  const FingertipSensorConfig s = LinearSensor();
  FingertipReading r;
  ReadFingertip(s, {0, 0, 4, 0, 0, 0}, &r);
  EXPECT_NEAR(r.max_force_n, 40.0, 1e-12);
  EXPECT_EQ(r.max_pad, 2);
  // The seed's slip.c kept the largest value ever seen; this read is lower.
  ReadFingertip(s, {0, 0, 1, 0.5, 0, 0}, &r);
  EXPECT_NEAR(r.max_force_n, 10.0, 1e-12);
  EXPECT_NEAR(r.max_volts, 1.0, 1e-15);
  EXPECT_NEAR(r.total_force_n, 15.0, 1e-12);
  EXPECT_EQ(r.max_pad, 2);
}

TEST(FingertipReadingTest, ReportsNoContactWhenAllBelowThreshold) {
  FingertipReading r;
  ASSERT_EQ(ReadFingertip(LinearSensor(), {0.01, 0.04, 0, -0.2, 0, 0.049}, &r), ReadStatus::kOk);
  EXPECT_FALSE(r.in_contact);
  EXPECT_EQ(r.edge, EdgeState::kNoContact);
  EXPECT_TRUE(std::isnan(r.centroid_m.x()));
  EXPECT_EQ(r.max_force_n, 0.0);
  EXPECT_EQ(r.max_pad, -1);
  EXPECT_EQ(r.volts[3], 0.0);  // small negative offset clamped, as the seed did
}

struct EdgeCase {
  const char* what;
  PadVolts volts;
  std::vector<int> dead;  // pad numbers 1..6
  EdgeState expected;
};

TEST(FingertipReadingTest, DetectsEdgeWhenTopRowUnloaded) {
  const std::vector<EdgeCase> cases = {
      {"on a face", {1, 1, 1, 1, 1, 1}, {}, EdgeState::kFace},
      {"top row only", {1, 1, 0, 0, 0, 1}, {}, EdgeState::kFace},
      {"edge: top row unloaded (Fig. 6.18b)", {0, 0, 1.5, 2, 1.5, 0}, {}, EdgeState::kEdge},
      {"edge with a dead top pad", {0, 3, 1.5, 2, 1.5, 0}, {2}, EdgeState::kEdge},
      {"one live top pad loaded", {0, 0, 1, 1, 1, 0.5}, {1, 2}, EdgeState::kFace},
      {"all top pads dead", {0, 0, 1, 1, 1, 0}, {1, 2, 6}, EdgeState::kUnknown},
      {"nothing loaded", {0, 0, 0, 0, 0, 0}, {}, EdgeState::kNoContact},
  };
  for (const EdgeCase& c : cases) {
    FingertipSensorConfig s = LinearSensor();
    for (int n : c.dead) s.pads[static_cast<std::size_t>(n - 1)].dead = true;
    FingertipReading r;
    ReadFingertip(s, c.volts, &r);
    EXPECT_EQ(r.edge, c.expected) << c.what << ": got " << ToString(r.edge);
  }
}

TEST(FingertipReadingTest, IgnoresDeadPadWhenItReadsForce) {
  FingertipSensorConfig s = LinearSensor();
  s.pads[3].dead = true;  // pad 4 reads 5 V but is known dead
  FingertipReading r;
  ASSERT_EQ(ReadFingertip(s, {1, 0, 0, 5, 0, 0}, &r), ReadStatus::kOk);
  EXPECT_EQ(r.state[3], PadState::kDead);
  EXPECT_NEAR(r.centroid_m.x(), kR, 1e-15);  // pad 1 alone
  EXPECT_NEAR(r.max_force_n, 10.0, 1e-12);
  EXPECT_EQ(r.force_n[3], 0.0);
}

TEST(FingertipReadingTest, FlagsFaultsAndSaturationWhenReadingsImplausible) {
  const FingertipSensorConfig s = LinearSensor();
  FingertipReading r;
  EXPECT_EQ(ReadFingertip(s, {1, std::nan(""), -3.0, 10.0, 0, 0}, &r), ReadStatus::kPadFault);
  EXPECT_EQ(r.state[1], PadState::kFault);
  EXPECT_EQ(r.state[2], PadState::kFault);
  EXPECT_EQ(r.state[3], PadState::kFault);  // at the converter rail
  EXPECT_EQ(r.state[0], PadState::kLoaded);
  EXPECT_NEAR(r.centroid_m.x(), kR, 1e-15);
  EXPECT_EQ(ReadFingertip(s, {std::nan(""), -1, -1, -1, -1, -1}, &r), ReadStatus::kNoLivePads);
  EXPECT_FALSE(r.in_contact);
  // 9 V is beyond the 8 V saturation: flagged, force a lower bound.
  EXPECT_EQ(ReadFingertip(s, {9.0, 0, 0, 0, 0, 0}, &r), ReadStatus::kOk);
  EXPECT_EQ(r.state[0], PadState::kSaturated);
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.max_force_n, 80.0, 1e-12);
}

TEST(HapticsConfigTest, LoadsSeedLayoutWhenDefaultFile) {
  const HapticsConfig h = Loaded();
  ASSERT_EQ(h.fingers.size(), 4u);
  const auto& pads = h.fingers[0].pads;
  const double du[6] = {1, 1, -1, -1, -1, 1};
  const double dv[6] = {0, -2, -2, 0, 2, 2};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(pads[i].u_m, du[i] * kR, 1e-15) << "pad " << i + 1;
    EXPECT_NEAR(pads[i].v_m, dv[i] * kR, 1e-15) << "pad " << i + 1;
    EXPECT_EQ(pads[i].top_row, du[i] > 0) << "pad " << i + 1;
  }
  EXPECT_NEAR(h.slip_check.tolerance_m, 0.05 * units::kMetresPerInch, 1e-15);
}

TEST(HapticsConfigTest, FailsWithFieldWhenInvalid) {
  std::string text;
  {
    std::ifstream in(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml");
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"- {dead_pads: []}", "- {dead_pads: [7]}",
       "fingers[0].dead_pads[0]: pad number 7 is not in 1..6"},
      {"threshold_v: 0.05}   # pad 3", "threshold_v: 0}   # pad 3",
       "pads[2]: 'threshold' must be positive"},
      {"pad_radius_in: 0.1875", "pad_radius_in: 0", "'pad_radius' must be positive"},
      {"model: power", "model: cubic",
       "calibration.model: value 'cubic' is not one of: power, linear, divider"},
      {"saturation_v: 9.0", "saturation_v: 12.0", "calibration: the pads saturate at"},
      {"saturation_v: 9.0", "saturation_v: 9.0\n  rated_force_lbf: 25",
       "calibration: give exactly one of 'saturation_v'"},
  };
  for (const Case& c : cases) {
    std::string bad = text;
    const auto at = bad.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    bad.replace(at, c.from.size(), c.to);
    try {
      ParseHapticsConfig(bad, "haptics.yaml");
      ADD_FAILURE() << c.expected << ": loaded";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("haptics.yaml:", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace tactus::haptics
