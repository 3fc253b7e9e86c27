#include "tactus/control/supervisor.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>

#include <Eigen/Geometry>

#include "tactus/core/units.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::control {

namespace {
constexpr double kPiRad = 3.14159265358979323846;

// A set-parameter value that is the code of one of `count` modes: 0, 1, ...
bool IsModeCode(double value, std::size_t count) {
  return value >= 0.0 && value < static_cast<double>(count) && value == std::floor(value);
}
}  // namespace

const char* ReconfigureName(ManipulateConfig::Reconfigure r) {
  const auto i = static_cast<std::size_t>(r);
  return i < ManipulateConfig::kReconfigureNames.size() ? ManipulateConfig::kReconfigureNames[i]
                                                         : "unknown";
}

const char* SupervisorStateName(SupervisorState s) {
  switch (s) {
    case SupervisorState::kDisabled:
      return "disabled";
    case SupervisorState::kIdle:
      return "idle";
    case SupervisorState::kMoving:
      return "moving";
    case SupervisorState::kHolding:
      return "holding";
    case SupervisorState::kStopping:
      return "stopping";
    case SupervisorState::kFault:
      return "fault";
    case SupervisorState::kAborted:
      return "aborted";
  }
  return "unknown";
}

Supervisor::Supervisor(const SupervisorConfig& config, ContourStreamer* streamer,
                       const board::AxisMap* map,
                       const std::array<kinematics::ArmDrive, kFingers>* drives,
                       const Boards& boards)
    : config_(config), streamer_(streamer), map_(map), drives_(drives), boards_(boards) {
  for (auto& q : joints_) q.setZero();
  for (auto& q : target_) q.setZero();
}

void Supervisor::Enter(SupervisorState next, double now_s, const char* why) {
  SupervisorEvent e;
  e.time_s = now_s;
  e.from = state_;
  e.to = next;
  std::snprintf(e.text.data(), e.text.size(), "%s -> %s: %s", SupervisorStateName(state_),
                SupervisorStateName(next), why);
  state_ = next;
  if (next != SupervisorState::kMoving) {
    manip_phase_ = ManipPhase::kNone;  // a stop ends the sequence
    calib_phase_ = CalibPhase::kNone;
  }
  events_.TryPush(e);                  // a full event queue drops the event, never blocks
}

void Supervisor::Latch(std::uint32_t bits, double now_s, const char* why) {
  faults_ |= bits;
  Enter(SupervisorState::kFault, now_s, why);
}

void Supervisor::Retire() {
  if (active_plan_ != nullptr) retired_.TryPush(active_plan_);
  active_plan_ = nullptr;
}

void Supervisor::HaltAllBoards() {
  for (board::MotionBoard* b : boards_) b->Stop(board::AxisSet::All());
}

void Supervisor::StopMotion() {
  if (active_plan_ != nullptr && streamer_->state() == StreamState::kStreaming)
    streamer_->RequestStop();
  pending_plan_ = 0;  // a plan still on its way is no longer wanted
}

PlanRequest Supervisor::NewRequest(CommandKind kind) {
  PlanRequest r;
  r.id = next_plan_id_++;
  r.kind = kind;
  r.from = joints_;
  r.to = joints_;
  r.start_counts = counts_;
  r.pad_volts = pad_volts_;
  return r;
}

bool Supervisor::Submit(const PlanRequest& r) {
  if (!plan_requests_.TryPush(r)) return false;
  pending_plan_ = r.id;
  pending_kind_ = r.kind;
  return true;
}

bool Supervisor::RequestPlan(CommandKind kind, const BenchJoints& target) {
  if (!have_records_) return false;
  PlanRequest r = NewRequest(kind);
  r.to = target;
  return Submit(r);
}

