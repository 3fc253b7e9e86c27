#include "tactus/control/skills/rotate_skill.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "tactus/control/hand_motion.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::control {

namespace {
constexpr double kPiRad = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPiRad;
}  // namespace

SkillStart RotateSkill::Start(const Command& c, SkillContext& ctx) {
  rotate_ = c.rotate;
  if (!(rotate_.max_step_rad > 0.0)) rotate_.max_step_rad = ctx.manipulate.default_max_step_rad;
  // A regrasp lets go of one finger: the other three must hold. A
  // three-finger hand (seed: fingers 1, 3, 4) has two of them at right
  // angles when an opposing one lets go, so it gets one step only. A
  // rolling finger keeps its contact: three fingers are enough.
  if (ctx.grasp.hand_size() < 4 &&
      ctx.manipulate.reconfigure == ManipulateConfig::Reconfigure::kRegrasp &&
      std::abs(c.rotate.angle_rad) > rotate_.max_step_rad + 1e-12)
    return SkillStart::Refuse(RejectCode::kUnsupported);
  remaining_rad_ = c.rotate.angle_rad;
  rotated_rad_ = 0.0;
  steps_ = 0;
  regrasps_ = 0;
  if (!RequestStep(ctx).running()) return SkillStart::Refuse(RejectCode::kBusy);
  return SkillStart::Accept();
}

SkillOutcome RotateSkill::RequestStep(SkillContext& ctx) {
  const double step =
      std::copysign(std::min(std::abs(remaining_rad_), rotate_.max_step_rad), remaining_rad_);
  PlanRequest r = ctx.NewRequest(CommandKind::kRotate);
  r.rotate = rotate_;
  r.rotate.angle_rad = step;
  r.rotate_total_rad = rotate_.angle_rad;
  r.rotate_done_rad = rotated_rad_;
  r.fingers = ctx.grasp.hand_mask;
  if (!ctx.Submit(r)) return SkillOutcome::Fault(kFaultPlan, kManipulationQueueFull);
  step_rad_ = step;
  phase_ = Phase::kStep;
  ctx.Event("rotation step %d: %.2f deg (%.2f of %.2f deg done)", steps_ + 1, step * kDegPerRad,
            rotated_rad_ * kDegPerRad, rotate_.angle_rad * kDegPerRad);
  return SkillOutcome::Running();
}

SkillOutcome RotateSkill::OnReply(const PlanReply& reply, SkillContext& ctx) {
  if (reply.trajectory == nullptr && phase_ == Phase::kRoll) {
    roll_refused_ = true;  // the finger regrasps instead, if it can
    return RollDone(ctx);
  }
  return Skill::OnReply(reply, ctx);
}

SkillActivity RotateSkill::activity() const {
  // Of the commanded angle: the completed steps over those and what remains.
  const double total = std::abs(rotated_rad_) + std::abs(remaining_rad_);
  const double progress = total > 0.0 ? std::abs(rotated_rad_) / total : -1.0;
  switch (phase_) {
    case Phase::kStep: return {"step", progress};
    case Phase::kSlipCheck: return {"slip check", progress};
    case Phase::kSecure: return {"secure", progress};
    case Phase::kRetract: return {"regrasp back-off", progress};
    case Phase::kReturn: return {"regrasp return", progress};
    case Phase::kRegraspClose: return {"regrasp close", progress};
    case Phase::kRelax: return {"relax", progress};
    case Phase::kRoll: return {"roll", progress};
    case Phase::kNone: break;
  }
  return {"", progress};
}

SkillOutcome RotateSkill::OnMotionDone(SkillContext& ctx) {
  switch (phase_) {
    case Phase::kStep:
      return StepDone(ctx);
    case Phase::kSlipCheck:
      return SlipCheck(ctx);
    case Phase::kSecure: {
      SkillOutcome out;
      return Secure(ctx, &out) ? out : ReconfigureFinger(ctx);
    }
    case Phase::kRetract: {
      // Back to the home contact, still backed off (the object's centre is
      // where it was: fixed-point steps do not move it). Open loop: straight
      // to the home joints, no closing (the seed's 6.2.1 uses nominal geometry).
      ctx.grasp.depth_offset_m[finger_] = 0.0;  // at its home pose the touch distance holds
      BenchJoints target = ctx.obs.joints;
      target[finger_] = ctx.grasp.home[finger_];
      if (rotate_.closed_loop) {
        const HandStatus s = OffsetFingertips(ctx.acquire, 1u << finger_, Vector3::Zero(),
                                              -ctx.manipulate.retract_m, &target,
                                              "regrasp: the return pose is unreachable");
        if (!s.ok()) return s.AsFault();
      }
      return Move(target, Phase::kReturn, ctx);
    }
    case Phase::kRoll:
      return RollDone(ctx);
    case Phase::kReturn:
      return Returned(ctx);
    case Phase::kRegraspClose:
      return Close(ctx);
    case Phase::kRelax:
      return Reconfigured(ctx);
    case Phase::kNone:
      break;
  }
  return SkillOutcome::Running();
}

