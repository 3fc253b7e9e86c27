// The summary of a scenario run as one JSON object (docs/scenarios.md
// "Summary"): its keys and their order are part of the interface.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario_run.h"
#include "tactus/build_info.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/zero_offset_calibration.h"

namespace tactus::app {
namespace {

using control::CommandKind;
using json = nlohmann::ordered_json;

json Vec(const Vector3& v) { return json::array({v.x(), v.y(), v.z()}); }

json Opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// 24 joint values, arm by arm.
json JointsJson(const control::BenchJoints& b) {
  json a = json::array();
  for (const auto& q : b) a.push_back(std::vector<double>(q.data(), q.data() + 6));
  return a;
}

// The loop's own fixed bins (DurationHistogram), from the first to the last
// non-empty one: counts[k] samples in [edges_us[k], edges_us[k + 1]).
json HistogramJson(const control::DurationHistogram& h) {
  using H = control::DurationHistogram;
  int first = -1, last = -1;
  for (int b = 0; b < H::kNumBins; ++b)
    if (h.bin_count(b) != 0) {
      if (first < 0) first = b;
      last = b;
    }
  json edges = json::array(), counts = json::array();
  for (int b = first; first >= 0 && b <= last; ++b) {
    edges.push_back(H::BinLowerEdgeNs(b) / 1e3);
    counts.push_back(h.bin_count(b));
  }
  if (first >= 0) edges.push_back(H::BinLowerEdgeNs(last + 1) / 1e3);
  return {{"edges_us", edges},
          {"counts", counts},
          {"overflow", h.bin_count(H::kNumBins)},
          {"max_us", static_cast<double>(h.max_ns()) / 1e3}};
}

json FileEntry(const std::string& role, const std::string& path) {
  return {{"role", role},
          {"path", std::filesystem::weakly_canonical(path).string()},
          {"sha256", Sha256File(path)}};
}

json StepJson(std::size_t i, const StepReport& s, const ScenarioStep& st) {
  json j = {{"index", i + 1}, {"name", s.name}, {"line", s.line}, {"result", s.result}};
  if (!s.detail.empty()) j["detail"] = s.detail;
  if (s.sent_s >= 0) j["sent_s"] = s.sent_s;
  if (s.completed_s >= 0) j["completed_s"] = s.completed_s;
  // What a motion step commanded, for plotting the achieved motion against it.
  if (!st.is_wait && st.command.kind == CommandKind::kRotate)
    j["command"] = {{"axis", Vec(st.command.rotate.axis_unit)},
                    {"angle_rad", st.command.rotate.angle_rad}};
  else if (!st.is_wait && st.command.kind == CommandKind::kTranslate)
    j["command"] = {{"displacement_m", Vec(st.command.displacement_m)}};
  if (s.seq != 0) {
    j["seq"] = s.seq;
    j["ack"] = s.acked ? json{{"accepted", s.accepted}, {"code", s.code}, {"reason", s.reason}}
                       : json(nullptr);
  }
  return j;
}

json StepsJson(const Scenario& sc, const ScenarioResult& r) {
  json steps = json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i)
    steps.push_back(StepJson(i, r.steps[i], sc.steps[i]));
  return steps;
}

json CubeOrientationJson(const std::optional<ScenarioResult::CubeOrientationOutcome>& co) {
  if (!co) return nullptr;
  const auto& o = *co;
  return {{"source", o.by_touch ? "touch" : "dead_reckoning"},
          {"belief_error_rad", o.belief_error_rad},
          {"plans_measured", o.measured},
          {"plans_corrected", o.corrected},
          {"plans_not_measured", o.unmeasured},
          {"largest_correction_rad", o.largest_correction_rad},
          {"last_step_change_rad", o.last_step_change_rad},
          {"touch_now_error_rad", Opt(o.touch_now_error_rad)},
          {"touch_now_why", o.touch_now_why}};
}

json BracketsJson(const std::vector<ScenarioResult::FaceSwitchOutcome::Bracket>& brackets) {
  json out = json::array();
  for (const auto& b : brackets)
    out.push_back({{"face", b.face},
                   {"commanded_m", b.commanded_m},
                   {"touching_at_end", b.touching_at_end},
                   {"along_edge_m", b.touching_at_end ? json(b.along_edge_m) : json(nullptr)},
                   {"off_edge_m", b.touching_at_end ? json(b.off_edge_m) : json(nullptr)}});
  return out;
}

json FaceSwitchesJson(const std::vector<ScenarioResult::FaceSwitchOutcome>& outcomes) {
  json face_switches = json::array();
  for (const auto& o : outcomes)
    face_switches.push_back({{"finger", o.finger},
                             {"to_face", o.to_face},
                             {"final_face", o.final_face},
                             {"completed", o.completed},
                             {"edge_felt", o.edge_felt},
                             {"approach_retries", o.approach_retries},
                             {"brackets", BracketsJson(o.brackets)}});
  return face_switches;
}

json FaultsJson(std::uint32_t faults) {
  json names = json::array();
  const std::pair<std::uint32_t, const char*> kFaultNames[] = {
      {control::kFaultEStop, "e-stop"},      {control::kFaultBoardLost, "board-lost"},
      {control::kFaultStreamer, "streamer"}, {control::kFaultPositionError, "position-error"},
      {control::kFaultAbort, "abort"},       {control::kFaultPlan, "plan"},
      {control::kFaultOverrun, "overrun"},   {control::kFaultForce, "force"},
      {control::kFaultAcquire, "acquire"},   {control::kFaultDrop, "drop"},
      {control::kFaultEdge, "edge"},         {control::kFaultPad, "pad"}};
  for (const auto& [bit, name] : kFaultNames)
    if ((faults & bit) != 0) names.push_back(name);
  return names;
}

// The controller's zero offsets against the truth δ, per joint and where it
// puts the fingertips at the acquisition pose, before and after calibrating.
struct CalibrationErrors {
  control::BenchJoints error{};  // δ − the controller's offsets [rad]
  double sum_err = 0.0, sum_unc = 0.0, sum_all = 0.0, max_err = 0.0;
  json tip_err = json::array(), tip_unc = json::array();
  json shape_after, shape_before;
};

CalibrationErrors MeasureCalibrationErrors(const DaemonConfig& cfg,
                                           const control::BenchJoints& offsets,
                                           const control::BenchJoints& controller) {
  const kinematics::BenchKinematics kin = kinematics::LoadBenchKinematics(cfg.bench_file);
  const kinematics::FingertipTarget& acq = kin.Acquisition(cfg.acquire.Grasp());
  JointVector q_acq = JointVector::Zero();
  kinematics::NearestSolution(kin.model, kinematics::SolveIk(kin.model, acq.X_Sf, kin.ik),
                              JointVector::Zero(), {}, &q_acq);
  CalibrationErrors c;
  std::array<Vector3, 4> p_true, e_after, e_before;
  for (std::size_t a = 0; a < 4; ++a) {
    c.error[a] = offsets[a] - controller[a];
    for (int j = 0; j < 6; ++j) {
      c.sum_all += c.error[a][j] * c.error[a][j];
      if (j == 5) continue;  // the tool roll does not move the fingertip
      c.sum_err += c.error[a][j] * c.error[a][j];
      c.sum_unc += offsets[a][j] * offsets[a][j];
      c.max_err = std::max(c.max_err, std::abs(c.error[a][j]));
    }
    // Where the finger centre truly is at the acquisition pose, against
    // where the controller believes it: before and after.
    const auto tip = [&](const JointVector& q) {
      return kinematics::FingerCentreInPalm(kin, static_cast<int>(a), q);
    };
    p_true[a] = tip(q_acq + offsets[a]);
    e_after[a] = p_true[a] - tip(q_acq + controller[a]);
    e_before[a] = p_true[a] - tip(q_acq);
    c.tip_err.push_back(e_after[a].norm());
    c.tip_unc.push_back(e_before[a].norm());
  }
  // Less the rigid motion of the whole hand, which touches cannot see and
  // which does not change the grasp (docs/calibration.md).
  c.shape_after = kinematics::GraspShapeErrors(p_true, e_after);
  c.shape_before = kinematics::GraspShapeErrors(p_true, e_before);
  return c;
}

// The controller's calibration against the truth (docs/calibration.md): only
// when it has one (a calibration file, calibrate, or the oracle).
json CalibrationJson(const Scenario& sc, const ScenarioRig& rig, const ScenarioResult& r,
                     double max_object_displacement_m) {
  bool has_calibration = r.calibrations > 0;
  for (const auto& q : r.controller_zero_offsets_rad) has_calibration |= !q.isZero();
  if (!has_calibration) return nullptr;
  const CalibrationErrors c =
      MeasureCalibrationErrors(rig.config(), rig.zero_offsets_rad(), r.controller_zero_offsets_rad);
  const Daemon::CalibrationReport calibration = rig.daemon().calibration();
  const kinematics::ZeroOffsetEstimate& est = calibration.estimate;
  const bool ran = r.calibrations > 0;
  return {{"source", ran                              ? "calibrate"
                     : sc.oracle_zero_offset_fraction ? "oracle (test only)"
                                                      : "file"},
          {"oracle_fraction", Opt(sc.oracle_zero_offset_fraction)},
          {"runs", r.calibrations},
          {"touches", calibration.touches.size()},
          {"iterations", est.iterations},
          {"rms_residual_m", est.rms_residual_m},
          {"rms_residual_before_m", est.rms_residual_before_m},
          {"centre_estimate_m", ran ? Vec(est.centre_P) : json(nullptr)},
          {"centre_truth_m", Vec(rig.model().object.p_PoOo_P)},
          {"distance_estimate_m", ran ? json(est.distance_m) : json(nullptr)},
          {"controller_zero_offsets_rad", JointsJson(r.controller_zero_offsets_rad)},
          {"sigma_rad", ran ? JointsJson(est.sigma_rad) : json(nullptr)},
          {"error_rad", JointsJson(c.error)},
          {"rms_error_j1_5_rad", std::sqrt(c.sum_err / 20.0)},
          {"max_abs_error_j1_5_rad", c.max_err},
          {"rms_uncalibrated_j1_5_rad", std::sqrt(c.sum_unc / 20.0)},
          {"rms_error_all_rad", std::sqrt(c.sum_all / 24.0)},
          {"fingertip_error_m", c.tip_err},
          {"fingertip_error_uncalibrated_m", c.tip_unc},
          {"grasp_shape_error_m", c.shape_after},
          {"grasp_shape_error_uncalibrated_m", c.shape_before},
          {"max_object_displacement_m", max_object_displacement_m},
          {"saved_to", calibration.saved_to.empty() ? json(nullptr) : json(calibration.saved_to)}};
}

json ObjectJson(const Scenario& sc, const ScenarioRig& rig, const ScenarioProbes& probes,
                const ScenarioResult& r) {
  const sim::ObjectModel& object = rig.model().object;
  const bool sphere = object.shape == sim::ObjectShape::kSphere;
  const std::optional<Vector3>& axis_P = probes.axis().axis_P;
  return {{"name", AcquireObjectName(sc.object)},
          {"grasp", rig.config().acquire.Grasp()},
          {"yaw_rad", object.yaw_rad},
          {"mass_kg", object.mass_kg},
          {"stiffness_n_m", object.material.stiffness_n_m},
          {"mu", object.material.mu},
          {"radius_m", sphere ? json(object.radius_m) : json(nullptr)},
          {"half_extents_m", sphere ? json(nullptr) : Vec(object.half_extents_m)},
          {"translation_m", Vec(r.translation_m)},
          {"translation_norm_m", r.translation_m.norm()},
          {"rotation_angle_rad", r.rotation_angle_rad},
          {"rotation_axis", axis_P ? Vec(*axis_P) : json(nullptr)},
          {"rotation_about_axis_rad", Opt(r.rotation_about_axis_rad)},
          {"rotation_commanded_rad", Opt(r.rotation_commanded_rad)},
          {"rotation_error_rad", Opt(r.rotation_error_rad)},
          {"off_axis_rotation_rad", axis_P ? json(r.off_axis_rotation_rad) : json(nullptr)},
          {"final_position_m", Vec(r.final_object_position_m)},
          {"expected_centre_m", Vec(r.expected_object_centre_m)},
          {"lifted_height_m", Opt(r.lifted_height_m)},
          {"dropped", r.dropped},
          {"dropped_at_s", r.dropped ? json(r.dropped_at_s) : json(nullptr)},
          {"drop_cause", r.dropped ? json(r.drop_cause) : json(nullptr)},
          {"drop_reason", r.drop_reason},
          {"drop_below_m", probes.drop_criteria().below_seat_m},
          {"contact_faces", sphere ? json(nullptr) : json(r.final_contact_faces)},
          {"face_switches", FaceSwitchesJson(r.face_switches)},
          {"orientation_estimate", CubeOrientationJson(r.cube_orientation)}};
}

json DefinitionsJson(const Scenario& sc, const ScenarioRig& rig, const ScenarioProbes& probes) {
  const MeasurementAxis& axis = probes.axis();
  const DropCriteria& drop = probes.drop_criteria();
  return {{"rotation",
           {{"measure",
             "unwrapped trapezoid integral over each control tick of the object's ground-truth "
             "angular velocity (palm frame) projected on the axis; off-axis: norm of the integral "
             "of the perpendicular part"},
            {"axis", axis.axis_P ? Vec(*axis.axis_P) : json(nullptr)},
            {"axis_source", axis.source ? json(axis.source) : json(nullptr)},
            {"period_s", rig.period_s()}}},
          {"dropped",
           {{"below_seat_m", drop.below_seat_m},
            {"below_lifted_m", sc.drop_below_lifted_m},
            {"min_fingers", sc.drop_min_fingers},
            {"grace_s", sc.drop_grace_s}}}};
}

json SuccessJson(const Scenario& sc, const ScenarioResult& r) {
  return {{"passed", r.success},
          {"detail", r.success_detail},
          {"criterion",
           {{"completed", sc.success.completed},
            {"not_dropped", sc.success.not_dropped},
            {"max_error_rad", sc.success.max_error_rad}}}};
}

json ReconfigurationsJson(const control::Supervisor::ReconfigurationCounts& c) {
  return {{"rolled", c.rolled},
          {"regrasped", c.regrasped},
          {"rolls_refused", c.rolls_refused},
          {"regrasps_skipped", c.regrasps_skipped}};
}

json ComplianceJson(const ScenarioResult& r) {
  return {{"used_m_per_v", r.compliance_used_m_per_v},
          {"measured", r.compliance_measured},
          {"measured_m_per_v",
           r.compliance_measured ? json(r.compliance_measured_m_per_v) : json(nullptr)},
          {"samples", r.compliance_samples},
          {"seed_index_per_v",
           r.compliance_measured ? json(r.compliance_seed_index_per_v) : json(nullptr)}};
}

json LoopJson(const ScenarioResult& r, const Daemon& daemon) {
  auto us = [](std::int64_t ns) { return static_cast<double>(ns) / 1e3; };
  return {{"ticks", r.loop.ticks},
          {"overruns", r.loop.overruns},
          {"compute_p50_us", us(r.loop.compute_p50_ns)},
          {"compute_p99_us", us(r.loop.compute_p99_ns)},
          {"compute_max_us", us(r.loop.compute_max_ns)},
          {"compute_histogram", HistogramJson(daemon.loop_stats().compute)}};
}

json ProvenanceJson(const Scenario& sc, const ScenarioRig& rig, const ScenarioResult& r) {
  const DaemonConfig& cfg = rig.config();
  json files =
      json::array({FileEntry("scenario", sc.file), FileEntry("daemon_config", cfg.file),
                   FileEntry("bench", cfg.bench_file), FileEntry("boards", cfg.boards_file)});
  return {{"tactus_version", build_info::kVersion},
          {"git_revision", build_info::kGitRevision},
          {"seed", r.seed},
          {"config",
           {{"rate_hz", cfg.control.rate_hz},
            {"pad_noise_sigma_v", rig.model().pads.noise_sigma_v},
            {"pad_profile", rig.model().pad_truth.name},
            {"link_collisions", rig.model().link_collisions},
            {"zero_offset_error_rad", JointsJson(sc.zero_offset_error_rad)},
            {"perturb",
             {{"zero_offset_bound_rad", Opt(sc.perturb_zero_offset_rad)},
              {"zero_offsets_rad", JointsJson(r.zero_offsets_rad)}}}}},
          {"files", files}};
}

// The simulator's arm link contacts (docs/sim.md, "Link collisions").
json LinkContactsJson(const ScenarioResult& r) {
  json pairs = json::array();
  for (const auto& p : r.link_contacts)
    pairs.push_back({{"pair", p.what},
                     {"first_s", p.first_s},
                     {"last_s", p.last_s},
                     {"ticks", p.ticks},
                     {"max_depth_m", p.max_depth_m}});
  return {{"ticks", r.link_contact_ticks}, {"pairs", pairs}};
}

}  // namespace