RejectCode Supervisor::OnCommand(const Command& c, double now_s) {
  now_s_ = now_s;
  if (c.client_id != 0 && c.client_id == lease_client_) lease_seen_s_ = now_s;
  const SupervisorState s = state_;
  switch (c.kind) {
    case CommandKind::kHeartbeat:
      return RejectCode::kNone;
    case CommandKind::kEStop:
      if (s == SupervisorState::kMoving || s == SupervisorState::kStopping) {
        hold_after_stop_ = false;
        StopMotion();
        faults_ |= kFaultEStop;
        if (s != SupervisorState::kStopping) Enter(SupervisorState::kStopping, now_s, "e-stop");
      } else if (s == SupervisorState::kIdle || s == SupervisorState::kHolding ||
                 s == SupervisorState::kFault) {
        Latch(kFaultEStop, now_s, "e-stop");
      } else {
        faults_ |= kFaultEStop;  // motors are off already; the fault still latches
      }
      return RejectCode::kNone;
    case CommandKind::kAbort:
      for (board::MotionBoard* b : boards_) {
        b->Abort();
        b->MotorOff(board::AxisSet::All());
      }
      Retire();
      pending_plan_ = 0;
      faults_ |= kFaultAbort;
      lease_client_ = 0;
      if (s != SupervisorState::kAborted)
        Enter(SupervisorState::kAborted, now_s, "abort: motors off");
      return RejectCode::kNone;
    case CommandKind::kReset:
      if (s == SupervisorState::kFault) {
        for (board::MotionBoard* b : boards_)
          if (!b->ServoHere(board::AxisSet::All()).ok()) return RejectCode::kFaultLatched;
        faults_ = 0;
        lease_client_ = 0;
        Enter(SupervisorState::kIdle, now_s, "reset");
        return RejectCode::kNone;
      }
      if (s == SupervisorState::kAborted) {
        faults_ = 0;
        Enter(SupervisorState::kDisabled, now_s, "reset");
        return RejectCode::kNone;
      }
      return RejectCode::kIllegalInState;
    case CommandKind::kEnable:
      if (s != SupervisorState::kDisabled) return RejectCode::kIllegalInState;
      for (board::MotionBoard* b : boards_)
        if (!b->ServoHere(board::AxisSet::All()).ok()) return RejectCode::kIllegalInState;
      Enter(SupervisorState::kIdle, now_s, "enabled: servo here");
      return RejectCode::kNone;
    case CommandKind::kHome:
    case CommandKind::kMove:
    case CommandKind::kAcquire: {
      if (s == SupervisorState::kFault || s == SupervisorState::kAborted)
        return RejectCode::kFaultLatched;
      if (s != SupervisorState::kIdle && s != SupervisorState::kHolding)
        return RejectCode::kIllegalInState;
      if (s == SupervisorState::kHolding && lease_client_ != 0 && lease_client_ != c.client_id)
        return RejectCode::kLeaseHeld;
      BenchJoints target = joints_;
      if (c.kind == CommandKind::kHome) target = config_.home;
      if (c.kind == CommandKind::kAcquire) {
        // The hand: the fingers that acquire and then hold and manipulate the
        // object (the seed ran most trials with three); the others stay put.
        int n = 0;
        for (std::size_t f = 0; f < kFingers; ++f) n += (c.finger_mask >> f) & 1u;
        if (n < 3) return RejectCode::kOutOfRange;
        for (std::size_t f = 0; f < kFingers; ++f)
          if ((c.finger_mask >> f) & 1u) target[f] = config_.acquire[f];
      }
      if (c.kind == CommandKind::kMove)
        for (std::size_t f = 0; f < kFingers; ++f)
          if ((c.finger_mask >> f) & 1u) target[f] = c.joints[f];
      for (const JointVector& q : target)
        for (int j = 0; j < 6; ++j)
          if (q[j] < config_.lower_rad[j] || q[j] > config_.upper_rad[j])
            return RejectCode::kOutOfRange;
      if (!RequestPlan(c.kind, target)) return RejectCode::kBusy;
      // Moving the arms by joints ends any hold on an object: the client
      // takes it away (release puts it down).
      holding_object_ = false;
      target_ = target;
      motion_kind_ = c.kind;
      acquire_phase_ =
          c.kind == CommandKind::kAcquire ? AcquirePhase::kApproach : AcquirePhase::kNone;
      if (c.kind == CommandKind::kAcquire) {
        hand_mask_ = c.finger_mask;
        object_moved_P_.setZero();  // the object rests where the bench says
        depth_offset_m_.fill(0.0);
      }
      close_iterations_ = 0;
      lease_client_ = c.client_id;
      lease_seen_s_ = now_s;
      Enter(SupervisorState::kMoving, now_s, CommandKindName(c.kind));
      return RejectCode::kNone;
    }
    case CommandKind::kHold:
      if (s == SupervisorState::kHolding) return RejectCode::kNone;
      if (s != SupervisorState::kMoving) return RejectCode::kIllegalInState;
      hold_after_stop_ = true;
      StopMotion();
      Enter(SupervisorState::kStopping, now_s, "hold");
      return RejectCode::kNone;
    case CommandKind::kResume:
      if (s != SupervisorState::kHolding) return RejectCode::kIllegalInState;
      if (motion_kind_ == CommandKind::kRotate || motion_kind_ == CommandKind::kTranslate ||
          motion_kind_ == CommandKind::kRelease || motion_kind_ == CommandKind::kSwitchFace ||
          motion_kind_ == CommandKind::kCalibrate)
        return RejectCode::kIllegalInState;  // object motions are re-commanded, not resumed
      if (lease_client_ != 0 && lease_client_ != c.client_id) return RejectCode::kLeaseHeld;
      if (!RequestPlan(motion_kind_, target_)) return RejectCode::kBusy;
      lease_client_ = c.client_id;
      lease_seen_s_ = now_s;
      Enter(SupervisorState::kMoving, now_s, "resume");
      return RejectCode::kNone;
    case CommandKind::kSetParameter:
      if (std::strcmp(c.name.data(), "lease_timeout_s") == 0) {
        if (!(c.value >= 0.05 && c.value <= 10.0)) return RejectCode::kOutOfRange;
        config_.lease_timeout_s = c.value;
        return RejectCode::kNone;
      }
      if (std::strcmp(c.name.data(), "object_compliance_mm_per_v") == 0) {  // the compliance input
        if (!(c.value >= 0.0 && c.value <= 1000.0)) return RejectCode::kOutOfRange;
        if (s == SupervisorState::kMoving) return RejectCode::kIllegalInState;
        acquire_.object_compliance_m_per_v = c.value * 1e-3;
        compliance_m_per_v_ = acquire_.object_compliance_m_per_v;  // told, until measured
        return RejectCode::kNone;
      }
      if (std::strcmp(c.name.data(), "measure_compliance") == 0) {  // 0 told, 1 measured at acquire
        if (!IsModeCode(c.value, 2)) return RejectCode::kOutOfRange;
        if (s == SupervisorState::kMoving) return RejectCode::kIllegalInState;
        acquire_.measure_compliance = c.value != 0.0;
        return RejectCode::kNone;
      }
      if (std::strcmp(c.name.data(), "object_mass_kg") == 0) {  // the weight input's object
        if (!(c.value >= 0.0 && c.value <= 50.0)) return RejectCode::kOutOfRange;
        if (s == SupervisorState::kMoving) return RejectCode::kIllegalInState;
        acquire_.object_weight_n = c.value * units::kStandardGravity;
        return RejectCode::kNone;
      }
      // Modes by code, the index of their name (ManipulateConfig::k*Names).
      if (std::strcmp(c.name.data(), "roll_together") == 0) {  // 0 one, 1 opposite pair, 2 hand
        if (!IsModeCode(c.value, ManipulateConfig::kRollGroupNames.size()))
          return RejectCode::kOutOfRange;
        if (s == SupervisorState::kMoving) return RejectCode::kIllegalInState;
        manipulate_.roll_group = static_cast<ManipulateConfig::RollGroup>(c.value);
        return RejectCode::kNone;
      }
      if (std::strcmp(c.name.data(), "reconfigure") == 0) {  // 0 none, 1 regrasp, 2 rolling
        if (!IsModeCode(c.value, ManipulateConfig::kReconfigureNames.size()))
          return RejectCode::kOutOfRange;
        if (s == SupervisorState::kMoving) return RejectCode::kIllegalInState;
        manipulate_.reconfigure = static_cast<ManipulateConfig::Reconfigure>(c.value);
        return RejectCode::kNone;
      }
      return RejectCode::kUnknownParameter;
    case CommandKind::kTranslate:
    case CommandKind::kRotate:
    case CommandKind::kRelease: {
      // Motions of the held object. A rotation is done in fixed-point steps
      // of at most max_step with every finger reconfigured between steps;
      // a translation is one fixed-point motion; release lowers the object
      // by the lift and opens the hand. Planned off this thread from the
      // measured grasp.
      if (s == SupervisorState::kFault || s == SupervisorState::kAborted)
        return RejectCode::kFaultLatched;
      if (s != SupervisorState::kIdle || !holding_object_) return RejectCode::kIllegalInState;
      if (!have_records_ || acquire_.model == nullptr) return RejectCode::kBusy;
      target_ = joints_;  // a hold keeps the arms where they stop; resume is not offered
      motion_kind_ = c.kind;
      acquire_phase_ = AcquirePhase::kNone;
      if (c.kind == CommandKind::kRelease) {
        BenchJoints target = joints_;
        if (!OffsetFingertips(hand_mask_, Vector3(0.0, 0.0, -acquire_.lift_m), 0.0, &target, now_s,
                              "release: the lowered pose is unreachable"))
          return RejectCode::kNone;  // latched, the event says why
        if (!RequestPlan(CommandKind::kMove, target)) return RejectCode::kBusy;
        manip_phase_ = ManipPhase::kLower;
      } else if (c.kind == CommandKind::kRotate) {
        rotate_ = c.rotate;
        if (!(rotate_.max_step_rad > 0.0)) rotate_.max_step_rad = manipulate_.default_max_step_rad;
        // A regrasp lets go of one finger: the other three must hold. A
        // three-finger hand (seed: fingers 1, 3, 4) has two of them at right
        // angles when an opposing one lets go, so it gets one step only. A
        // rolling finger keeps its contact: three fingers are enough.
        if (HandSize() < 4 && manipulate_.reconfigure == ManipulateConfig::Reconfigure::kRegrasp &&
            std::abs(c.rotate.angle_rad) > rotate_.max_step_rad + 1e-12)
          return RejectCode::kUnsupported;
        remaining_rad_ = c.rotate.angle_rad;
        rotated_rad_ = 0.0;
        rotation_steps_ = 0;
        regrasps_ = 0;
        if (!RequestRotationStep(now_s)) return RejectCode::kBusy;
      } else {
        PlanRequest r = NewRequest(c.kind);
        r.displacement_m = c.displacement_m;
        translation_P_ = c.kind == CommandKind::kTranslate ? c.displacement_m : Vector3::Zero();
        r.rotate = c.rotate;  // the finger model
        r.fingers = hand_mask_;
        rotate_ = c.rotate;
        if (!Submit(r)) return RejectCode::kBusy;
        manip_phase_ = ManipPhase::kNone;
      }
      lease_client_ = c.client_id;
      lease_seen_s_ = now_s;
      Enter(SupervisorState::kMoving, now_s, CommandKindName(c.kind));
      // Enter(kMoving) keeps the phase just set.
      return RejectCode::kNone;
    }
    case CommandKind::kSwitchFace: {
      // One finger of the hand goes over an edge onto the next face of the
      // held cube while the other three hold (seed 6.3.2): the perpendicular
      // pair presses in, then the planner's legs (place, roll to the edge,
      // pivot, roll on the new face) with the roll stopped by the pads.
      if (s == SupervisorState::kFault || s == SupervisorState::kAborted)
        return RejectCode::kFaultLatched;
      if (s != SupervisorState::kIdle || !holding_object_) return RejectCode::kIllegalInState;
      if (!have_records_ || acquire_.model == nullptr) return RejectCode::kBusy;
      std::size_t f = 0;
      while (f < kFingers && ((c.finger_mask >> f) & 1u) == 0) ++f;
      if (f >= kFingers || ((hand_mask_ >> f) & 1u) == 0) return RejectCode::kOutOfRange;
      if (HandSize() < 4) return RejectCode::kUnsupported;  // three must hold while one moves
      target_ = joints_;
      motion_kind_ = c.kind;
      acquire_phase_ = AcquirePhase::kNone;
      rotate_ = RotateArgs{};  // closed loop, CF: the drop check expects the holders' pads
      regrasp_finger_ = f;
      switch_to_face_ = c.to_face;
      switch_bracket_P_ = c.displacement_m;
      edge_detected_ = false;
      edge_detected_s_ = -1.0;
      edge_retries_ = 0;
      const std::uint32_t pair =
          static_cast<std::uint32_t>(hand_mask_) & ~((1u << f) | (1u << manipulate_.opposite[f]));
      if (manipulate_.regrasp_squeeze_m > 0.0 && pair != 0) {
        BenchJoints target = joints_;
        if (!OffsetFingertips(pair, Vector3::Zero(), manipulate_.regrasp_squeeze_m, &target, now_s,
                              "face switch: the squeeze pose is unreachable"))
          return RejectCode::kNone;  // latched, the event says why
        if (!RequestPlan(CommandKind::kMove, target)) return RejectCode::kBusy;
        manip_phase_ = ManipPhase::kSwitchSqueeze;
      } else if (!StartFaceSwitchLegs()) {
        return RejectCode::kBusy;
      }
      lease_client_ = c.client_id;
      lease_seen_s_ = now_s;
      Enter(SupervisorState::kMoving, now_s, CommandKindName(c.kind));
      Event(now_s, "face switch: finger %zu to face %u", f + 1, static_cast<unsigned>(c.to_face));
      return RejectCode::kNone;
    }
    case CommandKind::kCalibrate: {
      // Touch the ball on its stand (not while an object is held).
      if (s == SupervisorState::kFault || s == SupervisorState::kAborted)
        return RejectCode::kFaultLatched;
      if (s != SupervisorState::kIdle || holding_object_) return RejectCode::kIllegalInState;
      if (calibrate_.touches <= 0 || acquire_.model == nullptr) return RejectCode::kUnsupported;
      if (!have_records_) return RejectCode::kBusy;
      calib_mask_ = static_cast<std::uint8_t>(c.finger_mask & 0x0Fu);
      if (calib_mask_ == 0) return RejectCode::kOutOfRange;
      BenchJoints target = joints_;
      if (!CalibrationPose(0, calibrate_.transit_back_m, &target, now_s))
        return RejectCode::kNone;  // latched
      if (!RequestPlan(CommandKind::kMove, target)) return RejectCode::kBusy;
      motion_kind_ = CommandKind::kCalibrate;
      target_ = joints_;
      acquire_phase_ = AcquirePhase::kNone;
      manip_phase_ = ManipPhase::kNone;
      calib_pose_ = 0;
      touch_count_ = 0;
      lease_client_ = c.client_id;
      lease_seen_s_ = now_s;
      Enter(SupervisorState::kMoving, now_s, "calibrate: touching the ball on its stand");
      calib_phase_ = CalibPhase::kTransit;
      return RejectCode::kNone;
    }
    case CommandKind::kNone:
      break;
  }
  return RejectCode::kUnknownKind;
}

