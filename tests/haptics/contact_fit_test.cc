// The contact fit (contact_fit.h) against the simulator's pad model
// (tactus::sim::PadPatch, a different quadrature of the same Winkler patch):
// a face of the bench's cube pressed on the fingertip at a known direction
// and depth, read through the simulated converter and the controller's
// calibration. The fit must find the direction far better than the
// centroid does, with and without pad noise.
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tactus/haptics/contact.h"
#include "tactus/haptics/contact_fit.h"
#include "tactus/haptics/load.h"
#include "tactus/sim/pads.h"
#include "tactus/sim/sim_model.h"

namespace tactus::haptics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class ContactFitTest : public ::testing::Test {
 protected:
  ContactFitTest()
      : haptics_(LoadHapticsConfig(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml")),
        model_(sim::LoadSimModel(std::string(TACTUS_SOURCE_DIR) + "/config/testbed.yaml")),
        r_f_(model_.bench.tip_radius_m[0]),
        patch_(model_.pads, r_f_) {
    sim::SelectObject(model_, "cube");
    sim::SelectFingerType(model_, "compliant");
    const double k = 1.0 / (1.0 / model_.finger.stiffness_n_m +
                            1.0 / model_.object.material.stiffness_n_m);
    squeeze_at_reference_m_ = model_.pads.patch_reference_force_n / k;
  }

  // The normal force that squeezes the bench's compliant tip `depth` into
  // the cube: the simulator's Hertz-scaled patch law.
  double ForceAt(double depth) const {
    return model_.pads.patch_reference_force_n *
           std::pow(depth / squeeze_at_reference_m_, 1.5);
  }

  // The unit direction at latitude u (towards z_F) and longitude v (towards y_F).
  static Vector3 At(double u, double v) {
    return Vector3(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u));
  }

  // Reads the fingertip (centre at the origin, axes of the palm) pressed by a
  // cube face touching it at direction n, `depth` deep, with `force` newtons.
  FingertipReading Press(const Vector3& n, double depth, double force, double noise_v,
                         std::mt19937_64* rng) const {
    sim::ObjectGeometry cube;
    cube.shape = sim::ObjectShape::kBox;
    const double a = 2.875 * 0.0254;
    cube.half_extents_m = Vector3::Constant(a);
    Matrix3 R;  // the box's x axis along n: its −x face looks at the finger
    R.col(0) = n;
    R.col(1) = n.unitOrthogonal();
    R.col(2) = n.cross(R.col(1));
    cube.X_PO.linear() = R;
    cube.X_PO.translation() = (r_f_ - depth + a) * n;
    const sim::PadForces f =
        patch_.Split(Pose::Identity(), cube, (r_f_ - 0.5 * depth) * n, force, depth);
    std::normal_distribution<double> noise(0.0, noise_v);
    PadVolts v{};
    for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
      double volts = sim::PadVolts(model_.pads, f[k]);
      if (noise_v > 0.0) volts += noise(*rng);
      v[k] = sim::AdcVolts(model_.pads, sim::AdcCode(model_.pads, volts));
    }
    FingertipReading reading;
    ReadFingertip(haptics_.fingers[0], v, &reading);
    return reading;
  }

  double CentroidErrorRad(const FingertipReading& reading, const Vector3& n) const {
    const Vector3 c = SpherePoint_F(ChartFromCentroid(reading.centroid_m, r_f_), r_f_) / r_f_;
    return std::acos(std::clamp(c.dot(n), -1.0, 1.0));
  }

  HapticsConfig haptics_;
  sim::SimModel model_;
  double r_f_;
  sim::PadPatch patch_;
  double squeeze_at_reference_m_ = 0.0;
};

// The controller's squeeze law (haptics.yaml tip_squeeze) is the simulated
// compliant tip's on the cube, as the pad calibration is the simulator's.
TEST_F(ContactFitTest, SqueezeLawIsTheSimulatedTipsOnTheCube) {
  EXPECT_NEAR(haptics_.fingers[0].squeeze_at_reference_m, squeeze_at_reference_m_, 0.02e-3);
  EXPECT_EQ(haptics_.fingers[0].squeeze_reference_force_n, model_.pads.patch_reference_force_n);
}

