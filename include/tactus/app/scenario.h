#pragma once
/// @file
/// Headless scenarios: a YAML file of object, seed, overrides, daemon config and commands, run on
/// tactusd in lockstep as an LCM client would, reported from the bench's ground truth; reproducible
/// bit for bit but for wall-clock fields. Loading throws. Format and summary: docs/scenarios.md.

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tactus/app/daemon_config.h"
#include "tactus/control/command.h"
#include "tactus/control/supervisor.h"
#include "tactus/control/timing.h"
#include "tactus/core/types.h"
#include "tactus/planning/face_switch.h"
#include "tactus/sim/sim_model.h"

namespace tactus::app {

class Daemon;

/// When a step's command is sent.
enum class StepTrigger {
  kAfterPrevious,  ///< once the previous step completed (the default)
  kAtTime,         ///< at scenario time `at_s`, once the previous step was sent
  kWhenState,      ///< once the supervisor is in `when_state`, after the previous step was sent
};

/// One entry of the scenario's `steps:` list.
struct ScenarioStep {
  int line = 0;              ///< 1-based line in the file
  std::string name;          ///< kind as the CLI names it, or "wait"
  bool is_wait = false;      ///< `wait`: sends nothing, lasts `duration_s`
  double duration_s = 0.0;   ///< wait only [s]
  control::Command command;  ///< kind, joints, mask (client/seq set when sent)
  StepTrigger trigger = StepTrigger::kAfterPrevious;
  double at_s = 0.0;  ///< kAtTime [s of sim time]
  control::SupervisorState when_state = control::SupervisorState::kIdle;  ///< kWhenState
  double timeout_s = 30.0;       ///< from becoming eligible to completion [s of sim time]
  bool expect_rejected = false;  ///< `expect: rejected`
};

/// A loaded, validated scenario file.
struct Scenario {
  std::string file;
  std::string name;
  std::string description;
  std::string daemon_config_file;     ///< resolved; relative paths are relative to the scenario
  AcquireObject object = AcquireObject::kBall;  ///< ball | cube (testbed.yaml `sim.objects`)
  /// The acquisition the fingers close from (testbed.yaml `acquisition`,
  /// e.g. cube_edge); empty: the object's own.
  std::string grasp;
  /// Overrides the object's resting yaw about palm z (`sim.object_yaw_deg`):
  /// 45° turns the cube's edges to the fingers.
  std::optional<double> object_yaw_rad;
  /// Overrides the object's mass (`sim.object_mass_kg`), e.g. to find how
  /// heavy an object the slip controller holds (seed 6.4.2 proposed the
  /// object's weight as an input) [kg].
  std::optional<double> object_mass_kg;
  /// Overrides the object's surface stiffness (`sim.object_stiffness_n_m`);
  /// its damping is scaled by the square root of the change, keeping the
  /// contact's damping ratio — a softer or harder ball for the compliance
  /// input of the slip controller (seed 6.4.2) [N/m].
  std::optional<double> object_stiffness_n_m;
  /// Another size of object than the bench's, not told to the controller
  /// (`sim.object_radius_m|_in` for a sphere, `sim.object_half_extents_m|_in`
  /// for a box); the simulator re-seats it on its support (sim::ResizeObject) [m].
  std::optional<double> object_radius_m;
  std::optional<Vector3> object_half_extents_m;
  /// The object's surface friction coefficient (`sim.object_friction`).
  std::optional<double> object_friction;
  std::optional<std::uint64_t> seed;  ///< overrides the daemon config's `seed`
  std::optional<double> pad_noise_sigma_v;  ///< overrides `sim.pads.noise_sigma_v` [V]
  /// Overrides `sim.finger_type` (testbed.yaml `sim.finger_types`: compliant | rigid).
  std::optional<std::string> finger_type;
  /// Overrides testbed.yaml `sim.ode.stepper` (quick | exact; docs/sim.md "Friction creep").
  std::optional<sim::OdeStepper> ode_stepper;
  /// Overrides testbed.yaml `sim.pad_profile` (a `sim.pad_profiles` name, or
  /// nominal; docs/sim.md "Pad truth profiles").
  std::optional<std::string> pad_profile;
  /// Overrides testbed.yaml `sim.link_collisions` (docs/sim.md "Link collisions").
  std::optional<bool> link_collisions;
  /// Overrides manipulation.yaml `cube_orientation.source` (touch |
  /// dead_reckoning; decision 63).
  std::optional<planning::CubeOrientationOptions::Source> cube_orientation;
  /// Zero-offset (homing) error of every motor, at joint scale [rad]: the
  /// simulated encoders read as if each motor were this much further along
  /// than it is, so the controller believes m + δ where the motor is at m.
  control::BenchJoints zero_offset_error_rad = [] {  // Eigen does not zero on {}
    control::BenchJoints zero;
    for (auto& q : zero) q.setZero();
    return zero;
  }();
  /// Random per-joint encoder zero offsets (`perturb.zero_offset_deg`): each
  /// of the 24 joints gets δ ~ U(−bound, +bound) drawn from the seed
  /// (`DrawZeroOffsets`), and the simulated arm's true joint is what the
  /// controller believes + δ. Unset: none. [rad]
  std::optional<double> perturb_zero_offset_rad;
  /// TEST-ONLY feasibility knob (`sim.oracle_zero_offset_fraction`): the
  /// controller starts with this fraction of the simulator's true `perturb`
  /// offsets as its calibration, i.e. a residual error of (1 − f)·δ. It reads
  /// ground truth, so it answers "how good must a calibration be", never
  /// calibrates; `calibrate` never sees it. Unset: the controller keeps the
  /// daemon config's calibration.
  std::optional<double> oracle_zero_offset_fraction;
  /// Measurement axis (unit, palm frame). Unset: the axis of the scenario's
  /// `rotate` steps when they share one (docs/scenarios.md "Measurements").
  std::optional<Vector3> rotation_axis_P;
  std::optional<double>
      drop_below_m;  ///< centre z under this: dropped ("below-seat") [m] (default: rest − 0.05 m)
  double drop_below_lifted_m = 0.05;  ///< once held, this far under its highest held height [m]
  int drop_min_fingers = 2;           ///< off its support with fewer fingers touching: dropped
  double drop_grace_s = 0.1;          ///< ... for this long [s]
  /// Success criterion of one run (`success:`; docs/scenarios.md "Success").
  struct Success {
    bool completed = true;    ///< outcome must be `completed`
    bool not_dropped = true;  ///< the object must not have dropped
    double max_error_rad = 5.0 * 3.14159265358979323846 / 180.0;  ///< |achieved − commanded|
  } success;
  double max_time_s = 120.0;  ///< whole-scenario limit [s of sim time]
  double heartbeat_period_s = 0.1;
  double csv_period_s = 0.01;  ///< trajectory CSV row spacing [s of sim time]
  double settle_s = 0.2;       ///< run this long after the last step [s]
  std::vector<ScenarioStep> steps;
};

/// Loads and validates a scenario. @throws ConfigError naming the file, the
/// line, the field and the value (unknown keys are errors too).
Scenario LoadScenario(const std::string& path);

struct StepReport {
  std::string name;
  int line = 0;
  std::int64_t seq = 0;       ///< 0: never sent
  double sent_s = -1.0;       ///< sim time sent, −1: never
  double completed_s = -1.0;  ///< sim time completed, −1: never
  bool acked = false;
  bool accepted = false;
  std::int16_t code = 0;  ///< RejectCode of the ack
  std::string reason;     ///< the ack's text
  std::string result;     ///< completed | failed | interrupted | timeout | not-run
  std::string detail;     ///< why, when not completed
};

struct ScenarioResult {
  std::string outcome;   ///< completed | failed | timeout
  int failed_step = -1;  ///< 0-based index, −1 when none
  std::string reason;
  std::vector<StepReport> steps;
  std::int64_t heartbeats = 0;