bool Supervisor::RequestRoll(std::uint32_t mask) {
  if (!have_records_) return false;
  PlanRequest r = NewRequest(CommandKind::kRotate);
  for (std::size_t f = 0; f < kFingers; ++f)
    if ((mask >> f) & 1u) r.to[f] = home_grasp_[f];  // its home contact: where acquire left it
  r.rotate = rotate_;
  r.rotate.angle_rad = 0.0;
  r.fingers = hand_mask_;
  r.roll_mask = static_cast<std::uint8_t>(mask);
  return Submit(r);
}

bool Supervisor::RequestFaceSwitchLeg(std::uint8_t leg) {
  if (!have_records_) return false;
  PlanRequest r = NewRequest(CommandKind::kSwitchFace);
  r.fingers = hand_mask_;
  r.face_leg = leg;
  r.face_finger = static_cast<std::uint8_t>(regrasp_finger_);
  r.to_face = switch_to_face_;
  r.displacement_m = switch_bracket_P_;
  r.face_retry = static_cast<std::uint8_t>(edge_retries_);
  if (leg >= 4) r.roll_mask = static_cast<std::uint8_t>(1u << regrasp_finger_);  // it rolls
  return Submit(r);
}

bool Supervisor::StartFaceSwitchLegs() {
  const bool bracket = switch_bracket_P_.squaredNorm() > 0.0;
  if (!RequestFaceSwitchLeg(bracket ? 4 : 0)) return false;
  manip_phase_ = bracket ? ManipPhase::kSwitchBracketBefore : ManipPhase::kSwitchPlace;
  return true;
}

void Supervisor::ObserveEdges(const std::array<bool, kFingers>& at_edge,
                              const std::array<bool, kFingers>& on_face, double now_s) {
  if (state_ != SupervisorState::kMoving || manip_phase_ != ManipPhase::kSwitchRoll ||
      edge_detected_ || active_plan_ == nullptr)
    return;
  const std::size_t f = regrasp_finger_;
  if (on_face[f]) {  // the top row carries load: not at the edge yet
    edge_armed_ = true;
    edge_since_s_ = -1.0;
    return;
  }
  if (!edge_armed_ || !at_edge[f]) {
    edge_since_s_ = -1.0;
    return;
  }
  if (edge_since_s_ < 0.0) edge_since_s_ = now_s;
  if (now_s - edge_since_s_ < manipulate_.edge_confirm_s) return;
  edge_detected_ = true;
  edge_detected_s_ = now_s;
  if (streamer_->state() == StreamState::kStreaming) streamer_->RequestStop();
  Event(now_s, "face switch finger %zu: the pads feel the edge (top row unloaded): stop, pivot",
        f + 1);
}

void Supervisor::OnPlan(const PlanReply& reply) {
  if (reply.id != pending_plan_ || state_ != SupervisorState::kMoving) {
    if (reply.trajectory != nullptr) retired_.TryPush(reply.trajectory);  // stale
    return;
  }
  pending_plan_ = 0;
  if (calib_phase_ == CalibPhase::kSolve) {  // the estimate, not a motion
    lease_client_ = 0;
    Enter(SupervisorState::kIdle, now_s_,
          reply.zero_offsets != nullptr ? "calibrated: zero offsets estimated and applied"
                                        : "calibration failed: the estimate was refused");
    return;
  }
  if (reply.trajectory == nullptr) {
    if (manip_phase_ == ManipPhase::kRoll) {  // the finger regrasps instead, if it can
      roll_refused_ = true;
      NextManipulationStep(now_s_);
      return;
    }
    lease_client_ = 0;
    Enter(SupervisorState::kIdle, now_s_, "planning failed");
    return;
  }
  active_plan_ = reply.trajectory;
  if (streamer_->Start(active_plan_, counts_, boards_) == StreamState::kFault) {
    HaltAllBoards();
    Retire();
    Latch(kFaultStreamer, now_s_, "contour start refused by a board");
  }
}