std::string BuildSummaryJson(const Scenario& sc, const ScenarioRig& rig,
                             const ScenarioProbes& probes, const ScenarioResult& r) {
  const json summary = {
      {"scenario", sc.name},
      {"outcome", r.outcome},
      {"failed_step", r.failed_step < 0 ? json(nullptr) : json(r.failed_step + 1)},
      {"reason", r.reason},
      {"steps", StepsJson(sc, r)},
      {"heartbeats", r.heartbeats},
      {"object", ObjectJson(sc, rig, probes, r)},
      {"definitions", DefinitionsJson(sc, rig, probes)},
      {"success", SuccessJson(sc, r)},
      {"calibration", CalibrationJson(sc, rig, r, probes.calibrate_max_displacement_m())},
      {"reconfigurations", ReconfigurationsJson(r.reconfigurations)},
      {"compliance", ComplianceJson(r)},
      {"max_pad_force_n", r.max_pad_force_n},
      {"max_finger_normal_force_n", r.max_finger_normal_force_n},
      {"link_contacts", LinkContactsJson(r)},
      {"sim_time_s", r.sim_time_s},
      {"ticks", r.ticks},
      {"final_state", control::SupervisorStateName(r.final_state)},
      {"faults", FaultsJson(r.faults)},
      {"ode_messages", r.ode_messages},
      {"csv", r.csv_file.empty() ? json(nullptr) : json(r.csv_file)},
      {"wall_time_s", r.wall_time_s},
      {"loop", LoopJson(r, rig.daemon())},
      {"provenance", ProvenanceJson(sc, rig, r)}};
  return summary.dump(2);
}

}  // namespace tactus::app
