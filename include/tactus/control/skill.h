#pragma once
/// @file
/// A skill of the supervisor: one behaviour run by the kernel one at a time, seeing it only through
/// `SkillContext`. Control thread: no allocation, lock, log or throw. docs/architecture.md, "The
/// supervisor: kernel and skills".

#include <array>
#include <cstdarg>
#include <cstdint>

#include "tactus/board/axis_map.h"
#include "tactus/contact/compliance.h"
#include "tactus/control/command.h"
#include "tactus/control/plan_request.h"
#include "tactus/control/supervisor_config.h"
#include "tactus/control/supervisor_state.h"
#include "tactus/core/spsc_queue.h"

namespace tactus::control {

/// What the kernel has read of the bench, latest values (the kernel writes
/// it at every command and tick; skills read it).
struct Observation {
  double now_s = 0.0;          ///< the time of the tick or command being handled [s]
  bool have_records = false;   ///< a tick has read the boards at least once
  BenchJoints joints{};        ///< from the reference (commanded) counts [rad]
  board::BenchCounts counts{};  ///< reference counts: where every plan starts
  /// From the encoders' positions [rad], while the active skill asks for
  /// them (Skill::wants_encoder_joints: calibration records touches there).
  BenchJoints encoder_joints{};
  board::BenchPadVolts pad_volts{};            ///< every pad [V]
  std::array<double, kFingers> max_volts{};    ///< each finger's largest pad [V]
  std::array<bool, kFingers> contacts{};       ///< the pads feel contact
};

/// The grasp of the held object, shared by the skills that hold it: which
/// fingers, their home contacts, and what the kernel's dead reckoning says
/// of the object (palm frame, SI). Written only on the control thread.
struct HeldGrasp {
  bool holding = false;          ///< acquired and not released (or dropped) since
  std::uint8_t hand_mask = 0x0F;  ///< the fingers that acquired it (finger 1 = bit 0)
  BenchJoints home{};            ///< every finger's home contact: the joints at the acquire's end
  /// How far the object was moved from its resting centre: the lift, then
  /// each completed translation; zero again on release [m].
  Vector3 moved_P = Vector3::Zero();
  /// The completed rotation steps since the acquire, palm frame.
  Matrix3 turn_since_acquire = Matrix3::Identity();
  /// kDepth: per finger, what the rolls since it was last at its home grasp
  /// changed its centre distance |F − c| by (decision 56) [m].
  std::array<double, kFingers> depth_offset_m{};
  /// The slip controller's compliance input [m/V]: told, or measured by the
  /// acquire's closing (`compliance_fit`) until the next acquire.
  double compliance_m_per_v = 0.0;
  contact::GraspComplianceFit compliance_fit;
  bool compliance_reported = false;

  int hand_size() const;
  bool in_hand(std::size_t f) const { return ((hand_mask >> f) & 1u) != 0; }
  /// The first finger of the hand at or after `from` (kFingers: none).
  std::size_t NextFinger(std::size_t from) const;
};

/// The slip controller's closing, shared by the skills that close fingers:
/// iterations since it started and each finger's fingertip x where it did.
struct ClosingState {
  int iterations = 0;
  std::array<double, kFingers> approach_x_m{};
};

/// What the drop monitor should expect of the pads while a skill runs.
struct DropWatch {
  bool active = true;          ///< false: the hand is letting go (release's opening)
  bool pads_may_lose = false;  ///< contacts may roll off the pads without a drop (PCwF, SF)
  std::uint32_t moving = 0;    ///< fingers on the move, not expected to hold (bits)
};

/// What a skill's step ends in. Texts are static strings or the skill's own
/// buffers (the kernel copies them into the event).
struct SkillOutcome {
  enum class Kind : std::uint8_t {
    kRunning,  ///< a plan was requested (or the skill waits): the motion goes on
    kStream,   ///< OnReply only: stream the planner's trajectory
    kDone,     ///< finished: the kernel goes idle with `text` and frees the lease
    kFault,    ///< the kernel halts every board and latches `fault` with `text`
  };
  Kind kind = Kind::kRunning;
  std::uint32_t fault = 0;
  const char* text = "";

  static constexpr SkillOutcome Running() { return {}; }
  static constexpr SkillOutcome Stream() { return {Kind::kStream, 0, ""}; }
  static constexpr SkillOutcome Done(const char* why) { return {Kind::kDone, 0, why}; }
  static constexpr SkillOutcome Fault(std::uint32_t bits, const char* why) {
    return {Kind::kFault, bits, why};
  }
  bool running() const { return kind == Kind::kRunning; }
};

/// A skill's start: refused (`reject`, nothing changed) or accepted with its
/// first outcome (kRunning; kFault when its first pose is out of reach).
struct SkillStart {
  RejectCode reject = RejectCode::kNone;
  SkillOutcome outcome;
  static constexpr SkillStart Refuse(RejectCode code) { return {code, {}}; }
  static constexpr SkillStart Accept(SkillOutcome o = SkillOutcome::Running()) {
    return {RejectCode::kNone, o};
  }
};

/// Plan requests from the control thread to the planner: ids, the one the
/// supervisor waits for, and the queue. Real-time safe.
class PlanPort {
 public:
  /// A request from where the arms are (from = to = the joints now).
  PlanRequest NewRequest(CommandKind kind, const Observation& obs);
  /// Hands `r` to the planner and waits for it (false: the queue is full).
  bool Submit(const PlanRequest& r);
  /// A request to `target` (false: no records yet, or the queue is full).
  bool RequestMove(CommandKind kind, const BenchJoints& target, const Observation& obs);
  std::int64_t pending() const { return pending_; }
  /// A plan still on its way is no longer wanted.
  void Forget() { pending_ = 0; }
  SpscQueue<PlanRequest, 8>& queue() { return queue_; }