void Supervisor::Tick(double now_s, const Records& records) {
  now_s_ = now_s;
  // Where the arms are: reference (commanded) counts, the basis of every plan.
  board::BoardCounts per_board{};
  for (std::size_t b = 0; b < records.size(); ++b)
    for (std::size_t a = 0; a < 8; ++a) per_board[b][a] = records[b].axes[a].reference_counts();
  map_->Gather(per_board, counts_);
  for (std::size_t f = 0; f < kFingers; ++f) {
    Vector6 c;
    for (int j = 0; j < 6; ++j) c[j] = counts_[f][static_cast<std::size_t>(j)];
    joints_[f] = (*drives_)[f].JointsFromCounts(c);
  }
  have_records_ = true;
  if (calib_phase_ != CalibPhase::kNone) {  // a touch is recorded where the encoders are
    board::BoardCounts position{};
    for (std::size_t b = 0; b < records.size(); ++b)
      for (std::size_t a = 0; a < 8; ++a) position[b][a] = records[b].axes[a].position_counts;
    board::BenchCounts bench{};
    map_->Gather(position, bench);
    for (std::size_t f = 0; f < kFingers; ++f) {
      Vector6 c;
      for (int j = 0; j < 6; ++j) c[j] = bench[f][static_cast<std::size_t>(j)];
      measured_joints_[f] = (*drives_)[f].JointsFromCounts(c);
    }
  }

  const bool enabled = state_ != SupervisorState::kDisabled && state_ != SupervisorState::kAborted;
  if (enabled && state_ != SupervisorState::kFault) {
    for (const board::DataRecord& r : records)
      for (const board::AxisRecord& a : r.axes)
        if (std::abs(a.position_error_counts) > config_.max_position_error_counts ||
            a.error_limit()) {
          HaltAllBoards();
          Retire();
          pending_plan_ = 0;
          Latch(kFaultPositionError, now_s, "position error over the limit");
          return;
        }
  }

  if (state_ == SupervisorState::kMoving && lease_client_ != 0 &&
      now_s - lease_seen_s_ > config_.lease_timeout_s) {
    hold_after_stop_ = true;
    StopMotion();
    Enter(SupervisorState::kStopping, now_s, "lease lost: no heartbeat");
  }

  if (active_plan_ != nullptr) {
    const StreamState st = streamer_->Tick(records);
    if (st == StreamState::kFault) {
      HaltAllBoards();
      Retire();
      Latch(streamer_->fault() == StreamFault::kBoardRejected ? kFaultBoardLost : kFaultStreamer,
            now_s, "contour streaming failed");
      return;
    }
    if (st == StreamState::kDone) {
      Retire();
      if (state_ == SupervisorState::kMoving) {
        if (acquire_phase_ != AcquirePhase::kNone && acquire_.controller != nullptr) {
          NextAcquireStep(now_s);
        } else if (manip_phase_ != ManipPhase::kNone) {
          NextManipulationStep(now_s);
        } else if (calib_phase_ != CalibPhase::kNone) {
          NextCalibrationStep(now_s);
        } else {
          if (motion_kind_ == CommandKind::kTranslate) {
            // A fixed-point translation keeps every contact: where the
            // fingers are now is the home grasp of the moved object (the
            // regrasps and rolls of later rotations return there).
            object_moved_P_ += translation_P_;
            home_grasp_ = joints_;
          }
          translation_P_.setZero();
          lease_client_ = 0;
          Enter(SupervisorState::kIdle, now_s, "motion complete");
        }
      }
    }
  }
  if (state_ == SupervisorState::kMoving && calib_phase_ == CalibPhase::kSettle &&
      active_plan_ == nullptr && pending_plan_ == 0 && now_s >= settle_until_s_)
    NextCalibrationStep(now_s);
  if (state_ == SupervisorState::kStopping && active_plan_ == nullptr) {
    if (hold_after_stop_) {
      Enter(SupervisorState::kHolding, now_s, "stopped, holding");
    } else {
      Latch(kFaultEStop, now_s, "e-stop complete, servos on");
      lease_client_ = 0;
    }
  }
}

void Supervisor::ObserveForces(const std::array<double, kFingers>& max_force_n, double now_s) {
  if (state_ == SupervisorState::kDisabled || state_ == SupervisorState::kAborted ||
      state_ == SupervisorState::kFault)
    return;
  for (double f : max_force_n) {
    if (f > config_.max_fingertip_force_n) {
      HaltAllBoards();
      Retire();
      pending_plan_ = 0;
      Latch(kFaultForce, now_s, "fingertip force over the limit");
      return;
    }
  }
}

void Supervisor::Event(double now_s, const char* fmt, ...) {
  SupervisorEvent e;
  e.time_s = now_s;
  e.from = e.to = state_;
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(e.text.data(), e.text.size(), fmt, args);
  va_end(args);
  events_.TryPush(e);
}

bool Supervisor::ClosingStep(std::uint32_t mask, BenchJoints* target, bool* settled,
                             double* largest, double now_s) {
  const kinematics::Puma560Model& model = *acquire_.model;
  *settled = true;
  *largest = 0.0;
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (((mask >> f) & 1u) == 0) continue;
    const Pose X_Sf = kinematics::ForwardKinematics(model, joints_[f]);
    double position = X_Sf.translation().x();
    if (acquire_.position_input == AcquireConfig::PositionInput::kDepth)
      position = acquire_.touch_distance_m[f] - CentreDistance(f, X_Sf) + depth_offset_m_[f];
    std::array<double, 4> inputs{max_volts_[f], position, 0.0, 0.0};
    if (acquire_.weight_input >= 0)
      inputs[static_cast<std::size_t>(acquire_.weight_input)] = acquire_.object_weight_n;
    if (acquire_.compliance_input >= 0)
      inputs[static_cast<std::size_t>(acquire_.compliance_input)] = compliance_m_per_v_;
    const fuzzy::EvalStatus status = fuzzy::Evaluate(
        *acquire_.controller,
        std::span<const double>(inputs.data(), acquire_.controller->inputs.size()),
        fuzzy::Defuzzifier::kExactCentroid, *acquire_.workspace);
    const double delta = acquire_.workspace->outputs[0];
    if (status != fuzzy::EvalStatus::kOk || !std::isfinite(delta)) {
      HaltAllBoards();
      Latch(kFaultAcquire, now_s, "slip controller gave no output while closing");
      return false;
    }
    *largest = std::max(*largest, std::abs(delta));
    if (std::abs(delta) >= acquire_.tolerance_m) *settled = false;
    if (max_volts_[f] <= 0.0 &&
        X_Sf.translation().x() + delta - approach_x_m_[f] > acquire_.travel_limit_m) {
      HaltAllBoards();
      Latch(kFaultAcquire, now_s, "closing: travel limit reached with nothing touched");
      return false;
    }
    Pose X_target = X_Sf;
    X_target.translation() +=
        acquire_.gain * delta * X_Sf.linear().col(0);  // along the fingertip x-axis (5.3)
    kinematics::IkOptions ik = acquire_.ik;
    ik.theta4_if_singular = joints_[f][3];
    const kinematics::IkSolutions sols = kinematics::SolveIk(model, X_target, ik);
    JointVector q;
    if (!kinematics::NearestSolution(model, sols, joints_[f], {}, &q)) {
      HaltAllBoards();
      Latch(kFaultAcquire, now_s, "closing: no continuous IK solution");
      return false;
    }
    (*target)[f] = q;
  }
  return true;
}

bool Supervisor::OffsetFingertips(std::uint32_t mask, const Vector3& d_S, double along_x,
                                  BenchJoints* target, double now_s, const char* what) {
  if (d_S.isZero() && along_x == 0.0) return true;  // nothing moves: no FK/IK round trip
  const kinematics::Puma560Model& model = *acquire_.model;
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (((mask >> f) & 1u) == 0) continue;
    Pose X = kinematics::ForwardKinematics(model, (*target)[f]);
    X.translation() += d_S + along_x * X.linear().col(0);
    kinematics::IkOptions ik = acquire_.ik;
    ik.theta4_if_singular = (*target)[f][3];
    JointVector q;
    if (!kinematics::NearestSolution(model, kinematics::SolveIk(model, X, ik), (*target)[f], {},
                                     &q)) {
      HaltAllBoards();
      Latch(kFaultAcquire, now_s, what);
      return false;
    }
    (*target)[f] = q;
  }
  return true;
}

