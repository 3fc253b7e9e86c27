// The scenario runner: tactusd in lockstep, driven over memq:// LCM as a
// client would drive it, measured from the simulated bench's ground truth.
#include "tactus/app/scenario.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <tactus_lcm/command_ack_t.hpp>

#include "tactus/app/daemon.h"
#include "tactus/build_info.h"
#include "tactus/comms/command_codec.h"
#include "tactus/comms/wire.h"
#include "tactus/core/error.h"
#include "tactus/planning/face_switch.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/zero_offset_calibration.h"
#include "tactus/sim/sim_model.h"

namespace tactus::app {
namespace {

using control::CommandKind;
using control::SupervisorState;
using json = nlohmann::ordered_json;

constexpr std::int64_t kScenarioClientId = 7001;  // any nonzero id; one client per run
constexpr double kDefaultDropMargin_m = 0.05;     // below its resting centre: off its seat

const char* StateName(SupervisorState s) { return control::SupervisorStateName(s); }

// The planner's refusals that ended a motion: all of them less the refused
// rolls that the supervisor replaced by a regrasp (decision 49).
std::uint64_t UnrecoveredRefusals(const Daemon& daemon) {
  return daemon.plan_refusals() -
         static_cast<std::uint64_t>(daemon.supervisor().reconfigurations().rolls_refused);
}

// Per-step bookkeeping while running.
struct StepRun {
  bool sent = false, finished = false;
  bool saw_motion = false;
  std::uint64_t refusals_at_send = 0;  // UnrecoveredRefusals when it was sent
  double ready_s = -1.0;  // when its trigger's precondition held (timeout counts from here)
};

// Appended after the object pose (docs/scenarios.md): per finger the tip-ball
// centre F in the palm and the object frame, then whether it touches the object
// and the contact point in the object frame (nan when not touching). All from
// the simulator's ground truth (ODE's tip geom), not the controller's FK.
void WriteFingertipColumns(std::ostream& out, const sim::GroundTruth& truth) {
  char buf[64];
  const Pose X_OP = truth.X_PO.inverse();
  auto put = [&](const Vector3& p) {
    for (int k = 0; k < 3; ++k) {
      std::snprintf(buf, sizeof buf, ",%.9g", p[k]);
      out << buf;
    }
  };
  for (const auto& f : truth.fingers) put(f.X_PF_ball.translation());
  for (const auto& f : truth.fingers) put(X_OP * f.X_PF_ball.translation());
  for (const auto& f : truth.fingers) {
    out << ',' << (f.touching_object ? 1 : 0);
    if (f.touching_object)
      put(X_OP * f.p_contact_P);
    else
      out << ",nan,nan,nan";
  }
}

// One CSV row: time, state, faults, 24 joints, 24 counts, 24 pad volts, object
// pose, fingertips.
void WriteCsvRow(std::ostream& out, double t, SupervisorState s, std::uint32_t faults,
                 const Daemon& d, const sim::SimBench& bench) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f,%s,%u", t, StateName(s), faults);
  out << buf;
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 6; ++j) {
      std::snprintf(buf, sizeof buf, ",%.9g",
                    d.supervisor().joints()[static_cast<std::size_t>(f)][j]);
      out << buf;
    }
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 6; ++j)
      out << ','
          << d.supervisor().counts()[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)];
  std::array<std::array<double, sim::kPadsPerFinger>, sim::kNumArms> pads{};
  const auto& wiring = bench.model().wiring.analog;
  for (int b = 0; b < sim::kNumBoards; ++b)
    for (int ch = 0; ch < sim::kAnalogPerBoard; ++ch) {
      const auto& w = wiring[static_cast<std::size_t>(b)][static_cast<std::size_t>(ch)];
      pads[static_cast<std::size_t>(w.finger)][static_cast<std::size_t>(w.pad)] =
          bench.analog_volts(b, ch);
    }
  for (const auto& finger : pads)
    for (const double v : finger) {
      std::snprintf(buf, sizeof buf, ",%.9g", v);
      out << buf;
    }
  const Pose& X_PO = bench.truth().X_PO;
  const Eigen::Quaterniond q(X_PO.linear());
  for (const double v : {X_PO.translation().x(), X_PO.translation().y(), X_PO.translation().z(),
                         q.w(), q.x(), q.y(), q.z()}) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out << buf;
  }
  WriteFingertipColumns(out, bench.truth());
  out << '\n';
}

json Vec(const Vector3& v) { return json::array({v.x(), v.y(), v.z()}); }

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

// Ground truth around a face switch's brackets (ScenarioResult::
// FaceSwitchOutcome::Bracket): the switching finger's contact on the cube
// (object frame) when the supervisor's bracket phase begins and when it ends.
class BracketMeter {
 public:
  using Bracket = ScenarioResult::FaceSwitchOutcome::Bracket;
  explicit BracketMeter(double half_width_m) : half_width_m_(half_width_m) {}

