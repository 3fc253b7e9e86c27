#pragma once
// The parts of `RunScenario` (scenario.cc), private to the app layer:
//   - ScenarioRig (scenario_setup.cc): the loaded scenario made into a daemon
//     config, a simulated bench, an LCM node and a lockstep daemon;
//   - ScenarioDriver (scenario_driver.cc): the client side — each step's
//     command over LCM, heartbeats, acks, states and timeouts;
//   - ScenarioProbes (scenario_probes.cc): every ground-truth probe of
//     tactus/app/scenario_probes.h, fed after each tick;
//   - TrajectoryCsv (scenario_csv.cc) and BuildSummaryJson (scenario_summary.cc).
// All on the runner's thread, between lockstep ticks; docs/scenarios.md.
#include <chrono>
#include <cstddef>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tactus/app/daemon.h"
#include "tactus/app/daemon_config.h"
#include "tactus/app/scenario.h"
#include "tactus/app/scenario_probes.h"
#include "tactus/comms/lcm_node.h"
#include "tactus/sim/sim_model.h"

namespace tactus::app {

/// What a scenario makes of its daemon config and of the simulated bench.
struct ScenarioSetup {
  DaemonConfig daemon;  ///< lockstep on memq://, the scenario's seed, object and grasp
  sim::SimModel model;  ///< the bench's model with the scenario's overrides and errors
  control::BenchJoints zero_offsets_rad;  ///< drawn perturbation, true − believed [rad]
};
/// @throws ConfigError for bad daemon or bench config, or a backend other than sim.
ScenarioSetup MakeScenarioSetup(const Scenario& sc);

/// The daemon in lockstep on the scenario's bench, with the LCM node the
/// scenario's client shares with it. Not movable (the daemon holds the node).
class ScenarioRig {
 public:
  /// @throws ConfigError as MakeScenarioSetup and the Daemon do.
  explicit ScenarioRig(const Scenario& sc);
  ScenarioRig(const ScenarioRig&) = delete;
  ScenarioRig& operator=(const ScenarioRig&) = delete;

  const DaemonConfig& config() const { return setup_.daemon; }
  const sim::SimModel& model() const { return setup_.model; }
  const control::BenchJoints& zero_offsets_rad() const { return setup_.zero_offsets_rad; }
  Daemon& daemon() { return daemon_; }
  const Daemon& daemon() const { return daemon_; }
  comms::LcmNode& node() { return *node_; }
  const sim::SimBench& bench() const { return daemon_.sim()->bench(); }
  double period_s() const { return 1.0 / setup_.daemon.control.rate_hz; }

 private:
  ScenarioSetup setup_;
  std::shared_ptr<comms::LcmNode> node_;
  Daemon daemon_;
};

/// Drives the daemon as a client would: sends each step's command when its
/// trigger holds, keeps motions alive with heartbeats, and judges each step
/// from its ack, the supervisor's state and its timeout. `sc`, `options` and
/// `rig` must outlive it; it subscribes to the rig's ack channel, so it must
/// be built after the rig (LCM dispatches only inside a lockstep step).
class ScenarioDriver {
 public:
  ScenarioDriver(const Scenario& sc, const ScenarioOptions& options, ScenarioRig* rig);
  ScenarioDriver(const ScenarioDriver&) = delete;
  ScenarioDriver& operator=(const ScenarioDriver&) = delete;

  /// Announces the run (progress, the "start" key frame).
  void Start();
  /// Before a tick: judges the steps in flight, sends the next one when its
  /// trigger holds, heartbeats. False when the run is over (no tick).
  bool BeforeTick();
  /// The step BeforeTick sent, if it sent one.
  std::optional<std::size_t> just_sent() const { return just_sent_; }
  /// After a tick: the periodic key frames.
  void AfterTick();
  /// The first step of `kind` (not a wait) sent and not finished, if any.
  std::optional<std::size_t> InFlight(control::CommandKind kind) const;
  /// One progress line at sim time `t_s` (nothing when quiet): the percentage by
  /// simulated time (Fraction) and the time left at the wall-clock rate so far.
  void Progress(double t_s, const std::string& text) const;
  /// How far the run is at sim time `now`, 0..1 (docs/scenarios.md, "Progress").
  double Fraction(double now) const;
  /// Ends the run ("completed" unless a step failed, the "end" key frame)
  /// and moves the steps, the outcome and the heartbeats into `r`.
  void Finish(ScenarioResult* r);

