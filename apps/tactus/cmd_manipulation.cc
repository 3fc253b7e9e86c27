// tactus manip rotate | reconfigure: plan a fixed-point motion of the ball or a
// finger reconfiguration by rolling on the bench, check it, print a summary.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "tactus/contact/grasp.h"
#include "tactus/kinematics/bench.h"
#include "tactus/planning/manipulation.h"

namespace tactus::cli {
namespace {

using json = nlohmann::json;
using namespace tactus::planning;
constexpr double kDeg = std::numbers::pi / 180.0;

struct ManipArgs {
  std::string config, testbed, model = "PCwF";
  std::vector<int> fingers{1, 2, 3, 4};
  std::vector<double> axis{0, 0, 1};
  double angle_deg = 0.0;
  std::vector<double> translate_in{0, 0, 0};
  int finger = 1;
  std::vector<double> delta;  // reconfigure: change of (u_f, v_f, u_o, v_o, psi), degrees
  std::optional<double> sample_period_s, squeeze_in;
  // reconfigure: SUPCI and execution knobs (default: config)
  std::optional<int> sub_moves, intermediate_passes;
  std::optional<double> finger_return, critical_distance, rolling_speed, tolerance;
  std::optional<bool> limit_joint_speed, mirror_brackets;
  bool seed = false;  // the seed's method: one SUPCI run, constant speed
};

struct Loaded {
  kinematics::BenchKinematics bench;
  ManipulationOptions options;
  Grasp grasp;
};

Loaded Load(const GlobalOptions& g, const ManipArgs& a) {
  Loaded l{
      kinematics::LoadBenchKinematics(a.testbed.empty() ? DataPath(g, "config/testbed.yaml")
                                                        : a.testbed),
      LoadManipulationConfig(a.config.empty() ? DataPath(g, "config/manipulation.yaml") : a.config),
      {}};
  if (a.sample_period_s) {
    if (!(*a.sample_period_s > 0.0) || !std::isfinite(*a.sample_period_s))
      throw UsageError("--sample-period-s must be > 0");
    l.options.sample_period_s = *a.sample_period_s;
  }
  if (a.squeeze_in) l.options.squeeze_m = *a.squeeze_in * 0.0254;
  contact::FingerModel model;
  if (!contact::ParseFingerModel(a.model.c_str(), &model))
    throw UsageError("--model: expected FPC, PCwF, SF or CF, got " + a.model);
  std::vector<int> idx;
  for (int f : a.fingers) {
    if (f < 1 || f > kinematics::kNumFingers)
      throw UsageError("--fingers: " + std::to_string(f) + " outside 1..4");
    idx.push_back(f - 1);
  }
  l.grasp = SeedBallGrasp(idx, l.options.ball_radius_m, l.options.ball_centre_P_m,
                          l.options.squeeze_m, model);
  return l;
}

json CheckJson(const PlanCheck& c) {
  return {{"status", PlanStatusName(c.status)},
          {"sample", c.sample},
          {"finger", c.finger >= 0 ? c.finger + 1 : -1},
          {"other", c.other >= 0 ? c.other + 1 : -1},
          {"value", c.value},
          {"detail", c.detail}};
}

void Print(const GlobalOptions& g, const Loaded& l, const ManipulationPlan& p, json extra) {
  const PlanCheck check = CheckPlan(l.bench, l.grasp, p, l.options.checks);
  const HeldContactError held = MeasureHeldContacts(l.bench, l.grasp, p);
  json fingers = json::array();
  for (const FingerTrajectory& tr : p.fingers)
    fingers.push_back({{"finger", tr.finger + 1},
                       {"model", contact::FingerModelName(tr.model)},
                       {"moving", tr.moving}});
  json out{{"kind", p.kind == PlanKind::kFixedPoint ? "fixed_point" : "reconfiguration"},
           {"samples", p.samples()},
           {"sample_period_s", p.sample_period_s},
           {"duration_s", p.duration_s()},
           {"fingers", fingers},
           {"squeeze_m", l.grasp.squeeze_m},
           {"build", CheckJson(p.build)},
           {"check", CheckJson(check)},
           {"released", check.ok()}};
  if (p.kind == PlanKind::kFixedPoint) {
    out["contact_error"] = {{"centre_m", held.centre_m}, {"depth_m", held.depth_m}};
  } else {
    out["final_contact_error"] = p.final_contact_error;
    out["interpolation_error_m"] = p.interpolation_error_m;
    out["steering"] = {{"iterations", p.steering_iterations},
                       {"error", p.steering_error},
                       {"segments", p.segments.size()}};
  }
  out.update(extra);
  if (g.json) {
    std::cout << out.dump() << '\n';
  } else {
    std::cout << out["kind"].get<std::string>() << ": " << p.samples() << " samples at "
              << p.sample_period_s << " s, check " << PlanStatusName(check.status)
              << (check.ok() ? ""
                             : " at sample " + std::to_string(check.sample) + ", finger " +
                                   std::to_string(check.finger + 1) + ": " + check.detail)
              << '\n';
  }
}

void RunRotate(const GlobalOptions& g, const ManipArgs& a) {
  const Loaded l = Load(g, a);
  if (a.axis.size() != 3) throw UsageError("--axis: expected 3 numbers");
  Vector3 axis(a.axis[0], a.axis[1], a.axis[2]);
  if (!axis.allFinite() || axis.norm() < 1e-12)
    throw UsageError("--axis must be a finite nonzero vector");
  if (a.translate_in.size() != 3) throw UsageError("--translate-in: expected 3 numbers");
  if (!std::isfinite(a.angle_deg)) throw UsageError("--angle-deg must be finite");
  const ObjectMotion m{axis.normalized(), a.angle_deg * kDeg,
                       Vector3(a.translate_in[0], a.translate_in[1], a.translate_in[2]) * 0.0254};
  if (!m.translation_P_m.allFinite()) throw UsageError("--translate-in must be finite");
  if (m.angle_rad == 0.0 && m.translation_P_m.norm() == 0.0)
    throw UsageError("nothing to do: give --angle-deg or --translate-in");
  const ManipulationPlan p = PlanFixedPoint(l.bench, l.grasp, m, l.options);
  Print(g, l, p,
        {{"axis", {m.axis_P.x(), m.axis_P.y(), m.axis_P.z()}}, {"angle_deg", a.angle_deg}});
}

void RunReconfigure(const GlobalOptions& g, const ManipArgs& a) {
  const Loaded l = Load(g, a);
  int index = -1;
  for (std::size_t i = 0; i < l.grasp.contacts.size(); ++i)
    if (l.grasp.contacts[i].finger == a.finger - 1) index = static_cast<int>(i);
  if (index < 0) throw UsageError("--finger " + std::to_string(a.finger) + " is not in --fingers");
  if (a.delta.size() != 5)
    throw UsageError("--delta-deg: expected 5 numbers (u_f, v_f, u_o, v_o, psi), got " +
                     std::to_string(a.delta.size()));
  ContactCoords target = l.grasp.contacts[static_cast<std::size_t>(index)].x;
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(a.delta[static_cast<std::size_t>(i)]))
      throw UsageError("--delta-deg must be finite");
    target[i] += a.delta[static_cast<std::size_t>(i)] * kDeg;
  }
  ManipulationOptions o = l.options;
  if (a.seed) o.reconfiguration = ReconfigurationOptions{};
  // --sample-period-s is the reconfiguration's own spacing too (config:
  // reconfiguration.sample_period_s, the streamer's DT for the plan).
  if (a.sample_period_s) o.reconfiguration.sample_period_s = *a.sample_period_s;
  if (a.sub_moves) o.reconfiguration.sub_moves = *a.sub_moves;
  if (a.intermediate_passes) o.reconfiguration.intermediate_passes = *a.intermediate_passes;
  if (a.finger_return) o.reconfiguration.finger_return = *a.finger_return;
  if (a.limit_joint_speed) o.reconfiguration.limit_joint_speed = *a.limit_joint_speed;
  if (a.mirror_brackets) o.steering.mirror_brackets = *a.mirror_brackets;
  if (a.critical_distance) o.iterative.critical_distance = *a.critical_distance;
  if (a.tolerance) o.iterative.tolerance = *a.tolerance;
  if (a.rolling_speed) o.rolling_speed_rad_s = *a.rolling_speed;
  const ManipulationPlan p =
      PlanReconfiguration(l.bench, l.grasp, index, target, o);  // InvalidArgument → 2
  const ContactCoords& t = p.target;
  Print(g, l, p,
        {{"finger", a.finger},
         {"target", {t[0], t[1], t[2], t[3], t[4]}},
         {"reconfiguration",
          {{"sub_moves", o.reconfiguration.sub_moves},
           {"intermediate_passes", o.reconfiguration.intermediate_passes},
           {"max_interpolation_error_m", o.reconfiguration.max_interpolation_error_m},
           {"max_joint_accel_rad_s2", o.reconfiguration.max_joint_accel_rad_s2},
           {"finger_return", o.reconfiguration.finger_return},
           {"limit_joint_speed", o.reconfiguration.limit_joint_speed},
           {"mirror_brackets", o.steering.mirror_brackets},
           {"critical_distance", o.iterative.critical_distance},
           {"rolling_speed_rad_s", o.rolling_speed_rad_s}}}});
}