void Supervisor::ObserveContacts(const std::array<bool, kFingers>& in_contact, double now_s) {
  contacts_ = in_contact;
  const bool checking =
      holding_object_ &&
      (state_ == SupervisorState::kIdle || state_ == SupervisorState::kMoving ||
       state_ == SupervisorState::kHolding || state_ == SupervisorState::kStopping) &&
      manip_phase_ != ManipPhase::kOpen;
  if (!checking) {
    too_few_since_s_ = -1.0;
    return;
  }
  // With PCwF and SF the contact may roll off the pads while the object is
  // still held (a finger rolling off its pads is not a drop): the check
  // waits during such motions and re-arms once two fingers feel it again.
  const bool pads_may_lose =
      state_ == SupervisorState::kMoving && rotate_.finger_model != FingerModelCode::kCf &&
      (manip_phase_ == ManipPhase::kRotateStep || motion_kind_ == CommandKind::kTranslate);
  if (pads_may_lose) drop_check_armed_ = false;
  if (!drop_check_armed_) {
    int felt = 0;
    for (std::size_t f = 0; f < kFingers; ++f) felt += ((hand_mask_ >> f) & 1u) && in_contact[f];
    drop_check_armed_ = !pads_may_lose && felt >= 2;
    too_few_since_s_ = -1.0;
    return;
  }
  const bool regrasping =
      manip_phase_ == ManipPhase::kRetract || manip_phase_ == ManipPhase::kReturn ||
      manip_phase_ == ManipPhase::kRegraspClose || manip_phase_ == ManipPhase::kRoll ||
      manip_phase_ == ManipPhase::kSwitchPlace ||
      manip_phase_ == ManipPhase::kSwitchRoll || manip_phase_ == ManipPhase::kSwitchPivot ||
      manip_phase_ == ManipPhase::kSwitchRollOn ||
      manip_phase_ == ManipPhase::kSwitchBracketBefore ||
      manip_phase_ == ManipPhase::kSwitchBracketAfter;
  // The fingers on the move: the regrasping one, or those rolling together.
  const std::uint32_t moving =
      !regrasping                              ? 0u
      : manip_phase_ == ManipPhase::kRoll      ? roll_mask_
                                               : 1u << regrasp_finger_;
  int expected = 0, felt = 0;
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (((hand_mask_ >> f) & 1u) == 0 || ((moving >> f) & 1u)) continue;
    ++expected;
    felt += in_contact[f] ? 1 : 0;
  }
  if (felt >= 2 || expected < 2) {  // fewer than two hold still: the pads cannot tell
    too_few_since_s_ = -1.0;
    return;
  }
  if (too_few_since_s_ < 0.0) too_few_since_s_ = now_s;
  if (now_s - too_few_since_s_ < manipulate_.drop_confirm_s) return;
  HaltAllBoards();
  Retire();
  pending_plan_ = 0;
  holding_object_ = false;
  too_few_since_s_ = -1.0;
  char why[80];
  std::snprintf(why, sizeof why, "drop suspected: %d of %d holding fingers feel the object", felt,
                expected);
  Latch(kFaultDrop, now_s, why);
}

double Supervisor::CentreDistance(std::size_t f) const {
  return CentreDistance(f, kinematics::ForwardKinematics(*acquire_.model, joints_[f]));
}

double Supervisor::CentreDistance(std::size_t f, const Pose& X_Sf) const {
  const Pose& X_PS = acquire_.X_PS[f];
  const Vector3 c_S =
      X_PS.inverse() * acquire_.centre_P + X_PS.linear().transpose() * object_moved_P_;
  return (FingerCentre(f, X_Sf) - c_S).norm();
}

void Supervisor::StartClosing(std::uint32_t mask) {
  close_iterations_ = 0;
  for (std::size_t f = 0; f < kFingers; ++f)
    if ((mask >> f) & 1u)
      approach_x_m_[f] =
          kinematics::ForwardKinematics(*acquire_.model, joints_[f]).translation().x();
}

void Supervisor::MeasureCompliance(double now_s) {
  constexpr double kInContactV = 0.1;  // both fingers of a pair felt the object
  // The opposite pairs (the seed's bench: 1-2 and 3-4), each once.
  std::size_t p = 0;
  for (std::size_t a = 0; a < kFingers && p < contact::GraspComplianceFit::kPairs; ++a) {
    const std::size_t b = manipulate_.opposite[a];
    if (b <= a || b >= kFingers) continue;
    const std::size_t pair = p++;
    if (((hand_mask_ >> a) & 1u) == 0 || ((hand_mask_ >> b) & 1u) == 0) continue;
    if (max_volts_[a] <= kInContactV || max_volts_[b] <= kInContactV) continue;
    Vector3 F_P[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t f = i == 0 ? a : b;
      F_P[i] = acquire_.X_PS[f] *
               FingerCentre(f, kinematics::ForwardKinematics(*acquire_.model, joints_[f]));
    }
    const double width = (F_P[0] - F_P[1]).norm();
    const double r_f = 0.5 * (acquire_.tip_radius_m[a] + acquire_.tip_radius_m[b]);
    const double r_o = acquire_.object_radius_m;
    const double ss =
        acquire_.object_is_sphere
            ? contact::SharedSpaceSphere(0.5 * width, r_f, r_o)
            : contact::SharedSpaceFlat(contact::CapHeight(r_o, r_f, 0.5 * width), r_f);
    compliance_fit_.Add(pair, width, max_volts_[a], max_volts_[b], ss);
  }
  if (!acquire_.measure_compliance || !compliance_fit_.valid()) return;
  compliance_m_per_v_ = std::max(0.0, compliance_fit_.compliance_m_per_v());
  if (!compliance_reported_) {
    compliance_reported_ = true;
    Event(now_s, "compliance measured: %.2f mm/V from %d samples (seed index %.3f per V)",
          compliance_m_per_v_ * 1e3, compliance_fit_.samples(), compliance_fit_.seed_index_per_v());
  }
}

void Supervisor::NextAcquireStep(double now_s) {
  if (acquire_phase_ == AcquirePhase::kLift) {
    acquire_phase_ = AcquirePhase::kNone;
    lease_client_ = 0;
    holding_object_ = true;
    object_moved_P_ = Vector3(0.0, 0.0, acquire_.lift_m);  // station z is palm z
    drop_check_armed_ = true;
    home_grasp_ = joints_;
    turn_since_acquire_.setIdentity();
    Enter(SupervisorState::kIdle, now_s, "acquired: closed and lifted");
    return;
  }
  if (acquire_phase_ == AcquirePhase::kApproach) {
    StartClosing(hand_mask_);
    compliance_fit_.Reset();  // a new object, or the same one again: measured afresh
    compliance_reported_ = false;
    compliance_m_per_v_ = acquire_.object_compliance_m_per_v;
  }
  MeasureCompliance(now_s);
  BenchJoints target = joints_;
  bool settled = true;
  double largest = 0.0;
  if (!ClosingStep(hand_mask_, &target, &settled, &largest, now_s)) return;
  const char* why = "closing under the slip controller";
  if (settled || ++close_iterations_ > acquire_.max_iterations) {
    // Lift every fingertip straight up (station z is palm z).
    target = joints_;
    if (!OffsetFingertips(hand_mask_, Vector3(0.0, 0.0, acquire_.lift_m), 0.0, &target, now_s,
                          "acquire: the lift pose is unreachable"))
      return;
    acquire_phase_ = AcquirePhase::kLift;
    why = settled ? "closed (all |delta| below tolerance): lifting"
                  : "closing: iteration limit, lifting";
  } else {
    acquire_phase_ = AcquirePhase::kClose;
  }
  if (!RequestPlan(CommandKind::kAcquire, target)) {
    HaltAllBoards();
    Latch(kFaultPlan, now_s, "acquire: plan queue full");
    return;
  }
  Event(now_s, "%s (step %d, max |delta| %.2f mm)", why, close_iterations_, largest * 1e3);
}

int Supervisor::HandSize() const { return std::popcount(hand_mask_); }

double Supervisor::HomeObliquity(std::size_t f) const {
  if (manipulate_.regrasp_at == ManipulateConfig::RegraspAt::kAnyTurn) return 0.0;
  // The home pose's approach (its fingertip x, palm frame) in the turned
  // cube's axes; square to a face when along one of them.
  const Pose X_Sf = kinematics::ForwardKinematics(*acquire_.model, home_grasp_[f]);
  const Vector3 x_P = acquire_.X_PS[f].linear() * X_Sf.linear().col(0);
  const Vector3 d = turn_since_acquire_.transpose() * x_P;
  return std::acos(std::clamp(d.cwiseAbs().maxCoeff() / d.norm(), -1.0, 1.0));
}

std::size_t Supervisor::NextHandFinger(std::size_t from) const {
  for (std::size_t f = from; f < kFingers; ++f)
    if ((hand_mask_ >> f) & 1u) return f;
  return kFingers;
}

