#include "tactus/control/skills/move_skills.h"

#include <algorithm>

#include "tactus/control/hand_motion.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::control {

namespace {

bool WithinLimits(const BenchJoints& target, const SupervisorConfig& config) {
  for (const JointVector& q : target)
    for (int j = 0; j < 6; ++j)
      if (q[j] < config.lower_rad[j] || q[j] > config.upper_rad[j]) return false;
  return true;
}

}  // namespace

RejectCode MoveSkill::StartJointMove(const Command& c, SkillContext& ctx) {
  BenchJoints target = ctx.obs.joints;
  if (c.kind == CommandKind::kHome) target = ctx.config.home;
  if (c.kind == CommandKind::kAcquire) {
    // The hand: the fingers that acquire and then hold and manipulate the
    // object (the seed ran most trials with three); the others stay put.
    int n = 0;
    for (std::size_t f = 0; f < kFingers; ++f) n += (c.finger_mask >> f) & 1u;
    if (n < 3) return RejectCode::kOutOfRange;
    for (std::size_t f = 0; f < kFingers; ++f)
      if ((c.finger_mask >> f) & 1u) target[f] = ctx.config.acquire[f];
  }
  if (c.kind == CommandKind::kMove)
    for (std::size_t f = 0; f < kFingers; ++f)
      if ((c.finger_mask >> f) & 1u) target[f] = c.joints[f];
  if (!WithinLimits(target, ctx.config)) return RejectCode::kOutOfRange;
  if (!ctx.RequestMove(target, c.kind)) return RejectCode::kBusy;
  // Moving the arms by joints ends any hold on an object: the client
  // takes it away (release puts it down).
  ctx.grasp.holding = false;
  kind_ = c.kind;
  target_ = target;
  ctx.closing.iterations = 0;
  return RejectCode::kNone;
}

SkillStart MoveSkill::Start(const Command& c, SkillContext& ctx) {
  return SkillStart::Refuse(StartJointMove(c, ctx));
}

SkillStart AcquireSkill::Start(const Command& c, SkillContext& ctx) {
  const RejectCode code = StartJointMove(c, ctx);
  if (code != RejectCode::kNone) return SkillStart::Refuse(code);
  phase_ = Phase::kApproach;
  ctx.grasp.hand_mask = c.finger_mask;
  ctx.grasp.moved_P.setZero();  // the object rests where the bench says
  ctx.grasp.depth_offset_m.fill(0.0);
  return SkillStart::Accept();
}

SkillActivity AcquireSkill::activity() const {
  switch (phase_) {
    case Phase::kApproach: return {"approach"};
    case Phase::kClose: return {"close"};
    case Phase::kLift: return {"lift"};
    case Phase::kNone: break;
  }
  return {};
}

SkillOutcome AcquireSkill::OnMotionDone(SkillContext& ctx) {
  const AcquireConfig& acquire = ctx.acquire;
  HeldGrasp& grasp = ctx.grasp;
  if (acquire.controller == nullptr) return SkillOutcome::Done("motion complete");  // approach only
  if (phase_ == Phase::kLift) {
    phase_ = Phase::kNone;
    grasp.holding = true;
    grasp.moved_P = Vector3(0.0, 0.0, acquire.lift_m);  // station z is palm z
    grasp.home = ctx.obs.joints;
    grasp.turn_since_acquire.setIdentity();
    return SkillOutcome::Done("acquired: closed and lifted");
  }
  if (phase_ == Phase::kApproach) {
    StartClosing(ctx, grasp.hand_mask);
    grasp.compliance_fit.Reset();  // a new object, or the same one again: measured afresh
    grasp.compliance_reported = false;
    grasp.compliance_m_per_v = acquire.object_compliance_m_per_v;
  }
  MeasureCompliance(ctx);
  BenchJoints target = ctx.obs.joints;
  const ClosingResult step = ClosingStep(ctx, grasp.hand_mask, &target);
  if (!step.status.ok()) return step.status.AsFault();
  const char* why = "closing under the slip controller";
  if (step.settled || ++ctx.closing.iterations > acquire.max_iterations) {
    // Lift every fingertip straight up (station z is palm z).
    target = ctx.obs.joints;
    const HandStatus lift =
        OffsetFingertips(acquire, grasp.hand_mask, Vector3(0.0, 0.0, acquire.lift_m), 0.0,
                         &target, "acquire: the lift pose is unreachable");
    if (!lift.ok()) return lift.AsFault();
    phase_ = Phase::kLift;
    why = step.settled ? "closed (all |delta| below tolerance): lifting"
                       : "closing: iteration limit, lifting";
  } else {
    phase_ = Phase::kClose;
  }
  if (!ctx.RequestMove(target, CommandKind::kAcquire))
    return SkillOutcome::Fault(kFaultPlan, "acquire: plan queue full");
  ctx.Event("%s (step %d, max |delta| %.2f mm)", why, ctx.closing.iterations,
            step.largest_m * 1e3);
  return SkillOutcome::Running();
}

void AcquireSkill::MeasureCompliance(SkillContext& ctx) {
  constexpr double kInContactV = 0.1;  // both fingers of a pair felt the object
  const AcquireConfig& acquire = ctx.acquire;
  HeldGrasp& grasp = ctx.grasp;
  const auto& volts = ctx.obs.max_volts;
  // The opposite pairs (the seed's bench: 1-2 and 3-4), each once.
  std::size_t p = 0;
  for (std::size_t a = 0; a < kFingers && p < contact::GraspComplianceFit::kPairs; ++a) {
    const std::size_t b = ctx.manipulate.opposite[a];
    if (b <= a || b >= kFingers) continue;
    const std::size_t pair = p++;
    if (!grasp.in_hand(a) || !grasp.in_hand(b)) continue;
    if (volts[a] <= kInContactV || volts[b] <= kInContactV) continue;
    Vector3 F_P[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t f = i == 0 ? a : b;
      F_P[i] = acquire.X_PS[f] *
               FingerCentre(acquire, f,
                            kinematics::ForwardKinematics(*acquire.model, ctx.obs.joints[f]));
    }
    const double width = (F_P[0] - F_P[1]).norm();
    const double r_f = 0.5 * (acquire.tip_radius_m[a] + acquire.tip_radius_m[b]);
    const double r_o = acquire.object_radius_m;
    const double ss =
        acquire.object_is_sphere
            ? contact::SharedSpaceSphere(0.5 * width, r_f, r_o)
            : contact::SharedSpaceFlat(contact::CapHeight(r_o, r_f, 0.5 * width), r_f);
    grasp.compliance_fit.Add(pair, width, volts[a], volts[b], ss);
  }
  if (!acquire.measure_compliance || !grasp.compliance_fit.valid()) return;
  grasp.compliance_m_per_v = std::max(0.0, grasp.compliance_fit.compliance_m_per_v());
  if (!grasp.compliance_reported) {
    grasp.compliance_reported = true;
    ctx.Event("compliance measured: %.2f mm/V from %d samples (seed index %.3f per V)",
              grasp.compliance_m_per_v * 1e3, grasp.compliance_fit.samples(),
              grasp.compliance_fit.seed_index_per_v());
  }
}

}  // namespace tactus::control