void AddCommon(CLI::App* c, ManipArgs& a) {
  c->add_option("--fingers", a.fingers, "grasping fingers, 1-based (default 1,2,3,4)")
      ->delimiter(',');
  c->add_option("--model", a.model, "finger model: PCwF | SF | CF (default PCwF)");
  c->add_option("--squeeze-in", a.squeeze_in,
                "compression of each finger into the ball [in] (default: config)");
  c->add_option("--sample-period-s", a.sample_period_s,
                "sample spacing [s] (default: config, 1 ms)");
  c->add_option("--config", a.config, "manipulation config (default: config/manipulation.yaml)");
  c->add_option("--testbed", a.testbed, "bench config (default: config/testbed.yaml)");
}

}  // namespace

void RegisterManipulationCommands(CLI::App& app, GlobalOptions& g) {
  CLI::App* manip =
      app.add_subcommand("manip", "plan and check manipulation of the ball on the bench");
  manip->require_subcommand(1);
  auto ra = std::make_shared<ManipArgs>();
  CLI::App* rot = manip->add_subcommand(
      "rotate", "fixed-point rotation (and translation) of the ball with all fingers");
  AddCommon(rot, *ra);
  rot->add_option("--axis", ra->axis, "rotation axis in the palm frame (default 0,0,1)")
      ->delimiter(',');
  rot->add_option("--angle-deg", ra->angle_deg, "rotation angle [deg]");
  rot->add_option("--translate-in", ra->translate_in, "translation of the centre [in]")
      ->delimiter(',');
  rot->callback([&g, ra] { RunRotate(g, *ra); });
  auto ca = std::make_shared<ManipArgs>();
  CLI::App* rec =
      manip->add_subcommand("reconfigure", "roll one finger to new contact coordinates (SUPCI)");
  AddCommon(rec, *ca);
  rec->add_option("--finger", ca->finger, "the rolling finger, 1-based")->required();
  rec->add_option("--delta-deg", ca->delta, "change of (u_f, v_f, u_o, v_o, psi) [deg]")
      ->required()
      ->delimiter(',');
  rec->add_option("--sub-moves", ca->sub_moves,
                  "split the move into n sub-moves (default: config)");
  rec->add_option("--intermediate-passes", ca->intermediate_passes,
                  "passes for every sub-move but the last, 0: each to the tolerance "
                  "(default: config)");
  rec->add_option("--finger-return", ca->finger_return,
                  "fraction of the way (u_f, v_f, psi) return, 0..1 (default: config)");
  rec->add_option("--limit-joint-speed", ca->limit_joint_speed,
                  "true: slow the rolling where a joint would pass the speed limit");
  rec->add_option("--mirror-brackets", ca->mirror_brackets,
                  "true: realise bracket flows by their mirror sequences");
  rec->add_option("--critical-distance", ca->critical_distance, "SUPCI critical distance");
  rec->add_option("--tolerance", ca->tolerance, "SUPCI tolerance (state norm)");
  rec->add_option("--rolling-speed", ca->rolling_speed, "rolling speed [rad/s]");
  rec->add_flag("--seed", ca->seed,
                "the seed's method (one SUPCI run, constant speed) before the options above");
  rec->callback([&g, ca] { RunReconfigure(g, *ca); });
}

}  // namespace tactus::cli
