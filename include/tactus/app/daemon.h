#pragma once
/// @file
/// tactusd's wiring: boards, control tick, comms and planner service joined by lock-free queues,
/// run in lockstep (one thread, virtual time) or real time (three threads). Threads, hand-offs and
/// the two modes: docs/architecture.md, §1 and "4. Threads, queues and modes".

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tactus/app/board_backend.h"
#include "tactus/app/calibration_estimator.h"
#include "tactus/app/daemon_config.h"
#include "tactus/app/planner_service.h"
#include "tactus/board/axis_map.h"
#include "tactus/board/fake_board.h"
#include "tactus/comms/lcm_node.h"
#include "tactus/control/async_board.h"
#include "tactus/control/contour_streamer.h"
#include "tactus/control/move_planner.h"
#include "tactus/control/supervisor.h"
#include "tactus/control/timing.h"
#include "tactus/core/spsc_queue.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/fuzzy/load.h"
#include "tactus/haptics/load.h"
#include "tactus/kinematics/bench.h"
#include "tactus/planning/face_switch.h"
#include "tactus/planning/manipulation.h"
#include "tactus/sim/sim_board.h"

namespace tactus::app {

/// The simulator's ground truth as the control thread copies it with the
/// status (trivially copyable; TACTUS_SIM_TRUTH).
struct SimTruthPod {
  double position_m[3] = {};
  double orientation_wxyz[4] = {1.0, 0.0, 0.0, 0.0};
  double velocity_m_s[3] = {};
  double angular_velocity_rad_s[3] = {};
  double fingertip_m[control::kFingers][3] = {};
  bool touching[control::kFingers] = {};
  double contact_point_m[control::kFingers][3] = {};
  double normal_force_n[control::kFingers] = {};
  int support_contacts = 0;
};

/// What the control thread publishes every tick (trivially copyable).
struct StatusPod {
  std::int64_t tick = 0;
  double time_s = 0.0;
  control::SupervisorState state = control::SupervisorState::kDisabled;
  std::uint32_t faults = 0;
  std::int64_t lease_client = 0;
  char fault_text[80] = {};  ///< why the fault is latched (Supervisor::fault_text)
  double joints[control::kFingers][board::kJointsPerArm] = {};
  std::int32_t counts[control::kFingers][board::kJointsPerArm] = {};
  double pad_volts[control::kFingers][board::kPadsPerFinger] = {};
  double max_force_n[control::kFingers] = {};
  bool in_contact[control::kFingers] = {};
  double centroid_m[control::kFingers][2] = {};  ///< pad centroid (u, v) on the fingertip [m]
  control::LoopSummary loop;
  // What the hand is doing (TACTUS_SKILL): static strings of the supervisor's.
  const char* skill = "";
  const char* phase = "";
  double progress = -1.0;
  double plan_progress = -1.0;
  int rotation_steps = 0;
  double rotated_rad = 0.0;
  int regrasps = 0;
  // What the controller believes of the object (TACTUS_OBJECT).
  bool holding = false;
  std::uint8_t hand_mask = 0;      ///< the fingers that acquired it (finger 1 = bit 0)
  double object_centre_m[3] = {};  ///< the supervisor's expected centre, palm frame
  double object_turn_wxyz[4] = {1.0, 0.0, 0.0, 0.0};  ///< turn since the acquire, palm frame
  bool has_truth = false;  ///< on the simulator: `truth` is filled
  SimTruthPod truth;
};

/// The supervisor's calibration touches, as the control thread publishes
/// them for the planner's estimate (trivially copyable).
struct CalibrationTouchesPod {
  static constexpr int kMax = control::kFingers * control::kMaxCalibrationTouches;
  int count = 0;
  std::uint8_t finger[kMax] = {};  ///< 0-based
  double q_rad[kMax][board::kJointsPerArm] = {};
};

/// tactusd: boards, the control tick (supervisor + streamer), the comms side and the planner
/// service, connected by lock-free queues and snapshots. The parts are built from the config by
/// small factory functions (src/app/daemon_build.h); what the planner thread owns is the
/// PlannerService (planner_service.h). Lockstep: one thread, virtual time, bit-identical runs
/// (a command received before tick k+1 is acted on in tick k+1). Realtime: control, comms and
/// planner threads (docs/architecture.md §4).
class Daemon {
 public:
  /// Builds the bench. `node` is the LCM endpoint (tests pass a memq:// one
  /// they also use as the client). `sim_model`, when given, is the simulated
  /// bench's model instead of the one loaded from `config.bench_file` (the
  /// scenario runner uses it for object, noise and calibration-error
  /// overrides; the controller's own kinematics still come from the file).
  /// @throws ConfigError on bad config files.
  Daemon(const DaemonConfig& config, std::shared_ptr<comms::LcmNode> node,
         const sim::SimModel* sim_model = nullptr);
  ~Daemon();