 private:
  std::int64_t next_id_ = 1;
  std::int64_t pending_ = 0;
  SpscQueue<PlanRequest, 8> queue_;
};

/// Events for TACTUS_EVENT; a full queue drops the event, never blocks.
class EventLog {
 public:
  /// A state change from `from` to `to`: "from -> to: why".
  void Transition(double now_s, SupervisorState from, SupervisorState to, const char* why);
  /// A notable event in state `state` (printf-style).
  void Note(double now_s, SupervisorState state, const char* fmt, ...)
      __attribute__((format(printf, 4, 5)));
  void NoteV(double now_s, SupervisorState state, const char* fmt, va_list args)
      __attribute__((format(printf, 4, 0)));
  SpscQueue<SupervisorEvent, 64>& queue() { return queue_; }

 private:
  SpscQueue<SupervisorEvent, 64> queue_;
};

/// What a skill sees of the kernel for one call: the observation and the
/// set-up (read-only), the held grasp and the closing it may change, and the
/// plan and event outputs. Built by the kernel per call; never stored.
struct SkillContext {
  const Observation& obs;
  const SupervisorState state;
  const SupervisorConfig& config;
  const AcquireConfig& acquire;
  const ManipulateConfig& manipulate;
  const CalibrateConfig& calibrate;
  HeldGrasp& grasp;
  ClosingState& closing;
  PlanPort& plans;
  EventLog& events;

  PlanRequest NewRequest(CommandKind kind) const { return plans.NewRequest(kind, obs); }
  bool Submit(const PlanRequest& r) const { return plans.Submit(r); }
  bool RequestMove(const BenchJoints& target, CommandKind kind = CommandKind::kMove) const {
    return plans.RequestMove(kind, target, obs);
  }
  /// An event at the observation's time (printf-style).
  void Event(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
};

/// The fault text of a manipulation skill whose plan request found the queue full.
inline constexpr const char* kManipulationQueueFull = "manipulation: plan queue full";

/// A move to `target`, then `*phase = next`; a full plan queue (or no
/// records yet) is the fault kFaultPlan with `queue_full`.
template <typename Phase>
SkillOutcome MoveThen(const SkillContext& ctx, const BenchJoints& target, Phase* phase,
                      Phase next, const char* queue_full = kManipulationQueueFull) {
  if (!ctx.RequestMove(target)) return SkillOutcome::Fault(kFaultPlan, queue_full);
  *phase = next;
  return SkillOutcome::Running();
}

/// Which states a skill starts from (the kernel checks them before Start).
enum class Admission : std::uint8_t {
  kArms,        ///< idle, or holding (the lease's client): home, move, acquire
  kHeldObject,  ///< idle with an object held: translate, rotate, release, switch-face
  kFreeHand,    ///< idle with nothing held: calibrate
};

/// One behaviour. The kernel calls Start once per accepted command, then
/// OnMotionDone each time a streamed plan finishes, OnReply for each plan
/// the planner answers, and Poll every tick while no plan is in flight.
/// Interrupt ends it (a stop, a fault, or its own end). Real-time safe.
/// What a skill is doing: its phase (a static name, "" when it has none) and
/// how far its command is, 0..1 (negative: the skill cannot tell). Read for
/// the status (TACTUS_SKILL) and the trajectory CSV's phase bands.
struct SkillActivity {
  const char* phase = "";
  double progress = -1.0;
};

class Skill {
 public:
  virtual ~Skill() = default;
  virtual Admission admission() const = 0;
  /// The command's own checks and its first request.
  virtual SkillStart Start(const Command& c, SkillContext& ctx) = 0;
  /// After the kernel entered `moving` for it (an event that follows the transition).
  virtual void Announce(SkillContext&) {}
  /// The text of the transition to `moving`.
  virtual const char* StartText(const Command& c) const { return CommandKindName(c.kind); }
  /// A streamed plan finished.
  virtual SkillOutcome OnMotionDone(SkillContext& ctx) = 0;
  /// The planner answered: stream a trajectory; none ends the motion.
  virtual SkillOutcome OnReply(const PlanReply& reply, SkillContext&) {
    return reply.trajectory != nullptr ? SkillOutcome::Stream()
                                       : SkillOutcome::Done("planning failed");
  }
  /// Every tick in `moving` with no plan in flight or awaited.
  virtual SkillOutcome Poll(SkillContext&) { return SkillOutcome::Running(); }
  /// Every tick in `moving` while a plan streams: the pads' edge detection.
  /// True: stop the stream.
  virtual bool ObserveEdges(const std::array<bool, kFingers>&, const std::array<bool, kFingers>&,
                            double, SkillContext&) {
    return false;
  }
  /// After a hold: `resume` asks the same skill for its plan again (false:
  /// not resumable, the client re-commands it).
  virtual bool Resume(SkillContext&) { return false; }
  virtual bool resumable() const { return false; }
  /// The kernel left `moving` (stop, fault, or the skill's own end).
  virtual void Interrupt() {}
  virtual DropWatch drop_watch() const { return {}; }
  virtual bool wants_encoder_joints() const { return false; }
  /// The phase and progress of the current (or last) command. Real-time safe.
  virtual SkillActivity activity() const { return {}; }
};

}  // namespace tactus::control