  // After every tick: `phase` is Supervisor::face_bracket_in_flight(), `step`
  // the switch-face step in flight.
  void Update(int phase, std::optional<std::size_t> step, const Scenario& sc,
              const sim::GroundTruth& truth) {
    if (phase == phase_) return;
    phase_ = phase;
    const planning::CubeGeometry cube(half_width_m_);  // only the cube has brackets
    const Pose X_OP = truth.X_PO.inverse();
    if (now_) {  // one ended: measure it
      const ScenarioStep& st = sc.steps[now_->step];
      const auto& ft = truth.fingers[static_cast<std::size_t>(now_->finger)];
      const Vector3 e_O = cube.face(now_->from_face)
                              .normal_out_O.cross(cube.face(st.command.to_face).normal_out_O);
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
    if (phase == 0 || !step) return;
    InFlight b;  // one starts
    b.step = *step;
    const std::uint8_t mask = sc.steps[*step].command.finger_mask;
    while (b.finger < 3 && ((mask >> b.finger) & 1u) == 0) ++b.finger;
    const auto& ft = truth.fingers[static_cast<std::size_t>(b.finger)];
    b.p_O = X_OP * ft.p_contact_P;
    b.face = planning::FaceUnderFinger(cube, truth.X_PO, ft.p_contact_P);
    if (phase == 1) from_face_ = b.face;  // the first bracket is on the switch's first face
    b.from_face = from_face_;
    if (ft.touching_object && b.from_face != 0) now_ = b;
  }

  // The brackets measured during step `step`.
  std::vector<Bracket> Of(std::size_t step) const {
    std::vector<Bracket> out;
    for (const auto& [s, b] : done_)
      if (s == step) out.push_back(b);
    return out;
  }

 private:
  struct InFlight {
    std::size_t step = 0;
    int finger = 0;  // 0-based
    int face = 0;
    int from_face = 0;
    Vector3 p_O = Vector3::Zero();
  };
  double half_width_m_;
  int phase_ = 0;
  int from_face_ = 0;
  std::optional<InFlight> now_;
  std::vector<std::pair<std::size_t, Bracket>> done_;
};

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

}  // namespace

std::string TrajectoryCsvHeader() {
  std::string h = "time_s,state,faults";
  for (int f = 1; f <= 4; ++f)
    for (int j = 1; j <= 6; ++j) h += ",q" + std::to_string(f) + "_" + std::to_string(j) + "_rad";
  for (int f = 1; f <= 4; ++f)
    for (int j = 1; j <= 6; ++j) h += ",counts" + std::to_string(f) + "_" + std::to_string(j);
  for (int f = 1; f <= 4; ++f)
    for (int k = 1; k <= 6; ++k) h += ",pad" + std::to_string(f) + "_" + std::to_string(k) + "_v";
  h += ",obj_x_m,obj_y_m,obj_z_m,obj_qw,obj_qx,obj_qy,obj_qz";
  // Fingertips (appended: the columns before keep their places).
  for (const char* frame : {"", "o"})
    for (int f = 1; f <= 4; ++f)
      for (const char* axis : {"x", "y", "z"})
        h += ",tip" + std::to_string(f) + "_" + frame + axis + "_m";
  for (int f = 1; f <= 4; ++f) {
    const std::string c = ",contact" + std::to_string(f);
    h += c + c + "_ox_m" + c + "_oy_m" + c + "_oz_m";
  }
  return h;
}

