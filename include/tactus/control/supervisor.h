#pragma once
/// @file
/// The daemon's supervisor: an explicit state machine that owns the motion of
/// the bench (DESIGN §9, issue 6). It runs on the control thread, once per
/// tick, and never allocates, locks, logs or throws.
///
/// States and the commands legal in each (anything else is rejected with
/// kIllegalInState and moves nothing; e-stop and abort are legal everywhere
/// except where they mean nothing):
///
/// | state     | enable | home/move/acquire | hold | resume | e-stop | abort | reset |
/// |-----------|--------|-------------------|------|--------|--------|-------|-------|
/// | disabled  | → idle |                   |      |        |        | ✓     |       |
/// | idle      |        | → moving          |      |        | ✓      | ✓     |       |
/// | moving    |        |                   | ✓    |        | ✓      | ✓     |       |
/// | holding   |        | → moving          |      | ✓      | ✓      | ✓     |       |
/// | stopping  |        |                   |      |        | ✓      | ✓     |       |
/// | fault     |        |                   |      |        | ✓      | ✓     | → idle |
/// | aborted   |        |                   |      |        |        |       | → disabled |
///
/// - rotate, translate and release are legal in `idle` while an object is
///   held (after acquire); they move through `moving` like any motion, but a
///   hold ends them: `resume` is refused, the client re-commands what is left.
///   A rotation is done in fixed-point steps with every finger reconfigured
///   between them (ManipulateConfig).
/// - switch-face is legal in `idle` while the cube is held by four fingers:
///   one finger goes over an edge onto the next face while three hold, the
///   approach stopped by its pads feeling the edge (docs/manipulation.md
///   "Face switching on the cube"); like the object motions, not resumable.
/// - e-stop: controlled stop (the streamer ramps to rest within its stop
///   time), then `fault` with servos on; the fault latches until reset.
/// - abort: every board aborts and turns its motors off at once; latched.
/// - A motion is leased to the client that started it: without a command or
///   heartbeat from that client for `lease_timeout_s`, the supervisor stops
///   (controlled) and holds.
/// - A board that fails to answer, a streamer fault, or a position error over
///   the limit stops the streaming and latches `fault`. Each board drives all
///   four arms, so losing any board stops every finger.
/// - Motion plans are requested from the planner (off the control thread) and
///   handed back by pointer; the supervisor returns them when done.

#include <array>
#include <cstdint>

#include "tactus/board/axis_map.h"
#include "tactus/contact/compliance.h"
#include "tactus/control/command.h"
#include "tactus/control/contour_streamer.h"
#include "tactus/core/spsc_queue.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/puma560_model.h"