TEST_F(ContactFitTest, FindsTheFaceDirectionWhereTheCentroidFallsShort) {
  double worst_fit = 0.0, worst_centroid = 0.0;
  for (double depth_mm : {1.5, 2.5, 3.5})
    for (double u_deg : {-6.0, -3.0, 0.0, 3.0, 6.0})
      for (double v_deg : {-8.0, -4.0, 0.0, 4.0, 8.0}) {
        const double h = depth_mm * 1e-3;
        const Vector3 n = At(u_deg * kDeg, v_deg * kDeg);
        const FingertipReading reading = Press(n, h, ForceAt(h), 0.0, nullptr);
        const FlatContactFit fit = FitFlatContact(haptics_.fingers[0], reading, r_f_);
        const std::string where = "u " + std::to_string(u_deg) + ", v " + std::to_string(v_deg) +
                                  ", depth " + std::to_string(depth_mm);
        ASSERT_TRUE(fit.ok) << fit.why << " at " << where;
        const double e = std::acos(std::clamp(fit.n_F.dot(n), -1.0, 1.0));
        // Two columns loaded (the scale from the squeeze law): within 1.2°;
        // three (the pads give it): within 0.6°.
        EXPECT_LT(e, (fit.by_squeeze_law ? 1.2 : 0.6) * kDeg) << where;
        EXPECT_NEAR(fit.depth_m, h, 0.4e-3) << where;
        if (depth_mm >= 2.5) {
          worst_fit = std::max(worst_fit, e);
          worst_centroid = std::max(worst_centroid, CentroidErrorRad(reading, n));
        }
      }
  // Where the cap is wider than the pads, the centroid is degrees off.
  EXPECT_GT(worst_centroid, 3.0 * kDeg);
  EXPECT_GT(worst_centroid, 5.0 * worst_fit);
  RecordProperty("worst_fit_deg", std::to_string(worst_fit / kDeg));
  RecordProperty("worst_centroid_deg", std::to_string(worst_centroid / kDeg));
}

TEST_F(ContactFitTest, ALightTouchIsFittedOrRefusedNeverBadlyWrong) {
  int fitted = 0;
  for (double u_deg : {-6.0, -3.0, 0.0, 3.0, 6.0})
    for (double v_deg : {-8.0, -4.0, 0.0, 4.0, 8.0}) {
      const Vector3 n = At(u_deg * kDeg, v_deg * kDeg);
      const FingertipReading reading = Press(n, 0.8e-3, ForceAt(0.8e-3), 0.0, nullptr);
      const FlatContactFit fit = FitFlatContact(haptics_.fingers[0], reading, r_f_);
      if (!fit.ok) continue;
      ++fitted;
      EXPECT_LT(std::acos(std::clamp(fit.n_F.dot(n), -1.0, 1.0)), 1.5 * kDeg)
          << "u " << u_deg << ", v " << v_deg;
    }
  EXPECT_GE(fitted, 15);  // of 25: two pads alone are refused
}

TEST_F(ContactFitTest, StaysWithinADegreeAndAHalfUnderTheBenchsPadNoise) {
  std::mt19937_64 rng(7);
  double sum_sq = 0.0;
  int n_reads = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::uniform_real_distribution<double> angle(-6.0 * kDeg, 6.0 * kDeg);
    std::uniform_real_distribution<double> depth(1.5e-3, 3.0e-3);
    const Vector3 n = At(angle(rng), angle(rng));
    const double h = depth(rng);
    const FingertipReading reading = Press(n, h, ForceAt(h), 0.002, &rng);
    const FlatContactFit fit = FitFlatContact(haptics_.fingers[0], reading, r_f_);
    ASSERT_TRUE(fit.ok) << fit.why;
    const double e = std::acos(std::clamp(fit.n_F.dot(n), -1.0, 1.0));
    EXPECT_LT(e, 1.5 * kDeg) << "trial " << trial;
    sum_sq += e * e;
    ++n_reads;
  }
  EXPECT_LT(std::sqrt(sum_sq / n_reads), 0.6 * kDeg);
  RecordProperty("rms_deg", std::to_string(std::sqrt(sum_sq / n_reads) / kDeg));
}

TEST_F(ContactFitTest, SaysSoWhenThePadsCannotTell) {
  FingertipReading reading;  // nothing touches
  EXPECT_FALSE(FitFlatContact(haptics_.fingers[0], reading, r_f_).ok);
  // A contact 25° up the tip leaves only the top row's edge loaded, if any.
  const FingertipReading far = Press(At(25.0 * kDeg, 0.0), 1.5e-3, ForceAt(1.5e-3), 0.0, nullptr);
  const FlatContactFit fit = FitFlatContact(haptics_.fingers[0], far, r_f_);
  EXPECT_FALSE(fit.ok && std::acos(fit.n_F.dot(At(25.0 * kDeg, 0.0))) > 2.0 * kDeg)
      << "a confident fit that is wrong";
  // Three dead pads: fewer than four left.
  FingertipSensorConfig three = haptics_.fingers[0];
  for (int k : {0, 2, 4}) three.pads[static_cast<std::size_t>(k)].dead = true;
  FingertipReading r3;
  PadVolts v{};
  v.fill(1.0);
  ReadFingertip(three, v, &r3);
  const FlatContactFit f3 = FitFlatContact(three, r3, r_f_);
  EXPECT_FALSE(f3.ok);
  EXPECT_NE(std::string(f3.why).find("four"), std::string::npos) << f3.why;
}

}  // namespace
}  // namespace tactus::haptics
