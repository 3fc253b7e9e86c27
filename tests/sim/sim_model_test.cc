// Loading the sim section of config/testbed.yaml: the seed's numbers in SI,
// every choice present, and errors that name the field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim_test_util.h"
#include "tactus/core/error.h"

namespace tactus::sim {
namespace {

TEST(SimModelTest, SeedValuesArriveInSi) {
  const SimModel& m = testing::Model();
  EXPECT_DOUBLE_EQ(m.sample_time_s, 1e-3);                                 // TM 1000
  EXPECT_NEAR(m.object.radius_m, units::InchesToMetres(4.25), 1e-12);      // C.1
  EXPECT_NEAR(m.object.p_PoOo_P.z(), units::InchesToMetres(8.5), 1e-12);   // C.8
  EXPECT_NEAR(m.object.p_PoOo_P.x(), units::InchesToMetres(47.0), 1e-12);  // 5.1 platform centre
  EXPECT_NEAR(m.pads.du_m[0], units::InchesToMetres(3.0 / 16.0), 1e-12);   // C.9
  EXPECT_NEAR(m.pads.dv_m[4], units::InchesToMetres(3.0 / 8.0), 1e-12);
  EXPECT_EQ(m.object.name, "ball");
  EXPECT_EQ(m.finger_type, "compliant");
  EXPECT_EQ(m.dynamics, ArmDynamics::kReduced);
}

TEST(SimModelTest, ObjectsAndFingersAreSwappable) {
  SimModel m = testing::Model();
  SelectObject(m, "cube");
  EXPECT_EQ(m.object.shape, ObjectShape::kBox);
  EXPECT_NEAR(m.object.half_extents_m.x(), units::InchesToMetres(2.875), 1e-12);  // C.1
  SelectFingerType(m, "rigid");
  EXPECT_GT(m.finger.stiffness_n_m, 10 * testing::Model().finger.stiffness_n_m);
  EXPECT_THROW(SelectObject(m, "egg"), InvalidArgument);
  EXPECT_THROW(SelectFingerType(m, "wooden"), InvalidArgument);
  // A cube on its pedestal builds and rests.
  SimBench b(m, 1);
  b.StepSamples(200);
  EXPECT_NEAR(b.truth().X_PO.translation().z(), m.object.p_PoOo_P.z(), 1e-3);
  EXPECT_GT(b.truth().support_contacts, 0);
  EXPECT_EQ(b.ode_message_count(), 0);
}

TEST(SimModelTest, BadValueIsReportedWithFieldAndLine) {
  std::ifstream in(testing::SourcePath("config/testbed.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "    kp: [174,";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "    kp: [5000,");
  const std::string path = ::testing::TempDir() + "/bad_testbed.yaml";
  {
    std::ofstream out(path);
    out << yaml;
  }
  // The URDF is found relative to the file: point the copy at the real one.
  std::string fixed = yaml;
  const std::string urdf = "urdf: ../models/puma560.urdf";
  fixed.replace(fixed.find(urdf), urdf.size(),
                "urdf: " + testing::SourcePath("models/puma560.urdf"));
  {
    std::ofstream out(path);
    out << fixed;
  }
  try {
    LoadSimModel(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim.servo.kp"), std::string::npos) << what;
    EXPECT_NE(what.find("5000"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tactus::sim

namespace tactus::sim {
namespace {

// docs/sim.md "Objects of another size": the support stays, the object is
// re-seated on it from its geometry, and rests there.
TEST(ResizeObjectTest, ABallOfAnotherSizeRestsOnTheSameSeatsAtTheHeightItsRadiusGives) {
  SimModel m = testing::Model();
  const double r0 = m.object.radius_m, z0 = m.object.p_PoOo_P.z();
  const SupportModel& s = m.Support(m.object.support);
  const double rc = s.seat_circle_radius_m, rs = s.seat_radius_m;
  const double z_seat = z0 - std::sqrt((r0 + rs) * (r0 + rs) - rc * rc);
  const double r = units::InchesToMetres(3.5);
  ResizeObject(m, r);
  EXPECT_DOUBLE_EQ(m.object.radius_m, r);
  EXPECT_NEAR(m.object.p_PoOo_P.z(), z_seat + std::sqrt((r + rs) * (r + rs) - rc * rc), 1e-12);
  EXPECT_LT(m.object.p_PoOo_P.z(), z0);  // smaller: lower
  SimBench b(m, 1);
  b.StepSamples(1000);
  EXPECT_NEAR(b.truth().X_PO.translation().z(), m.object.p_PoOo_P.z(), 1e-3);
  EXPECT_LT(b.truth().V_PO.head<3>().norm(), 1e-3);  // at rest, not falling
  EXPECT_GT(b.truth().support_contacts, 0);
  // Through the seats, or the wrong shape: refused.
  EXPECT_THROW(ResizeObject(m, 0.01), InvalidArgument);
  EXPECT_THROW(ResizeObject(m, Vector3(0.05, 0.05, 0.05)), InvalidArgument);
}

TEST(ResizeObjectTest, ABiggerCubeStandsOnTheSamePedestalTop) {
  SimModel m = testing::Model();
  SelectObject(m, "cube");
  const double bottom = m.object.p_PoOo_P.z() - m.object.half_extents_m.z();
  const Vector3 h(0.08, 0.08, 0.08);
  ResizeObject(m, h);
  EXPECT_DOUBLE_EQ(m.object.p_PoOo_P.z() - h.z(), bottom);
  SimBench b(m, 1);
  b.StepSamples(500);
  EXPECT_NEAR(b.truth().X_PO.translation().z(), m.object.p_PoOo_P.z(), 1e-3);
  EXPECT_THROW(ResizeObject(m, 0.1), InvalidArgument);
}

}  // namespace
}  // namespace tactus::sim
