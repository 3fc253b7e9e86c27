// Ground-truth probes of a scenario run (docs/scenarios.md "Measurements").
#include "tactus/app/scenario_probes.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "scenario_run.h"
#include "tactus/planning/cube.h"
#include "tactus/planning/face_switch.h"

namespace tactus::app {
namespace {

using control::CommandKind;

constexpr double kDefaultDropMargin_m = 0.05;  // below its resting centre: off its seat

// The cube's orientation as the controller believes it and as its pads
// measure it now, against the truth X_PO (decision 63).
ScenarioResult::CubeOrientationOutcome MeasureCubeOrientation(const Daemon& daemon,
                                                              const Pose& X_PO) {
  const Daemon::CubeOrientationReport co = daemon.cube_orientation();
  ScenarioResult::CubeOrientationOutcome o;
  o.by_touch = co.by_touch;
  o.belief_error_rad = Eigen::AngleAxisd(co.R_PO * X_PO.linear().transpose()).angle();
  o.measured = co.measured;
  o.corrected = co.corrected;
  o.unmeasured = co.unmeasured;
  o.largest_correction_rad = co.largest_change_rad;
  o.last_step_change_rad = co.last_step_change_rad;
  const planning::TouchedOrientation now = daemon.TouchCubeNow();
  if (now.ok)
    o.touch_now_error_rad = Eigen::AngleAxisd(now.R_PO * X_PO.linear().transpose()).angle();
  else
    o.touch_now_why = now.why;
  return o;
}

}  // namespace

MeasurementAxis ChooseMeasurementAxis(const Scenario& sc) {
  MeasurementAxis m;
  m.axis_P = sc.rotation_axis_P;
  m.source = m.axis_P ? "report" : nullptr;
  bool rotates = false, common_axis = true;
  Vector3 rotate_axis = Vector3::Zero();
  for (const auto& st : sc.steps)
    if (!st.is_wait && st.command.kind == CommandKind::kRotate) {
      if (rotates && (st.command.rotate.axis_unit - rotate_axis).norm() > 1e-9) common_axis = false;
      rotate_axis = st.command.rotate.axis_unit;
      rotates = true;
    }
  if (!m.axis_P && rotates && common_axis) {
    m.axis_P = rotate_axis;
    m.source = "command";
  }
  if (m.axis_P && rotates) {
    double commanded = 0.0;
    for (const auto& st : sc.steps)
      if (!st.is_wait && st.command.kind == CommandKind::kRotate)
        commanded += st.command.rotate.angle_rad * st.command.rotate.axis_unit.dot(*m.axis_P);
    m.commanded_rad = commanded;
  }
  return m;
}

RotationProbe::RotationProbe(const Vector3& axis_unit_P, double period_s, const Vector3& w0_P)
    : axis_P_(axis_unit_P), period_s_(period_s), w_prev_P_(w0_P) {}

void RotationProbe::Observe(const Vector3& w_P) {
  const Vector3 dtheta = 0.5 * (w_P + w_prev_P_) * period_s_;  // trapezoid over the tick
  const double about = dtheta.dot(axis_P_);
  about_axis_rad_ += about;
  off_axis_P_ += dtheta - about * axis_P_;
  w_prev_P_ = w_P;
}

void DropProbe::Drop(const char* cause, double at_s, const std::string& why) {
  result_.dropped = true;
  result_.at_s = at_s;
  result_.cause = cause;
  result_.reason = why;
}

bool DropProbe::Observe(double t_s, const sim::GroundTruth& truth, bool releasing) {
  if (result_.dropped) return false;
  int touching = 0;
  for (const auto& f : truth.fingers) touching += f.touching_object ? 1 : 0;
  const double z = truth.X_PO.translation().z();
  const bool off_support = truth.support_contacts == 0;
  std::optional<double>& lifted = result_.lifted_height_m;
  if (off_support && touching >= criteria_.min_fingers) lifted = std::max(lifted.value_or(z), z);
  if (z < criteria_.below_seat_m) {
    Drop("below-seat", t_s, "object centre below " + std::to_string(criteria_.below_seat_m) + " m");
  } else if (lifted && !releasing && z < *lifted - criteria_.below_lifted_m) {
    Drop("below-lifted", t_s,
         "object centre " + std::to_string(criteria_.below_lifted_m) +
             " m below its highest held height " + std::to_string(*lifted) + " m");
  } else if (off_support && touching < criteria_.min_fingers) {
    if (unsupported_since_s_ < 0) unsupported_since_s_ = t_s;
    if (t_s - unsupported_since_s_ >= criteria_.grace_s)
      Drop("fingers-lost", unsupported_since_s_,
           "off its support with " + std::to_string(touching) + " finger(s) touching for " +
               std::to_string(criteria_.grace_s) + " s");
  } else {
    unsupported_since_s_ = -1.0;
  }
  return result_.dropped;
}

void PeakForceProbe::Observe(const sim::GroundTruth& truth) {
  for (const auto& f : truth.fingers) {
    max_finger_normal_force_n_ = std::max(max_finger_normal_force_n_, f.normal_force_n);
    for (const double p : f.pad_forces_n) max_pad_force_n_ = std::max(max_pad_force_n_, p);
  }
}

void CalibrationDisplacementProbe::Start(const Vector3& p_PO_P) {
  active_ = true;
  start_P_ = p_PO_P;
}

void CalibrationDisplacementProbe::Observe(const Vector3& p_PO_P, bool in_flight) {
  if (!active_) return;
  max_displacement_m_ = std::max(max_displacement_m_, (p_PO_P - start_P_).norm());
  active_ = in_flight;
}

int SwitchingFinger(const control::Command& command) {
  int f = 0;
  while (f < 3 && ((command.finger_mask >> f) & 1u) == 0) ++f;
  return f;
}

void BracketProbe::Observe(int phase, std::optional<std::size_t> step, const Scenario& sc,
                           const sim::GroundTruth& truth) {
  if (phase == phase_) return;
  phase_ = phase;
  const planning::CubeGeometry cube(half_width_m_);  // only the cube has brackets
  if (now_) Measure(cube, sc, truth);                // one ended
  if (phase != 0 && step) Begin(cube, phase, *step, sc, truth);
}

void BracketProbe::Measure(const planning::CubeGeometry& cube, const Scenario& sc,
                           const sim::GroundTruth& truth) {
  const Pose X_OP = truth.X_PO.inverse();
  const ScenarioStep& st = sc.steps[now_->step];
  const auto& ft = truth.fingers[static_cast<std::size_t>(now_->finger)];
  const Vector3 e_O =
      cube.face(now_->from_face).normal_out_O.cross(cube.face(st.command.to_face).normal_out_O);
  const Vector3 d_O = X_OP * ft.p_contact_P - now_->p_O;
  Bracket b;
  b.face = now_->face;
  b.commanded_m = st.command.displacement_m.dot(truth.X_PO.linear() * e_O);
  b.touching_at_end = ft.touching_object;
  b.along_edge_m = b.touching_at_end ? d_O.dot(e_O) : 0.0;
  b.off_edge_m = b.touching_at_end ? (d_O - b.along_edge_m * e_O).norm() : 0.0;
  done_.emplace_back(now_->step, b);
  now_.reset();
}

void BracketProbe::Begin(const planning::CubeGeometry& cube, int phase, std::size_t step,
                         const Scenario& sc, const sim::GroundTruth& truth) {
  const Pose X_OP = truth.X_PO.inverse();
  InFlight b;
  b.step = step;
  b.finger = SwitchingFinger(sc.steps[step].command);
  const auto& ft = truth.fingers[static_cast<std::size_t>(b.finger)];
  b.p_O = X_OP * ft.p_contact_P;
  b.face = planning::FaceUnderFinger(cube, truth.X_PO, ft.p_contact_P);
  if (phase == 1) from_face_ = b.face;  // the first bracket is on the switch's first face
  b.from_face = from_face_;
  if (ft.touching_object && b.from_face != 0) now_ = b;
}

std::vector<BracketProbe::Bracket> BracketProbe::Of(std::size_t step) const {
  std::vector<Bracket> out;
  for (const auto& [s, b] : done_)
    if (s == step) out.push_back(b);
  return out;
}

std::array<int, 4> ContactFaces(const sim::GroundTruth& truth, double half_width_m) {
  const planning::CubeGeometry cube(half_width_m);
  std::array<int, 4> faces{};
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& ft = truth.fingers[f];
    faces[f] = ft.touching_object ? planning::FaceUnderFinger(cube, truth.X_PO, ft.p_contact_P) : 0;
  }
  return faces;
}

