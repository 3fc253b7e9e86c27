// The arm links' collisions in the simulator (docs/sim.md, "Link
// collisions"): shapes read from the URDF and placed by the kinematics,
// contacts with fixtures and the object reported by name in both arm modes,
// the object pushed by a link, none at the bench's own poses, and no
// allocation while links touch.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "alloc_counter.h"
#include "sim_test_util.h"
#include "tactus/core/error.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::sim {
namespace {

using testing::Model;
using testing::SourcePath;

// Index of the URDF link `name` in the model's link shapes.
std::size_t LinkIndex(const SimModel& m, const std::string& name) {
  for (std::size_t i = 0; i < m.link_shapes.size(); ++i)
    if (m.link_shapes[i].name == name) return i;
  ADD_FAILURE() << "no link shapes for " << name;
  return 0;
}

// The link's first shape's vertices in the palm frame with arm `arm` at q:
// X_PS · g_1(q_1) ⋯ g_k(q_k) · X_SG, through the kinematics layer's own
// exponentials (not the simulator's frames).
std::vector<Vector3> HullInPalm(const SimModel& m, int arm, const JointVector& q,
                                const LinkCollisionModel& link) {
  Pose g = Pose::Identity();
  for (int j = 0; j < link.joint; ++j) g = g * kinematics::JointMotion(m.bench.model, j, q[j]);
  const Pose X = m.bench.X_PS[static_cast<std::size_t>(arm)] * g * link.shapes.front().X_SoG_S;
  std::vector<Vector3> out;
  for (const Vector3& v : link.shapes.front().vertices) out.push_back(X * v);
  return out;
}

// Whether p lies inside the convex shape (its vertices and outward faces).
bool InsideHull(const LinkShape& s, const Vector3& p_G) {
  for (const auto& f : s.faces) {
    const Vector3& a = s.vertices[static_cast<std::size_t>(f[0])];
    const Vector3 n = (s.vertices[static_cast<std::size_t>(f[1])] - a)
                          .cross(s.vertices[static_cast<std::size_t>(f[2])] - a);
    if (n.norm() > 1e-14 && n.normalized().dot(p_G - a) > 0.0) return false;
  }
  return true;
}

bool Reported(const SimBench& b, const std::string& what, double* depth = nullptr) {
  const GroundTruth& t = b.truth();
  for (int i = 0; i < std::min(t.link_contact_count, kMaxLinkContacts); ++i)
    if (DescribeLinkContact(b.model(), t.link_contacts[static_cast<std::size_t>(i)]) == what) {
      if (depth) *depth = t.link_contacts[static_cast<std::size_t>(i)].depth_m;
      return true;
    }
  return false;
}

TEST(LinkCollisionTest, ShapesComeFromTheUrdfWhereTheKinematicsPutsTheJoints) {
  const SimModel& m = Model();
  ASSERT_EQ(m.link_shapes.size(), 8u);
  const std::vector<std::pair<std::string, int>> expected = {
      {"station", 0}, {"link1", 1}, {"link2", 2}, {"link3", 3},
      {"link4", 4},   {"link5", 5}, {"finger", 6}, {"link6", 6}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(m.link_shapes[i].name, expected[i].first);
    EXPECT_EQ(m.link_shapes[i].joint, expected[i].second) << expected[i].first;
    ASSERT_EQ(m.link_shapes[i].shapes.size(), 1u);
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const LinkShape& s = m.link_shapes[i].shapes.front();
    EXPECT_EQ(s.kind, LinkShape::Kind::kConvex) << m.link_shapes[i].name;
    EXPECT_LE(s.vertices.size(), 96u);
    EXPECT_GE(s.faces.size(), 4u);
  }
  EXPECT_EQ(m.link_shapes[LinkIndex(m, "finger")].shapes.front().kind,
            LinkShape::Kind::kCylinder);
  // At θ = 0 the elbow's axis passes through the upper arm's hull and the
  // forearm's, and the wrist centre lies in the wrist's (the URDF's joint
  // origins, composed by the loader, agree with the kinematic model's axes).
  const auto& arm = m.bench.model;
  const auto inside = [&](const std::string& link, const Vector3& p_S) {
    const LinkShape& s = m.link_shapes[LinkIndex(m, link)].shapes.front();
    return InsideHull(s, s.X_SoG_S.inverse() * p_S);
  };
  const auto axis_through = [&](const std::string& link, int joint) {
    for (double t = -0.5; t <= 0.5; t += 0.002)
      if (inside(link, arm.joint(joint).q_S + t * arm.joint(joint).w_S)) return true;
    return false;
  };
  EXPECT_TRUE(axis_through("link2", 2));
  EXPECT_TRUE(axis_through("link3", 2));
  EXPECT_TRUE(axis_through("link1", 1));
  EXPECT_TRUE(inside("link4", arm.p_wrist_S()) || inside("link5", arm.p_wrist_S()));
  EXPECT_FALSE(inside("link2", arm.p_wrist_S()));
  EXPECT_FALSE(axis_through("link2", 4));
}

TEST(LinkCollisionTest, ANonConvexCollisionMeshIsRefusedWithTheFileAndLink) {
  // The forearm's visual mesh is not convex: a URDF that collides it fails.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tactus_link_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream urdf_in(SourcePath("models/puma560.urdf"));
  std::stringstream urdf;
  urdf << urdf_in.rdbuf();
  std::string text = urdf.str();
  const std::string models = SourcePath("models/");
  for (std::size_t at = 0; (at = text.find("filename=\"", at)) != std::string::npos;)
    text.insert(at += 10, models);
  const std::string hull = "collision/link3.stl";
  text.replace(text.find(hull), hull.size(), "link3.stl");
  std::ofstream(dir / "puma.urdf") << text;
  std::ifstream bench_in(SourcePath("config/testbed.yaml"));
  std::stringstream bench;
  bench << bench_in.rdbuf();
  std::string yaml = bench.str();
  const std::string key = "urdf: ../models/puma560.urdf";
  yaml.replace(yaml.find(key), key.size(), "urdf: " + (dir / "puma.urdf").string());
  std::ofstream(dir / "testbed.yaml") << yaml;
  try {
    (void)LoadSimModel((dir / "testbed.yaml").string());
    ADD_FAILURE() << "a non-convex collision mesh was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not convex"), std::string::npos) << what;
    EXPECT_NE(what.find("link3"), std::string::npos) << what;
    EXPECT_NE(what.find("testbed.yaml"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

class LinkCollisionModes : public ::testing::TestWithParam<ArmDynamics> {
 protected:
  SimModel ModelInMode() const {
    SimModel m = Model();
    m.dynamics = GetParam();
    return m;
  }
};

TEST_P(LinkCollisionModes, NoLinkTouchesAnythingAtTheBenchsOwnPoses) {
  // The seed's zero pose and the acquisition pose (fingers just off the ball).
  SimModel m = ModelInMode();
  SimBench b(m, 1);
  b.StepSamples(200);
  EXPECT_EQ(b.truth().link_contact_count, 0);
  b.ResetArms(testing::AcquisitionJoints(m, "ball"));
  for (int i = 0; i < 200; ++i) {
    b.StepSample();
    ASSERT_EQ(b.truth().link_contact_count, 0) << "sample " << i << ": "
                                               << DescribeLinkContact(
                                                      m, b.truth().link_contacts[0]);
  }
}

TEST_P(LinkCollisionModes, AForearmInAFixtureIsReportedByNameWithoutAllocating) {
  SimModel m = ModelInMode();
  const LinkCollisionModel& forearm = m.link_shapes[LinkIndex(m, "link3")];
  Vector3 centroid = Vector3::Zero();
  const auto hull = HullInPalm(m, 0, JointVector::Zero(), forearm);
  for (const Vector3& v : hull) centroid += v;
  centroid /= static_cast<double>(hull.size());
  m.fixtures.push_back(FixtureModel{centroid, Vector3::Constant(0.01), 0.5});
  SimBench b(m, 1);
  b.StepSamples(5);
  double depth = 0.0;
  ASSERT_TRUE(Reported(b, "arm 1 link3 - fixture 1", &depth));
  EXPECT_GT(depth, 0.0);
  EXPECT_FALSE(Reported(b, "arm 2 link3 - fixture 1"));
  tactus::testing::AllocationCounter counter;
  b.StepSamples(100);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(Reported(b, "arm 1 link3 - fixture 1") || GetParam() == ArmDynamics::kFull);
}

TEST_P(LinkCollisionModes, AForearmPushesTheBallItOverlaps) {
  // The ball placed 5 mm into arm 1's forearm from the palm's side, on its
  // stand: the link pushes it away along that direction; without link
  // collisions it stays where it is.
  SimModel m = ModelInMode();
  const auto hull = HullInPalm(m, 0, JointVector::Zero(), m.link_shapes[LinkIndex(m, "link3")]);
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& v : hull) centroid += v;
  centroid /= static_cast<double>(hull.size());
  Vector3 d = -centroid;
  d.z() = 0.0;
  d.normalize();
  double reach = -std::numeric_limits<double>::infinity();
  Vector3 extreme = Vector3::Zero();
  for (const Vector3& v : hull)
    if (d.dot(v) > reach) {
      reach = d.dot(v);
      extreme = v;
    }
  const double r = m.object.radius_m;
  m.object.p_PoOo_P = extreme + d * (r - 0.005);
  m.object.p_PoOo_P.z() = std::max(m.object.p_PoOo_P.z(), r + 0.05);
  for (const bool links : {true, false}) {
    SCOPED_TRACE(links ? "link collisions" : "tips only");
    m.link_collisions = links;
    SimBench b(m, 1);
    const Vector3 start = b.truth().X_PO.translation();
    b.StepSample();
    if (links) {
      double depth = 0.0;
      ASSERT_TRUE(Reported(b, "arm 1 link3 - object", &depth));
      EXPECT_GT(depth, 0.002);
    } else {
      EXPECT_EQ(b.truth().link_contact_count, 0);
    }
    tactus::testing::AllocationCounter counter;
    b.StepSamples(299);
    EXPECT_EQ(counter.count(), 0u);
    const double pushed = d.dot(b.truth().X_PO.translation() - start);
    if (links)
      EXPECT_GT(pushed, 0.003);
    else
      EXPECT_LT(std::abs(pushed), 0.0005);
  }
}

TEST_P(LinkCollisionModes, ArmsThatShareAStationTouchLinkByLinkAndApartTheyDoNot) {
  // Arm 2 moved onto arm 1's station: each moving link meets its twin (the
  // bases, both static, are never paired); moved 1.5 m to the side, no link
  // of one touches the other.
  for (const double offset : {0.0, 1.5}) {
    SimModel m = ModelInMode();
    m.bench.X_PS[1] = m.bench.X_PS[0];
    m.bench.X_PS[1].translation() += m.bench.X_PS[0].linear() * Vector3(0.0, offset, 0.0);
    SimBench b(m, 1);
    b.StepSample();
    const bool shared = offset == 0.0;
    SCOPED_TRACE(shared ? "shared station" : "1.5 m apart");
    EXPECT_EQ(Reported(b, "arm 1 link2 - arm 2 link2"), shared);
    EXPECT_EQ(Reported(b, "arm 1 link3 - arm 2 link3"), shared);
    EXPECT_EQ(Reported(b, "arm 1 link1 - arm 2 link1"), shared);
    EXPECT_FALSE(Reported(b, "arm 1 station - arm 2 station"));
    bool any_between = false;
    for (int i = 0; i < std::min(b.truth().link_contact_count, kMaxLinkContacts); ++i) {
      const auto& c = b.truth().link_contacts[static_cast<std::size_t>(i)];
      any_between |= c.with == LinkContactWith::kLink &&
                     ((c.arm == 0 && c.other_arm == 1) || (c.arm == 1 && c.other_arm == 0));
    }
    EXPECT_EQ(any_between, shared);
  }
}

INSTANTIATE_TEST_SUITE_P(BothArmModes, LinkCollisionModes,
                         ::testing::Values(ArmDynamics::kReduced, ArmDynamics::kFull),
                         [](const auto& param_info) {
                           return param_info.param == ArmDynamics::kReduced ? std::string("Reduced")
                                                                      : std::string("Full");
                         });

}  // namespace
}  // namespace tactus::sim