 private:
  struct StepRun {
    bool sent = false, finished = false;
    bool saw_motion = false;
    std::uint64_t refusals_at_send = 0;  // UnrecoveredRefusals when it was sent
    double ready_s = -1.0;  // when its trigger's precondition held (timeout counts from here)
  };

  void OnAck(const void* data, std::size_t size);
  std::int64_t Publish(control::Command command);
  void KeyFrame(const std::string& label) const;
  void JudgeInFlight(double now, control::SupervisorState state);
  void JudgeStep(std::size_t i, double now, control::SupervisorState state);
  void JudgeMotion(std::size_t i, double now, control::SupervisorState state);
  void Complete(std::size_t i, double now);
  void Fail(std::size_t i, const std::string& result, const std::string& why, double t);
  void SendNextWhenDue(double now, control::SupervisorState state);
  void Send(double now);
  bool Over(double now);
  void Heartbeat(double now);

  const Scenario* sc_;
  const ScenarioOptions* options_;
  ScenarioRig* rig_;
  std::vector<StepReport> reports_;
  std::vector<StepRun> run_;
  std::string outcome_, reason_;
  int failed_step_ = -1;
  std::int64_t heartbeats_ = 0;
  std::int64_t seq_ = 0;
  std::size_t next_ = 0;  // next step to send
  std::optional<std::size_t> just_sent_;
  control::SupervisorState last_state_;
  double next_heartbeat_s_ = 0.0;
  double end_at_s_ = -1.0;  // set when the steps are over: run settle_s more
  double next_frame_s_;
  int frame_index_ = 0;
  std::chrono::steady_clock::time_point wall_start_, last_line_;  // progress lines
};

/// Every ground-truth probe of a run, fed after each tick.
class ScenarioProbes {
 public:
  /// `model` the bench's (the drop threshold, the cube's size); `truth0` at the start.
  ScenarioProbes(const Scenario& sc, const sim::SimModel& model, const sim::GroundTruth& truth0,
                 double period_s);
  /// Step `step` was just sent, the bench at `truth`.
  void OnSent(const ScenarioStep& step, const sim::GroundTruth& truth);
  /// After a tick at sim time `t_s`, with the daemon's bracket phase and the
  /// driver's steps in flight. Returns true on the tick the object drops.
  bool Observe(const Scenario& sc, double t_s, const sim::GroundTruth& truth, const Daemon& daemon,
               const ScenarioDriver& driver);
  /// The measurements into `r`, from the probes, the final truth and the daemon.
  void Finish(const Scenario& sc, const Daemon& daemon, const sim::GroundTruth& truth,
              ScenarioResult* r) const;

  const MeasurementAxis& axis() const { return axis_; }
  const DropCriteria& drop_criteria() const { return drop_criteria_; }
  const DropProbe& drop() const { return drop_; }
  double calibrate_max_displacement_m() const { return calibration_.max_displacement_m(); }

 private:
  std::optional<double> cube_half_width_m_;  // unset: the ball
  Pose X_PO0_;
  MeasurementAxis axis_;
  std::optional<RotationProbe> rotation_;
  DropCriteria drop_criteria_;
  DropProbe drop_;
  PeakForceProbe forces_;
  LinkContactProbe links_;
  CalibrationDisplacementProbe calibration_;
  BracketProbe brackets_;
  const sim::SimModel* model_;  // the link contacts' names
  bool releasing_ = false;  // a release puts the object down on purpose: not below-lifted
};

/// The trajectory CSV (docs/scenarios.md "Trajectory CSV"): a row every
/// `csv_period_s` of sim time; no file when `path` is empty.
class TrajectoryCsv {
 public:
  /// Writes the header. @throws Error when `path` cannot be written.
  TrajectoryCsv(const std::string& path, double csv_period_s, double period_s);
  /// After each tick.
  void Observe(const Daemon& daemon);
  /// The file written, or empty.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::ofstream out_;
  int every_;
};

/// The scenario's success criterion (docs/scenarios.md "Success") into
/// `r->success` and `r->success_detail`, from the result's measurements.
void JudgeSuccess(const Scenario& sc, ScenarioResult* r);

/// The whole summary as one JSON text (docs/scenarios.md "Summary").
std::string BuildSummaryJson(const Scenario& sc, const ScenarioRig& rig,
                             const ScenarioProbes& probes, const ScenarioResult& r);

}  // namespace tactus::app