namespace tactus::control {

enum class SupervisorState : std::uint8_t {
  kDisabled = 0,
  kIdle,
  kMoving,
  kHolding,
  kStopping,
  kFault,
  kAborted,
};
const char* SupervisorStateName(SupervisorState s);

/// Latched fault causes (bits).
enum FaultBit : std::uint32_t {
  kFaultEStop = 1u << 0,
  kFaultBoardLost = 1u << 1,
  kFaultStreamer = 1u << 2,
  kFaultPositionError = 1u << 3,
  kFaultAbort = 1u << 4,
  kFaultPlan = 1u << 5,
  kFaultOverrun = 1u << 6,
  kFaultForce = 1u << 7,
  kFaultAcquire = 1u << 8,  ///< nothing touched within the travel limit, or IK failed while closing
  kFaultDrop =
      1u << 9,  ///< the held object is no longer felt by two of the fingers expected to hold it
  kFaultEdge = 1u << 10,  ///< face switch: the pads did not feel the edge within the roll
};

struct SupervisorConfig {
  double lease_timeout_s = 0.25;                  ///< motion lease (heartbeat) timeout
  std::int32_t max_position_error_counts = 2000;  ///< |TE| that faults
  BenchJoints home{};                             ///< joint angles of "home" (zero offsets)
  BenchJoints acquire{};                          ///< approach pose for acquire
  /// Joint limits that every move target must respect [rad] (from the URDF).
  JointVector lower_rad = JointVector::Constant(-1e9);
  JointVector upper_rad = JointVector::Constant(1e9);
  /// A fingertip force above this halts every axis and latches a fault [N].
  double max_fingertip_force_n = 40.0;
};

/// The seed's acquisition (C.8, 5.3): after the approach, each finger closes
/// along its fingertip x-axis by the slip controller's Δ (inputs: the
/// finger's largest pad voltage and its fingertip's station-frame x), one
/// small move at a time, until every |Δ| is below the tolerance; then all
/// fingers lift the object. Disabled (acquire = approach only) while
/// `controller` is null.
struct AcquireConfig {
  const kinematics::Puma560Model* model = nullptr;
  /// Inputs "force" [V] and a position [m], output Δ [m]. The position is
  /// the seed's fingertip station x (`PositionInput::kStationX`) or the
  /// depth past the expected contact (`kDepth`, seed 6.4.2's "position
  /// difference"; docs/fuzzy.md).
  const fuzzy::Controller* controller = nullptr;
  fuzzy::Workspace* workspace = nullptr;  ///< preallocated for `controller`
  enum class PositionInput : std::uint8_t { kStationX, kDepth };
  PositionInput position_input = PositionInput::kStationX;
  /// The controller's optional inputs after force and position (seed 6.4.2:
  /// "the object's weight and compliance as inputs"), by index; -1 when the
  /// controller does not have it (the daemon checks the names).
  int weight_input = -1;
  int compliance_input = -1;
  /// The weight input: the object's weight [N], what the daemon is told
  /// (set-parameter object_mass_kg).
  double object_weight_n = 0.0;
  /// The compliance input [m/V]: what the daemon is told
  /// (set-parameter object_compliance_mm_per_v) until the acquire has
  /// measured it (`measure_compliance`: from the widths of the opposite
  /// finger pairs against their pad voltages while they close,
  /// `contact::GraspComplianceFit`); the measurement then stands until the
  /// next acquire.
  double object_compliance_m_per_v = 0.0;
  bool measure_compliance = true;
  /// For the seed's compliance index (reported, not an input): the object's
  /// centre-to-surface distance along the approach and whether it is a
  /// sphere (else a flat face, seed eq. 3.29).
  double object_radius_m = 0.0;
  bool object_is_sphere = true;
  /// Station → palm poses (the finger pairs' widths, the depth input's centre).
  std::array<Pose, kFingers> X_PS{};
  std::array<double, kFingers> tip_radius_m{};
  /// kDepth: the object's nominal resting centre, and each finger's
  /// centre-to-centre distance at touch (surface distance along the
  /// approach + r_f). depth = distance − |F − c|, F the finger centre, c the
  /// centre moved by the lift and the translations since.
  Vector3 centre_P = Vector3::Zero();  ///< the nominal resting centre, palm frame
  std::array<double, kFingers> touch_distance_m{};
  kinematics::IkOptions ik;
  double tolerance_m = 0.00127;  ///< |Δ| < 0.05 in ends the closing (seed 5.3)
  /// Fraction of Δ applied per step. The seed applied all of it (gain 1),
  /// which limit-cycles on a stiff object (±0.83 in, in and out); < 1 converges.
  double gain = 1.0;
  int max_iterations = 25;
  double travel_limit_m = 0.0508;  ///< 2 in past the approach with no pad loaded: fault
  double lift_m = 0.127;           ///< 5 in (seed C.8)
};

/// The manipulation sequence (seed 5.13, Figs. 5.27–5.29, issue 7): a rotate
/// command larger than the step is done as fixed-point steps of at most
/// `max_step` with a reconfiguration of every finger back to its home
/// contact between steps; release lowers the object and opens the hand.
struct ManipulateConfig {
  enum class Reconfigure : std::uint8_t {
    kNone,     ///< fixed-point steps back to back (stops at the arms' limits)
    kRegrasp,  ///< one finger at a time: back off, return to its home pose, close under the slip
               ///< controller
    kRolling,  ///< one finger at a time rolls back to its home contact by Lie brackets (the
               ///< planner's checked reconfiguration, seed 5.12) while the others hold, then
               ///< (closed loop) closes under the slip controller
  };
  Reconfigure reconfigure = Reconfigure::kRegrasp;
  /// Rolling: which fingers roll home together (seed 6.4.3 rolled one at a
  /// time and named rolling them together as the way to speed it up).
  enum class RollGroup : std::uint8_t {
    kOne,           ///< one finger at a time, the others holding
    kOppositePair,  ///< a finger and its opposite together, the perpendicular pair holding
    kHand,          ///< every finger of the hand at once (no finger holds still)
  };
  RollGroup roll_group = RollGroup::kOne;
  /// A roll the planner refuses is replaced by a regrasp of that finger (a
  /// four-finger hand). False: the rotation stops there, the object held —
  /// the daemon's choice for the cube held on its edges, where a regrasp
  /// drops it (docs/results.md "Rolling on the cube's edges").
  bool regrasp_refused_rolls = true;
  /// Which fingers regrasp between steps (decision 59). A regrasping finger
  /// goes back to its home pose, which meets the object as at the acquire
  /// only where the object's turn since then brings a face back square to
  /// it: any turn for a ball. kSquareFaces, the daemon's choice for the cube
  /// held on its faces (square to the palm axes, as the face acquisition
  /// grasps it): a finger regrasps only if its home approach is within
  /// `regrasp_square_tolerance_rad` of a face normal of the turned cube (a
  /// finger on the rotation axis always; every finger at a turn in the
  /// cube's symmetry group). Otherwise its home pose meets a face
  /// obliquely, off the opposite finger's normal, and the cube turns under
  /// the closing finger and drops (docs/results.md "Regrasping on the cube's
  /// faces"); that finger is carried on to the next step as it is, and a
  /// refused roll of it stops the rotation, the cube held.
  enum class RegraspAt : std::uint8_t { kAnyTurn, kSquareFaces };
  RegraspAt regrasp_at = RegraspAt::kAnyTurn;
  double regrasp_square_tolerance_rad = 0.03490658503988659;  ///< 2°
  /// The names of Reconfigure's and RollGroup's values in their order (config
  /// and scenario files); the index is also set-parameter's code.
  static constexpr std::array<const char*, 3> kReconfigureNames{"none", "regrasp", "rolling"};
  static constexpr std::array<const char*, 3> kRollGroupNames{"one", "opposite_pair", "hand"};
  double default_max_step_rad = 0.5235987755982988;  ///< when the command gives none: 30°
  double retract_m = 0.0254;       ///< regrasp: back off 1 in along -x of the fingertip
  double release_open_m = 0.0508;  ///< release: open 2 in along -x after lowering
  /// Drop suspected when fewer than two of the fingers expected to hold the
  /// object (all but a regrasping one) feel it for this long [s].
  double drop_confirm_s = 0.3;
  /// Each finger's opposite across the object (0-based; the seed's bench:
  /// 1-2 and 3-4 face each other). The other two fingers of the hand are the
  /// regrasping finger's perpendicular pair.
  std::array<std::uint8_t, 4> opposite{1, 0, 3, 2};
  /// While a finger regrasps, its perpendicular pair presses this much
  /// further in along their x axes (more normal force, so friction carries
  /// the opposite finger's unbalanced push and the weight), and relaxes after.
  double regrasp_squeeze_m = 0.0;
  /// ... and its opposite backs off this much (less unbalanced push), coming
  /// back when the regrasping finger has closed.
  double regrasp_relieve_m = 0.0;
  /// Close every finger under the slip controller after each step, before
  /// the regrasps (seed 5.13's slip check). Off by default: on the simulated
  /// bench it left lighter grips and more drops (docs/results.md).
  bool slip_check_after_step = false;
  /// Face switch (seed 6.3.2): the rolling finger's pads must read "edge"
  /// (top row unloaded, bottom row loaded) this long in a row, after they
  /// have read "face" in the same roll, before the roll stops for the pivot [s].
  double edge_confirm_s = 0.02;
  /// Face switch: an approach that ends with the pads still on the face and
  /// no edge felt goes on this many more times, each the planner's overshoot
  /// further (the edge lies higher than the planner's cube says: with zero
  /// offsets the placement can land millimetres low). 0: the seed's one try.
  int edge_approach_retries = 1;
};
const char* ReconfigureName(ManipulateConfig::Reconfigure r);

/// Touch poses per finger that `calibrate` can visit.
inline constexpr int kMaxCalibrationTouches = 16;

/// Joint zero-offset calibration by touch (`calibrate`, docs/calibration.md;
/// seed 3.7 and its conclusion): before acquiring, the ball on its stand is
/// touched by every finger of the command's mask at each touch pose in turn.
/// Per touch: all those fingers move to the pose's transit point (off the
/// ball), then to its start (nearer, the fingertip aimed at the nominal
/// centre), then step along their x axes — coarse steps, one step back at
/// the first feel, then fine steps — each stopping where its pads first feel
/// the ball (a guarded move, like acquire's closing); the joints measured by
/// the encoders there are recorded and the finger backs off. After the last
/// touch the fingers return to the first transit point and the planner
/// thread estimates the offsets (kinematics::EstimateZeroOffsets); the
/// daemon applies them to the drives before the supervisor hears back.
struct CalibrateConfig {
  int touches = 0;  ///< touch poses (0: calibrate is not available)
  /// Probe start joints of every finger, per touch pose (from config at set-up).
  std::array<BenchJoints, kMaxCalibrationTouches> start{};
  double transit_back_m = 0.0127;  ///< transit point: this far back from the start along −x
  /// After the last touch the fingers return in front of the ball, to the
  /// first touch's start this far back along −x: far enough that the joint
  /// move there from the last touch's transit clears the ball.
  double return_back_m = 0.0635;
  double coarse_step_m = 0.0015;
  double fine_step_m = 0.0002;
  /// A finger that has stepped this far past its start without feeling
  /// anything skips this touch (the touch is not recorded).
  double max_travel_m = 0.025;
  double threshold_v = 0.1;  ///< felt: the finger's largest pad voltage at or above this
  double settle_s = 0.05;    ///< after each step, wait this long before reading the pads
};

/// One recorded touch.
struct CalibrationTouch {
  std::uint8_t finger = 0;  ///< 0-based
  std::uint8_t pose = 0;    ///< index of the touch pose
  JointVector q_rad = JointVector::Zero();  ///< joints from the encoders' positions when felt
  double max_volts = 0.0;                   ///< the finger's largest pad voltage then
};

/// What the supervisor asks the planner for.
struct PlanRequest {
  std::int64_t id = 0;
  CommandKind kind = CommandKind::kNone;
  BenchJoints from{};  ///< where the arms are [rad]
  BenchJoints to{};    ///< where to go [rad] (home, move, acquire)
  board::BenchCounts start_counts{};
  RotateArgs rotate;                         ///< kRotate: axis, angle, finger model
  /// kTranslate: the displacement; kSwitchFace: the brackets' (Command).
  Vector3 displacement_m = Vector3::Zero();
  std::uint8_t fingers = 0x0F;  ///< kRotate / kTranslate: the hand holding the object (bits)
  /// kSwitchFace: which leg (planning::FaceSwitchLeg: 0 place, 1 roll to the
  /// edge, 2 pivot, 3 roll on the new face, 4 bracket on the first face, 5
  /// bracket on the new face), the finger (0-based), the face it goes to.
  std::uint8_t face_leg = 0;
  std::uint8_t face_finger = 0;
  std::uint8_t to_face = 0;
  /// kSwitchFace, leg 1 (to the edge): how many times this approach has
  /// ended short of the edge already; the planner's cube is taken that many
  /// overshoots further up for it and every leg after.
  std::uint8_t face_retry = 0;
  /// kRotate with roll_mask != 0 (bits, finger 1 = bit 0): not a step but
  /// those fingers' rolling reconfiguration back to their home contacts, the
  /// contacts their joints `to[f]` make with the object, all at once; every
  /// other finger holds.
  std::uint8_t roll_mask = 0;
  /// Every pad's volts at the request (the tick's last read): what the
  /// fingertips feel where `from` was measured, for plans that measure the
  /// object by touch (decision 63).
  board::BenchPadVolts pad_volts{};
  /// kRotate steps: the command's whole angle and the part the supervisor
  /// has stepped before this one (its dead reckoning) [rad]. With the cube's
  /// orientation measured by touch, the last step is sized to what touch
  /// says is left (decision 63).
  double rotate_total_rad = 0.0;
  double rotate_done_rad = 0.0;
};

/// The planner's answer: a trajectory it owns until it is handed back.
struct PlanReply {
  std::int64_t id = 0;
  const BenchTrajectory* trajectory = nullptr;  ///< null: planning failed
  /// kCalibrate: the estimated zero-offset correction (true − believed joint,
  /// rad), already applied to the drives when the supervisor sees it; null:
  /// the estimate was refused.
  const BenchJoints* zero_offsets = nullptr;
};

/// A state change or notable event, for TACTUS_EVENT.
struct SupervisorEvent {
  double time_s = 0.0;
  SupervisorState from = SupervisorState::kDisabled;
  SupervisorState to = SupervisorState::kDisabled;
  std::array<char, 96> text{};
};

class Supervisor {
 public:
  using Boards = ContourStreamer::Boards;
  using Records = ContourStreamer::Records;