bool Supervisor::RequestRotationStep(double now_s) {
  const double step =
      std::copysign(std::min(std::abs(remaining_rad_), rotate_.max_step_rad), remaining_rad_);
  PlanRequest r = NewRequest(CommandKind::kRotate);
  r.rotate = rotate_;
  r.rotate.angle_rad = step;
  r.rotate_total_rad = rotate_.angle_rad;
  r.rotate_done_rad = rotated_rad_;
  r.fingers = hand_mask_;
  if (!Submit(r)) return false;
  step_rad_ = step;
  manip_phase_ = ManipPhase::kRotateStep;
  Event(now_s, "rotation step %d: %.2f deg (%.2f of %.2f deg done)", rotation_steps_ + 1,
        step * 180.0 / kPiRad, rotated_rad_ * 180.0 / kPiRad, rotate_.angle_rad * 180.0 / kPiRad);
  return true;
}

void Supervisor::NextManipulationStep(double now_s) {
  const auto finish = [&](const char* why) {
    manip_phase_ = ManipPhase::kNone;
    lease_client_ = 0;
    Enter(SupervisorState::kIdle, now_s, why);
  };
  const auto queue_full = [&] {
    HaltAllBoards();
    Latch(kFaultPlan, now_s, "manipulation: plan queue full");
  };
  const auto request = [&](const BenchJoints& target, ManipPhase next) {
    if (!RequestPlan(CommandKind::kMove, target)) {
      queue_full();
      return;
    }
    manip_phase_ = next;
  };
  // The next leg of a face switch (planning::FaceSwitchLeg), then `next`.
  const auto switch_leg = [&](std::uint8_t leg, ManipPhase next) {
    if (!RequestFaceSwitchLeg(leg)) {
      queue_full();
      return;
    }
    manip_phase_ = next;
  };
  const auto finger_bit = [&] { return 1u << regrasp_finger_; };
  // The fingers of the reconfiguration in hand: the rolling group, or the regrasping finger.
  const auto reconfiguring = [&] { return rolled_ ? roll_mask_ : finger_bit(); };
  // The perpendicular pair of the regrasping finger: the hand without it and its opposite.
  const auto perpendicular = [&] {
    const std::uint32_t off = finger_bit() | (1u << manipulate_.opposite[regrasp_finger_]);
    return static_cast<std::uint32_t>(hand_mask_) & ~off;
  };
  const auto opposite_bit = [&] {
    return static_cast<std::uint32_t>(hand_mask_) & (1u << manipulate_.opposite[regrasp_finger_]);
  };
  // A face switch with brackets: the opposite finger presses in for the bracket on the new face.
  const auto opposite_presses = [&] {
    return switch_bracket_P_.squaredNorm() > 0.0 && manipulate_.regrasp_squeeze_m > 0.0 &&
           opposite_bit() != 0;
  };
  // The end of a face switch: the pair (and the opposite, if it pressed) relax.
  const auto relax_after_switch = [&] {
    const std::uint32_t pair = perpendicular() | (opposite_presses() ? opposite_bit() : 0u);
    if (manipulate_.regrasp_squeeze_m > 0.0 && pair != 0) {
      BenchJoints relaxed = joints_;
      if (OffsetFingertips(pair, Vector3::Zero(), -manipulate_.regrasp_squeeze_m, &relaxed, now_s,
                           "face switch: the relaxed pose is unreachable"))
        request(relaxed, ManipPhase::kSwitchRelax);
      return;
    }
    finish("face switch complete");
  };
  // The bracket on the new face, if the finger's pads feel that face; else an event and the end.
  const auto bracket_on_new_face = [&] {
    if (contacts_[regrasp_finger_]) {
      switch_leg(5, ManipPhase::kSwitchBracketAfter);
      return;
    }
    Event(now_s, "face switch finger %zu: its pads do not feel face %u: no bracket there",
          regrasp_finger_ + 1, static_cast<unsigned>(switch_to_face_));
    relax_after_switch();
  };
  const bool rolling = manipulate_.reconfigure == ManipulateConfig::Reconfigure::kRolling;
  // The fingers that move next: the regrasping finger, or the group that
  // rolls with it (ManipulateConfig::RollGroup) less those already done.
  const auto moving_group = [&](std::size_t f) -> std::uint32_t {
    std::uint32_t m = 1u << f;
    if (rolling && manipulate_.roll_group == ManipulateConfig::RollGroup::kOppositePair)
      m |= 1u << manipulate_.opposite[f];
    if (rolling && manipulate_.roll_group == ManipulateConfig::RollGroup::kHand) m = hand_mask_;
    return m & hand_mask_ & ~reconfigured_;
  };
  // The hand's fingers other than the moving ones that do not feel the
  // object now (calibration error can carry a finger off it during a step).
  const auto unfelt_holders = [&] {
    std::uint32_t m = 0;
    const std::uint32_t moving = moving_group(regrasp_finger_);
    for (std::size_t g = 0; g < kFingers; ++g)
      if (((hand_mask_ >> g) & 1u) && ((moving >> g) & 1u) == 0 && !contacts_[g]) m |= 1u << g;
    return m;
  };
  const auto back_off = [&] {
    BenchJoints target = joints_;
    if (!OffsetFingertips(finger_bit(), Vector3::Zero(), -manipulate_.retract_m, &target, now_s,
                          "regrasp: the back-off pose is unreachable"))
      return;
    if (rotate_.closed_loop && manipulate_.regrasp_squeeze_m > 0.0 &&
        !OffsetFingertips(perpendicular(), Vector3::Zero(), manipulate_.regrasp_squeeze_m, &target,
                          now_s, "regrasp: the squeeze pose is unreachable"))
      return;
    if (rotate_.closed_loop && manipulate_.regrasp_relieve_m > 0.0 &&
        !OffsetFingertips(opposite_bit(), Vector3::Zero(), -manipulate_.regrasp_relieve_m, &target,
                          now_s, "regrasp: the relieved pose is unreachable"))
      return;
    rolled_ = false;
    Event(now_s, "regrasp finger %zu: back off", regrasp_finger_ + 1);
    request(target, ManipPhase::kRetract);
  };
  // Before a finger lets go, every other finger of the hand must feel the
  // object: those that do not close under the slip controller first.
  const auto secure = [&]() -> bool {  // true: a closing step was requested
    const std::uint32_t unfelt = unfelt_holders();
    if (!rotate_.closed_loop || unfelt == 0) return false;
    BenchJoints target = joints_;
    bool settled = true;
    double largest = 0.0;
    if (!ClosingStep(unfelt, &target, &settled, &largest, now_s)) return true;
    if (++close_iterations_ > acquire_.max_iterations) {
      HaltAllBoards();
      Latch(kFaultAcquire, now_s, "regrasp: a holding finger does not find the object again");
      return true;
    }
    request(target, ManipPhase::kSecure);
    return true;
  };
  // Rolling reconfiguration: the planner rolls the finger (and its group)
  // back to the home contacts while the others hold.
  const auto roll = [&] {
    roll_mask_ = moving_group(regrasp_finger_);
    if (!RequestRoll(roll_mask_)) {
      queue_full();
      return;
    }
    manip_phase_ = ManipPhase::kRoll;
    rolled_ = true;
    for (std::size_t g = 0; g < kFingers; ++g)
      if ((roll_mask_ >> g) & 1u) roll_start_distance_m_[g] = CentreDistance(g);
    char names[16] = {};
    for (std::size_t g = 0, n = 0; g < kFingers; ++g)
      if ((roll_mask_ >> g) & 1u)
        n += static_cast<std::size_t>(
            std::snprintf(names + n, sizeof names - n, n ? "+%zu" : "%zu", g + 1));
    Event(now_s, "reconfigure finger %s: rolling back to the home contact", names);
  };
  const auto reconfigure_finger = [&] {
    if (rolling)
      roll();
    else
      back_off();
  };
  const auto start_regrasp = [&](std::size_t f) {
    regrasp_finger_ = f;
    const std::uint32_t unfelt = unfelt_holders();
    StartClosing(unfelt);
    if (rotate_.closed_loop && unfelt != 0)
      Event(now_s, "reconfigure finger %zu: first setting the holders that lost the object (mask %u)",
            f + 1, static_cast<unsigned>(unfelt));
    if (!secure()) reconfigure_finger();
  };
  const auto next_rotation = [&] {
    if (!RequestRotationStep(now_s)) queue_full();
  };
  // The first finger of the hand from `from` on not yet reconfigured since
  // the step regrasps next; none left, the next step.
  const auto regrasp_from = [&](std::size_t from) {
    std::size_t next = NextHandFinger(from);
    while (next < kFingers && ((reconfigured_ >> next) & 1u)) next = NextHandFinger(next + 1);
    if (next < kFingers)
      start_regrasp(next);
    else
      next_rotation();
  };
  // After a step: the hand's regrasps, less (decision 59) the fingers whose
  // home pose would meet the turned object obliquely, which stay as they are.
  const auto reconfigure_hand = [&] {
    double worst_rad = 0.0;
    if (manipulate_.reconfigure == ManipulateConfig::Reconfigure::kRegrasp)
      for (std::size_t f = 0; f < kFingers; ++f) {
        if (((hand_mask_ >> f) & 1u) == 0) continue;
        const double off_rad = HomeObliquity(f);
        if (off_rad <= manipulate_.regrasp_square_tolerance_rad) continue;
        reconfigured_ |= 1u << f;
        ++reconfigurations_.regrasps_skipped;
        worst_rad = std::max(worst_rad, off_rad);
      }
    if (reconfigured_ != 0)
      Event(now_s,
            "step %d: fingers (mask %u) not regrasped: their home poses would meet the turned "
            "object up to %.1f deg obliquely",
            rotation_steps_, static_cast<unsigned>(reconfigured_), worst_rad * 180.0 / kPiRad);
    regrasp_from(0);
  };
  // A finger's regrasp is over: the next finger of the hand, or the next step.
  const auto regrasped = [&] {
    const std::uint32_t done = reconfiguring();
    reconfigured_ |= done;
    regrasps_ += std::popcount(done);
    (rolled_ ? reconfigurations_.rolled : reconfigurations_.regrasped) += std::popcount(done);
    regrasp_from(regrasp_finger_ + 1);
  };
  switch (manip_phase_) {
    case ManipPhase::kRotateStep:
      rotated_rad_ += step_rad_;
      remaining_rad_ -= step_rad_;
      ++rotation_steps_;
      turn_since_acquire_ =
          Eigen::AngleAxisd(step_rad_, rotate_.axis_unit).toRotationMatrix() * turn_since_acquire_;
      if (std::abs(remaining_rad_) < 1e-9) {
        finish("rotation complete");
        return;
      }
      if (manipulate_.reconfigure == ManipulateConfig::Reconfigure::kNone) {
        next_rotation();
        return;
      }
      reconfigured_ = 0;
      // Every finger's travel limit counts from where the step left it. With
      // slip_check_after_step, the seed's slip check (5.13) follows: every
      // finger of the hand closes under the slip controller before the
      // regrasps (off by default: lighter grips, more drops here).
      StartClosing(hand_mask_);
      if (!manipulate_.slip_check_after_step) {
        reconfigure_hand();
        return;
      }
      [[fallthrough]];
    case ManipPhase::kSlipCheck: {
      if (rotate_.closed_loop) {
        BenchJoints target = joints_;
        bool settled = true;
        double largest = 0.0;
        if (!ClosingStep(hand_mask_, &target, &settled, &largest, now_s)) return;
        if (!settled && ++close_iterations_ <= acquire_.max_iterations) {
          request(target, ManipPhase::kSlipCheck);
          return;
        }
        Event(now_s, "slip check after step %d: settled in %d steps (max |delta| %.2f mm)",
              rotation_steps_, close_iterations_, largest * 1e3);
      }
      reconfigure_hand();
      return;
    }
    case ManipPhase::kSecure:
      if (!secure()) reconfigure_finger();
      return;
    case ManipPhase::kRetract: {
      // Back to the home contact, still backed off (the object's centre is
      // where it was: fixed-point steps do not move it). Open loop: straight
      // to the home joints, no closing (the seed's 6.2.1 uses nominal geometry).
      depth_offset_m_[regrasp_finger_] = 0.0;  // at its home pose the touch distance holds
      BenchJoints target = joints_;
      target[regrasp_finger_] = home_grasp_[regrasp_finger_];
      if (rotate_.closed_loop &&
          !OffsetFingertips(finger_bit(), Vector3::Zero(), -manipulate_.retract_m, &target, now_s,
                            "regrasp: the return pose is unreachable"))
        return;
      request(target, ManipPhase::kReturn);
      return;
    }
    case ManipPhase::kRoll:
      if (roll_refused_) {
        // The planner refused the rolling plan (its reason is in the daemon's
        // log): a four-finger hand regrasps that finger instead; three
        // fingers cannot let one go, and on some grasps a regrasp is worse
        // than stopping (regrasp_refused_rolls, or a home pose oblique to
        // the turned object: regrasp_at), so the rotation stops, the object held.
        roll_refused_ = false;
        if (HandSize() < 4 || !manipulate_.regrasp_refused_rolls ||
            HomeObliquity(regrasp_finger_) > manipulate_.regrasp_square_tolerance_rad) {
          finish("planning failed: rolling reconfiguration refused");
          return;
        }
        ++reconfigurations_.rolls_refused;  // and recovered by the regrasp
        Event(now_s, "reconfigure finger %zu: rolling refused by the planner, regrasping",
              regrasp_finger_ + 1);
        back_off();
        return;
      }
      // The roll is done: what it changed |F − c| by is not depth (above).
      for (std::size_t g = 0; g < kFingers; ++g)
        if ((roll_mask_ >> g) & 1u)
          depth_offset_m_[g] += CentreDistance(g) - roll_start_distance_m_[g];
      [[fallthrough]];
    case ManipPhase::kReturn:
      if (!rotate_.closed_loop) {
        Event(now_s, "%s finger %zu: back at its home %s (open loop)",
              rolled_ ? "rolled" : "regrasp", regrasp_finger_ + 1, rolled_ ? "contact" : "joints");
        regrasped();
        return;
      }
      StartClosing(reconfiguring());
      [[fallthrough]];
    case ManipPhase::kRegraspClose: {
      BenchJoints target = joints_;
      bool settled = true;
      double largest = 0.0;
      if (!ClosingStep(reconfiguring(), &target, &settled, &largest, now_s)) return;
      if (!settled && ++close_iterations_ <= acquire_.max_iterations) {
        request(target, ManipPhase::kRegraspClose);
        return;
      }
      Event(now_s, "%s finger %zu: closed (%d steps, max |delta| %.2f mm)",
            rolled_ ? "rolled" : "regrasp", regrasp_finger_ + 1, close_iterations_,
            largest * 1e3);
      if (!rolled_ && (manipulate_.regrasp_squeeze_m > 0.0 || manipulate_.regrasp_relieve_m > 0.0)) {
        BenchJoints relaxed = joints_;
        if (!OffsetFingertips(perpendicular(), Vector3::Zero(), -manipulate_.regrasp_squeeze_m,
                              &relaxed, now_s, "regrasp: the relaxed pose is unreachable") ||
            !OffsetFingertips(opposite_bit(), Vector3::Zero(), manipulate_.regrasp_relieve_m,
                              &relaxed, now_s, "regrasp: the opposite's return is unreachable"))
          return;
        request(relaxed, ManipPhase::kRelax);
        return;
      }
    }
      [[fallthrough]];
    case ManipPhase::kRelax:
      regrasped();
      return;
    case ManipPhase::kLower: {
      BenchJoints target = joints_;
      if (!OffsetFingertips(hand_mask_, Vector3::Zero(), -manipulate_.release_open_m, &target,
                            now_s, "release: the open pose is unreachable"))
        return;
      request(target, ManipPhase::kOpen);
      return;
    }
    case ManipPhase::kOpen:
      holding_object_ = false;
      object_moved_P_.setZero();  // put down where it was picked up
      finish("released");
      return;
    case ManipPhase::kSwitchSqueeze:
      if (!StartFaceSwitchLegs()) queue_full();
      return;
    case ManipPhase::kSwitchBracketBefore:
      Event(now_s, "face switch finger %zu: bracket on the first face done, placing",
            regrasp_finger_ + 1);
      switch_leg(0, ManipPhase::kSwitchPlace);
      return;
    case ManipPhase::kSwitchPlace:
      edge_armed_ = false;
      edge_since_s_ = -1.0;
      edge_detected_ = false;
      Event(now_s, "face switch finger %zu: placed near the edge, going to it",
            regrasp_finger_ + 1);
      switch_leg(1, ManipPhase::kSwitchRoll);
      return;
    case ManipPhase::kSwitchRoll:
      if (!edge_detected_ && contacts_[regrasp_finger_] &&
          edge_retries_ < manipulate_.edge_approach_retries) {
        // Still on the face and no edge: it lies higher than planned.
        ++edge_retries_;
        Event(now_s, "face switch finger %zu: the approach ended on the face, no edge felt: "
              "going on (%d of %d)", regrasp_finger_ + 1, edge_retries_,
              manipulate_.edge_approach_retries);
        switch_leg(1, ManipPhase::kSwitchRoll);
        return;
      }
      if (!edge_detected_) {
        HaltAllBoards();
        Latch(kFaultEdge, now_s,
              "face switch: the approach ended and the pads never felt the edge");
        return;
      }
      switch_leg(2, ManipPhase::kSwitchPivot);
      return;
    case ManipPhase::kSwitchPivot:
      Event(now_s, "face switch finger %zu: over the edge, rolling on face %u", regrasp_finger_ + 1,
            static_cast<unsigned>(switch_to_face_));
      switch_leg(3, ManipPhase::kSwitchRollOn);
      return;
    case ManipPhase::kSwitchOppositePress:
      bracket_on_new_face();
      return;
    case ManipPhase::kSwitchRollOn:
      ++face_switches_;
      if (switch_bracket_P_.squaredNorm() > 0.0) {
        // On the new face, near the edge, the finger's press and its rolling
        // friction turn the cube about the perpendicular pair's axis; only
        // the opposite finger's friction holds that. It presses in as the
        // pair did, for the bracket (docs/manipulation.md).
        if (opposite_presses()) {
          BenchJoints target = joints_;
          if (!OffsetFingertips(opposite_bit(), Vector3::Zero(), manipulate_.regrasp_squeeze_m,
                                &target, now_s, "face switch: the opposite's press is unreachable"))
            return;
          request(target, ManipPhase::kSwitchOppositePress);
          return;
        }
        bracket_on_new_face();
        return;
      }
      relax_after_switch();
      return;
    case ManipPhase::kSwitchBracketAfter:
      relax_after_switch();
      return;
    case ManipPhase::kSwitchRelax:
      finish("face switch complete");
      return;
    case ManipPhase::kNone:
      return;
  }
}

