#pragma once
/// @file
/// The daemon's supervisor: the state machine that owns the bench's motion, its kernel and skills.
/// Control thread, once per tick; never allocates, locks, logs or throws. States, legal commands,
/// faults and leases: docs/architecture.md, "7. The supervisor's states".

#include <array>
#include <cstdint>

#include "tactus/board/axis_map.h"
#include "tactus/control/command.h"
#include "tactus/control/contour_streamer.h"
#include "tactus/control/monitors.h"
#include "tactus/control/plan_request.h"
#include "tactus/control/skill.h"
#include "tactus/control/skills/skill_table.h"
#include "tactus/control/supervisor_config.h"
#include "tactus/control/supervisor_state.h"
#include "tactus/core/spsc_queue.h"
#include "tactus/kinematics/drive.h"

namespace tactus::control {

/// The kernel: what must never be bypassed — the states (docs/architecture.md §7), the motion
/// lease, the fault latch, the limits (position error, fingertip force, a
/// dropped object), e-stop and abort, and the hand-off of plans to the
/// streamer. It runs one skill at a time (SkillTable) and knows them only
/// through `Skill`.
class Supervisor {
 public:
  using Boards = ContourStreamer::Boards;
  using Records = ContourStreamer::Records;
  using ReconfigurationCounts = RotateSkill::Counts;

  Supervisor(const SupervisorConfig& config, ContourStreamer* streamer, const board::AxisMap* map,
             const std::array<kinematics::ArmDrive, kFingers>* drives, const Boards& boards);

  /// Decides one command (already well-formed). Real-time safe.
  RejectCode OnCommand(const Command& command, double now_s);
  /// A ramped stop and hold, as the hold command, with the event saying why (the daemon's own
  /// holds: the loop overran its deadlines, the daemon is stopping). Real-time safe.
  RejectCode Hold(double now_s, const char* why);

  /// One control tick, after the boards' records were read. Real-time safe.
  void Tick(double now_s, const Records& records);

  /// Fingertip forces of this tick (from the pads) [N]: over the limit, every
  /// axis halts and a fault latches. Real-time safe.
  void ObserveForces(const std::array<double, kFingers>& max_force_n, double now_s);
  /// The largest pad voltage of each finger this tick [V], the slip controller's input.
  void ObservePadVolts(const std::array<double, kFingers>& max_volts) {
    obs_.max_volts = max_volts;
  }
  /// Every pad's volts this tick, carried by the plan requests. Real-time safe.
  void ObservePads(const board::BenchPadVolts& volts) { obs_.pad_volts = volts; }
  /// The pads' own health this tick (after ObservePads): an implausible or stuck pad halts
  /// every axis and latches kFaultPad naming finger and pad; the start of a saturation
  /// episode is an event. Real-time safe.
  void ObservePadHealth(const BenchPadConditions& conditions, double now_s);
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
    grasp_.compliance_m_per_v = acquire.object_compliance_m_per_v;
  }
  /// How rotations beyond one step and release are sequenced (set-up).
  void SetManipulation(const ManipulateConfig& manipulate) { manipulate_ = manipulate; }
  /// Turns on `calibrate` (set-up; needs SetAcquisition's model).
  void SetCalibration(const CalibrateConfig& calibrate) { calibrate_ = calibrate; }
  /// The touches recorded by the latest `calibrate` (CalibrateSkill::touch);
  /// the control thread's to read (the daemon publishes them in a snapshot).
  int calibration_touch_count() const { return skills_.calibrate.touch_count(); }
  const CalibrationTouch& calibration_touch(int i) const { return skills_.calibrate.touch(i); }

  /// The caller could not read `board` (0-based) this tick, for `why`: stop everything,
  /// latch, and say which board and why (event, status fault_text).
  void ReportBoardLost(double now_s, int board = -1,
                       board::BoardStatus why = board::BoardStatus::kDisconnected);

  /// Delivers a plan the planner built for `reply.id`. Real-time safe.
  void OnPlan(const PlanReply& reply);