SkillOutcome RotateSkill::StepDone(SkillContext& ctx) {
  rotated_rad_ += step_rad_;
  remaining_rad_ -= step_rad_;
  ++steps_;
  ctx.grasp.turn_since_acquire =
      Eigen::AngleAxisd(step_rad_, rotate_.axis_unit).toRotationMatrix() *
      ctx.grasp.turn_since_acquire;
  if (std::abs(remaining_rad_) < 1e-9) return SkillOutcome::Done("rotation complete");
  if (ctx.manipulate.reconfigure == ManipulateConfig::Reconfigure::kNone) return RequestStep(ctx);
  reconfigured_ = 0;
  // Every finger's travel limit counts from where the step left it. With
  // slip_check_after_step, the seed's slip check (5.13) follows: every
  // finger of the hand closes under the slip controller before the
  // reconfigurations (off by default: lighter grips, more drops here).
  StartClosing(ctx, ctx.grasp.hand_mask);
  if (!ctx.manipulate.slip_check_after_step) return ReconfigureHand(ctx);
  return SlipCheck(ctx);
}

SkillOutcome RotateSkill::SlipCheck(SkillContext& ctx) {
  if (rotate_.closed_loop) {
    BenchJoints target = ctx.obs.joints;
    const ClosingResult step = ClosingStep(ctx, ctx.grasp.hand_mask, &target);
    if (!step.status.ok()) return step.status.AsFault();
    if (!step.settled && ++ctx.closing.iterations <= ctx.acquire.max_iterations)
      return Move(target, Phase::kSlipCheck, ctx);
    ctx.Event("slip check after step %d: settled in %d steps (max |delta| %.2f mm)", steps_,
              ctx.closing.iterations, step.largest_m * 1e3);
  }
  return ReconfigureHand(ctx);
}

SkillOutcome RotateSkill::ReconfigureHand(SkillContext& ctx) {
  // After a step: the hand's regrasps, less (decision 59) the fingers whose
  // home pose would meet the turned object obliquely, which stay as they are.
  double worst_rad = 0.0;
  if (ctx.manipulate.reconfigure == ManipulateConfig::Reconfigure::kRegrasp)
    for (std::size_t f = 0; f < kFingers; ++f) {
      if (!ctx.grasp.in_hand(f)) continue;
      const double off_rad = HomeObliquity(f, ctx);
      if (off_rad <= ctx.manipulate.regrasp_square_tolerance_rad) continue;
      reconfigured_ |= 1u << f;
      ++counts_.regrasps_skipped;
      worst_rad = std::max(worst_rad, off_rad);
    }
  if (reconfigured_ != 0)
    ctx.Event(
        "step %d: fingers (mask %u) not regrasped: their home poses would meet the turned "
        "object up to %.1f deg obliquely",
        steps_, static_cast<unsigned>(reconfigured_), worst_rad * kDegPerRad);
  return ReconfigureFrom(0, ctx);
}

SkillOutcome RotateSkill::ReconfigureFrom(std::size_t from, SkillContext& ctx) {
  // The first finger of the hand from `from` on not yet reconfigured since
  // the step goes next; none left, the next step.
  std::size_t next = ctx.grasp.NextFinger(from);
  while (next < kFingers && ((reconfigured_ >> next) & 1u)) next = ctx.grasp.NextFinger(next + 1);
  return next < kFingers ? StartReconfiguring(next, ctx) : RequestStep(ctx);
}

SkillOutcome RotateSkill::StartReconfiguring(std::size_t f, SkillContext& ctx) {
  finger_ = f;
  const std::uint32_t unfelt = UnfeltHolders(ctx);
  StartClosing(ctx, unfelt);
  if (rotate_.closed_loop && unfelt != 0)
    ctx.Event("reconfigure finger %zu: first setting the holders that lost the object (mask %u)",
              f + 1, static_cast<unsigned>(unfelt));
  SkillOutcome out;
  return Secure(ctx, &out) ? out : ReconfigureFinger(ctx);
}

bool RotateSkill::Secure(SkillContext& ctx, SkillOutcome* out) {
  // Before a finger lets go, every other finger of the hand must feel the
  // object: those that do not close under the slip controller first.
  const std::uint32_t unfelt = UnfeltHolders(ctx);
  if (!rotate_.closed_loop || unfelt == 0) return false;
  BenchJoints target = ctx.obs.joints;
  const ClosingResult step = ClosingStep(ctx, unfelt, &target);
  if (!step.status.ok()) {
    *out = step.status.AsFault();
  } else if (++ctx.closing.iterations > ctx.acquire.max_iterations) {
    *out = SkillOutcome::Fault(kFaultAcquire,
                               "regrasp: a holding finger does not find the object again");
  } else {
    *out = Move(target, Phase::kSecure, ctx);
  }
  return true;
}

