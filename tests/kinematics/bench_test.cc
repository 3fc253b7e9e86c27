#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "test_util.h"

namespace tactus::kinematics {
namespace {

using testing::Bench;
using testing::SourcePath;
using units::InchesToMetres;

TEST(BenchKinematicsTest, StationPosesAreTheSeeds) {
  const auto& b = Bench();
  // Seed 5.1: g_PS1 = [[0,−1,0],[1,0,0],[0,0,1]], (47, 14, 0) in.
  Matrix3 R1;
  R1 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(b.X_PS[0].linear().isApprox(R1));
  EXPECT_TRUE(b.X_PS[0].translation().isApprox(Vector3(InchesToMetres(47), InchesToMetres(14), 0)));
  EXPECT_TRUE(b.X_PS[2].translation().isApprox(Vector3(InchesToMetres(80), InchesToMetres(47), 0)));
  EXPECT_TRUE(b.X_PS[3].linear().isIdentity());
}

TEST(BenchKinematicsTest, AcquisitionFingertipsSurroundThePlatformCentre) {
  // C.8: (28, 0, 8.5) in in each station frame puts every fingertip 5 in from
  // the platform centre (47, 47) in, facing it.
  const auto& b = Bench();
  const Pose& X_Sf = b.Acquisition("ball").X_Sf;
  const Vector3 centre(InchesToMetres(47), InchesToMetres(47), InchesToMetres(8.5));
  for (int i = 0; i < kNumFingers; ++i) {
    const Pose X_Pf = b.X_PS[static_cast<std::size_t>(i)] * X_Sf;
    EXPECT_NEAR((X_Pf.translation() - centre).norm(), InchesToMetres(5), 1e-12)
        << "finger " << i + 1;
    // The finger's x-axis points at the centre.
    EXPECT_GT(X_Pf.linear().col(0).dot((centre - X_Pf.translation()).normalized()), 1.0 - 1e-12);
  }
  EXPECT_THROW(b.Acquisition("teapot"), InvalidArgument);
}

TEST(BenchKinematicsTest, AcquisitionsNameTheirObjectCentreAndSurface) {
  const auto& b = Bench();
  const Vector3 centre(InchesToMetres(47), InchesToMetres(47), InchesToMetres(8.5));
  const auto& ball = b.Acquisition("ball");
  EXPECT_EQ(ball.object, "ball");
  EXPECT_NEAR(ball.surface_distance_m, InchesToMetres(4.25), 1e-12);
  EXPECT_TRUE(ball.p_PoOo_P.isApprox(centre));
  // The cube on its edges: the cube, turned, touched 4.066 in out (a √2).
  const auto& edge = b.Acquisition("cube_edge");
  EXPECT_EQ(edge.object, "cube");
  EXPECT_NEAR(edge.surface_distance_m, std::sqrt(2.0) * InchesToMetres(2.875), 1e-5);
  // Every acquisition waits outside what it grasps, closer than 1.5 in.
  for (const auto& t : b.acquisition)
    for (int i = 0; i < kNumFingers; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const Vector3 F_P = (b.X_PS[u] * t.X_Sf * b.X_fF(i)).translation();
      const double gap = (F_P - t.p_PoOo_P).norm() - t.surface_distance_m - b.tip_radius_m[u];
      EXPECT_GT(gap, 0.0) << t.name << " finger " << i + 1;
      EXPECT_LT(gap, InchesToMetres(1.5)) << t.name << " finger " << i + 1;
    }
}

TEST(BenchKinematicsTest, FingerCentreIsOneRadiusBehindTheTip) {
  const auto& b = Bench();
  EXPECT_NEAR(b.tip_radius_m[0], InchesToMetres(1.375), 1e-15);
  EXPECT_TRUE(b.X_fF(0).translation().isApprox(Vector3(-InchesToMetres(1.375), 0, 0)));
}

// Each broken copy of testbed.yaml must fail naming the file, field and value.
struct BadBenchCase {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;
};

// Readable names in test listings instead of a byte dump.
void PrintTo(const BadBenchCase& c, std::ostream* os) { *os << c.name; }

const BadBenchCase kBadBench[] = {
    {"not_a_rotation", "[[0, -1, 0], [1, 0, 0], [0, 0, 1]]", "[[0, -1, 0], [1, 0.5, 0], [0, 0, 1]]",
     "stations[0].rotation: is not a rotation matrix"},
    {"short_position", "position_in: [47, 14, 0]", "position_in: [47, 14]",
     "stations[0].position_in: expected 3 numbers, got 2"},
    {"text_number", "c56: -0.181", "c56: minus",
     "wrist_coupling.c56: expected a number, got 'minus'"},
    {"bad_sign", "sign: [1, 1, 1, 1, 1, 1]", "sign: [1, 1, 2, 1, 1, 1]",
     "encoders.sign[2]: sign must be 1 or -1"},
    {"both_units", "  - tip_radius_in: 1.375   # 2.75 in diameter",
     "  - tip_radius_in: 1.375\n    tip_radius_m: 0.03", "give 'tip_radius' once"},
    {"missing_urdf", "urdf: ../models/puma560.urdf", "urdf: ../models/nope.urdf",
     "URDF file not found"},
    {"acquisition_inside_the_object", "fingertip_in: [27.8, 0, 8.5]", "fingertip_in: [29.5, 0, 8.5]",
     "acquisition.cube_edge: fingertip of arm 1 starts"},
    {"acquisition_without_surface", "    surface_distance_in: 4.25       # r_o [seed C.1]\n", "",
     "acquisition.ball: missing length 'surface_distance_m' (or 'surface_distance_in')"},
    {"acquisition_surface_too_far", "surface_distance_in: 4.25 ", "surface_distance_in: 50 ",
     "acquisition.ball: surface_distance must be in (0, 1) m"},
};

class BadBenchTest : public ::testing::TestWithParam<BadBenchCase> {};

TEST_P(BadBenchTest, NamesFileFieldAndValue) {
  const BadBenchCase& c = GetParam();
  std::ifstream in(SourcePath("config/testbed.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(c.from);
  ASSERT_NE(pos, std::string::npos) << c.from;
  text.replace(pos, std::string(c.from).size(), c.to);
  // Written next to the real one so the relative URDF path still resolves.
  const std::string path = SourcePath("config/.test_bad_testbed_") + c.name + ".yaml";
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    LoadBenchKinematics(path);
    std::filesystem::remove(path);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    std::filesystem::remove(path);
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(BenchKinematicsTest, BadBenchTest, ::testing::ValuesIn(kBadBench),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace tactus::kinematics