bool Supervisor::CalibrationPose(int pose, double back_m, BenchJoints* target, double now_s) {
  const std::uint32_t mask = calib_mask_;
  for (std::size_t f = 0; f < kFingers; ++f)
    if ((mask >> f) & 1u) (*target)[f] = calibrate_.start[static_cast<std::size_t>(pose)][f];
  return OffsetFingertips(mask, Vector3::Zero(), -back_m, target, now_s,
                          "calibrate: a transit pose is unreachable");
}

void Supervisor::NextCalibrationStep(double now_s) {
  const auto request = [&](const BenchJoints& target, CalibPhase next) {
    if (!RequestPlan(CommandKind::kMove, target)) {
      HaltAllBoards();
      Latch(kFaultPlan, now_s, "calibrate: plan queue full");
      return;
    }
    calib_phase_ = next;
  };
  switch (calib_phase_) {
    case CalibPhase::kTransit: {  // at the transit point: on to the start
      BenchJoints target = joints_;
      if (!CalibrationPose(calib_pose_, 0.0, &target, now_s)) return;
      request(target, CalibPhase::kStart);
      return;
    }
    case CalibPhase::kStart:
      for (std::size_t f = 0; f < kFingers; ++f) {
        probe_stage_[f] = ((calib_mask_ >> f) & 1u) ? ProbeStage::kCoarse : ProbeStage::kSkipped;
        probe_travel_m_[f] = 0.0;
      }
      [[fallthrough]];
    case CalibPhase::kProbe:  // a step done: let the arms settle before reading the pads
      calib_phase_ = CalibPhase::kSettle;
      settle_until_s_ = now_s + calibrate_.settle_s;
      return;
    case CalibPhase::kSettle: {
      // Each finger still probing: felt at a coarse step → one step back and
      // go on finely; felt at a fine step → record, back off; else step on.
      BenchJoints target = joints_;
      bool probing = false;
      for (std::size_t f = 0; f < kFingers; ++f) {
        const ProbeStage stage = probe_stage_[f];
        if (stage == ProbeStage::kFelt || stage == ProbeStage::kSkipped) continue;
        const bool felt = max_volts_[f] >= calibrate_.threshold_v;
        double along_x = 0.0;
        if (stage == ProbeStage::kCoarse && felt) {
          probe_stage_[f] = ProbeStage::kFine;
          along_x = -calibrate_.coarse_step_m;
          probe_travel_m_[f] -= calibrate_.coarse_step_m;
        } else if (felt) {
          if (touch_count_ < static_cast<int>(touches_.size())) {
            CalibrationTouch& t = touches_[static_cast<std::size_t>(touch_count_++)];
            t.finger = static_cast<std::uint8_t>(f);
            t.pose = static_cast<std::uint8_t>(calib_pose_);
            t.q_rad = measured_joints_[f];
            t.max_volts = max_volts_[f];
          }
          probe_stage_[f] = ProbeStage::kFelt;
          along_x = -calibrate_.coarse_step_m;  // off the ball while the others go on
        } else if (probe_travel_m_[f] >= calibrate_.max_travel_m) {
          probe_stage_[f] = ProbeStage::kSkipped;
          Event(now_s, "calibrate: finger %zu felt nothing at touch %d", f + 1, calib_pose_ + 1);
        } else {
          along_x =
              stage == ProbeStage::kCoarse ? calibrate_.coarse_step_m : calibrate_.fine_step_m;
          probe_travel_m_[f] += along_x;
        }
        probing |= probe_stage_[f] == ProbeStage::kCoarse || probe_stage_[f] == ProbeStage::kFine;
        if (along_x != 0.0 &&
            !OffsetFingertips(1u << f, Vector3::Zero(), along_x, &target, now_s,
                              "calibrate: a probe pose is unreachable"))
          return;
      }
      if (probing) {
        request(target, CalibPhase::kProbe);
        return;
      }
      if (!CalibrationPose(calib_pose_, calibrate_.transit_back_m, &target, now_s)) return;
      Event(now_s, "calibrate: touch %d of %d done (%d recorded)", calib_pose_ + 1,
            calibrate_.touches, touch_count_);
      request(target, CalibPhase::kBack);
      return;
    }
    case CalibPhase::kBack: {  // at the transit point of this touch: the next, or home
      BenchJoints target = joints_;
      const bool last = calib_pose_ + 1 >= calibrate_.touches;
      if (!last) ++calib_pose_;
      if (!CalibrationPose(last ? 0 : calib_pose_,
                           last ? calibrate_.return_back_m : calibrate_.transit_back_m, &target,
                           now_s))
        return;
      request(target, last ? CalibPhase::kHome : CalibPhase::kTransit);
      return;
    }
    case CalibPhase::kHome:
      if (touch_count_ == 0) {
        lease_client_ = 0;
        Enter(SupervisorState::kIdle, now_s, "calibration failed: no touch was felt");
        return;
      }
      if (!RequestPlan(CommandKind::kCalibrate, joints_)) {
        HaltAllBoards();
        Latch(kFaultPlan, now_s, "calibrate: plan queue full");
        return;
      }
      calib_phase_ = CalibPhase::kSolve;
      Event(now_s, "calibrate: %d touches recorded, estimating the zero offsets", touch_count_);
      return;
    case CalibPhase::kSolve:
    case CalibPhase::kNone:
      return;
  }
}

void Supervisor::ReportBoardLost(double now_s) {
  if (state_ == SupervisorState::kFault || state_ == SupervisorState::kAborted ||
      state_ == SupervisorState::kDisabled)
    return;
  HaltAllBoards();
  Retire();
  pending_plan_ = 0;
  Latch(kFaultBoardLost, now_s, "a board stopped answering: every finger stops");
}

}  // namespace tactus::control