SkillOutcome RotateSkill::ReconfigureFinger(SkillContext& ctx) {
  return ctx.manipulate.reconfigure == ManipulateConfig::Reconfigure::kRolling ? Roll(ctx)
                                                                              : BackOff(ctx);
}

SkillOutcome RotateSkill::BackOff(SkillContext& ctx) {
  const ManipulateConfig& m = ctx.manipulate;
  BenchJoints target = ctx.obs.joints;
  HandStatus s = OffsetFingertips(ctx.acquire, 1u << finger_, Vector3::Zero(), -m.retract_m,
                                  &target, "regrasp: the back-off pose is unreachable");
  if (s.ok() && rotate_.closed_loop && m.regrasp_squeeze_m > 0.0)
    s = OffsetFingertips(ctx.acquire, PerpendicularPair(ctx, finger_), Vector3::Zero(),
                         m.regrasp_squeeze_m, &target, "regrasp: the squeeze pose is unreachable");
  if (s.ok() && rotate_.closed_loop && m.regrasp_relieve_m > 0.0)
    s = OffsetFingertips(ctx.acquire, OppositeInHand(ctx, finger_), Vector3::Zero(),
                         -m.regrasp_relieve_m, &target,
                         "regrasp: the relieved pose is unreachable");
  if (!s.ok()) return s.AsFault();
  rolled_ = false;
  ctx.Event("regrasp finger %zu: back off", finger_ + 1);
  return Move(target, Phase::kRetract, ctx);
}

SkillOutcome RotateSkill::Roll(SkillContext& ctx) {
  // Rolling reconfiguration: the planner rolls the finger (and its group)
  // back to the home contacts while the others hold.
  roll_mask_ = MovingGroup(finger_, ctx);
  if (!ctx.obs.have_records)
    return SkillOutcome::Fault(kFaultPlan, kManipulationQueueFull);
  PlanRequest r = ctx.NewRequest(CommandKind::kRotate);
  for (std::size_t f = 0; f < kFingers; ++f)
    if ((roll_mask_ >> f) & 1u) r.to[f] = ctx.grasp.home[f];  // its home contact
  r.rotate = rotate_;
  r.rotate.angle_rad = 0.0;
  r.fingers = ctx.grasp.hand_mask;
  r.roll_mask = static_cast<std::uint8_t>(roll_mask_);
  if (!ctx.Submit(r)) return SkillOutcome::Fault(kFaultPlan, kManipulationQueueFull);
  phase_ = Phase::kRoll;
  rolled_ = true;
  for (std::size_t g = 0; g < kFingers; ++g)
    if ((roll_mask_ >> g) & 1u) roll_start_distance_m_[g] = CentreDistance(ctx, g);
  char names[16] = {};
  for (std::size_t g = 0, n = 0; g < kFingers; ++g)
    if ((roll_mask_ >> g) & 1u)
      n += static_cast<std::size_t>(
          std::snprintf(names + n, sizeof names - n, n ? "+%zu" : "%zu", g + 1));
  ctx.Event("reconfigure finger %s: rolling back to the home contact", names);
  return SkillOutcome::Running();
}

SkillOutcome RotateSkill::RollDone(SkillContext& ctx) {
  if (roll_refused_) {
    // The planner refused the rolling plan (its reason is in the daemon's
    // log): a four-finger hand regrasps that finger instead; three fingers
    // cannot let one go, and on some grasps a regrasp is worse than
    // stopping (regrasp_refused_rolls, or a home pose oblique to the turned
    // object: regrasp_at), so the rotation stops, the object held.
    roll_refused_ = false;
    if (ctx.grasp.hand_size() < 4 || !ctx.manipulate.regrasp_refused_rolls ||
        HomeObliquity(finger_, ctx) > ctx.manipulate.regrasp_square_tolerance_rad)
      return SkillOutcome::Done("planning failed: rolling reconfiguration refused");
    ++counts_.rolls_refused;  // and recovered by the regrasp
    ctx.Event("reconfigure finger %zu: rolling refused by the planner, regrasping", finger_ + 1);
    return BackOff(ctx);
  }
  // The roll is done: what it changed |F − c| by is not depth (decision 56).
  for (std::size_t g = 0; g < kFingers; ++g)
    if ((roll_mask_ >> g) & 1u)
      ctx.grasp.depth_offset_m[g] += CentreDistance(ctx, g) - roll_start_distance_m_[g];
  return Returned(ctx);
}

