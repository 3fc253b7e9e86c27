#include "tactus/control/supervisor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "tactus/core/units.h"

namespace tactus::control {

namespace {

// A set-parameter value that is the code of one of `count` modes: 0, 1, ...
bool IsModeCode(double value, std::size_t count) {
  return value >= 0.0 && value < static_cast<double>(count) && value == std::floor(value);
}

bool Named(const Command& c, const char* name) { return std::strcmp(c.name.data(), name) == 0; }

}  // namespace

const char* ReconfigureName(ManipulateConfig::Reconfigure r) {
  const auto i = static_cast<std::size_t>(r);
  return i < ManipulateConfig::kReconfigureNames.size() ? ManipulateConfig::kReconfigureNames[i]
                                                         : "unknown";
}

Supervisor::Supervisor(const SupervisorConfig& config, ContourStreamer* streamer,
                       const board::AxisMap* map,
                       const std::array<kinematics::ArmDrive, kFingers>* drives,
                       const Boards& boards)
    : config_(config), streamer_(streamer), map_(map), drives_(drives), boards_(boards) {
  for (BenchJoints* q : {&obs_.joints, &obs_.encoder_joints, &grasp_.home})
    for (JointVector& v : *q) v.setZero();
}

SkillContext Supervisor::Context() {
  return {obs_,   state_,   config_,  acquire_, manipulate_, calibrate_,
          grasp_, closing_, plans_,   events_};
}

void Supervisor::Enter(SupervisorState next, double now_s, const char* why) {
  events_.Transition(now_s, state_, next, why);
  if (next == SupervisorState::kFault) {
    std::size_t n = 0;
    for (; why != nullptr && why[n] != '\0' && n + 1 < fault_text_.size(); ++n)
      fault_text_[n] = why[n];
    fault_text_[n] = '\0';
  }
  state_ = next;
  if (next != SupervisorState::kMoving && skill_ != nullptr) skill_->Interrupt();  // a stop ends it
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

void Supervisor::HaltAndLatch(std::uint32_t bits, double now_s, const char* why) {
  HaltAllBoards();
  Retire();
  plans_.Forget();
  Latch(bits, now_s, why);
}

void Supervisor::StopMotion() {
  if (active_plan_ != nullptr && streamer_->state() == StreamState::kStreaming)
    streamer_->RequestStop();
  plans_.Forget();  // a plan still on its way is no longer wanted
}

void Supervisor::Apply(const SkillOutcome& outcome) {
  switch (outcome.kind) {
    case SkillOutcome::Kind::kRunning:
    case SkillOutcome::Kind::kStream:
      return;
    case SkillOutcome::Kind::kDone:
      lease_.Free();
      Enter(SupervisorState::kIdle, obs_.now_s, outcome.text);
      return;
    case SkillOutcome::Kind::kFault:
      HaltAllBoards();
      Latch(outcome.fault, obs_.now_s, outcome.text);
      return;
  }
}

RejectCode Supervisor::OnCommand(const Command& c, double now_s) {
  obs_.now_s = now_s;
  lease_.Seen(c.client_id, now_s);
  const SupervisorState s = state_;
  switch (c.kind) {
    case CommandKind::kHeartbeat:
      return RejectCode::kNone;
    case CommandKind::kEStop:
      return EStop();
    case CommandKind::kAbort:
      for (board::MotionBoard* b : boards_) {
        b->Abort();
        b->MotorOff(board::AxisSet::All());
      }
      Retire();
      plans_.Forget();
      faults_ |= kFaultAbort;
      lease_.Free();
      if (s != SupervisorState::kAborted)
        Enter(SupervisorState::kAborted, obs_.now_s, "abort: motors off");
      return RejectCode::kNone;
    case CommandKind::kReset:
      return Reset();
    case CommandKind::kEnable:
      if (s != SupervisorState::kDisabled) return RejectCode::kIllegalInState;
      for (board::MotionBoard* b : boards_)
        if (!b->ServoHere(board::AxisSet::All()).ok()) return RejectCode::kIllegalInState;
      Enter(SupervisorState::kIdle, obs_.now_s, "enabled: servo here");
      return RejectCode::kNone;
    case CommandKind::kHold:
      return Hold(now_s, "hold");
    case CommandKind::kResume:
      return Resume(c);
    case CommandKind::kSetParameter:
      return SetParameter(c);
    default:
      break;
  }
  Skill* skill = skills_.For(c.kind);
  return skill != nullptr ? StartSkill(skill, c) : RejectCode::kUnknownKind;
}

RejectCode Supervisor::EStop() {
  const SupervisorState s = state_;
  if (s == SupervisorState::kMoving || s == SupervisorState::kStopping) {
    hold_after_stop_ = false;
    StopMotion();
    faults_ |= kFaultEStop;
    if (s != SupervisorState::kStopping) Enter(SupervisorState::kStopping, obs_.now_s, "e-stop");
  } else if (s == SupervisorState::kIdle || s == SupervisorState::kHolding ||
             s == SupervisorState::kFault) {
    Latch(kFaultEStop, obs_.now_s, "e-stop");
  } else {
    faults_ |= kFaultEStop;  // motors are off already; the fault still latches
  }
  return RejectCode::kNone;
}

RejectCode Supervisor::Reset() {
  if (state_ == SupervisorState::kFault) {
    // The cause must have cleared: a pad still reading implausible keeps the latch.
    if ((faults_ & kFaultPad) != 0 && pad_health_.any_implausible())
      return RejectCode::kFaultLatched;
    for (board::MotionBoard* b : boards_)
      if (!b->ServoHere(board::AxisSet::All()).ok()) return RejectCode::kFaultLatched;
    faults_ = 0;
    fault_text_[0] = '\0';
    lease_.Free();
    Enter(SupervisorState::kIdle, obs_.now_s, "reset");
    return RejectCode::kNone;
  }
  if (state_ == SupervisorState::kAborted) {
    faults_ = 0;
    fault_text_[0] = '\0';
    Enter(SupervisorState::kDisabled, obs_.now_s, "reset");
    return RejectCode::kNone;
  }
  return RejectCode::kIllegalInState;
}

RejectCode Supervisor::Hold(double now_s, const char* why) {
  obs_.now_s = now_s;
  if (state_ == SupervisorState::kHolding) return RejectCode::kNone;
  if (state_ != SupervisorState::kMoving) return RejectCode::kIllegalInState;
  hold_after_stop_ = true;
  StopMotion();
  Enter(SupervisorState::kStopping, obs_.now_s, why);
  return RejectCode::kNone;
}

bool Supervisor::HoldingLeaseBlocks(std::int64_t client) const {
  return lease_.HeldByOther(client) && !lease_.Expired(obs_.now_s, config_.holding_lease_s);
}

RejectCode Supervisor::Resume(const Command& c) {
  if (state_ != SupervisorState::kHolding) return RejectCode::kIllegalInState;
  // Object motions are re-commanded, not resumed.
  if (skill_ == nullptr || !skill_->resumable()) return RejectCode::kIllegalInState;
  if (HoldingLeaseBlocks(c.client_id)) return RejectCode::kLeaseHeld;
  SkillContext ctx = Context();
  if (!skill_->Resume(ctx)) return RejectCode::kBusy;
  lease_.Take(c.client_id, obs_.now_s);
  Enter(SupervisorState::kMoving, obs_.now_s, "resume");
  return RejectCode::kNone;
}

RejectCode Supervisor::Admit(const Skill& skill, const Command& c) const {
  const SupervisorState s = state_;
  if (s == SupervisorState::kFault || s == SupervisorState::kAborted)
    return RejectCode::kFaultLatched;
  const bool idle = s == SupervisorState::kIdle;
  switch (skill.admission()) {
    case Admission::kArms:
      if (!idle && s != SupervisorState::kHolding) return RejectCode::kIllegalInState;
      if (s == SupervisorState::kHolding && HoldingLeaseBlocks(c.client_id))
        return RejectCode::kLeaseHeld;
      return RejectCode::kNone;
    case Admission::kHeldObject:
      // Planned off this thread from the measured grasp.
      if (!idle || !grasp_.holding) return RejectCode::kIllegalInState;
      if (!obs_.have_records || acquire_.model == nullptr) return RejectCode::kBusy;
      return RejectCode::kNone;
    case Admission::kFreeHand:  // the ball on its stand, not while an object is held
      return idle && !grasp_.holding ? RejectCode::kNone : RejectCode::kIllegalInState;
  }
  return RejectCode::kIllegalInState;
}

RejectCode Supervisor::StartSkill(Skill* skill, const Command& c) {
  const RejectCode admitted = Admit(*skill, c);
  if (admitted != RejectCode::kNone) return admitted;
  SkillContext ctx = Context();
  const SkillStart start = skill->Start(c, ctx);
  if (start.reject != RejectCode::kNone) return start.reject;
  skill_ = skill;
  motion_name_ = CommandKindName(c.kind);
  if (start.outcome.kind == SkillOutcome::Kind::kFault) {
    Apply(start.outcome);  // latched; the event says why
    return RejectCode::kNone;
  }
  lease_.Take(c.client_id, obs_.now_s);
  Enter(SupervisorState::kMoving, obs_.now_s, skill->StartText(c));
  SkillContext moving = Context();
  skill->Announce(moving);
  return RejectCode::kNone;
}

Supervisor::Activity Supervisor::activity() const {
  Activity a;
  const bool in_motion = state_ == SupervisorState::kMoving ||
                         state_ == SupervisorState::kStopping ||
                         state_ == SupervisorState::kHolding;
  if (skill_ == nullptr || !in_motion) return a;
  a.skill = motion_name_;
  a.of = skill_->activity();
  const StreamState stream = streamer_->state();
  if (active_plan_ != nullptr && stream == StreamState::kStreaming) {
    const double duration = active_plan_->duration();
    a.plan_progress =
        duration > 0.0 ? std::clamp(streamer_->sent_time_s() / duration, 0.0, 1.0) : 1.0;
  }
  return a;
}

RejectCode Supervisor::SetParameter(const Command& c) {
  const double v = c.value;
  if (Named(c, "lease_timeout_s")) {
    if (!(v >= 0.05 && v <= 10.0)) return RejectCode::kOutOfRange;
    config_.lease_timeout_s = v;
    return RejectCode::kNone;
  }
  // The rest change what the skills are set up with: not during a motion.
  const bool moving = state_ == SupervisorState::kMoving;
  const auto set = [&](bool valid, auto apply) {
    if (!valid) return RejectCode::kOutOfRange;
    if (moving) return RejectCode::kIllegalInState;
    apply();
    return RejectCode::kNone;
  };
  if (Named(c, "object_compliance_mm_per_v"))  // the compliance input, told until measured
    return set(v >= 0.0 && v <= 1000.0, [&] {
      acquire_.object_compliance_m_per_v = v * 1e-3;
      grasp_.compliance_m_per_v = acquire_.object_compliance_m_per_v;
    });
  if (Named(c, "measure_compliance"))  // 0 told, 1 measured at acquire
    return set(IsModeCode(v, 2), [&] { acquire_.measure_compliance = v != 0.0; });
  if (Named(c, "object_mass_kg"))  // the weight input's object
    return set(v >= 0.0 && v <= 50.0,
               [&] { acquire_.object_weight_n = v * units::kStandardGravity; });
  // Modes by code, the index of their name (ManipulateConfig::k*Names).
  if (Named(c, "roll_together"))  // 0 one, 1 opposite pair, 2 hand
    return set(IsModeCode(v, ManipulateConfig::kRollGroupNames.size()), [&] {
      manipulate_.roll_group = static_cast<ManipulateConfig::RollGroup>(v);
    });
  if (Named(c, "reconfigure"))  // 0 none, 1 regrasp, 2 rolling
    return set(IsModeCode(v, ManipulateConfig::kReconfigureNames.size()), [&] {
      manipulate_.reconfigure = static_cast<ManipulateConfig::Reconfigure>(v);
    });
  return RejectCode::kUnknownParameter;
}

void Supervisor::OnPlan(const PlanReply& reply) {
  if (reply.id != plans_.pending() || state_ != SupervisorState::kMoving) {
    if (reply.trajectory != nullptr) retired_.TryPush(reply.trajectory);  // stale
    return;
  }
  plans_.Forget();
  SkillContext ctx = Context();
  const SkillOutcome outcome = skill_->OnReply(reply, ctx);
  if (outcome.kind != SkillOutcome::Kind::kStream) {
    Apply(outcome);
    return;
  }
  active_plan_ = reply.trajectory;
  if (streamer_->Start(active_plan_, obs_.counts, boards_) == StreamState::kFault) {
    HaltAllBoards();
    Retire();
    Latch(kFaultStreamer, obs_.now_s, "contour start refused by a board");
  }
}

void Supervisor::GiveUpOnALatePlan(double now_s) {
  const std::int64_t id = plans_.pending();
  if (id != awaited_plan_) {
    awaited_plan_ = id;
    awaited_since_s_ = now_s;
    return;
  }
  if (now_s - awaited_since_s_ <= config_.plan_timeout_s) return;
  events_.Note(now_s, state_, "planner: no plan %lld within %.1f s: the motion gives up",
               static_cast<long long>(id), config_.plan_timeout_s);
  OnPlan({id, nullptr, nullptr});
}

void Supervisor::ReadJoints(const Records& records) {
  // Where the arms are: reference (commanded) counts, the basis of every plan.
  const auto joints_of = [&](auto counts_of, board::BenchCounts* bench, BenchJoints* joints) {
    board::BoardCounts per_board{};
    for (std::size_t b = 0; b < records.size(); ++b)
      for (std::size_t a = 0; a < 8; ++a) per_board[b][a] = counts_of(records[b].axes[a]);
    map_->Gather(per_board, *bench);
    for (std::size_t f = 0; f < kFingers; ++f) {
      Vector6 c;
      for (int j = 0; j < 6; ++j) c[j] = (*bench)[f][static_cast<std::size_t>(j)];
      (*joints)[f] = (*drives_)[f].JointsFromCounts(c);
    }
  };
  joints_of([](const board::AxisRecord& a) { return a.reference_counts(); }, &obs_.counts,
            &obs_.joints);
  obs_.have_records = true;
  if (skill_ != nullptr && skill_->wants_encoder_joints()) {  // a touch is recorded there
    board::BenchCounts position{};
    joints_of([](const board::AxisRecord& a) { return a.position_counts; }, &position,
              &obs_.encoder_joints);
  }
}

bool Supervisor::StreamTick(const Records& records) {
  const StreamState st = streamer_->Tick(records);
  if (st == StreamState::kFault) {
    HaltAllBoards();
    Retire();
    const bool rejected = streamer_->fault() == StreamFault::kBoardRejected;
    char why[80];
    if (streamer_->fault_board() < 0)
      std::snprintf(why, sizeof why, "contour streaming failed");
    else
      std::snprintf(why, sizeof why, "contour streaming failed: board %d %s",
                    streamer_->fault_board() + 1,
                    rejected ? "refused a contour command" : "ran dry (buffer underrun)");
    Latch(rejected ? kFaultBoardLost : kFaultStreamer, obs_.now_s, why);
    return false;
  }
  if (st != StreamState::kDone) return true;
  Retire();
  if (state_ != SupervisorState::kMoving) return true;
  SkillContext ctx = Context();
  Apply(skill_->OnMotionDone(ctx));
  return true;
}

void Supervisor::Tick(double now_s, const Records& records) {
  obs_.now_s = now_s;
  ReadJoints(records);
  const bool enabled = state_ != SupervisorState::kDisabled && state_ != SupervisorState::kAborted;
  if (enabled && state_ != SupervisorState::kFault) {
    if (const AxisOverLimit over =
            FirstPositionErrorOverLimit(records, config_.max_position_error_counts)) {
      char why[80];
      std::snprintf(why, sizeof why, "position error over the limit: board %d axis %c, %d counts",
                    over.board + 1, board::AxisLetter(static_cast<board::Axis>(over.axis)),
                    static_cast<int>(over.error_counts));
      HaltAndLatch(kFaultPositionError, obs_.now_s, why);
      return;
    }
  }
  if (state_ == SupervisorState::kMoving && lease_.Expired(now_s, config_.lease_timeout_s)) {
    hold_after_stop_ = true;
    StopMotion();
    Enter(SupervisorState::kStopping, obs_.now_s, "lease lost: no heartbeat");
  }
  if (active_plan_ != nullptr && !StreamTick(records)) return;
  if (state_ == SupervisorState::kMoving && plans_.pending() != 0) GiveUpOnALatePlan(now_s);
  if (state_ == SupervisorState::kMoving && active_plan_ == nullptr && plans_.pending() == 0) {
    SkillContext ctx = Context();
    Apply(skill_->Poll(ctx));
  }
  if (state_ == SupervisorState::kStopping && active_plan_ == nullptr) {
    if (hold_after_stop_) {
      Enter(SupervisorState::kHolding, obs_.now_s, "stopped, holding");
    } else {
      Latch(kFaultEStop, obs_.now_s, "e-stop complete, servos on");
      lease_.Free();
    }
  }
}

void Supervisor::ObserveForces(const std::array<double, kFingers>& max_force_n, double now_s) {
  if (state_ == SupervisorState::kDisabled || state_ == SupervisorState::kAborted ||
      state_ == SupervisorState::kFault)
    return;
  const int finger = FirstFingerOverForce(max_force_n, config_.max_fingertip_force_n);
  if (finger < 0) return;
  char why[80];
  std::snprintf(why, sizeof why, "fingertip force over the limit: finger %d, %.1f N", finger + 1,
                max_force_n[static_cast<std::size_t>(finger)]);
  HaltAndLatch(kFaultForce, now_s, why);
}

void Supervisor::ObservePadHealth(const BenchPadConditions& conditions, double now_s) {
  const bool watching = state_ != SupervisorState::kDisabled &&
                        state_ != SupervisorState::kAborted && state_ != SupervisorState::kFault;
  const PadMonitor::Verdict v = pad_health_.Observe(conditions, obs_.pad_volts, obs_.joints,
                                                    watching, config_.pads, now_s);
  if (v.saturated_finger >= 0)
    events_.Note(now_s, state_, "pad saturated: finger %d pad %d at %.2f V, its force a lower bound",
                 v.saturated_finger + 1, v.saturated_pad + 1, v.saturated_volts);
  if (!v) return;
  char why[80];
  if (v.kind == PadMonitor::Kind::kImplausible)
    std::snprintf(why, sizeof why, "pad fault: finger %d pad %d reads %.2f V, not a force",
                  v.finger + 1, v.pad + 1, v.volts);
  else
    std::snprintf(why, sizeof why, "pad stuck: finger %d pad %d at %.3f V for %.1f s of motion",
                  v.finger + 1, v.pad + 1, v.volts, v.for_s);
  HaltAndLatch(kFaultPad, now_s, why);
}

void Supervisor::ObserveContacts(const std::array<bool, kFingers>& in_contact, double now_s) {
  obs_.contacts = in_contact;
  const SupervisorState s = state_;
  const DropWatch watch =
      s == SupervisorState::kMoving && skill_ != nullptr ? skill_->drop_watch() : DropWatch{};
  const bool checking = grasp_.holding &&
                        (s == SupervisorState::kIdle || s == SupervisorState::kMoving ||
                         s == SupervisorState::kHolding || s == SupervisorState::kStopping) &&
                        watch.active;
  const DropMonitor::Verdict v =
      drop_.Observe(in_contact, checking, grasp_, watch, manipulate_.drop_confirm_s, now_s);
  if (!v.dropped) return;
  HaltAllBoards();
  Retire();
  plans_.Forget();
  grasp_.holding = false;
  char why[80];
  std::snprintf(why, sizeof why, "drop suspected: %d of %d holding fingers feel the object",
                v.felt, v.expected);
  Latch(kFaultDrop, now_s, why);
}

void Supervisor::ObserveEdges(const std::array<bool, kFingers>& at_edge,
                              const std::array<bool, kFingers>& on_face, double now_s) {
  if (state_ != SupervisorState::kMoving || active_plan_ == nullptr || skill_ == nullptr) return;
  SkillContext ctx = Context();
  if (skill_->ObserveEdges(at_edge, on_face, now_s, ctx) &&
      streamer_->state() == StreamState::kStreaming)
    streamer_->RequestStop();
}

void Supervisor::ReportBoardLost(double now_s, int board, board::BoardStatus why) {
  if (state_ == SupervisorState::kFault || state_ == SupervisorState::kAborted ||
      state_ == SupervisorState::kDisabled)
    return;
  char text[96];
  if (board >= 0)
    std::snprintf(text, sizeof text, "board %d stopped answering (%s): every finger stops",
                  board + 1, board::BoardStatusText(why));
  else
    std::snprintf(text, sizeof text, "a board stopped answering: every finger stops");
  HaltAndLatch(kFaultBoardLost, now_s, text);
}

}  // namespace tactus::control
