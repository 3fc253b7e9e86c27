#include "tactus/kinematics/bench.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"
#include "tactus/core/se3.h"

namespace tactus::kinematics {
namespace {

using config::Field;

Pose ReadStationPose(const Field& f) {
  const Matrix3 R = config::ReadMatrix3(f["rotation"]);
  if ((R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      std::abs(R.determinant() - 1.0) > 1e-9)
    f["rotation"].Fail("is not a rotation matrix (RᵀR ≠ I or det ≠ 1)");
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = config::ReadLength3(f, "position");
  return X;
}

ArmDrive ReadDrive(const Field& root) {
  ArmDrive d;
  const Field c = root["wrist_coupling"];
  d.coupling.c45 = c["c45"].NumberIn(-1.0, 1.0);
  d.coupling.c46 = c["c46"].NumberIn(-1.0, 1.0);
  d.coupling.c56 = c["c56"].NumberIn(-1.0, 1.0);

  const Field e = root["encoders"];
  const double counts_per_rev = e["counts_per_motor_rev"].NumberIn(1.0, 1e9);
  const auto gear = e["gear_ratio"].Numbers<6>();
  const auto sign = e["sign"].Numbers<6>();
  const auto zero = e["zero_counts"].Numbers<6>();
  for (std::size_t i = 0; i < 6; ++i) {
    if (!(std::abs(gear[i]) > 0.0)) e["gear_ratio"].At(i).Fail("gear ratio must be nonzero");
    if (sign[i] != 1.0 && sign[i] != -1.0) e["sign"].At(i).Fail("sign must be 1 or -1");
    d.encoders.counts_per_rad[i] = counts_per_rev * std::abs(gear[i]) / (2.0 * std::numbers::pi);
    d.encoders.sign[i] = static_cast<int>(sign[i]);
    d.encoders.zero_counts[i] = zero[i];
  }
  return d;
}

Puma560Model LoadModel(const Field& m, const std::string& urdf) {
  try {
    return Puma560Model::FromUrdfFile(urdf, m["base_link"].String(), m["tip_link"].String());
  } catch (const ConfigError& e) {
    m["urdf"].Fail(e.what());
  }
}

}  // namespace

Pose BenchKinematics::X_fF(int finger) const {
  Pose X = Pose::Identity();
  X.translation() = Vector3(-tip_radius_m.at(static_cast<std::size_t>(finger)), 0.0, 0.0);
  return X;
}

const FingertipTarget& BenchKinematics::Acquisition(const std::string& object) const {
  std::string names;
  for (const auto& t : acquisition) {
    if (t.name == object) return t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  throw InvalidArgument("no acquisition pose for object '" + object + "' (have: " + names + ")");
}

BenchKinematics LoadBenchKinematics(const std::string& testbed_yaml) {
  const Field root = Field::LoadFile(testbed_yaml);
  const Field m = root["model"];
  const std::string urdf = (std::filesystem::path(testbed_yaml).parent_path() / m["urdf"].String())
                               .lexically_normal()
                               .string();
  BenchKinematics b{.file = testbed_yaml,
                    .urdf_file = urdf,
                    .model = LoadModel(m, urdf),
                    .X_PS = {},
                    .tip_radius_m = {},
                    .drive = {},
                    .ik = {},
                    .continuity = {},
                    .acquisition = {}};

  const Field stations = root["stations"];
  if (!stations.IsSequence() || stations.Size() != kNumFingers)
    stations.Fail("expected a list of 4 station poses, got " + std::to_string(stations.Size()));
  for (std::size_t i = 0; i < kNumFingers; ++i) b.X_PS[i] = ReadStationPose(stations.At(i));

  const Field fingers = root["fingers"];
  if (!fingers.IsSequence() || fingers.Size() != kNumFingers)
    fingers.Fail("expected a list of 4 fingers, got " + std::to_string(fingers.Size()));
  for (std::size_t i = 0; i < kNumFingers; ++i) {
    const Field f = fingers.At(i);
    const double r = config::ReadLength(f, "tip_radius");
    if (!(r > 0.0 && r < 0.2))
      f.Fail("tip radius " + std::to_string(r) + " m is outside (0, 0.2) m");
    b.tip_radius_m[i] = r;
  }

  const ArmDrive drive = ReadDrive(root);
  b.drive.fill(drive);

  if (auto ik = root.Find("ik")) {
    if (auto v = ik->Find("shoulder_singular_sine"))
      b.ik.shoulder_singular_sine = v->NumberIn(0.0, 1.0);
    if (auto v = ik->Find("elbow_singular_sine")) b.ik.elbow_singular_sine = v->NumberIn(0.0, 1.0);
    if (auto v = ik->Find("wrist_singular_sine")) b.ik.wrist_singular_sine = v->NumberIn(0.0, 1.0);
    if (ik->Has("max_joint_step_rad") || ik->Has("max_joint_step_deg"))
      b.continuity.max_joint_step_rad = config::ReadAngle(*ik, "max_joint_step");
    if (!(b.continuity.max_joint_step_rad > 0.0)) ik->Fail("max_joint_step must be positive");
  }

  const Field acq = root["acquisition"];
  for (const std::string& name : acq.Keys()) {
    const Field t = acq[name];
    Pose X = Pose::Identity();
    X.translation() = config::ReadLength3(t, "fingertip");
    if (auto rot = t.Find("rotation")) X.linear() = config::ReadMatrix3(*rot);
    FingertipTarget target{.name = name, .object = name, .X_Sf = X};
    if (auto o = t.Find("object")) target.object = o->String();
    target.p_PoOo_P = config::ReadLength3(t, "centre");
    target.surface_distance_m = config::ReadLength(t, "surface_distance");
    if (!(target.surface_distance_m > 0.0 && target.surface_distance_m < 1.0))
      t.Fail("surface_distance must be in (0, 1) m, got " +
             std::to_string(target.surface_distance_m) + " m");
    // The fingers wait outside the object: every fingertip's centre farther
    // from the centre than the surface plus the tip.
    for (std::size_t i = 0; i < kNumFingers; ++i) {
      const Vector3 c_S = b.X_PS[i].inverse() * target.p_PoOo_P;
      const Vector3 F_S = (X * b.X_fF(static_cast<int>(i))).translation();
      const double gap = (F_S - c_S).norm() - target.surface_distance_m - b.tip_radius_m[i];
      if (!(gap > 0.0))
        t.Fail("fingertip of arm " + std::to_string(i + 1) + " starts " +
               std::to_string(-gap * 1e3) +
               " mm inside the object (its centre and surface_distance); it must wait outside");
    }
    b.acquisition.push_back(std::move(target));
  }
  return b;
}

}  // namespace tactus::kinematics