  // Ground truth (palm frame P) from the start of the run to its end.
  Vector3 translation_m = Vector3::Zero();        ///< centre displacement
  double rotation_angle_rad = 0.0;                ///< net rotation angle, [0, π]
  std::optional<double> rotation_about_axis_rad;  ///< ∫ ω·axis dt, unwrapped
  std::optional<Vector3> rotation_axis_P;         ///< that axis (unit, palm frame)
  std::optional<double> rotation_commanded_rad;   ///< Σ rotate angle × (its axis · axis)
  std::optional<double> rotation_error_rad;       ///< about_axis − commanded
  double off_axis_rotation_rad = 0.0;             ///< |∫ (ω − (ω·a)a) dt|
  bool dropped = false;
  double dropped_at_s = -1.0;
  std::string drop_cause;  ///< below-seat | below-lifted | fingers-lost; empty: not dropped
  std::string drop_reason;
  std::optional<double> lifted_height_m;  ///< highest centre z while held off its support
  bool success = false;                   ///< the scenario's success criterion held
  std::string success_detail;             ///< why not, when not
  /// Drawn perturbation, true − believed joint [rad] (zero without `perturb`).
  control::BenchJoints zero_offsets_rad = [] {
    control::BenchJoints zero;
    for (auto& q : zero) q.setZero();
    return zero;
  }();
  /// Cube only: the face (1..6, planning/cube.h) each fingertip touches at
  /// the end, from the ground-truth contact point; 0 when it touches nothing.
  std::array<int, 4> final_contact_faces{};
  /// One per `switch-face` step, judged at the end from ground truth: the
  /// finger touches the cube on `to_face` and the cube was not dropped.
  struct FaceSwitchOutcome {
    int finger = 0;  ///< 1-based
    int to_face = 0;
    int final_face = 0;  ///< 0: not touching
    bool completed = false;
    /// The supervisor stopped the roll because the pads felt the edge (the
    /// last face switch of the run; what the controller saw, not ground truth).
    bool edge_felt = false;
    /// Approaches that ended on the face with no edge felt and went on (the
    /// last face switch of the run; ManipulateConfig::edge_approach_retries).
    int approach_retries = 0;
    /// The step's Lie-bracket motions (its `bracket`), from ground truth: how
    /// far the finger's contact moved on the cube (object frame) between the
    /// bracket's start and end, along the edge between the switch's faces
    /// (+e = n_from × n_to) and off it.
    struct Bracket {
      int face = 0;               ///< the face the finger touched at the start
      double commanded_m = 0.0;   ///< the command's part along the edge
      double along_edge_m = 0.0;  ///< measured
      double off_edge_m = 0.0;    ///< measured, the rest of the displacement
      bool touching_at_end = true;  ///< false: lost the face; nothing measured (JSON null)
    };
    std::vector<Bracket> brackets;
  };
  std::vector<FaceSwitchOutcome> face_switches;
  /// The cube: its orientation as the controller believes it at the end
  /// against ground truth, and what touch measured (decision 63).
  struct CubeOrientationOutcome {
    bool by_touch = false;         ///< cube_orientation.source touch
    double belief_error_rad = 0.0;  ///< the controller's orientation at the end vs truth
    int measured = 0, corrected = 0, unmeasured = 0;  ///< Daemon::CubeOrientationReport
    double largest_correction_rad = 0.0;
    /// The last rotation step sized by touch: planned − asked [rad].
    double last_step_change_rad = 0.0;
    /// The pads' measurement at the end (the cube on its faces), vs truth;
    /// nullopt when they could not tell (touch_now_why).
    std::optional<double> touch_now_error_rad;
    std::string touch_now_why;
  };
  std::optional<CubeOrientationOutcome> cube_orientation;
  /// The controller's zero offsets at the end (its start-up calibration plus
  /// every `calibrate`), and how many `calibrate` estimates were applied.
  control::BenchJoints controller_zero_offsets_rad = [] {
    control::BenchJoints zero;
    for (auto& q : zero) q.setZero();
    return zero;
  }();
  int calibrations = 0;
  /// Reconfigurations between rotation steps (control::Supervisor).
  control::Supervisor::ReconfigurationCounts reconfigurations;
  /// The object's compliance as the slip controller had it at the end
  /// (measured by the last acquire, or told) [m/V], and the last acquire's
  /// measurement: whether it had enough samples, the value, the sample count
  /// and the seed's compliance index [1/V] (decision 58).
  double compliance_used_m_per_v = 0.0;
  bool compliance_measured = false;
  double compliance_measured_m_per_v = 0.0;
  int compliance_samples = 0;
  double compliance_seed_index_per_v = 0.0;
  /// The simulator's arm link contacts (docs/sim.md, "Link collisions"), per
  /// pair: first and last seen, on how many ticks, the deepest penetration.
  struct LinkContactOutcome {
    std::string what;  ///< e.g. "arm 2 link3 - object" (sim::DescribeLinkContact)
    double first_s = 0.0;
    double last_s = 0.0;
    int ticks = 0;
    double max_depth_m = 0.0;
  };
  std::vector<LinkContactOutcome> link_contacts;
  int link_contact_ticks = 0;  ///< ticks with any link contact
  double max_pad_force_n = 0.0;            ///< largest true load on one pad
  double max_finger_normal_force_n = 0.0;  ///< largest object normal force on a tip
  Vector3 final_object_position_m = Vector3::Zero();
  /// Where the supervisor expects the centre at the end (its dead reckoning
  /// through the lift and translations, decision 52), against the truth above.
  Vector3 expected_object_centre_m = Vector3::Zero();

