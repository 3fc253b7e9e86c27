#pragma once
/// @file
/// tactusd's wiring (DESIGN §1, §4): boards, the control tick (supervisor +
/// streamer), the comms side (LCM in, acks/status/events out) and the
/// planner, connected by lock-free queues and a status snapshot.
///
/// Two ways to run the same objects:
///  - lockstep: one thread alternates "comms", "one control tick", "serve the
///    planner", "advance the boards one period", on virtual time. Same config
///    and inputs → the same run, bit for bit; a command received before tick
///    k+1 is acted on in tick k+1.
///  - realtime: a control thread on absolute deadlines (SCHED_FIFO, pinned,
///    memory locked where permitted), a comms thread and a planner thread.

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tactus/app/daemon_config.h"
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

/// What the control thread publishes every tick (trivially copyable).
struct StatusPod {
  std::int64_t tick = 0;
  double time_s = 0.0;
  control::SupervisorState state = control::SupervisorState::kDisabled;
  std::uint32_t faults = 0;
  std::int64_t lease_client = 0;
  double joints[4][6] = {};
  std::int32_t counts[4][6] = {};
  double pad_volts[4][6] = {};
  double max_force_n[4] = {};
  bool in_contact[4] = {};
  double centroid_m[4][2] = {};  ///< pad centroid (u, v) on the fingertip [m]
  control::LoopSummary loop;
};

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
  const sim::SimBoards* sim() const { return sim_.get(); }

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
  /// Plans the planner refused so far, and the reason of the latest (for
  /// scenarios: a refusal ends the motion before a status shows it).
  std::uint64_t plan_refusals() const;
  std::string last_plan_refusal() const;
  const control::RealtimeReport& realtime_report() const { return rt_report_; }

  /// The latest `calibrate` (docs/calibration.md): what was estimated from
  /// which touches, and the offsets the controller applies since.
  struct CalibrationReport {
    int runs = 0;                           ///< calibrations estimated and applied so far
    std::vector<kinematics::SphereTouch> touches;  ///< of the latest
    kinematics::ZeroOffsetEstimate estimate;       ///< the latest correction
    /// Applied to the encoders now: the config's start-up offsets plus every
    /// correction since (true − believed joint) [rad].
    kinematics::BenchZeroOffsets applied_rad{};
    std::string saved_to;  ///< file written, or empty
  };
  CalibrationReport calibration() const;

  /// The held cube's orientation as the controller believes it (palm frame,
  /// the labelled cube of the acquire: on its edges, the acquire's 45° turn
  /// included), and how the touch measurement of it has gone (decision 63).
  struct CubeOrientationReport {
    Matrix3 R_PO = Matrix3::Identity();
    bool by_touch = false;  ///< cube_orientation.source is touch
    int measured = 0;       ///< plans before which the pads measured the cube
    int corrected = 0;      ///< ... and their measurement replaced dead reckoning
    int unmeasured = 0;     ///< plans before which the pads could not tell
    double largest_change_rad = 0.0;  ///< largest correction of dead reckoning by touch
    double last_residual_rad = 0.0;   ///< RMS misfit of the latest measurement
    /// The last rotation step sized by touch: planned minus asked [rad].
    double last_step_change_rad = 0.0;
    std::string last_why;             ///< why the latest fallback happened
  };
  CubeOrientationReport cube_orientation() const;
  /// The cube's orientation as the four fingertips' pads feel it now, from
  /// the supervisor's last joints and pad volts (the controller's own
  /// measurement; a lockstep caller's check of it). For the cube on its faces.
  planning::TouchedOrientation TouchCubeNow() const;
  /// Overrides manipulation.yaml's cube_orientation.source (a scenario's
  /// `cube_orientation`). Before the first plan.
  void set_cube_orientation_source(planning::CubeOrientationOptions::Source source);

 private:
  struct AckItem {
    std::int64_t client_id, seq;
    std::int8_t kind;
    control::RejectCode code;
  };
  void ControlTick();              // control thread
  void CommsStep(int timeout_ms);  // comms thread
  void PlannerStep();              // planner thread
  // Planner thread: the zero-offset estimate from the supervisor's touches;
  // the correction to apply, or null with *why set.
  const control::BenchJoints* EstimateCalibration(std::string* why);
  // Control thread, between plans: a correction of the zero offsets into
  // every copy of the drive trains.
  void ApplyZeroOffsets(const control::BenchJoints& delta_rad);
  // Planner thread: a fixed-point rotation/translation of the held object
  // from the measured grasp; null with *why set when it cannot be done.
  std::unique_ptr<control::BenchTrajectory> PlanObjectMotion(const control::PlanRequest& r,
                                                             std::string* why);
  // The same for the request's step exactly as given (PlanObjectMotion sizes
  // a cube's last rotation step by touch first).
  std::unique_ptr<control::BenchTrajectory> PlanFixedPointMotion(const control::PlanRequest& r,
                                                                 std::string* why);
  // The hand's grasp of the held object measured from the request's joints
  // (planner thread): centre, chart, every finger's contact and the mean
  // squeeze, each contact of the given model.
  planning::Grasp MeasuredGrasp(const control::PlanRequest& r, contact::FingerModel model) const;
  // The hand's contacts and mean squeeze measured from the request's joints
  // with the object at X_PO (its chart's orientation included).
  planning::Grasp GraspInChart(const control::PlanRequest& r, const Pose& X_PO,
                               contact::FingerModel model) const;
  // The rolling reconfiguration of the fingers of r.roll_mask, together, back
  // to the contacts of their joints r.to[f] (planner thread), each finger's
  // plan checked; null with *why when one is refused.
  std::unique_ptr<control::BenchTrajectory> PlanRollingReconfiguration(
      const control::PlanRequest& r, std::string* why);
  // The poses of the hand's finger centres (r.fingers, in finger order) in
  // the palm frame, from r.from.
  std::vector<Pose> HandFingerCentres(const control::PlanRequest& r) const;
  // The cube as the hand holds it (decision 27): centre from the hand's
  // finger centres (planning::HandCentre; the centres returned in *F, palm
  // frame), orientation dead-reckoned. For the face switch and the rolls on
  // the faces.
  Pose HeldCubePose(const control::PlanRequest& r, std::array<Vector3, 4>* F) const;
  // Its orientation alone: R_PO_estimate_, with the edge grasp's 45° turn.
  Matrix3 HeldCubeOrientation() const;
  // cube_orientation.source touch, the cube on its faces: R_PO_estimate_
  // from the face normals the pads of r.fingers feel in the request's pad
  // volts (haptics::FitFlatContact, planning::CubeOrientationFromTouch);
  // unchanged where they cannot tell (planner thread).
  void MeasureCubeOrientation(const control::PlanRequest& r);
  // A rotation step's angle: as asked, except the command's last step of the
  // cube on its faces by touch, which is what touch says is left (within
  // four times the step asked for, in its sense).
  double LastStepByTouch(const control::PlanRequest& r);
  // The measurement itself, with R_prior naming the faces under the fingers.
  planning::TouchedOrientation TouchCube(const control::PlanRequest& r,
                                         const Matrix3& R_prior) const;
  // The acquisition closes on the cube's edges (centre to surface a√2, not a).
  bool CubeHeldOnEdges() const { return cube_grasp_distance_m_ > 1.1 * cube_half_width_m_; }
  // The held cube's orientation comes from touch: cube_orientation.source
  // touch, and the cube held on its faces (on its edges the pads feel no
  // face normal).
  bool CubeByTouch() const {
    return cube_orientation_.source == planning::CubeOrientationOptions::Source::kTouch &&
           config_.acquire_object == "cube" && !CubeHeldOnEdges();
  }
  // Rolling on the cube's faces (sphere on plane, one face per finger).
  std::unique_ptr<control::BenchTrajectory> PlanRollingOnCube(const control::PlanRequest& r,
                                                              std::string* why);
  // A roll on an edge whose contact leaves it (near a face or a corner):
  // the refusal; otherwise plan.build.
  planning::PlanCheck EdgeContactCheck(const planning::ManipulationPlan& plan,
                                       std::pair<int, int> edge, int finger) const;
  // One finger's rolling plan: its joints, and the offset from the measured
  // joints that its first sample is carried by.
  struct PlannedRoll {
    std::size_t finger;
    std::vector<JointVector> q;
    JointVector offset;
  };
  // The rolls side by side (each resting at its end until the longest is
  // done), checked for their start offsets (at most a hair: another IK
  // branch is refused), arm clearance and by the streamer.
  // `what` begins every refusal.
  std::unique_ptr<control::BenchTrajectory> MergeRolls(
      const control::PlanRequest& r, std::vector<PlannedRoll>& rolls, double period,
      std::string* why, const std::string& what = "rolling reconfiguration") const;
  // A face switch's leg (planner thread): the planning layer's plan from the
  // current joints, checked, as a trajectory; null with `why` when refused.
  std::unique_ptr<control::BenchTrajectory> PlanFaceSwitch(const control::PlanRequest& r,
                                                           std::string* why);
  // Its brackets (the legs kBracketBefore and kBracketAfter): the request's
  // displacement along the edge (the planner refuses one off the edge).
  std::unique_ptr<control::BenchTrajectory> PlanFaceBracket(const control::PlanRequest& r,
                                                            const planning::FaceSwitchRequest& q,
                                                            std::string* why) const;
  // The planner's contact surface for the held object: the ball, or the
  // sphere through the cube's grasped faces or edges (fixed-point plans keep
  // the finger centres in the object frame; decisions 44, 53).
  contact::ObjectSurface HeldObjectSurface() const;
  void OnCommandBytes(const void* data, std::size_t size);
  void PublishAck(std::int64_t client, std::int64_t seq, std::int8_t kind, const comms::Verdict& v);
  void PublishStatus();
  void StepBoards();  // the in-process "hardware" advances one control period

  DaemonConfig config_;
  std::shared_ptr<comms::LcmNode> node_;
  comms::Channels channels_;
  kinematics::BenchKinematics bench_;
  board::AxisMap map_;
  haptics::HapticsConfig haptics_;
  planning::ManipulationOptions manip_;  // fixed-point plans (planner thread)
  planning::FaceSwitchOptions face_switch_;  // face switches on the cube (planner thread)
  double cube_half_width_m_ = 0.0;           // as the planner believes it (manipulation.yaml)
  double cube_grasp_distance_m_ = 0.0;       // centre to the grasped faces or edges (bench)
  planning::CubeHold cube_hold_;             // the cube at the start of the current face switch
  int switch_from_face_ = 0;                 // the face the switching finger leaves
  int switch_retries_applied_ = 0;           // approaches retried, cube_hold_ moved for them
  Matrix3 R_PO_estimate_ =
      Matrix3::Identity();  // object orientation, dead-reckoned or by touch (planner thread)
  planning::CubeOrientationOptions cube_orientation_;
  // The pads' measurement of the cube for the plan in hand (none: they could
  // not tell), and the one at the rotate command's first step.
  std::optional<Matrix3> touch_now_, touch_at_command_start_;
  CubeOrientationReport cube_touch_;  // planner thread writes (under refusal_mutex_)
  std::unique_ptr<fuzzy::Controller> slip_;  // the acquisition's slip controller
  std::unique_ptr<fuzzy::Workspace> slip_ws_;
  std::array<board::FakeBoard, board::kBoardCount> fake_;      // backend "fake"
  std::unique_ptr<sim::SimBoards> sim_;                        // backend "sim"
  std::array<std::unique_ptr<board::MotionBoard>, 3> tcp_;     // backend "galil": the real boards
  std::array<std::unique_ptr<control::AsyncBoard>, 3> async_;  // ... behind their I/O threads
  control::Supervisor::Boards boards_{};
  std::unique_ptr<control::ContourStreamer> streamer_;
  std::unique_ptr<control::MovePlanner> planner_;
  std::unique_ptr<control::Supervisor> supervisor_;

  // Hand-offs.
  SpscQueue<control::Command, 64> commands_;                                 // comms → control
  SpscQueue<AckItem, 64> acks_;                                              // control → comms
  SpscQueue<control::PlanReply, 8> plan_replies_;                            // planner → control
  Snapshot<StatusPod> status_;                                               // control → comms
  std::map<std::int64_t, std::unique_ptr<control::BenchTrajectory>> plans_;  // planner-owned
  std::map<const control::BenchTrajectory*, std::int64_t> plan_ids_;

  comms::SequenceTracker sequences_;  // comms thread only
  std::uint64_t decode_failures_ = 0;
  mutable std::mutex refusal_mutex_;  // planner thread writes, clients read
  std::uint64_t plan_refusals_ = 0;
  std::string last_plan_refusal_;
  CalibrationReport calibration_;            // planner thread writes (under refusal_mutex_)
  control::BenchJoints calibration_delta_{};  // the correction handed to the control thread
  std::int64_t event_seq_ = 0;
  double next_status_s_ = 0.0;

  double period_s_;
  int samples_per_tick_ = 1;
  std::int64_t tick_ = 0;
  std::atomic<std::int64_t> ticks_done_{0};
  control::LoopStats loop_stats_;
  control::LoopSummary loop_summary_;
  control::DurationHistogram command_latency_;
  control::RealtimeReport rt_report_;
};

}  // namespace tactus::app