  Supervisor(const SupervisorConfig& config, ContourStreamer* streamer, const board::AxisMap* map,
             const std::array<kinematics::ArmDrive, kFingers>* drives, const Boards& boards);

  /// Decides one command (already well-formed). Real-time safe.
  RejectCode OnCommand(const Command& command, double now_s);

  /// One control tick, after the boards' records were read. Real-time safe.
  void Tick(double now_s, const Records& records);

  /// Fingertip forces of this tick (from the pads) [N]: over the limit, every
  /// axis halts and a fault latches. Real-time safe.
  void ObserveForces(const std::array<double, kFingers>& max_force_n, double now_s);
  /// The largest pad voltage of each finger this tick [V], the slip controller's input.
  void ObservePadVolts(const std::array<double, kFingers>& max_volts) { max_volts_ = max_volts; }
  /// Every pad's volts this tick, carried by the plan requests. Real-time safe.
  void ObservePads(const board::BenchPadVolts& volts) { pad_volts_ = volts; }
  /// Which fingertips feel contact this tick (pads): the drop check while an
  /// object is held. Real-time safe.
  void ObserveContacts(const std::array<bool, kFingers>& in_contact, double now_s);
  /// The pads' edge detection this tick (haptics EdgeState): `at_edge` when a
  /// finger feels the object through its bottom pad row only, `on_face` when
  /// its top row is loaded. A face switch's roll stops on the edge. Real-time safe.
  void ObserveEdges(const std::array<bool, kFingers>& at_edge,
                    const std::array<bool, kFingers>& on_face, double now_s);
  /// Turns on closing and lifting after the acquire approach (set-up).
  void SetAcquisition(const AcquireConfig& acquire) {
    acquire_ = acquire;
    compliance_m_per_v_ = acquire.object_compliance_m_per_v;
  }
  /// How rotations beyond one step and release are sequenced (set-up).
  void SetManipulation(const ManipulateConfig& manipulate) { manipulate_ = manipulate; }
  /// Turns on `calibrate` (set-up; needs SetAcquisition's model).
  void SetCalibration(const CalibrateConfig& calibrate) { calibrate_ = calibrate; }
  /// The touches recorded by the latest `calibrate`. The planner thread reads
  /// them after the kCalibrate request, while the supervisor waits for the
  /// estimate and writes none (the request queue orders the two).
  int calibration_touch_count() const { return touch_count_; }
  const CalibrationTouch& calibration_touch(int i) const {
    return touches_[static_cast<std::size_t>(i)];
  }