  SupervisorState state() const { return state_; }
  std::uint32_t faults() const { return faults_; }
  /// Why the supervisor last entered kFault (the event's text, cut to fit), "" when
  /// no fault is latched: status `fault_text`.
  const char* fault_text() const { return fault_text_.data(); }
  std::int64_t lease_client() const { return lease_.client(); }
  /// True after an acquire completed (the object is held) until the hand moves away.
  bool holding_object() const { return grasp_.holding; }
  /// Where the supervisor expects the object's centre (palm frame): the
  /// acquisition's nominal centre moved by the lift and the completed
  /// translations since acquire (the depth input's c, decision 52).
  Vector3 expected_object_centre_P() const { return acquire_.centre_P + grasp_.moved_P; }
  /// Rotation done so far by the current (or last) rotate command [rad]: the
  /// sum of the completed fixed-point steps as planned.
  double rotated_rad() const { return skills_.rotate.rotated_rad(); }
  /// Completed fixed-point steps and finger regrasps of the current (or last) rotate command.
  int rotation_steps() const { return skills_.rotate.steps(); }
  int regrasps() const { return skills_.rotate.regrasps(); }
  /// Reconfigurations since start-up (RotateSkill::Counts).
  const ReconfigurationCounts& reconfigurations() const { return skills_.rotate.counts(); }
  /// How fingers are reconfigured between rotation steps (config, or set-parameter `reconfigure`).
  ManipulateConfig::Reconfigure reconfigure_mode() const { return manipulate_.reconfigure; }
  /// What the slip controller's weight input is told (set-parameter
  /// object_mass_kg, times standard gravity) [N].
  double object_weight_n() const { return acquire_.object_weight_n; }
  /// What the compliance input is told or, after an acquire that measured
  /// it, the measurement [m/V].
  double object_compliance_m_per_v() const { return grasp_.compliance_m_per_v; }
  /// The last acquire's measurement (valid: enough samples over enough
  /// pad voltage), with the seed's compliance index beside it.
  const contact::GraspComplianceFit& compliance_fit() const { return grasp_.compliance_fit; }
  ManipulateConfig::RollGroup roll_group() const { return manipulate_.roll_group; }
  /// Face switches completed since start-up, and whether the last face
  /// switch's roll was stopped by the pads feeling the edge.
  int face_switches() const { return skills_.face_switch.switches(); }
  bool edge_detected() const { return skills_.face_switch.edge_detected(); }
  /// Approaches of the last face switch that ended on the face and went on.
  int edge_retries() const { return skills_.face_switch.edge_retries(); }
  /// The face switch's Lie-bracket motion in flight: 1 on the first face, 2
  /// on the new face, 0 none (for ground-truth measurement in scenarios).
  int face_bracket_in_flight() const { return skills_.face_switch.bracket_in_flight(); }
  /// What the hand is doing (status, TACTUS_SKILL): the command of the motion
  /// in progress, held or stopping ("" when none), its skill's phase and
  /// progress, and how much of the plan streaming now is sent (−1: none).
  struct Activity {
    const char* skill = "";
    SkillActivity of;
    double plan_progress = -1.0;
  };
  Activity activity() const;
  /// The held object's turn since the acquire, as dead-reckoned from the
  /// completed steps (palm frame).
  const Matrix3& object_turn_since_acquire() const { return grasp_.turn_since_acquire; }
  /// The fingers that acquired (and hold) the object, as bits (finger 1 = bit 0).
  std::uint8_t hand() const { return grasp_.hand_mask; }
  /// Joint angles from the latest records [rad].
  const BenchJoints& joints() const { return obs_.joints; }
  const board::BenchPadVolts& pad_volts() const { return obs_.pad_volts; }
  const board::BenchCounts& counts() const { return obs_.counts; }

  // Outputs for the other threads (single consumer each).
  SpscQueue<PlanRequest, 8>& plan_requests() { return plans_.queue(); }
  /// Plans the supervisor is done with; the planner frees them.
  SpscQueue<const BenchTrajectory*, 8>& retired_plans() { return retired_; }
  SpscQueue<SupervisorEvent, 64>& events() { return events_.queue(); }

 private:
  SkillContext Context();
  RejectCode StartSkill(Skill* skill, const Command& c);
  // The kernel's checks of a skill's start: its states, the lease.
  RejectCode Admit(const Skill& skill, const Command& c) const;
  RejectCode Resume(const Command& c);
  /// In holding: another client holds the lease and was heard within holding_lease_s.
  bool HoldingLeaseBlocks(std::int64_t client) const;
  RejectCode SetParameter(const Command& c);
  RejectCode EStop();
  RejectCode Reset();
  void Apply(const SkillOutcome& outcome);
  void Enter(SupervisorState next, double now_s, const char* why);
  void Latch(std::uint32_t bits, double now_s, const char* why);
  void StopMotion();     // controlled: streamer ramps to rest
  void HaltAllBoards();  // ST on every board that answers
  // Every board halted, the plan in hand freed and the awaited one forgotten, `bits` latched.
  void HaltAndLatch(std::uint32_t bits, double now_s, const char* why);
  void Retire();
  // Joints from the records: the references (every plan's start) and, while
  // the skill asks, the encoders'.
  void ReadJoints(const Records& records);
  // The awaited plan is later than plan_timeout_s: the motion gives up (its skill is told
  // the plan failed) and the plan, when it comes, is stale.
  void GiveUpOnALatePlan(double now_s);
  // The plan in hand streams one tick; false after a streaming fault.
  bool StreamTick(const Records& records);

  SupervisorConfig config_;
  ContourStreamer* streamer_;
  const board::AxisMap* map_;
  const std::array<kinematics::ArmDrive, kFingers>* drives_;
  Boards boards_;
  AcquireConfig acquire_;
  ManipulateConfig manipulate_;
  CalibrateConfig calibrate_;

  SupervisorState state_ = SupervisorState::kDisabled;
  std::uint32_t faults_ = 0;
  std::array<char, 80> fault_text_{};  ///< status_t.fault_text's size
  Lease lease_;
  Observation obs_;
  HeldGrasp grasp_;
  ClosingState closing_;
  DropMonitor drop_;
  PadMonitor pad_health_;
  SkillTable skills_;
  Skill* skill_ = nullptr;  // the skill of the current (or last) motion
  const char* motion_name_ = "";  // its command (CommandKindName)
  const BenchTrajectory* active_plan_ = nullptr;
  bool hold_after_stop_ = false;  // stopping because of hold / lease, not e-stop
  std::int64_t awaited_plan_ = 0;  // the request GiveUpOnALatePlan times, since awaited_since_s_
  double awaited_since_s_ = 0.0;

  PlanPort plans_;
  SpscQueue<const BenchTrajectory*, 8> retired_;
  EventLog events_;
};

}  // namespace tactus::control