std::vector<ScenarioResult::FaceSwitchOutcome> FaceSwitchOutcomes(const Scenario& sc,
                                                                  const std::array<int, 4>& faces,
                                                                  bool dropped, bool edge_felt,
                                                                  int approach_retries,
                                                                  const BracketProbe& brackets) {
  std::vector<ScenarioResult::FaceSwitchOutcome> out;
  for (std::size_t i = 0; i < sc.steps.size(); ++i) {
    const ScenarioStep& st = sc.steps[i];
    if (st.is_wait || st.command.kind != CommandKind::kSwitchFace) continue;
    ScenarioResult::FaceSwitchOutcome o;
    const int f = SwitchingFinger(st.command);
    o.finger = f + 1;
    o.to_face = st.command.to_face;
    o.final_face = faces[static_cast<std::size_t>(f)];
    o.completed = o.final_face == o.to_face && !dropped;
    o.edge_felt = edge_felt;
    o.approach_retries = approach_retries;
    o.brackets = brackets.Of(i);
    out.push_back(o);
  }
  return out;
}

void LinkContactProbe::Observe(double t_s, const sim::SimModel& model,
                               const sim::GroundTruth& truth) {
  if (truth.link_contact_count == 0) return;
  ++ticks_;
  const int n = std::min(truth.link_contact_count, sim::kMaxLinkContacts);
  for (int i = 0; i < n; ++i) {
    const sim::LinkContactTruth& c = truth.link_contacts[static_cast<std::size_t>(i)];
    std::string what = sim::DescribeLinkContact(model, c);
    auto it = std::find_if(pairs_.begin(), pairs_.end(),
                           [&](const Pair& p) { return p.what == what; });
    if (it == pairs_.end()) {
      pairs_.push_back(Pair{std::move(what), t_s, t_s, 0, 0.0});
      it = std::prev(pairs_.end());
    }
    it->last_s = t_s;
    ++it->ticks;
    it->max_depth_m = std::max(it->max_depth_m, c.depth_m);
  }
}