SkillOutcome RotateSkill::Returned(SkillContext& ctx) {
  if (!rotate_.closed_loop) {
    ctx.Event("%s finger %zu: back at its home %s (open loop)", rolled_ ? "rolled" : "regrasp",
              finger_ + 1, rolled_ ? "contact" : "joints");
    return Reconfigured(ctx);
  }
  StartClosing(ctx, Reconfiguring());
  return Close(ctx);
}

SkillOutcome RotateSkill::Close(SkillContext& ctx) {
  const ManipulateConfig& m = ctx.manipulate;
  BenchJoints target = ctx.obs.joints;
  const ClosingResult step = ClosingStep(ctx, Reconfiguring(), &target);
  if (!step.status.ok()) return step.status.AsFault();
  if (!step.settled && ++ctx.closing.iterations <= ctx.acquire.max_iterations)
    return Move(target, Phase::kRegraspClose, ctx);
  ctx.Event("%s finger %zu: closed (%d steps, max |delta| %.2f mm)", rolled_ ? "rolled" : "regrasp",
            finger_ + 1, ctx.closing.iterations, step.largest_m * 1e3);
  if (rolled_ || !(m.regrasp_squeeze_m > 0.0 || m.regrasp_relieve_m > 0.0))
    return Reconfigured(ctx);
  BenchJoints relaxed = ctx.obs.joints;
  HandStatus s = OffsetFingertips(ctx.acquire, PerpendicularPair(ctx, finger_), Vector3::Zero(),
                                  -m.regrasp_squeeze_m, &relaxed,
                                  "regrasp: the relaxed pose is unreachable");
  if (s.ok())
    s = OffsetFingertips(ctx.acquire, OppositeInHand(ctx, finger_), Vector3::Zero(),
                         m.regrasp_relieve_m, &relaxed,
                         "regrasp: the opposite's return is unreachable");
  if (!s.ok()) return s.AsFault();
  return Move(relaxed, Phase::kRelax, ctx);
}

SkillOutcome RotateSkill::Reconfigured(SkillContext& ctx) {
  // A finger's (or group's) reconfiguration is over: the next, or the next step.
  const std::uint32_t done = Reconfiguring();
  reconfigured_ |= done;
  regrasps_ += std::popcount(done);
  (rolled_ ? counts_.rolled : counts_.regrasped) += std::popcount(done);
  return ReconfigureFrom(finger_ + 1, ctx);
}

SkillOutcome RotateSkill::Move(const BenchJoints& target, Phase next, SkillContext& ctx) {
  return MoveThen(ctx, target, &phase_, next);
}

std::uint32_t RotateSkill::MovingGroup(std::size_t f, const SkillContext& ctx) const {
  const ManipulateConfig& m = ctx.manipulate;
  const bool rolling = m.reconfigure == ManipulateConfig::Reconfigure::kRolling;
  std::uint32_t group = 1u << f;
  if (rolling && m.roll_group == ManipulateConfig::RollGroup::kOppositePair)
    group |= 1u << m.opposite[f];
  if (rolling && m.roll_group == ManipulateConfig::RollGroup::kHand) group = ctx.grasp.hand_mask;
  return group & ctx.grasp.hand_mask & ~reconfigured_;
}

std::uint32_t RotateSkill::UnfeltHolders(const SkillContext& ctx) const {
  // Calibration error can carry a finger off the object during a step.
  std::uint32_t m = 0;
  const std::uint32_t moving = MovingGroup(finger_, ctx);
  for (std::size_t g = 0; g < kFingers; ++g)
    if (ctx.grasp.in_hand(g) && ((moving >> g) & 1u) == 0 && !ctx.obs.contacts[g]) m |= 1u << g;
  return m;
}

double RotateSkill::HomeObliquity(std::size_t f, const SkillContext& ctx) const {
  if (ctx.manipulate.regrasp_at == ManipulateConfig::RegraspAt::kAnyTurn) return 0.0;
  // The home pose's approach (its fingertip x, palm frame) in the turned
  // cube's axes; square to a face when along one of them.
  const Pose X_Sf = kinematics::ForwardKinematics(*ctx.acquire.model, ctx.grasp.home[f]);
  const Vector3 x_P = ctx.acquire.X_PS[f].linear() * X_Sf.linear().col(0);
  const Vector3 d = ctx.grasp.turn_since_acquire.transpose() * x_P;
  return std::acos(std::clamp(d.cwiseAbs().maxCoeff() / d.norm(), -1.0, 1.0));
}

DropWatch RotateSkill::drop_watch() const {
  DropWatch w;
  w.pads_may_lose = phase_ == Phase::kStep && rotate_.finger_model != FingerModelCode::kCf;
  if (phase_ == Phase::kRoll) w.moving = roll_mask_;
  if (phase_ == Phase::kRetract || phase_ == Phase::kReturn || phase_ == Phase::kRegraspClose)
    w.moving = 1u << finger_;
  return w;
}

}  // namespace tactus::control