  /// The simulated bench (ground truth for tests and reports), or null.
  const sim::SimBoards* sim() const { return backend_.sim(); }

  /// One lockstep step: comms, one control tick, planner, boards advance one period.
  void StepLockstep();
  /// Runs lockstep steps until `stop` is set or `max_ticks` ticks (≤ 0: no limit).
  void RunLockstep(std::int64_t max_ticks, const std::atomic<bool>& stop);
  /// Runs the three threads until `stop` is set; then stops the motion (controlled),
  /// waits for rest, and returns. Calls `ready()` once the loop runs and
  /// `alive()` from the comms thread while the control loop makes progress.
  void RunRealtime(const std::atomic<bool>& stop, const std::function<void()>& ready,
                   const std::function<void()>& alive);
  /// A controlled stop, then wait (lockstep steps) until the arms are at rest.
  void StopAndSettle(int max_ticks);

  // The control thread's state: in lockstep the caller's own thread, in
  // realtime readable once RunRealtime has returned.
  double time_s() const { return static_cast<double>(tick_) * period_s_; }
  std::int64_t tick() const { return tick_; }
  control::SupervisorState state() const { return supervisor_->state(); }
  const control::Supervisor& supervisor() const { return *supervisor_; }
  const control::LoopStats& loop_stats() const { return loop_stats_; }
  /// Command receipt (decode on the comms thread) to the control tick that
  /// acted on it. Read after the run (the control thread writes it).
  const control::DurationHistogram& command_latency() const { return command_latency_; }
  const comms::Channels& channels() const { return channels_; }
  std::uint64_t decode_failures() const { return decode_failures_; }
  const control::RealtimeReport& realtime_report() const { return rt_report_; }
  /// The largest force one pad can measure (the calibration's force at saturation) [N]: above
  /// it the fingertip force limit cannot be seen, only the saturation (docs/reliability.md).
  double measurable_pad_force_n() const {
    return haptics_.fingers[0].calibration.NewtonsFromVolts(
        haptics_.fingers[0].calibration.SaturationVolts());
  }

  // The planner's reports: any thread.
  /// Plans the planner refused so far, and the reason of the latest (for
  /// scenarios: a refusal ends the motion before a status shows it).
  std::uint64_t plan_refusals() const { return planner_service_->refusals(); }
  std::string last_plan_refusal() const { return planner_service_->last_refusal().message; }
  /// ... and the latest with its code.
  PlanRefusal last_plan_refusal_detail() const { return planner_service_->last_refusal(); }
  /// The held object, chosen at start from the config (held_object.h).
  const HeldObject& held_object() const { return planner_service_->held(); }

  /// The latest `calibrate` (docs/calibration.md): what was estimated from
  /// which touches, and the offsets the controller applies since.
  using CalibrationReport = app::CalibrationReport;
  CalibrationReport calibration() const { return planner_service_->calibration(); }

  /// The held cube's orientation as the controller believes it (palm frame,
  /// the labelled cube of the acquire: on its edges, the acquire's 45° turn
  /// included), and how the touch measurement of it has gone (decision 63).
  using CubeOrientationReport = app::CubeOrientationReport;
  CubeOrientationReport cube_orientation() const { return planner_service_->cube_orientation(); }
  /// The cube's orientation as the four fingertips' pads feel it now, from
  /// the last status's joints and pad volts (the controller's own
  /// measurement; a lockstep caller's check of it). For the cube on its faces.
  planning::TouchedOrientation TouchCubeNow() const;
  /// Overrides manipulation.yaml's cube_orientation.source (a scenario's
  /// `cube_orientation`). Before the first plan.
  void set_cube_orientation_source(planning::CubeOrientationOptions::Source source) {
    planner_service_->set_cube_orientation_source(source);
  }

