#include "tactus/control/skills/object_skills.h"

#include "tactus/control/hand_motion.h"

namespace tactus::control {

SkillStart TranslateSkill::Start(const Command& c, SkillContext& ctx) {
  PlanRequest r = ctx.NewRequest(c.kind);
  r.displacement_m = c.displacement_m;
  r.rotate = c.rotate;  // the finger model
  r.fingers = ctx.grasp.hand_mask;
  translation_P_ = c.displacement_m;
  finger_model_ = c.rotate.finger_model;
  if (!ctx.Submit(r)) return SkillStart::Refuse(RejectCode::kBusy);
  return SkillStart::Accept();
}

SkillOutcome TranslateSkill::OnMotionDone(SkillContext& ctx) {
  // A fixed-point translation keeps every contact: where the fingers are now
  // is the home grasp of the moved object (the regrasps and rolls of later
  // rotations return there).
  ctx.grasp.moved_P += translation_P_;
  ctx.grasp.home = ctx.obs.joints;
  translation_P_.setZero();
  return SkillOutcome::Done("motion complete");
}

DropWatch TranslateSkill::drop_watch() const {
  DropWatch w;
  w.pads_may_lose = finger_model_ != FingerModelCode::kCf;  // a contact may roll off its pads
  return w;
}

SkillStart ReleaseSkill::Start(const Command&, SkillContext& ctx) {
  BenchJoints target = ctx.obs.joints;
  const HandStatus s =
      OffsetFingertips(ctx.acquire, ctx.grasp.hand_mask, Vector3(0.0, 0.0, -ctx.acquire.lift_m),
                       0.0, &target, "release: the lowered pose is unreachable");
  if (!s.ok()) return SkillStart::Accept(s.AsFault());
  if (!ctx.RequestMove(target)) return SkillStart::Refuse(RejectCode::kBusy);
  phase_ = Phase::kLower;
  return SkillStart::Accept();
}

SkillActivity ReleaseSkill::activity() const {
  switch (phase_) {
    case Phase::kLower: return {"lower"};
    case Phase::kOpen: return {"open"};
    case Phase::kNone: break;
  }
  return {};
}

SkillOutcome ReleaseSkill::OnMotionDone(SkillContext& ctx) {
  if (phase_ == Phase::kLower) {
    BenchJoints target = ctx.obs.joints;
    const HandStatus s =
        OffsetFingertips(ctx.acquire, ctx.grasp.hand_mask, Vector3::Zero(),
                         -ctx.manipulate.release_open_m, &target,
                         "release: the open pose is unreachable");
    if (!s.ok()) return s.AsFault();
    return MoveThen(ctx, target, &phase_, Phase::kOpen);
  }
  if (phase_ == Phase::kOpen) {
    ctx.grasp.holding = false;
    ctx.grasp.moved_P.setZero();  // put down where it was picked up
    return SkillOutcome::Done("released");
  }
  return SkillOutcome::Running();
}

DropWatch ReleaseSkill::drop_watch() const {
  DropWatch w;
  w.active = phase_ != Phase::kOpen;  // opening lets go on purpose
  return w;
}

}  // namespace tactus::control