  /// The caller could not read a board this tick: stop everything, latch.
  void ReportBoardLost(double now_s);

  /// Delivers a plan the planner built for `reply.id`. Real-time safe.
  void OnPlan(const PlanReply& reply);

  SupervisorState state() const { return state_; }
  std::uint32_t faults() const { return faults_; }
  std::int64_t lease_client() const { return lease_client_; }
  /// True after an acquire completed (the object is held) until the hand moves away.
  bool holding_object() const { return holding_object_; }
  /// Where the supervisor expects the object's centre (palm frame): the
  /// acquisition's nominal centre moved by the lift and the completed
  /// translations since acquire (the depth input's c, decision 52).
  Vector3 expected_object_centre_P() const { return acquire_.centre_P + object_moved_P_; }
  /// Rotation done so far by the current (or last) rotate command [rad]: the
  /// sum of the completed fixed-point steps as planned.
  double rotated_rad() const { return rotated_rad_; }
  /// Completed fixed-point steps and finger regrasps of the current (or last) rotate command.
  int rotation_steps() const { return rotation_steps_; }
  int regrasps() const { return regrasps_; }
  /// Reconfigurations since start-up: fingers rolled home, fingers regrasped,
  /// and rolling plans the planner refused that a regrasp then replaced (a
  /// refusal a three-finger hand cannot replace ends the rotation: "planning
  /// failed", not counted here).
  struct ReconfigurationCounts {
    int rolled = 0;
    int regrasped = 0;
    int rolls_refused = 0;
    /// Finger regrasps left out between steps: the finger's home pose would
    /// meet the turned object obliquely (ManipulateConfig::regrasp_at).
    int regrasps_skipped = 0;
  };
  const ReconfigurationCounts& reconfigurations() const { return reconfigurations_; }
  /// How fingers are reconfigured between rotation steps (config, or set-parameter `reconfigure`).
  ManipulateConfig::Reconfigure reconfigure_mode() const { return manipulate_.reconfigure; }
  /// What the slip controller's weight input is told (set-parameter
  /// object_mass_kg, times standard gravity) [N].
  double object_weight_n() const { return acquire_.object_weight_n; }
  /// What the compliance input is told or, after an acquire that measured
  /// it, the measurement [m/V].
  double object_compliance_m_per_v() const { return compliance_m_per_v_; }
  /// The last acquire's measurement (valid: enough samples over enough
  /// pad voltage), with the seed's compliance index beside it.
  const contact::GraspComplianceFit& compliance_fit() const { return compliance_fit_; }
  ManipulateConfig::RollGroup roll_group() const { return manipulate_.roll_group; }
  /// Face switches completed since start-up, and whether the last face
  /// switch's roll was stopped by the pads feeling the edge.
  int face_switches() const { return face_switches_; }
  bool edge_detected() const { return edge_detected_; }
  /// Approaches of the last face switch that ended on the face and went on.
  int edge_retries() const { return edge_retries_; }
  /// The face switch's Lie-bracket motion in flight: 1 on the first face, 2
  /// on the new face, 0 none (for ground-truth measurement in scenarios).
  int face_bracket_in_flight() const {
    return manip_phase_ == ManipPhase::kSwitchBracketBefore  ? 1
           : manip_phase_ == ManipPhase::kSwitchBracketAfter ? 2
                                                             : 0;
  }
  /// The fingers that acquired (and hold) the object, as bits (finger 1 = bit 0).
  std::uint8_t hand() const { return hand_mask_; }
  /// Joint angles from the latest records [rad].
  const BenchJoints& joints() const { return joints_; }
  const board::BenchPadVolts& pad_volts() const { return pad_volts_; }
  const board::BenchCounts& counts() const { return counts_; }