 private:
  struct AckItem {
    std::int64_t client_id, seq;
    std::int8_t kind;
    control::RejectCode code;
  };
  // Control thread.
  void ControlTick();
  bool ReadBoards(control::Supervisor::Records* records, int* board, board::BoardStatus* why);
  void ServeCommands(double now);
  void ServePlanReplies();
  void ObservePads(const control::Supervisor::Records& records, bool lost, double now,
                   StatusPod* pod);
  void PublishTouches();
  // Between plans: a correction of the zero offsets into every copy of the
  // drive trains.
  void ApplyZeroOffsets(const control::BenchJoints& delta_rad);
  void StepBoards() { backend_.Step(samples_per_tick_); }
  // Planner thread.
  void PlannerStep();
  std::vector<kinematics::SphereTouch> CalibrationTouches() const;
  // Comms thread.
  void CommsStep(int timeout_ms);
  void OnCommandBytes(const void* data, std::size_t size);
  void PublishAck(std::int64_t client, std::int64_t seq, std::int8_t kind, const comms::Verdict& v);
  void PublishEvents();
  void PublishStatus(const StatusPod& pod);
  // The status's companions (status_channels.cc): what the supervisor does and believes of
  // the object, and the simulator's truth, copied on the control thread (allocation-free)...
  void ObserveActivity(StatusPod* pod) const;
  // ... and published with the status on TACTUS_SKILL, TACTUS_OBJECT, TACTUS_SIM_TRUTH.
  void PublishStatusCompanions(const StatusPod& pod, std::int64_t utime);
  void PublishPlan(const control::PlanRequest& req, const control::BenchTrajectory& plan);
  // Construction.
  void PrimeSupervisor();

  // Who owns what (docs/architecture.md §4): each member is written by one
  // thread only; "read-only" members are set in the constructor.
  DaemonConfig config_;                       // read-only
  std::shared_ptr<comms::LcmNode> node_;      // comms thread
  comms::Channels channels_;                  // read-only
  // Control thread; the planner thread reads its geometry (never `drive`,
  // which ApplyZeroOffsets corrects between plans) and the comms thread its
  // tip radii.
  kinematics::BenchKinematics bench_;
  board::AxisMap map_;                        // read-only
  haptics::HapticsConfig haptics_;            // read-only (the control tick's copy)
  double period_s_;                           // read-only
  int samples_per_tick_ = 1;                  // read-only
  BoardBackend backend_;                      // control thread (its I/O threads their own)
  // Control thread; the planner thread validates plans against its limits.
  std::unique_ptr<control::ContourStreamer> streamer_;
  // Planner thread plans joint moves with it; the control thread corrects
  // its drives between plans (ApplyZeroOffsets).
  std::unique_ptr<control::MovePlanner> planner_;
  // Control thread: the acquisition's slip controller (the supervisor runs it).
  std::unique_ptr<fuzzy::Controller> slip_;
  std::unique_ptr<fuzzy::Workspace> slip_ws_;
  std::unique_ptr<control::Supervisor> supervisor_;  // control thread
  std::unique_ptr<PlannerService> planner_service_;  // planner thread (reports: any)

  // Hand-offs. The supervisor's own queues are held by their ends: the other
  // threads never touch the supervisor itself.
  SpscQueue<control::Command, 64> commands_;       // comms → control
  SpscQueue<AckItem, 64> acks_;                    // control → comms
  SpscQueue<control::PlanReply, 8> plan_replies_;  // planner → control
  Snapshot<StatusPod> status_;                     // control → comms, realtime, TouchCubeNow
  Snapshot<CalibrationTouchesPod> touches_;        // control → planner
  SpscQueue<control::PlanRequest, 8>* plan_requests_ = nullptr;           // control → planner
  SpscQueue<const control::BenchTrajectory*, 8>* retired_plans_ = nullptr;  // control → planner
  SpscQueue<control::SupervisorEvent, 64>* events_ = nullptr;             // control → comms
  std::atomic<std::int64_t> ticks_done_{0};        // control → comms (the watchdog)
  std::atomic<std::int64_t> lease_client_{0};      // control → comms (kept in sequences_)

  // Comms thread.
  comms::SequenceTracker sequences_{config_.commands.forget_client_after_s};
  std::uint64_t decode_failures_ = 0;
  std::int64_t event_seq_ = 0;
  double next_status_s_ = 0.0;

  // Control thread.
  std::int64_t tick_ = 0;
  int touches_published_ = -1;  // the touch count last published to touches_
  control::LoopStats loop_stats_;
  control::LoopSummary loop_summary_;
  control::DurationHistogram command_latency_;
  control::RealtimeReport rt_report_;
};

}  // namespace tactus::app