ScenarioProbes::ScenarioProbes(const Scenario& sc, const sim::SimModel& model,
                               const sim::GroundTruth& truth0, double period_s)
    : cube_half_width_m_(model.object.shape == sim::ObjectShape::kSphere
                             ? std::nullopt
                             : std::optional<double>(model.object.half_extents_m.x())),
      X_PO0_(truth0.X_PO),
      axis_(ChooseMeasurementAxis(sc)),
      drop_criteria_{.below_seat_m =
                         sc.drop_below_m.value_or(model.object.p_PoOo_P.z() - kDefaultDropMargin_m),
                     .below_lifted_m = sc.drop_below_lifted_m,
                     .min_fingers = sc.drop_min_fingers,
                     .grace_s = sc.drop_grace_s},
      drop_(drop_criteria_),
      brackets_(model.object.half_extents_m.x()),
      model_(&model) {
  if (axis_.axis_P) rotation_.emplace(*axis_.axis_P, period_s, truth0.V_PO.tail<3>());
}

void ScenarioProbes::OnSent(const ScenarioStep& step, const sim::GroundTruth& truth) {
  if (step.command.kind == CommandKind::kRelease) releasing_ = true;
  if (!step.is_wait && step.command.kind == CommandKind::kCalibrate)
    calibration_.Start(truth.X_PO.translation());
}

bool ScenarioProbes::Observe(const Scenario& sc, double t_s, const sim::GroundTruth& truth,
                             const Daemon& daemon, const ScenarioDriver& driver) {
  calibration_.Observe(truth.X_PO.translation(),
                       driver.InFlight(CommandKind::kCalibrate).has_value());
  brackets_.Observe(daemon.supervisor().face_bracket_in_flight(),
                    driver.InFlight(CommandKind::kSwitchFace), sc, truth);
  if (rotation_) rotation_->Observe(truth.V_PO.tail<3>());
  forces_.Observe(truth);
  links_.Observe(t_s, *model_, truth);
  return drop_.Observe(t_s, truth, releasing_);
}

void ScenarioProbes::Finish(const Scenario& sc, const Daemon& daemon, const sim::GroundTruth& truth,
                            ScenarioResult* r) const {
  const Pose& X_PO = truth.X_PO;
  r->translation_m = X_PO.translation() - X_PO0_.translation();
  r->final_object_position_m = X_PO.translation();
  r->expected_object_centre_m = daemon.supervisor().expected_object_centre_P();
  r->rotation_angle_rad = Eigen::AngleAxisd(X_PO0_.linear().transpose() * X_PO.linear()).angle();
  r->rotation_commanded_rad = axis_.commanded_rad;
  if (rotation_) {
    r->rotation_about_axis_rad = rotation_->about_axis_rad();
    r->rotation_axis_P = axis_.axis_P;
    r->off_axis_rotation_rad = rotation_->off_axis_rad();
  }
  if (r->rotation_commanded_rad)  // only with an axis, so with a rotation probe
    r->rotation_error_rad = rotation_->about_axis_rad() - *r->rotation_commanded_rad;
  const DropProbe::Result& drop = drop_.result();
  r->dropped = drop.dropped;
  r->dropped_at_s = drop.at_s;
  r->drop_cause = drop.cause;
  r->drop_reason = drop.reason;
  r->lifted_height_m = drop.lifted_height_m;
  r->max_pad_force_n = forces_.max_pad_force_n();
  r->max_finger_normal_force_n = forces_.max_finger_normal_force_n();
  r->link_contacts = links_.pairs();
  r->link_contact_ticks = links_.ticks();
  if (cube_half_width_m_) {
    r->final_contact_faces = ContactFaces(truth, *cube_half_width_m_);
    r->cube_orientation = MeasureCubeOrientation(daemon, X_PO);
  }
  r->face_switches = FaceSwitchOutcomes(sc, r->final_contact_faces, r->dropped,
                                        daemon.supervisor().edge_detected(),
                                        daemon.supervisor().edge_retries(), brackets_);
}

}  // namespace tactus::app