ScenarioResult RunScenario(const Scenario& sc, const ScenarioOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  DaemonConfig cfg = LoadDaemonConfig(sc.daemon_config_file);
  if (cfg.backend != "sim")
    throw ConfigError(sc.file + ": daemon_config: '" + sc.daemon_config_file + "' has backend '" +
                      cfg.backend +
                      "'; scenarios need the simulated bench (backend: sim) for ground truth");
  cfg.mode = "lockstep";
  cfg.lcm_url = "memq://";
  if (sc.seed) cfg.seed = *sc.seed;
  cfg.acquire_object = sc.object;
  if (!sc.grasp.empty()) cfg.acquire_grasp = sc.grasp;

  // The simulated bench as the scenario wants it; the controller keeps the file's calibration.
  sim::SimModel model = sim::LoadSimModel(cfg.bench_file);
  sim::SelectObject(model, sc.object);
  if (sc.finger_type) sim::SelectFingerType(model, *sc.finger_type);
  if (sc.ode_stepper)
    model.ode.stepper =
        *sc.ode_stepper == "exact" ? sim::OdeStepper::kExact : sim::OdeStepper::kQuick;
  if (sc.object_yaw_rad) model.object.yaw_rad = *sc.object_yaw_rad;
  if (sc.object_mass_kg) model.object.mass_kg = *sc.object_mass_kg;
  if (sc.object_stiffness_n_m) {
    auto& m = model.object.material;
    m.damping_n_s_m *= std::sqrt(*sc.object_stiffness_n_m / m.stiffness_n_m);
    m.stiffness_n_m = *sc.object_stiffness_n_m;
  }
  if (sc.pad_noise_sigma_v) model.pads.noise_sigma_v = *sc.pad_noise_sigma_v;
  // Perturbation: true joint = believed + δ, so the true motors are C⁻¹δ further
  // along than the encoders say; the fixed `zero_offset_error` reads the other way.
  const control::BenchJoints offsets =
      DrawZeroOffsets(cfg.seed, sc.perturb_zero_offset_rad.value_or(0.0));
  for (std::size_t a = 0; a < model.bench.drive.size(); ++a) {
    auto& drive = model.bench.drive[a];
    auto& enc = drive.encoders;
    const Vector6 dm = drive.coupling.MotorFromJoint() * offsets[a];
    for (std::size_t j = 0; j < 6; ++j) {
      const int i = static_cast<int>(j);
      enc.zero_counts[j] +=
          enc.sign[j] * enc.counts_per_rad[j] * (sc.zero_offset_error_rad[a][i] - dm[i]);
    }
  }

  // TEST-ONLY (feasibility): the controller is told a fraction of the truth.
  if (sc.oracle_zero_offset_fraction)
    for (std::size_t a = 0; a < offsets.size(); ++a)
      cfg.calibration.initial_offsets_rad[a] += *sc.oracle_zero_offset_fraction * offsets[a];

  auto node = std::make_shared<comms::LcmNode>("memq://");
  Daemon daemon(cfg, node, &model);
  if (sc.cube_orientation) {
    using Source = planning::CubeOrientationOptions::Source;
    daemon.set_cube_orientation_source(*sc.cube_orientation == "touch" ? Source::kTouch
                                                                       : Source::kDeadReckoning);
  }
  const sim::SimBench& bench = daemon.sim()->bench();
  const double period_s = 1.0 / cfg.rate_hz;

  ScenarioResult r;
  r.seed = cfg.seed;
  r.zero_offsets_rad = offsets;
  r.steps.resize(sc.steps.size());
  std::vector<StepRun> run(sc.steps.size());
  for (std::size_t i = 0; i < sc.steps.size(); ++i) {
    r.steps[i].name = sc.steps[i].name;
    r.steps[i].line = sc.steps[i].line;
    r.steps[i].result = "not-run";
  }

  std::int64_t seq = 0;
  node->Subscribe(daemon.channels().ack, [&](const void* data, std::size_t size) {
    tactus_lcm::command_ack_t a{};
    if (comms::DecodeFixed(data, size, &a) != comms::DecodeStatus::kOk ||
        a.client_id != kScenarioClientId)
      return;
    for (auto& s : r.steps)
      if (s.seq == a.seq && !s.acked) {
        s.acked = true;
        s.accepted = a.accepted;
        s.code = a.code;
        s.reason = reinterpret_cast<const char*>(a.reason);
      }
  });
  auto publish = [&](control::Command c) {
    c.client_id = kScenarioClientId;
    c.seq = ++seq;
    node->Publish(daemon.channels().command, comms::ToWire(c, 0));  // utime 0: reproducible bytes
    return c.seq;
  };

  std::ofstream csv;
  const int csv_every = std::max(1, static_cast<int>(std::lround(sc.csv_period_s / period_s)));
  if (!options.csv_path.empty()) {
    csv.open(options.csv_path);
    if (!csv) throw Error("cannot write the trajectory CSV '" + options.csv_path + "'");
    csv << TrajectoryCsvHeader() << '\n';
    r.csv_file = options.csv_path;
  }
  auto progress = [&](double t, const std::string& text) {
    if (options.progress == nullptr) return;
    std::size_t done = 0;
    for (const auto& s : run) done += s.finished;
    char head[64];
    std::snprintf(head, sizeof head, "scenario: [%8.3f s] %3zu%% ", t, 100 * done / run.size());
    *options.progress << head << text << '\n';
  };

  // Ground-truth tracking.
  const Pose X_PO0 = bench.truth().X_PO;
  const double drop_below_m =
      sc.drop_below_m.value_or(model.object.p_PoOo_P.z() - kDefaultDropMargin_m);
  // Measurement axis: the report's, else the rotate steps' common axis.
  std::optional<Vector3> axis_P = sc.rotation_axis_P;
  const char* axis_source = axis_P ? "report" : nullptr;
  bool rotates = false, common_axis = true;
  Vector3 rotate_axis = Vector3::Zero();
  for (const auto& st : sc.steps)
    if (!st.is_wait && st.command.kind == CommandKind::kRotate) {
      if (rotates && (st.command.rotate.axis_unit - rotate_axis).norm() > 1e-9) common_axis = false;
      rotate_axis = st.command.rotate.axis_unit;
      rotates = true;
    }
  if (!axis_P && rotates && common_axis) {
    axis_P = rotate_axis;
    axis_source = "command";
  }
  if (axis_P && rotates) {
    double commanded = 0.0;
    for (const auto& st : sc.steps)
      if (!st.is_wait && st.command.kind == CommandKind::kRotate)
        commanded += st.command.rotate.angle_rad * st.command.rotate.axis_unit.dot(*axis_P);
    r.rotation_commanded_rad = commanded;
  }
  double unsupported_since_s = -1.0;
  // Ground truth while a calibrate step is in flight: how far the touches
  // moved the ball on its stand.
  bool calibrating = false;
  Vector3 calibrate_start_P = Vector3::Zero();
  double calibrate_max_displacement_m = 0.0;
  double rotation_integral = 0.0;
  Vector3 off_axis_integral = Vector3::Zero();
  Vector3 w_prev = bench.truth().V_PO.tail<3>();

  BracketMeter brackets(model.object.half_extents_m.x());

  SupervisorState last_state = daemon.state();
  double next_heartbeat_s = 0.0;
  double end_at_s = -1.0;  // set when the steps are over: run settle_s more
  std::size_t next = 0;    // next step to send
  auto fail = [&](std::size_t i, const std::string& outcome, const std::string& result,
                  const std::string& why, double t) {
    run[i].finished = true;
    r.steps[i].result = result;
    r.steps[i].detail = why;
    if (r.outcome.empty()) {
      r.outcome = outcome;
      r.failed_step = static_cast<int>(i);
      r.reason = "step " + std::to_string(i + 1) + " (" + sc.steps[i].name + ", line " +
                 std::to_string(sc.steps[i].line) + "): " + why;
      progress(t, r.outcome + ": " + r.reason);
    }
  };

  progress(0.0, "'" + sc.name + "': " + std::to_string(sc.steps.size()) + " steps, seed " +
                    std::to_string(r.seed) + ", object " + sc.object);
  auto key_frame = [&](const std::string& label) {
    if (options.key_frame) options.key_frame(label, daemon);
  };
  key_frame("start");
  double next_frame_s = options.frame_period_s > 0.0 ? options.frame_period_s : -1.0;
  bool releasing = false;  // a release puts the object down on purpose: not below-lifted
  int frame_index = 0;
  for (;;) {
    const double now = daemon.time_s();
    const SupervisorState state = daemon.state();
    if (state != last_state) {
      progress(now, std::string("state ") + StateName(last_state) + " -> " + StateName(state));
      last_state = state;
    }

    // Completion of the steps in flight.
    for (std::size_t i = 0; i < next && r.outcome.empty(); ++i) {
      if (run[i].finished) continue;
      const ScenarioStep& st = sc.steps[i];
      StepReport& rep = r.steps[i];
      auto complete = [&] {
        run[i].finished = true;
        rep.completed_s = now;
        rep.result = "completed";
        progress(now, "step " + std::to_string(i + 1) + " " + st.name + " completed");
        char label[64];
        std::snprintf(label, sizeof label, "step%02zu_%s", i + 1, st.name.c_str());
        key_frame(label);
      };
      if (st.is_wait) {
        if (now >= rep.sent_s + st.duration_s) complete();
      } else if (rep.acked) {
        const CommandKind k = st.command.kind;
        if (!rep.accepted) {
          if (st.expect_rejected)
            complete();
          else
            fail(i, "failed", "failed",
                 "refused (code " + std::to_string(rep.code) + "): " + rep.reason, now);
        } else if (st.expect_rejected) {
          fail(i, "failed", "failed", "accepted, but the scenario expects a refusal", now);
        } else if (control::IsMotion(k)) {
          if (state == SupervisorState::kMoving || state == SupervisorState::kStopping)
            run[i].saw_motion = true;
          if (UnrecoveredRefusals(daemon) > run[i].refusals_at_send && i + 1 == next &&
              state == SupervisorState::kIdle) {
            fail(i, "failed", "failed", "planning refused: " + daemon.last_plan_refusal(), now);
          } else if (run[i].saw_motion && state == SupervisorState::kIdle) {
            complete();
          } else if (run[i].saw_motion && state != SupervisorState::kMoving &&
                     state != SupervisorState::kStopping) {
            if (i + 1 < next) {  // a later step (hold, e-stop, ...) stopped it on purpose
              run[i].finished = true;
              rep.completed_s = now;
              rep.result = "interrupted";
              rep.detail = std::string("ended in ") + StateName(state) + " after a later step";
            } else {
              fail(i, "failed", "failed", std::string("motion ended in state ") + StateName(state),
                   now);
            }
          }
        } else if (k == CommandKind::kHold) {
          if (state == SupervisorState::kHolding) complete();
        } else if (k == CommandKind::kEStop) {
          if (state == SupervisorState::kFault) complete();
        } else if (k == CommandKind::kAbort) {
          if (state == SupervisorState::kAborted) complete();
        } else {
          complete();  // enable, reset, set-parameter: done when accepted
        }
      }
      if (!run[i].finished && now - run[i].ready_s > st.timeout_s)
        fail(i, "timeout", "timeout",
             "not complete " + std::to_string(st.timeout_s) + " s after it was due", now);
    }
    // Steps interrupted by a later one no longer block "after previous".
    if (r.outcome.empty() && next < sc.steps.size()) {
      const ScenarioStep& st = sc.steps[next];
      const bool prev_sent = next == 0 || run[next - 1].sent;
      const bool prev_done = next == 0 || run[next - 1].finished;
      StepRun& sr = run[next];
      bool go = false;
      switch (st.trigger) {
        case StepTrigger::kAfterPrevious:
          if (prev_done && sr.ready_s < 0) sr.ready_s = now;
          go = prev_done;
          break;
        case StepTrigger::kAtTime:
          if (prev_sent && now >= st.at_s && sr.ready_s < 0) sr.ready_s = now;
          go = prev_sent && now >= st.at_s;
          break;
        case StepTrigger::kWhenState:
          if (prev_sent && sr.ready_s < 0) sr.ready_s = now;
          go = prev_sent && state == st.when_state;
          break;
      }
      if (go) {
        sr.sent = true;
        sr.refusals_at_send = UnrecoveredRefusals(daemon);
        if (st.command.kind == CommandKind::kRelease) releasing = true;
        if (!st.is_wait && st.command.kind == CommandKind::kCalibrate) {
          calibrating = true;
          calibrate_start_P = bench.truth().X_PO.translation();
        }
        r.steps[next].sent_s = now;
        if (!st.is_wait) r.steps[next].seq = publish(st.command);
        progress(now,
                 "step " + std::to_string(next + 1) + "/" + std::to_string(sc.steps.size()) + " " +
                     st.name +
                     (st.is_wait ? "" : " sent (seq " + std::to_string(r.steps[next].seq) + ")"));
        ++next;
      } else if (sr.ready_s >= 0 && now - sr.ready_s > st.timeout_s) {
        fail(next, "timeout", "timeout",
             st.trigger == StepTrigger::kWhenState
                 ? std::string("state ") + StateName(st.when_state) + " not reached in " +
                       std::to_string(st.timeout_s) + " s"
                 : "not sent in time",
             now);
      }
    }
    bool all_done = next == sc.steps.size();
    for (std::size_t i = 0; i < next; ++i) all_done = all_done && run[i].finished;
    if (end_at_s < 0 && (all_done || !r.outcome.empty())) end_at_s = now + sc.settle_s;
    if (end_at_s >= 0 && now >= end_at_s) break;
    if (now >= sc.max_time_s && r.outcome.empty()) {
      std::size_t i = 0;
      while (i < sc.steps.size() && run[i].finished) ++i;
      fail(std::min(i, sc.steps.size() - 1), "timeout", "timeout",
           "scenario max_time_s " + std::to_string(sc.max_time_s) + " s reached", now);
      break;
    }

    // A client holding a motion lease keeps it alive.
    bool motion_in_flight = false;
    for (std::size_t i = 0; i < next; ++i)
      motion_in_flight |=
          !run[i].finished && !sc.steps[i].is_wait && control::IsMotion(sc.steps[i].command.kind);
    if (motion_in_flight && r.outcome.empty() && now >= next_heartbeat_s) {
      control::Command hb;
      hb.kind = CommandKind::kHeartbeat;
      publish(hb);
      ++r.heartbeats;
      next_heartbeat_s = now + sc.heartbeat_period_s;
    }

    daemon.StepLockstep();
    if (next_frame_s > 0.0 && daemon.time_s() >= next_frame_s) {
      char label[32];
      std::snprintf(label, sizeof label, "frame%04d", frame_index++);
      key_frame(label);
      next_frame_s += options.frame_period_s;
    }

    // Ground truth after the step.
    const sim::GroundTruth& truth = bench.truth();
    if (calibrating) {
      calibrate_max_displacement_m = std::max(
          calibrate_max_displacement_m, (truth.X_PO.translation() - calibrate_start_P).norm());
      bool in_flight = false;
      for (std::size_t i = 0; i < next; ++i)
        in_flight |= !run[i].finished && !sc.steps[i].is_wait &&
                     sc.steps[i].command.kind == CommandKind::kCalibrate;
      calibrating = in_flight;
    }
    // The switch step in flight, if any (for a face switch's brackets).
    std::optional<std::size_t> switching;
    for (std::size_t i = 0; i < next && !switching; ++i)
      if (!run[i].finished && !sc.steps[i].is_wait &&
          sc.steps[i].command.kind == CommandKind::kSwitchFace)
        switching = i;
    brackets.Update(daemon.supervisor().face_bracket_in_flight(), switching, sc, truth);
    const Vector3 w = truth.V_PO.tail<3>();
    if (axis_P) {
      const Vector3 dtheta = 0.5 * (w + w_prev) * period_s;  // trapezoid over the tick
      const double about = dtheta.dot(*axis_P);
      rotation_integral += about;
      off_axis_integral += dtheta - about * *axis_P;
    }
    w_prev = w;
    int touching = 0;
    for (const auto& f : truth.fingers) {
      touching += f.touching_object ? 1 : 0;
      r.max_finger_normal_force_n = std::max(r.max_finger_normal_force_n, f.normal_force_n);
      for (const double p : f.pad_forces_n) r.max_pad_force_n = std::max(r.max_pad_force_n, p);
    }
    const double t_after = daemon.time_s();
    if (!r.dropped) {
      // docs/scenarios.md "Measurements": the object left the fingers.
      const double z = truth.X_PO.translation().z();
      const bool off_support = truth.support_contacts == 0;
      if (off_support && touching >= sc.drop_min_fingers)
        r.lifted_height_m = std::max(r.lifted_height_m.value_or(z), z);
      auto drop = [&](const char* cause, double at_s, const std::string& why) {
        r.dropped = true;
        r.dropped_at_s = at_s;
        r.drop_cause = cause;
        r.drop_reason = why;
      };
      if (z < drop_below_m) {
        drop("below-seat", t_after, "object centre below " + std::to_string(drop_below_m) + " m");
      } else if (r.lifted_height_m && !releasing &&
                 z < *r.lifted_height_m - sc.drop_below_lifted_m) {
        drop("below-lifted", t_after,
             "object centre " + std::to_string(sc.drop_below_lifted_m) +
                 " m below its highest held height " + std::to_string(*r.lifted_height_m) + " m");
      } else if (off_support && touching < sc.drop_min_fingers) {
        if (unsupported_since_s < 0) unsupported_since_s = t_after;
        if (t_after - unsupported_since_s >= sc.drop_grace_s)
          drop("fingers-lost", unsupported_since_s,
               "off its support with " + std::to_string(touching) + " finger(s) touching for " +
                   std::to_string(sc.drop_grace_s) + " s");
      } else {
        unsupported_since_s = -1.0;
      }
      if (r.dropped) progress(t_after, "object dropped: " + r.drop_reason);
    }
    if (csv.is_open() && daemon.tick() % csv_every == 0)
      WriteCsvRow(csv, t_after, daemon.state(), daemon.supervisor().faults(), daemon, bench);
  }
  if (r.outcome.empty()) r.outcome = "completed";
  key_frame("end");

  // Summary from ground truth and the daemon.
  const Pose& X_PO = bench.truth().X_PO;
  r.translation_m = X_PO.translation() - X_PO0.translation();
  r.final_object_position_m = X_PO.translation();
  r.expected_object_centre_m = daemon.supervisor().expected_object_centre_P();
  r.rotation_angle_rad = Eigen::AngleAxisd(X_PO0.linear().transpose() * X_PO.linear()).angle();
  if (axis_P) {
    r.rotation_about_axis_rad = rotation_integral;
    r.off_axis_rotation_rad = off_axis_integral.norm();
  }
  if (r.rotation_commanded_rad)
    r.rotation_error_rad = rotation_integral - *r.rotation_commanded_rad;
  // Face switches, from ground truth: the face each fingertip touches now
  // (the face whose outward normal is most along the contact point in O).
  if (model.object.shape != sim::ObjectShape::kSphere) {
    const planning::CubeGeometry cube(model.object.half_extents_m.x());
    for (std::size_t f = 0; f < 4; ++f) {
      const auto& ft = bench.truth().fingers[f];
      r.final_contact_faces[f] =
          ft.touching_object ? planning::FaceUnderFinger(cube, X_PO, ft.p_contact_P) : 0;
    }
  }
  if (model.object.shape != sim::ObjectShape::kSphere) {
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
    r.cube_orientation = o;
  }
  for (const auto& st : sc.steps)
    if (!st.is_wait && st.command.kind == CommandKind::kSwitchFace) {
      ScenarioResult::FaceSwitchOutcome o;
      int f = 0;
      while (f < 3 && ((st.command.finger_mask >> f) & 1u) == 0) ++f;
      o.finger = f + 1;
      o.to_face = st.command.to_face;
      o.final_face = r.final_contact_faces[static_cast<std::size_t>(f)];
      o.completed = o.final_face == o.to_face && !r.dropped;
      o.edge_felt = daemon.supervisor().edge_detected();
      o.approach_retries = daemon.supervisor().edge_retries();
      o.brackets = brackets.Of(static_cast<std::size_t>(&st - sc.steps.data()));
      r.face_switches.push_back(o);
    }
  // The scenario's success criterion (docs/scenarios.md "Success").
  r.success = true;
  auto unmet = [&](const std::string& why) {
    r.success = false;
    r.success_detail += (r.success_detail.empty() ? "" : "; ") + why;
  };
  if (sc.success.completed && r.outcome != "completed") unmet("outcome " + r.outcome);
  if (sc.success.not_dropped && r.dropped) unmet("dropped (" + r.drop_cause + ")");
  for (const auto& o : r.face_switches)
    if (!o.completed)
      unmet("finger " + std::to_string(o.finger) + " is on face " + std::to_string(o.final_face) +
            ", not face " + std::to_string(o.to_face));
  if (r.rotation_error_rad && !(std::abs(*r.rotation_error_rad) <= sc.success.max_error_rad))
    unmet("rotation error " + std::to_string(*r.rotation_error_rad) + " rad over " +
          std::to_string(sc.success.max_error_rad) + " rad");
  r.sim_time_s = daemon.time_s();
  r.ticks = daemon.tick();
  r.final_state = daemon.state();
  r.faults = daemon.supervisor().faults();
  r.ode_messages = bench.ode_message_count();
  r.loop = control::Summarize(daemon.loop_stats());
  const Daemon::CalibrationReport calibration = daemon.calibration();
  r.controller_zero_offsets_rad = calibration.applied_rad;
  r.calibrations = calibration.runs;
  r.reconfigurations = daemon.supervisor().reconfigurations();
  const contact::GraspComplianceFit& fit = daemon.supervisor().compliance_fit();
  r.compliance_used_m_per_v = daemon.supervisor().object_compliance_m_per_v();
  r.compliance_measured = fit.valid();
  r.compliance_measured_m_per_v = fit.compliance_m_per_v();
  r.compliance_samples = fit.samples();
  r.compliance_seed_index_per_v = fit.seed_index_per_v();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  json steps = json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const StepReport& s = r.steps[i];
    json j = {{"index", i + 1}, {"name", s.name}, {"line", s.line}, {"result", s.result}};
    if (!s.detail.empty()) j["detail"] = s.detail;
    if (s.sent_s >= 0) j["sent_s"] = s.sent_s;
    if (s.completed_s >= 0) j["completed_s"] = s.completed_s;
    // What a motion step commanded, for plotting the achieved motion against it.
    const ScenarioStep& st = sc.steps[i];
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
    steps.push_back(j);
  }
  json cube_orientation_json = nullptr;
  if (r.cube_orientation) {
    const auto& o = *r.cube_orientation;
    cube_orientation_json = {
        {"source", o.by_touch ? "touch" : "dead_reckoning"},
        {"belief_error_rad", o.belief_error_rad},
        {"plans_measured", o.measured},
        {"plans_corrected", o.corrected},
        {"plans_not_measured", o.unmeasured},
        {"largest_correction_rad", o.largest_correction_rad},
        {"last_step_change_rad", o.last_step_change_rad},
        {"touch_now_error_rad",
         o.touch_now_error_rad ? json(*o.touch_now_error_rad) : json(nullptr)},
        {"touch_now_why", o.touch_now_why}};
  }
  json face_switches = json::array();
  for (const auto& o : r.face_switches)
    face_switches.push_back({{"finger", o.finger},
                             {"to_face", o.to_face},
                             {"final_face", o.final_face},
                             {"completed", o.completed},
                             {"edge_felt", o.edge_felt},
                             {"approach_retries", o.approach_retries},
                             {"brackets", BracketsJson(o.brackets)}});
  json faults = json::array();
  const std::pair<std::uint32_t, const char*> kFaultNames[] = {
      {control::kFaultEStop, "e-stop"},      {control::kFaultBoardLost, "board-lost"},
      {control::kFaultStreamer, "streamer"}, {control::kFaultPositionError, "position-error"},
      {control::kFaultAbort, "abort"},       {control::kFaultPlan, "plan"},
      {control::kFaultOverrun, "overrun"},   {control::kFaultForce, "force"},
      {control::kFaultAcquire, "acquire"},   {control::kFaultDrop, "drop"},
      {control::kFaultEdge, "edge"}};
  for (const auto& [bit, name] : kFaultNames)
    if ((r.faults & bit) != 0) faults.push_back(name);
  json files =
      json::array({FileEntry("scenario", sc.file), FileEntry("daemon_config", cfg.file),
                   FileEntry("bench", cfg.bench_file), FileEntry("boards", cfg.boards_file)});
  auto us = [](std::int64_t ns) { return static_cast<double>(ns) / 1e3; };
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  auto bench_joints = [](const control::BenchJoints& b) {
    json a = json::array();
    for (const auto& q : b) a.push_back(std::vector<double>(q.data(), q.data() + 6));
    return a;
  };
  // The controller's calibration against the truth (docs/calibration.md):
  // only when it has one (a calibration file, calibrate, or the oracle).
  json calibration_json = nullptr;
  bool has_calibration = r.calibrations > 0;
  for (const auto& q : r.controller_zero_offsets_rad) has_calibration |= !q.isZero();
  if (has_calibration) {
    const kinematics::BenchKinematics kin = kinematics::LoadBenchKinematics(cfg.bench_file);
    const kinematics::FingertipTarget& acq = kin.Acquisition(cfg.AcquireGrasp());
    JointVector q_acq = JointVector::Zero();
    kinematics::NearestSolution(kin.model, kinematics::SolveIk(kin.model, acq.X_Sf, kin.ik),
                                JointVector::Zero(), {}, &q_acq);
    control::BenchJoints error{};
    double sum_err = 0.0, sum_unc = 0.0, sum_all = 0.0, max_err = 0.0;
    json tip_err = json::array(), tip_unc = json::array();
    std::array<Vector3, 4> p_true, e_after, e_before;
    for (std::size_t a = 0; a < 4; ++a) {
      error[a] = offsets[a] - r.controller_zero_offsets_rad[a];
      for (int j = 0; j < 6; ++j) {
        sum_all += error[a][j] * error[a][j];
        if (j == 5) continue;  // the tool roll does not move the fingertip
        sum_err += error[a][j] * error[a][j];
        sum_unc += offsets[a][j] * offsets[a][j];
        max_err = std::max(max_err, std::abs(error[a][j]));
      }
      // Where the finger centre truly is at the acquisition pose, against
      // where the controller believes it: before and after.
      const auto tip = [&](const JointVector& q) {
        return kinematics::FingerCentreInPalm(kin, static_cast<int>(a), q);
      };
      p_true[a] = tip(q_acq + offsets[a]);
      e_after[a] = p_true[a] - tip(q_acq + r.controller_zero_offsets_rad[a]);
      e_before[a] = p_true[a] - tip(q_acq);
      tip_err.push_back(e_after[a].norm());
      tip_unc.push_back(e_before[a].norm());
    }
    // Less the rigid motion of the whole hand, which touches cannot see and
    // which does not change the grasp (docs/calibration.md).
    const auto shape_after = kinematics::GraspShapeErrors(p_true, e_after);
    const auto shape_before = kinematics::GraspShapeErrors(p_true, e_before);
    auto joints_json = [](const control::BenchJoints& b) {
      json arr = json::array();
      for (const auto& q : b) arr.push_back(std::vector<double>(q.data(), q.data() + 6));
      return arr;
    };
    const kinematics::ZeroOffsetEstimate& est = calibration.estimate;
    calibration_json = {
        {"source", r.calibrations > 0 ? "calibrate"
                   : sc.oracle_zero_offset_fraction ? "oracle (test only)"
                                                    : "file"},
        {"oracle_fraction", sc.oracle_zero_offset_fraction ? json(*sc.oracle_zero_offset_fraction)
                                                           : json(nullptr)},
        {"runs", r.calibrations},
        {"touches", calibration.touches.size()},
        {"iterations", est.iterations},
        {"rms_residual_m", est.rms_residual_m},
        {"rms_residual_before_m", est.rms_residual_before_m},
        {"centre_estimate_m", r.calibrations > 0 ? Vec(est.centre_P) : json(nullptr)},
        {"centre_truth_m", Vec(model.object.p_PoOo_P)},
        {"distance_estimate_m", r.calibrations > 0 ? json(est.distance_m) : json(nullptr)},
        {"controller_zero_offsets_rad", joints_json(r.controller_zero_offsets_rad)},
        {"sigma_rad", r.calibrations > 0 ? joints_json(est.sigma_rad) : json(nullptr)},
        {"error_rad", joints_json(error)},
        {"rms_error_j1_5_rad", std::sqrt(sum_err / 20.0)},
        {"max_abs_error_j1_5_rad", max_err},
        {"rms_uncalibrated_j1_5_rad", std::sqrt(sum_unc / 20.0)},
        {"rms_error_all_rad", std::sqrt(sum_all / 24.0)},
        {"fingertip_error_m", tip_err},
        {"fingertip_error_uncalibrated_m", tip_unc},
        {"grasp_shape_error_m", shape_after},
        {"grasp_shape_error_uncalibrated_m", shape_before},
        {"max_object_displacement_m", calibrate_max_displacement_m},
        {"saved_to", calibration.saved_to.empty() ? json(nullptr) : json(calibration.saved_to)}};
  }
  json summary = {
      {"scenario", sc.name},
      {"outcome", r.outcome},
      {"failed_step", r.failed_step < 0 ? json(nullptr) : json(r.failed_step + 1)},
      {"reason", r.reason},
      {"steps", steps},
      {"heartbeats", r.heartbeats},
      {"object",
       {{"name", sc.object},
        {"grasp", cfg.AcquireGrasp()},
        {"yaw_rad", model.object.yaw_rad},
        {"mass_kg", model.object.mass_kg},
        {"stiffness_n_m", model.object.material.stiffness_n_m},
        {"radius_m", model.object.shape == sim::ObjectShape::kSphere ? json(model.object.radius_m)
                                                                     : json(nullptr)},
        {"half_extents_m", model.object.shape == sim::ObjectShape::kSphere
                               ? json(nullptr)
                               : Vec(model.object.half_extents_m)},
        {"translation_m", Vec(r.translation_m)},
        {"translation_norm_m", r.translation_m.norm()},
        {"rotation_angle_rad", r.rotation_angle_rad},
        {"rotation_axis", axis_P ? Vec(*axis_P) : json(nullptr)},
        {"rotation_about_axis_rad",
         r.rotation_about_axis_rad ? json(*r.rotation_about_axis_rad) : json(nullptr)},
        {"rotation_commanded_rad", opt(r.rotation_commanded_rad)},
        {"rotation_error_rad", opt(r.rotation_error_rad)},
        {"off_axis_rotation_rad", axis_P ? json(r.off_axis_rotation_rad) : json(nullptr)},
        {"final_position_m", Vec(r.final_object_position_m)},
        {"expected_centre_m", Vec(r.expected_object_centre_m)},
        {"lifted_height_m", opt(r.lifted_height_m)},
        {"dropped", r.dropped},
        {"dropped_at_s", r.dropped ? json(r.dropped_at_s) : json(nullptr)},
        {"drop_cause", r.dropped ? json(r.drop_cause) : json(nullptr)},
        {"drop_reason", r.drop_reason},
        {"drop_below_m", drop_below_m},
        {"contact_faces", model.object.shape == sim::ObjectShape::kSphere
                              ? json(nullptr)
                              : json(r.final_contact_faces)},
        {"face_switches", face_switches},
        {"orientation_estimate", cube_orientation_json}}},
      {"definitions",
       {{"rotation",
         {{"measure",
           "unwrapped trapezoid integral over each control tick of the object's ground-truth "
           "angular velocity (palm frame) projected on the axis; off-axis: norm of the integral "
           "of the perpendicular part"},
          {"axis", axis_P ? Vec(*axis_P) : json(nullptr)},
          {"axis_source", axis_source ? json(axis_source) : json(nullptr)},
          {"period_s", period_s}}},
        {"dropped",
         {{"below_seat_m", drop_below_m},
          {"below_lifted_m", sc.drop_below_lifted_m},
          {"min_fingers", sc.drop_min_fingers},
          {"grace_s", sc.drop_grace_s}}}}},
      {"success",
       {{"passed", r.success},
        {"detail", r.success_detail},
        {"criterion",
         {{"completed", sc.success.completed},
          {"not_dropped", sc.success.not_dropped},
          {"max_error_rad", sc.success.max_error_rad}}}}},
      {"calibration", calibration_json},
      {"reconfigurations",
       {{"rolled", r.reconfigurations.rolled},
        {"regrasped", r.reconfigurations.regrasped},
        {"rolls_refused", r.reconfigurations.rolls_refused},
        {"regrasps_skipped", r.reconfigurations.regrasps_skipped}}},
      {"compliance",
       {{"used_m_per_v", r.compliance_used_m_per_v},
        {"measured", r.compliance_measured},
        {"measured_m_per_v",
         r.compliance_measured ? json(r.compliance_measured_m_per_v) : json(nullptr)},
        {"samples", r.compliance_samples},
        {"seed_index_per_v",
         r.compliance_measured ? json(r.compliance_seed_index_per_v) : json(nullptr)}}},
      {"max_pad_force_n", r.max_pad_force_n},
      {"max_finger_normal_force_n", r.max_finger_normal_force_n},
      {"sim_time_s", r.sim_time_s},
      {"ticks", r.ticks},
      {"final_state", StateName(r.final_state)},
      {"faults", faults},
      {"ode_messages", r.ode_messages},
      {"csv", r.csv_file.empty() ? json(nullptr) : json(r.csv_file)},
      {"wall_time_s", r.wall_time_s},
      {"loop",
       {{"ticks", r.loop.ticks},
        {"overruns", r.loop.overruns},
        {"compute_p50_us", us(r.loop.compute_p50_ns)},
        {"compute_p99_us", us(r.loop.compute_p99_ns)},
        {"compute_max_us", us(r.loop.compute_max_ns)},
        {"compute_histogram", HistogramJson(daemon.loop_stats().compute)}}},
      {"provenance",
       {{"tactus_version", build_info::kVersion},
        {"git_revision", build_info::kGitRevision},
        {"seed", r.seed},
        {"config",
         {{"rate_hz", cfg.rate_hz},
          {"pad_noise_sigma_v", model.pads.noise_sigma_v},
          {"zero_offset_error_rad", bench_joints(sc.zero_offset_error_rad)},
          {"perturb",
           {{"zero_offset_bound_rad", opt(sc.perturb_zero_offset_rad)},
            {"zero_offsets_rad", bench_joints(r.zero_offsets_rad)}}}}},
        {"files", files}}}};
  r.json = summary.dump(2);
  return r;
}

}  // namespace tactus::app
