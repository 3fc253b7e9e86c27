#include "tactus/sim/sim_model.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "link_shapes.h"
#include "tactus/config/yaml.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::sim {
namespace {

using config::Field;

template <std::size_t N>
std::array<double, N> ReadNumbersIn(const Field& parent, std::string_view key, double lo,
                                    double hi) {
  const Field f = parent[key];
  const auto v = f.Numbers<N>();
  for (std::size_t i = 0; i < N; ++i)
    if (!(v[i] >= lo && v[i] <= hi))
      f.At(i).Fail("value " + std::to_string(v[i]) + " is outside [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
  return v;
}

// A list of N lengths written `name_m: [...]` or `name_in: [...]`.
template <std::size_t N>
std::array<double, N> ReadLengths(const Field& parent, const std::string& name) {
  double scale = 1.0;
  std::optional<Field> f = parent.Find(name + "_m");
  if (!f) {
    f = parent.Find(name + "_in");
    scale = units::kMetresPerInch;
  }
  if (!f) parent.Fail("missing lengths '" + name + "_m' (or '" + name + "_in')");
  auto v = f->Numbers<N>();
  for (double& x : v) x *= scale;
  return v;
}

double PositiveLength(const Field& parent, std::string_view name, double max_m) {
  const double v = config::ReadLength(parent, name);
  if (!(v > 0.0 && v <= max_m))
    parent.Fail(std::string(name) + " = " + std::to_string(v) + " m is outside (0, " +
                std::to_string(max_m) + "] m");
  return v;
}

SurfaceMaterial ReadMaterial(const Field& f, bool contact_params) {
  SurfaceMaterial m;
  m.mu = f["mu"].NumberIn(0.0, 10.0);
  if (contact_params) {
    m.stiffness_n_m = f["stiffness_n_m"].NumberIn(1.0, 1e9);
    m.damping_n_s_m = f["damping_n_s_m"].NumberIn(0.0, 1e7);
  }
  if (auto v = f.Find("spin_friction_m")) m.spin_friction_m = v->NumberIn(0.0, 0.1);
  if (auto v = f.Find("rolling_friction_m")) m.rolling_friction_m = v->NumberIn(0.0, 0.1);
  return m;
}

Vector3 JointPoint(const kinematics::Puma560Model& arm, const std::string& from, const Field& f) {
  // Points of the arm at θ = 0 (seed C.5): shoulder on axes 1,2; elbow on
  // axis 3 (q3 = (l2, 0, l0)) moved to the forearm's plane y = l3 − l1; wrist
  // centre where axes 4..6 meet.
  if (from == "base") return Vector3::Zero();
  if (from == "shoulder") return arm.p_shoulder_S();
  if (from == "elbow") {
    Vector3 p = arm.joint(2).q_S;
    p.y() = arm.p_wrist_S().y();
    return p;
  }
  if (from == "wrist") return arm.p_wrist_S();
  f.Fail("com_from '" + from + "' is not one of base, shoulder, elbow, wrist");
}

std::array<double, 2> Pair(const Field& f) {
  const std::vector<double> v = f.NumberList();
  if (v.size() != 2) f.Fail("expected a pair of numbers");
  return {v[0], v[1]};
}

SimWiring ReadWiring(const Field& w) {
  if (!w.IsSequence() || w.Size() != kNumBoards)
    w.Fail("expected a list of 3 boards, got " + std::to_string(w.Size()));
  SimWiring out;
  std::array<std::array<int, kJointsPerArm>, kNumArms> seen_joint{};
  std::array<std::array<int, kPadsPerFinger>, kNumArms> seen_pad{};
  for (std::size_t b = 0; b < kNumBoards; ++b) {
    const Field axes = w.At(b)["axes"];
    const Field analog = w.At(b)["analog"];
    if (axes.Size() != kAxesPerBoard) axes.Fail("expected 8 [arm, joint] pairs");
    if (analog.Size() != kAnalogPerBoard) analog.Fail("expected 8 [finger, pad] pairs");
    for (std::size_t a = 0; a < kAxesPerBoard; ++a) {
      const auto p = Pair(axes.At(a));
      if (p[0] < 1 || p[0] > kNumArms || p[1] < 1 || p[1] > kJointsPerArm)
        axes.At(a).Fail("expected [arm 1..4, joint 1..6]");
      const int arm = static_cast<int>(p[0]) - 1;
      const int joint = static_cast<int>(p[1]) - 1;
      if (seen_joint[static_cast<std::size_t>(arm)][static_cast<std::size_t>(joint)]++)
        axes.At(a).Fail("arm " + std::to_string(arm + 1) + " joint " + std::to_string(joint + 1) +
                        " is wired twice");
      out.axis[b][a] = {arm, joint};
    }
    for (std::size_t c = 0; c < kAnalogPerBoard; ++c) {
      const auto p = Pair(analog.At(c));
      if (p[0] < 1 || p[0] > kNumArms || p[1] < 1 || p[1] > kPadsPerFinger)
        analog.At(c).Fail("expected [finger 1..4, pad 1..6]");
      const int finger = static_cast<int>(p[0]) - 1;
      const int pad = static_cast<int>(p[1]) - 1;
      if (seen_pad[static_cast<std::size_t>(finger)][static_cast<std::size_t>(pad)]++)
        analog.At(c).Fail("finger " + std::to_string(finger + 1) + " pad " +
                          std::to_string(pad + 1) + " is wired twice");
      out.analog[b][c] = {finger, pad};
    }
  }
  return out;
}

ObjectModel ReadObject(const std::string& name, const Field& f) {
  ObjectModel o;
  o.name = name;
  const std::string shape = f["shape"].OneOf({"sphere", "box"});
  if (shape == "sphere") {
    o.shape = ObjectShape::kSphere;
    o.radius_m = PositiveLength(f, "radius", 1.0);
  } else {
    o.shape = ObjectShape::kBox;
    const double h = PositiveLength(f, "half_width", 1.0);
    o.half_extents_m = Vector3::Constant(h);
  }
  o.mass_kg = f["mass_kg"].NumberIn(1e-3, 100.0);
  o.p_PoOo_P = config::ReadLength3(f, "centre");
  if (config::FindQuantity(f, "yaw", {config::kAngleUnits})) {
    o.yaw_rad = config::ReadAngle(f, "yaw");
    if (!(std::abs(o.yaw_rad) <= std::numbers::pi))
      f.Fail("yaw must be within ±180 deg, got " + std::to_string(o.yaw_rad) + " rad");
  }
  o.material = ReadMaterial(f, true);
  o.support = f["support"].String();
  return o;
}

SupportModel ReadSupport(const std::string& name, const Field& f) {
  SupportModel s;
  s.name = name;
  if (name == "tripod") {
    s.kind = SupportKind::kTripod;
    s.seat_radius_m = PositiveLength(f, "seat_radius", 0.5);
    s.seat_circle_radius_m = PositiveLength(f, "seat_circle_radius", 0.5);
    s.post_half_width_m = PositiveLength(f, "post_half_width", 0.5);
  } else if (name == "pedestal") {
    s.kind = SupportKind::kPedestal;
    s.half_width_m = PositiveLength(f, "half_width", 1.0);
  } else {
    f.Fail("unknown support '" + name + "' (have: tripod, pedestal)");
  }
  s.material = ReadMaterial(f, false);
  return s;
}

}  // namespace

const SupportModel& SimModel::Support(const std::string& name) const {
  std::string names;
  for (const SupportModel& s : supports) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InvalidArgument("no support '" + name + "' (have: " + names + ")");
}

void SelectObject(SimModel& model, const std::string& name) {
  std::string names;
  for (const ObjectModel& o : model.objects) {
    if (o.name == name) {
      model.object = o;
      (void)model.Support(o.support);
      return;
    }
    names += (names.empty() ? "" : ", ") + o.name;
  }
  throw InvalidArgument("no object '" + name + "' (have: " + names + ")");
}

double TripodSeatLift(const SupportModel& tripod, double radius_m) {
  const double reach = radius_m + tripod.seat_radius_m, rc = tripod.seat_circle_radius_m;
  if (!(reach > rc))
    throw InvalidArgument("a ball of radius " + std::to_string(radius_m) +
                          " m falls through the tripod's seats (object radius + seat radius " +
                          std::to_string(reach) + " m is not wider than the seat circle's " +
                          std::to_string(rc) + " m)");
  return std::sqrt(reach * reach - rc * rc);
}

void ResizeObject(SimModel& model, double radius_m) {
  ObjectModel& o = model.object;
  if (o.shape != ObjectShape::kSphere)
    throw InvalidArgument("object '" + o.name + "' is a box: give half extents, not a radius");
  if (!(radius_m > 0.0)) throw InvalidArgument("the radius must be > 0");
  const SupportModel& s = model.Support(o.support);
  if (s.kind == SupportKind::kTripod) {
    // The seats stay at the height the configured ball puts them.
    const double z_seat = o.p_PoOo_P.z() - TripodSeatLift(s, o.radius_m);
    o.p_PoOo_P.z() = z_seat + TripodSeatLift(s, radius_m);
  } else {
    o.p_PoOo_P.z() += radius_m - o.radius_m;  // on the pedestal's top
  }
  o.radius_m = radius_m;
}

void ResizeObject(SimModel& model, const Vector3& half_extents_m) {
  ObjectModel& o = model.object;
  if (o.shape != ObjectShape::kBox)
    throw InvalidArgument("object '" + o.name + "' is a sphere: give a radius, not half extents");
  if (!(half_extents_m.minCoeff() > 0.0)) throw InvalidArgument("half extents must be > 0");
  if (model.Support(o.support).kind != SupportKind::kPedestal)
    throw InvalidArgument("a box rests on a pedestal");
  o.p_PoOo_P.z() += half_extents_m.z() - o.half_extents_m.z();
  o.half_extents_m = half_extents_m;
}

void SelectPadProfile(SimModel& model, const std::string& name) {
  std::string names;
  for (const PadTruthModel& p : model.pad_profiles) {
    if (p.name == name) {
      model.pad_truth = p;
      return;
    }
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw InvalidArgument("no pad profile '" + name + "' (have: " + names + ")");
}

void SelectFingerType(SimModel& model, const std::string& name) {
  std::string names;
  for (const auto& [n, m] : model.finger_types) {
    if (n == name) {
      model.finger = m;
      model.finger_type = n;
      return;
    }
    names += (names.empty() ? "" : ", ") + n;
  }
  throw InvalidArgument("no finger type '" + name + "' (have: " + names + ")");
}

namespace {

// The arms' start (`initial_joints_deg` or `_rad`), within the URDF's limits.
JointVector ReadInitialJoints(const Field& s, const kinematics::Puma560Model& arm) {
  const bool deg = s.Has("initial_joints_deg");
  const Field q = deg ? s["initial_joints_deg"] : s["initial_joints_rad"];
  const auto v = q.Numbers<6>();
  JointVector q0;
  for (int i = 0; i < 6; ++i)
    q0[i] = deg ? units::DegreesToRadians(v[static_cast<std::size_t>(i)])
                : v[static_cast<std::size_t>(i)];
  if (!arm.WithinLimits(q0)) q.Fail("initial joints are outside the URDF's joint limits");
  return q0;
}

OdeSettings ReadOde(const Field& ode) {
  OdeSettings o;
  o.stepper =
      ode["stepper"].OneOf({"quick", "exact"}) == "exact" ? OdeStepper::kExact : OdeStepper::kQuick;
  o.quick_iterations = static_cast<int>(ode["quick_iterations"].NumberIn(1, 1000));
  o.full_quick_iterations = static_cast<int>(ode["full_quick_iterations"].NumberIn(1, 1000));
  o.erp = ode["erp"].NumberIn(0.0, 1.0);
  o.cfm = ode["cfm"].NumberIn(0.0, 1.0);
  o.contact_surface_layer_m = ode["contact_surface_layer_m"].NumberIn(0.0, 0.01);
  o.max_contacts_per_pair = static_cast<int>(ode["max_contacts_per_pair"].NumberIn(1, 8));
  return o;
}

void ReadLinks(const Field& links, const kinematics::Puma560Model& arm, SimModel* m) {
  if (!links.IsSequence() || links.Size() != kJointsPerArm) links.Fail("expected 6 links");
  for (std::size_t i = 0; i < kJointsPerArm; ++i) {
    const Field l = links.At(i);
    LinkInertial& li = m->links[i];
    li.mass_kg = l["mass_kg"].NumberIn(1e-4, 1000.0);
    li.p_SoLcm_S = JointPoint(arm, l["com_from"].String(), l["com_from"]) +
                   config::ReadLength3(l, "com_offset");
    const auto I = ReadNumbersIn<3>(l, "inertia_kg_m2", 1e-7, 100.0);
    li.I_Lcm_S = Vector3(I[0], I[1], I[2]).asDiagonal();
  }
}

// sim.motors, with the gear ratios of `encoders`.
void ReadMotors(const Field& motors, const Field& enc, SimModel* m) {
  const auto jm = ReadNumbersIn<6>(motors, "rotor_inertia_kg_m2", 1e-9, 1.0);
  const auto b = ReadNumbersIn<6>(motors, "viscous_nm_s_rad", 0.0, 10.0);
  const auto tc = ReadNumbersIn<6>(motors, "coulomb_nm", 0.0, 100.0);
  const auto kv = ReadNumbersIn<6>(motors, "torque_per_volt_nm_v", 1e-6, 100.0);
  const auto gear = enc["gear_ratio"].Numbers<6>();
  for (std::size_t i = 0; i < kJointsPerArm; ++i)
    m->motors[i] = MotorModel{.rotor_inertia_kg_m2 = jm[i],
                              .gear_ratio = std::abs(gear[i]),
                              .viscous_nm_s_rad = b[i],
                              .coulomb_nm = tc[i],
                              .torque_per_volt_nm_v = kv[i]};
}

void ReadServo(const Field& servo, SimModel* m) {
  const auto kp = ReadNumbersIn<6>(servo, "kp", 0.0, 1023.875);  // DMC-18x0 ranges
  const auto kd = ReadNumbersIn<6>(servo, "kd", 0.0, 4095.875);
  const auto ki = ReadNumbersIn<6>(servo, "ki", 0.0, 2047.875);
  ServoParams common;
  common.integrator_limit_v = servo["integrator_limit_v"].NumberIn(0.0, 9.998);
  common.torque_limit_v = servo["torque_limit_v"].NumberIn(0.0, 9.998);
  common.error_limit_counts = servo["error_limit_counts"].NumberIn(1.0, 32767.0);
  common.off_on_error = servo["off_on_error"].Bool();
  for (std::size_t i = 0; i < kJointsPerArm; ++i) {
    m->servo[i] = common;
    m->servo[i].kp = kp[i];
    m->servo[i].kd = kd[i];
    m->servo[i].ki = ki[i];
  }
}

// Runs `select` and reports its InvalidArgument at the field `f`.
template <typename Select>
void SelectAt(const Field& f, Select select) {
  try {
    select();
  } catch (const InvalidArgument& e) {
    f.Fail(e.what());
  }
}

// The finger types, supports and objects, and the ones selected.
void ReadCatalogue(const Field& s, SimModel* m) {
  const Field types = s["finger_types"];
  for (const std::string& name : types.Keys())
    m->finger_types.emplace_back(name, ReadMaterial(types[name], true));
  SelectAt(s["finger_type"], [&] { SelectFingerType(*m, s["finger_type"].String()); });
  const Field supports = s["supports"];
  for (const std::string& name : supports.Keys())
    m->supports.push_back(ReadSupport(name, supports[name]));
  m->platform_mu = s["platform_mu"].NumberIn(0.0, 10.0);
  const Field objects = s["objects"];
  for (const std::string& name : objects.Keys()) {
    m->objects.push_back(ReadObject(name, objects[name]));
    SelectAt(objects[name]["support"], [&] { (void)m->Support(m->objects.back().support); });
  }
  SelectAt(s["object"], [&] { SelectObject(*m, s["object"].String()); });
}

// The pressure pads and their sensor chain.
PadModel ReadPads(const Field& pads) {
  PadModel p;
  p.pad_radius_m = PositiveLength(pads, "pad_radius", 0.05);
  p.du_m = ReadLengths<6>(pads, "du");
  p.dv_m = ReadLengths<6>(pads, "dv");
  p.sensitivity_v = pads["sensitivity_v"].NumberIn(1e-6, 100.0);
  p.exponent = pads["exponent"].NumberIn(0.1, 3.0);
  p.saturation_v = pads["saturation_v"].NumberIn(0.0, 10.0);
  p.noise_sigma_v = pads["noise_sigma_v"].NumberIn(0.0, 1.0);
  p.adc_range_v = pads["adc_range_v"].NumberIn(0.1, 100.0);
  p.adc_bits = static_cast<int>(pads["adc_bits"].NumberIn(8, 16));
  p.patch_reference_force_n = pads["patch_reference_force_n"].NumberIn(1e-3, 1e4);
  return p;
}

// One pad profile: every field optional, zero by default (the nominal sensor).
PadTruthModel ReadPadProfile(const std::string& name, const Field& f) {
  PadTruthModel p;
  p.name = name;
  const auto num = [&](const char* key, double lo, double hi, double* out) {
    if (const auto v = f.Find(key)) *out = v->NumberIn(lo, hi);
  };
  num("gain_spread", 0.0, 0.5, &p.gain_spread);
  num("offset_spread_v", 0.0, 1.0, &p.offset_spread_v);
  num("hysteresis", 0.0, 0.5, &p.hysteresis);
  num("hysteresis_time_s", 0.01, 1e4, &p.hysteresis_time_s);
  num("creep_per_decade", 0.0, 0.5, &p.creep_per_decade);
  num("creep_time_s", 0.001, 1e4, &p.creep_time_s);
  num("crosstalk", 0.0, 0.5, &p.crosstalk);
  const auto pads = [&](const char* key, std::vector<PadTruthModel::Pad>* out) {
    const auto list = f.Find(key);
    if (!list) return;
    for (std::size_t i = 0; i < list->Size(); ++i) {
      const auto v = list->At(i).Numbers<2>();  // [finger, pad], 1-based
      if (!(v[0] >= 1 && v[0] <= kNumArms && v[1] >= 1 && v[1] <= kPadsPerFinger &&
            v[0] == std::floor(v[0]) && v[1] == std::floor(v[1])))
        list->At(i).Fail("expected [finger 1-4, pad 1-6]");
      out->push_back({static_cast<int>(v[0]) - 1, static_cast<int>(v[1]) - 1});
    }
  };
  pads("dead_pads", &p.dead_pads);
  pads("saturated_pads", &p.saturated_pads);
  return p;
}

// The pad profiles and the one selected (optional: nominal without).
void ReadPadProfiles(const Field& s, SimModel* m) {
  m->pad_profiles.push_back(PadTruthModel{});
  if (const auto profiles = s.Find("pad_profiles"))
    for (const std::string& name : profiles->Keys()) {
      if (name == "nominal") (*profiles)[name].Fail("'nominal' is the built-in profile");
      m->pad_profiles.push_back(ReadPadProfile(name, (*profiles)[name]));
    }
  if (const auto f = s.Find("pad_profile")) SelectAt(*f, [&] { SelectPadProfile(*m, f->String()); });
}

// Each pad within the tip radius of the fingertip point.
void CheckPadsOnTip(const Field& pads, const PadModel& p, double tip_radius_m) {
  for (std::size_t k = 0; k < kPadsPerFinger; ++k)
    if (std::abs(p.du_m[k]) > tip_radius_m || std::abs(p.dv_m[k]) > tip_radius_m)
      pads.Fail("pad " + std::to_string(k + 1) +
                " lies farther than the tip radius from the fingertip point");
}

std::vector<FixtureModel> ReadFixtures(const Field& fixtures) {
  std::vector<FixtureModel> out;
  for (std::size_t i = 0; i < fixtures.Size(); ++i) {
    const Field f = fixtures.At(i);
    FixtureModel fx;
    fx.p_PoBo_P = config::ReadLength3(f, "centre");
    fx.half_extents_m = config::ReadLength3(f, "half_extents");
    if (!(fx.half_extents_m.minCoeff() > 0.0)) f.Fail("half extents must be positive");
    fx.mu = f["mu"].NumberIn(0.0, 10.0);
    out.push_back(fx);
  }
  return out;
}

// Whether links collide, their material, and their shapes from the URDF.
void ReadLinkCollisions(const Field& root, const Field& s, SimModel* m) {
  if (const auto f = s.Find("link_collisions")) m->link_collisions = f->Bool();
  m->link_material = SurfaceMaterial{.stiffness_n_m = 1e5, .damping_n_s_m = 300.0, .mu = 0.3};
  if (const auto f = s.Find("link_material")) m->link_material = ReadMaterial(*f, true);
  const Field base = root["model"]["base_link"];
  try {
    m->link_shapes = internal::LoadLinkCollisions(m->bench.urdf_file, base.String());
  } catch (const ConfigError& e) {
    base.Fail(e.what());
  }
}

}  // namespace

SimModel LoadSimModel(const std::string& testbed_yaml) {
  SimModel m{.bench = kinematics::LoadBenchKinematics(testbed_yaml)};
  const Field root = Field::LoadFile(testbed_yaml);
  const Field s = root["sim"];
  const kinematics::Puma560Model& arm = m.bench.model;

  m.sample_time_s = s["sample_time_us"].NumberIn(250.0, 20000.0) * 1e-6;  // Galil TM range
  m.physics_substeps = static_cast<int>(s["physics_substeps"].NumberIn(1, 100));
  m.dynamics = s["arm_dynamics"].OneOf({"reduced", "full"}) == "full" ? ArmDynamics::kFull
                                                                      : ArmDynamics::kReduced;
  const auto g = s["gravity_m_s2"].Numbers<3>();
  m.gravity_P = Vector3(g[0], g[1], g[2]);
  m.initial_joints.fill(ReadInitialJoints(s, arm));
  m.ode = ReadOde(s["ode"]);
  m.wiring = ReadWiring(s["wiring"]);
  ReadLinks(s["links"], arm, &m);
  m.finger_assembly_mass_kg = s["finger_assembly_mass_kg"].NumberIn(1e-3, 10.0);
  m.finger_mount_stiffness_n_m = s["finger_mount_stiffness_n_m"].NumberIn(1.0, 1e9);
  m.finger_mount_damping_n_s_m = s["finger_mount_damping_n_s_m"].NumberIn(0.0, 1e7);
  ReadMotors(s["motors"], root["encoders"], &m);
  ReadServo(s["servo"], &m);
  ReadCatalogue(s, &m);
  const Field pads = s["pads"];
  m.pads = ReadPads(pads);
  ReadPadProfiles(s, &m);
  m.fixtures = ReadFixtures(s["fixtures"]);
  ReadLinkCollisions(root, s, &m);
  CheckPadsOnTip(pads, m.pads, m.bench.tip_radius_m[0]);
  return m;
}

}  // namespace tactus::sim