  double sim_time_s = 0.0;
  std::int64_t ticks = 0;
  control::SupervisorState final_state = control::SupervisorState::kDisabled;
  std::uint32_t faults = 0;
  int ode_messages = 0;

  // Machine-dependent (excluded from reproducibility).
  double wall_time_s = 0.0;
  control::LoopSummary loop;

  std::uint64_t seed = 0;
  std::string csv_file;  ///< empty: none written
  std::string lcmlog_file;  ///< empty: none written
  std::uint64_t lcmlog_messages = 0;
  /// The whole summary as one JSON object (docs/scenarios.md "Summary").
  std::string json;
};

struct ScenarioOptions {
  std::string csv_path;              ///< empty: no CSV
  /// Every message of the run's channels as an LCM log (lcm-logger's format), stamped with
  /// the run's sim time; empty: none.
  std::string lcmlog_path;
  /// Every message of the run's channels republished on this LCM URL too (udpm: for
  /// tactus-view), the run held to `live_rate` times real time; empty: neither.
  std::string live_url;
  double live_rate = 1.0;
  std::ostream* progress = nullptr;  ///< state changes and percentage; null: quiet
  /// Called at the key moments of a run — "start", after each step completes
  /// ("step03_acquire"), and "end" — with the daemon, whose `sim()` gives the
  /// ground truth to draw (e.g. `tactus scenario --render DIR`). Optional.
  std::function<void(const std::string& label, const Daemon& daemon)> key_frame;
  /// Also call `key_frame` every this many seconds of sim time ("frame0042"); 0: never.
  double frame_period_s = 0.0;
};

/// Runs `scenario` to its end (completed, a failed step, or a timeout).
/// @throws ConfigError for bad daemon or bench config; Error when the CSV
/// cannot be written.
ScenarioResult RunScenario(const Scenario& scenario, const ScenarioOptions& options);

/// The per-joint encoder zero offsets of `perturb.zero_offset_deg`: 24 values
/// (arm by arm, joint by joint), each uniform in [−bound_rad, +bound_rad],
/// from a generator of their own seeded with `seed` (independent of the pad
/// noise and of ODE's), identical on every platform. bound_rad 0 gives zeros.
control::BenchJoints DrawZeroOffsets(std::uint64_t seed, double bound_rad);

/// The trajectory CSV's header line (docs/scenarios.md "Trajectory CSV").
std::string TrajectoryCsvHeader();

/// SHA-256 of a file's bytes, lowercase hex. @throws Error if unreadable.
std::string Sha256File(const std::string& path);
/// SHA-256 of a string, lowercase hex.
std::string Sha256(const std::string& bytes);

}  // namespace tactus::app