  // Outputs for the other threads (single consumer each).
  SpscQueue<PlanRequest, 8>& plan_requests() { return plan_requests_; }
  /// Plans the supervisor is done with; the planner frees them.
  SpscQueue<const BenchTrajectory*, 8>& retired_plans() { return retired_; }
  SpscQueue<SupervisorEvent, 64>& events() { return events_; }

 private:
  void Enter(SupervisorState next, double now_s, const char* why);
  bool RequestPlan(CommandKind kind, const BenchJoints& target);
  void StopMotion();     // controlled: streamer ramps to rest
  void HaltAllBoards();  // ST on every board that answers
  void Retire();
  void Latch(std::uint32_t bits, double now_s, const char* why);
  // After an acquire motion: the next closing step, the lift, or done.
  void NextAcquireStep(double now_s);
  // One closing step of the slip controller for the fingers in `mask`: their
  // targets in `target`, `*settled` when every |Δ| is below the tolerance,
  // `*largest` the largest |Δ|. False after latching a fault.
  // The acquire's closing: one sample per opposite pair for the compliance fit,
  // and the compliance input updated from it once it is valid.
  void MeasureCompliance(double now_s);
  bool ClosingStep(std::uint32_t mask, BenchJoints* target, bool* settled, double* largest,
                   double now_s);
  // Every fingertip in `mask` moved by `d_S` (station frame) or by `along_x`
  // along its own x axis; false after latching a fault.
  bool OffsetFingertips(std::uint32_t mask, const Vector3& d_S, double along_x, BenchJoints* target,
                        double now_s, const char* what);
  // Closing under the slip controller starts now for the fingers in `mask`:
  // the iteration count restarts and their travel limit counts from here.
  void StartClosing(std::uint32_t mask);
  // kDepth: finger f's centre distance |F − c| from the expected object centre
  // at the commanded joints (the depth input's measure), from its fingertip
  // pose X_Sf = FK(joints_[f]) when the caller has it.
  double CentreDistance(std::size_t f) const;
  double CentreDistance(std::size_t f, const Pose& X_Sf) const;
  // Finger f's centre F (the tip ball's centre, r_f behind the fingertip
  // along its x axis) in its station frame, from its fingertip pose X_Sf.
  Vector3 FingerCentre(std::size_t f, const Pose& X_Sf) const {
    return X_Sf.translation() - acquire_.tip_radius_m[f] * X_Sf.linear().col(0);
  }
  // After a manipulation motion (rotation step, regrasp phase, release phase).
  void NextManipulationStep(double now_s);
  bool RequestRotationStep(double now_s);
  // After a calibration motion (transit, start, probe step, back off), or
  // when a probe step has settled: the next motion of the touch sequence.
  void NextCalibrationStep(double now_s);
  // Fingers in the calibration mask to the transit point (back > 0) or the
  // start of touch pose `pose`; false after latching a fault.
  bool CalibrationPose(int pose, double back_m, BenchJoints* target, double now_s);
  // The first finger of the hand at or after `from` (kFingers: none).
  std::size_t NextHandFinger(std::size_t from) const;
  void Event(double now_s, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

  SupervisorConfig config_;
  ContourStreamer* streamer_;
  const board::AxisMap* map_;
  const std::array<kinematics::ArmDrive, kFingers>* drives_;
  Boards boards_;

  SupervisorState state_ = SupervisorState::kDisabled;
  std::uint32_t faults_ = 0;
  std::int64_t lease_client_ = 0;
  double lease_seen_s_ = 0.0;
  double now_s_ = 0.0;
  std::int64_t next_plan_id_ = 1;
  std::int64_t pending_plan_ = 0;  // waiting for this plan id
  CommandKind pending_kind_ = CommandKind::kNone;
  BenchJoints target_{};  // of the current or held motion
  CommandKind motion_kind_ = CommandKind::kNone;
  const BenchTrajectory* active_plan_ = nullptr;
  bool hold_after_stop_ = false;  // stopping because of hold / lease, not e-stop
  bool have_records_ = false;
  enum class AcquirePhase : std::uint8_t { kNone, kApproach, kClose, kLift };
  AcquireConfig acquire_;
  AcquirePhase acquire_phase_ = AcquirePhase::kNone;
  int close_iterations_ = 0;
  std::array<double, kFingers> max_volts_{};
  board::BenchPadVolts pad_volts_{};
  std::array<double, kFingers> approach_x_m_{};
  // kDepth: how far the object has been moved from its resting centre (palm
  // frame): the lift, then each completed translation; zero again on release.
  Vector3 object_moved_P_ = Vector3::Zero();
  // kDepth: per finger, what the rolls since it was last at its home grasp
  // changed its centre distance |F − c| by. A planned roll keeps the
  // contact's squeeze (on the ball |F − c| stays; hinged by φ about a
  // cube's edge d out, with the centre ρ from the edge, it shortens by about
  // ρ (1 − cos φ) d / (d + ρ), 1.5 mm at 20°), so the depth input counts it
  // back: depth = touch − |F − c| + offset. Zero at the acquire and whenever
  // the finger regrasps to its home pose (decision 56).
  std::array<double, kFingers> depth_offset_m_{};
  std::array<double, kFingers> roll_start_distance_m_{};  // |F − c| when the roll began
  // The compliance input and its measurement during the acquire's closing.
  double compliance_m_per_v_ = 0.0;
  contact::GraspComplianceFit compliance_fit_;
  bool compliance_reported_ = false;
  Vector3 translation_P_ = Vector3::Zero();  // the translation under way
  bool holding_object_ = false;  // acquired and not released since
  // The manipulation sequence.
  enum class ManipPhase : std::uint8_t {
    kNone,
    kRotateStep,
    kSlipCheck,
    kSecure,
    kRetract,
    kReturn,
    kRegraspClose,
    kRelax,
    kRoll,  // rolling reconfiguration of regrasp_finger_ (Reconfigure::kRolling)
    kLower,
    kOpen,
    kSwitchSqueeze,  // face switch: the perpendicular pair presses in
    kSwitchPlace,    // back off, to the start near the edge, press in
    kSwitchRoll,     // roll toward the edge until the pads feel it
    kSwitchPivot,    // over the edge
    kSwitchRollOn,   // roll on the new face
    kSwitchBracketBefore,  // the Lie-bracket motion on the first face (a bracket was asked for)
    kSwitchOppositePress,  // the opposite finger presses in for it
    kSwitchBracketAfter,   // and on the new face
    kSwitchRelax,    // the pair relaxes
  };
  ManipulateConfig manipulate_;
  ManipPhase manip_phase_ = ManipPhase::kNone;
  RotateArgs rotate_;           // the command being carried out
  double remaining_rad_ = 0.0;  // of the command, after the completed steps
  double step_rad_ = 0.0;       // the step in flight
  double rotated_rad_ = 0.0;
  int rotation_steps_ = 0;
  int regrasps_ = 0;
  bool roll_refused_ = false;  // the planner refused the rolling plan in flight
  ReconfigurationCounts reconfigurations_;
  bool rolled_ = false;        // the finger in reconfiguration rolls (not regrasps)
  std::uint32_t roll_mask_ = 0;        // the fingers rolling together (regrasp_finger_ among them)
  std::uint32_t reconfigured_ = 0;     // the hand's fingers reconfigured since the last step
  std::size_t regrasp_finger_ = 0;
  std::uint8_t hand_mask_ = 0x0F;          // the fingers that acquired the object (bits)
  std::array<bool, kFingers> contacts_{};  // the pads' contact, latest tick
  BenchJoints home_grasp_{};       // the joints at the end of acquire: every finger's home contact
  Matrix3 turn_since_acquire_ = Matrix3::Identity();  // the completed steps' rotations, palm frame
  double too_few_since_s_ = -1.0;  // drop check: fewer than two expected contacts since then
  bool drop_check_armed_ = false;
  // Face switch.
  std::uint8_t switch_to_face_ = 0;
  Vector3 switch_bracket_P_ = Vector3::Zero();  // the brackets beside it (zero: none)
  bool edge_armed_ = false;     // the rolling finger's top row was loaded in this roll
  double edge_since_s_ = -1.0;  // the pads have read "edge" since then
  bool edge_detected_ = false;
  double edge_detected_s_ = -1.0;
  int edge_retries_ = 0;  // approaches of this switch that ended short of the edge
  int face_switches_ = 0;
  bool RequestFaceSwitchLeg(std::uint8_t leg);
  // The first leg of a switch after the squeeze: the bracket on the first
  // face if one was asked for, else the placement (false: the queue is full).
  bool StartFaceSwitchLegs();
  bool RequestRoll(std::uint32_t mask);
  int HandSize() const;  // fingers in the hand
  // The angle between the approach of finger f's home pose and the nearest
  // face normal of the object as turned since the acquire
  // (ManipulateConfig::regrasp_at): 0 for kAnyTurn.
  double HomeObliquity(std::size_t f) const;
  // A plan request from where the arms are (from = to = the joints now), and
  // its hand-over to the planner (false: the queue is full).
  PlanRequest NewRequest(CommandKind kind);
  bool Submit(const PlanRequest& r);
  BenchJoints joints_{};
  board::BenchCounts counts_{};
  // Calibration by touch.
  enum class CalibPhase : std::uint8_t {
    kNone,
    kTransit,  // to a touch's transit point
    kStart,    // to its start
    kProbe,    // a guarded step
    kSettle,   // waiting before the pads are read
    kBack,     // back to the transit point
    kHome,     // in front of the ball after the last touch
    kSolve     // waiting for the estimate
  };
  enum class ProbeStage : std::uint8_t { kCoarse, kFine, kFelt, kSkipped };
  CalibrateConfig calibrate_;
  CalibPhase calib_phase_ = CalibPhase::kNone;
  int calib_pose_ = 0;
  std::uint8_t calib_mask_ = 0;
  std::array<ProbeStage, kFingers> probe_stage_{};
  std::array<double, kFingers> probe_travel_m_{};
  double settle_until_s_ = 0.0;
  std::array<CalibrationTouch, kFingers * kMaxCalibrationTouches> touches_{};
  int touch_count_ = 0;
  BenchJoints measured_joints_{};  // from the encoders' positions (not the references)

  SpscQueue<PlanRequest, 8> plan_requests_;
  SpscQueue<const BenchTrajectory*, 8> retired_;
  SpscQueue<SupervisorEvent, 64> events_;
};

}  // namespace tactus::control
