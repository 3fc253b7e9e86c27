// Loading config/manipulation.yaml into ManipulationOptions.
#include <numbers>
#include <string>

#include "tactus/config/yaml.h"
#include "tactus/planning/manipulation_config.h"

namespace tactus::planning {
namespace {

double Positive(const config::Field& parent, const char* key) {
  const config::Field f = parent[key];
  const double v = f.Number();
  if (!(v > 0.0)) f.Fail("must be > 0, got " + std::to_string(v));
  return v;
}

double PositiveLength(const config::Field& parent, const char* stem) {
  const double v = config::ReadLength(parent, stem);
  if (!(v > 0.0)) parent.Fail(std::string(stem) + ": must be > 0, got " + std::to_string(v));
  return v;
}

// An angular speed written `<stem>_rad_s` or `<stem>_deg_s`, in rad/s.
double PositiveAngularSpeed(const config::Field& parent, const std::string& stem) {
  if (parent.Has(stem + "_deg_s"))
    return Positive(parent, (stem + "_deg_s").c_str()) * std::numbers::pi / 180.0;
  if (parent.Has(stem + "_rad_s")) return Positive(parent, (stem + "_rad_s").c_str());
  parent.Fail("missing '" + stem + "_rad_s' (or '" + stem + "_deg_s')");
}

// The bench's furniture the arms must clear (`checks`: optional, none without).
void ReadFixtures(const config::Field& c, PlanCheckOptions* k) {
  k->min_fixture_clearance_m = config::ReadLength(c, "min_fixture_clearance", 0.0);
  if (!(k->min_fixture_clearance_m >= 0.0 && k->min_fixture_clearance_m <= 0.5))
    c.Fail("min_fixture_clearance: expected a length in [0, 0.5] m, got " +
           std::to_string(k->min_fixture_clearance_m) + " m");
  k->platform_z_m = config::ReadLength(c, "platform_z", -1.0);  // below everything: unchecked
  const auto list = c.Find("fixtures");
  if (!list) return;
  for (std::size_t i = 0; i < list->Size(); ++i) {
    const config::Field f = list->At(i);
    FixtureBox b;
    b.name = f["name"].String();
    const std::string under = f["under"].OneOf({"any", "ball", "cube"});
    b.under = under == "ball"   ? FixtureBox::Under::kBall
              : under == "cube" ? FixtureBox::Under::kCube
                                : FixtureBox::Under::kAny;
    b.centre_P = config::ReadLength3(f, "centre");
    b.half_extents_m = config::ReadLength3(f, "half_extents");
    if (!(b.half_extents_m.minCoeff() > 0.0))
      f.Fail("half_extents: every half width must be > 0");
    k->fixtures.push_back(b);
  }
}

}  // namespace

ManipulationOptions LoadManipulationConfig(const std::string& path) {
  const config::Field root = config::Field::LoadFile(path);
  ManipulationOptions o;
  const config::Field s = root["sampling"];
  o.sample_period_s = Positive(s, "sample_period_s");
  o.object_angular_speed_rad_s = PositiveAngularSpeed(s, "object_angular_speed");
  o.object_linear_speed_m_s = Positive(s, "object_linear_speed_m_s");
  o.rolling_speed_rad_s = Positive(s, "rolling_speed_rad_s");
  o.hold_theta6 = s["hold_theta6"].Bool();
  o.no_rolling = s["fixed_point_no_rolling"].Bool();

  const config::Field b = root["ball"];
  o.ball_radius_m = PositiveLength(b, "radius");
  o.ball_centre_P_m = config::ReadLength3(b, "centre");
  o.squeeze_m = config::ReadLength(b, "squeeze");
  if (!(o.squeeze_m >= 0.0)) b.Fail("squeeze: must be >= 0");

  const config::Field r = root["reconfiguration"];
  o.iterative.tolerance = r["tolerance"].NumberIn(1e-15, 1.0);
  {
    const config::Field f = r["max_iterations"];
    const long long v = f.Integer();
    if (v < 1 || v > 1000) f.Fail("expected a whole number in [1, 1000], got " + std::to_string(v));
    o.iterative.max_iterations = static_cast<int>(v);
  }
  {
    const config::Field f = r["h_steps"];
    const long long v = f.Integer();
    if (v < 1 || v > 100000)
      f.Fail("expected a whole number in [1, 100000], got " + std::to_string(v));
    o.steering.h_steps = static_cast<int>(v);
  }
  o.steering.flow_step_s = r["flow_step_s"].NumberIn(1e-7, 1.0);
  if (const auto f = r.Find("critical_distance"))
    o.iterative.critical_distance = f->NumberIn(1e-9, 1e9);
  if (const auto f = r.Find("h_integration"))
    o.steering.h_integration =
        f->OneOf({"exact", "rk4"}) == "exact" ? HIntegration::kExact : HIntegration::kRk4;
  if (const auto f = r.Find("mirror_brackets")) o.steering.mirror_brackets = f->Bool();
  ReconfigurationOptions& ro = o.reconfiguration;
  if (const auto f = r.Find("sub_moves")) {
    const long long v = f->Integer();
    if (v < 1 || v > 10000)
      f->Fail("expected a whole number in [1, 10000], got " + std::to_string(v));
    ro.sub_moves = static_cast<int>(v);
  }
  if (const auto f = r.Find("retry_chart_turns_deg")) {
    if (!f->IsSequence()) f->Fail("expected a list of angles in [-180, 180] deg");
    for (std::size_t i = 0; i < f->Size(); ++i)
      ro.retry_chart_turns_rad.push_back(f->At(i).NumberIn(-180.0, 180.0) * std::numbers::pi /
                                         180.0);
  }
  if (const auto f = r.Find("intermediate_passes")) {
    const long long v = f->Integer();
    if (v < 0 || v > 1000)
      f->Fail("expected a whole number in [0, 1000], got " + std::to_string(v));
    ro.intermediate_passes = static_cast<int>(v);
  }
  if (const auto f = r.Find("sample_period_s")) ro.sample_period_s = f->NumberIn(1e-4, 10.0);
  ro.max_interpolation_error_m = config::ReadLength(r, "max_interpolation_error", 0.0);
  if (!(ro.max_interpolation_error_m >= 0.0 && ro.max_interpolation_error_m <= 0.1))
    r.Fail("max_interpolation_error: expected a length in [0, 0.1] m, got " +
           std::to_string(ro.max_interpolation_error_m) + " m");
  if (const auto f = r.Find("max_joint_accel_rad_s2"))
    ro.max_joint_accel_rad_s2 = f->NumberIn(0.0, 1000.0);
  if (const auto f = r.Find("finger_return")) ro.finger_return = f->NumberIn(0.0, 1.0);
  if (const auto f = r.Find("limit_joint_speed")) ro.limit_joint_speed = f->Bool();
  if (const auto f = r.Find("speed_fraction")) ro.speed_fraction = f->NumberIn(1e-3, 1.0);
  if (const auto f = r.Find("single_branch_ik")) ro.single_branch_ik = f->Bool();
  if (const auto f = r.Find("single_branch_min_sine"))
    ro.single_branch_min_sine = f->NumberIn(0.0, 1.0);
  if (const auto f = r.Find("max_samples")) {
    const long long v = f->Integer();
    if (v < 1 || v > 100000000)
      f->Fail("expected a whole number in [1, 1e8], got " + std::to_string(v));
    ro.max_samples = static_cast<int>(v);
  }
  ro.edge_radius_m = config::ReadLength(r, "edge_radius", ro.edge_radius_m);
  if (!(ro.edge_radius_m > 0.0 && ro.edge_radius_m <= 0.01))
    r.Fail("edge_radius: expected a length in (0, 0.01] m, got " +
           std::to_string(ro.edge_radius_m) + " m");
  if (const auto f = r.Find("edge_planner"))
    ro.edge_supci = f->OneOf({"straight", "supci"}) == "supci";
  if (const auto f = r.Find("edge_face_margin_deg"))
    ro.edge_face_margin_rad = f->NumberIn(0.0, 44.0) * std::numbers::pi / 180.0;
  ro.edge_end_margin_m = config::ReadLength(r, "edge_end_margin", ro.edge_end_margin_m);
  if (!(ro.edge_end_margin_m >= 0.0 && ro.edge_end_margin_m <= 0.1))
    r.Fail("edge_end_margin: expected a length in [0, 0.1] m, got " +
           std::to_string(ro.edge_end_margin_m) + " m");

  const config::Field c = root["checks"];
  PlanCheckOptions& k = o.checks;
  k.max_joint_speed_rad_s = Positive(c, "max_joint_speed_rad_s");
  k.shoulder_margin_sine = c["shoulder_margin_sine"].NumberIn(0.0, 1.0);
  k.elbow_margin_sine = c["elbow_margin_sine"].NumberIn(0.0, 1.0);
  k.wrist_margin_sine = c["wrist_margin_sine"].NumberIn(0.0, 1.0);
  k.min_arm_clearance_m = config::ReadLength(c, "min_arm_clearance");
  k.min_object_clearance_m = config::ReadLength(c, "min_object_clearance");
  k.arm.column_radius_m = PositiveLength(c, "column_radius");
  k.arm.upper_arm_radius_m = PositiveLength(c, "upper_arm_radius");
  k.arm.elbow_radius_m = PositiveLength(c, "elbow_radius");
  k.arm.forearm_radius_m = PositiveLength(c, "forearm_radius");
  k.arm.finger_radius_m = PositiveLength(c, "finger_radius");
  ReadFixtures(c, &k);
  return o;
}

}  // namespace tactus::planning
