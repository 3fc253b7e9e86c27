#include "tactus/control/skills/calibrate_skill.h"

namespace tactus::control {

SkillStart CalibrateSkill::Start(const Command& c, SkillContext& ctx) {
  if (ctx.calibrate.touches <= 0 || ctx.acquire.model == nullptr)
    return SkillStart::Refuse(RejectCode::kUnsupported);
  if (!ctx.obs.have_records) return SkillStart::Refuse(RejectCode::kBusy);
  mask_ = static_cast<std::uint8_t>(c.finger_mask & 0x0Fu);
  if (mask_ == 0) return SkillStart::Refuse(RejectCode::kOutOfRange);
  BenchJoints target = ctx.obs.joints;
  const HandStatus s = Pose(0, ctx.calibrate.transit_back_m, &target, ctx);
  if (!s.ok()) return SkillStart::Accept(s.AsFault());
  if (!ctx.RequestMove(target)) return SkillStart::Refuse(RejectCode::kBusy);
  pose_ = 0;
  touch_count_ = 0;
  phase_ = Phase::kTransit;
  return SkillStart::Accept();
}

HandStatus CalibrateSkill::Pose(int pose, double back_m, BenchJoints* target,
                                const SkillContext& ctx) const {
  for (std::size_t f = 0; f < kFingers; ++f)
    if ((mask_ >> f) & 1u) (*target)[f] = ctx.calibrate.start[static_cast<std::size_t>(pose)][f];
  return OffsetFingertips(ctx.acquire, mask_, Vector3::Zero(), -back_m, target,
                          "calibrate: a transit pose is unreachable");
}

SkillOutcome CalibrateSkill::Move(const BenchJoints& target, Phase next, SkillContext& ctx) {
  return MoveThen(ctx, target, &phase_, next, "calibrate: plan queue full");
}

SkillActivity CalibrateSkill::activity() const {
  switch (phase_) {
    case Phase::kTransit: return {"transit"};
    case Phase::kStart: return {"touch start"};
    case Phase::kProbe: return {"probe"};
    case Phase::kSettle: return {"settle"};
    case Phase::kBack: return {"back"};
    case Phase::kHome: return {"home"};
    case Phase::kSolve: return {"solve"};
    case Phase::kNone: break;
  }
  return {};
}

SkillOutcome CalibrateSkill::OnMotionDone(SkillContext& ctx) {
  switch (phase_) {
    case Phase::kTransit: {  // at the transit point: on to the start
      BenchJoints target = ctx.obs.joints;
      const HandStatus s = Pose(pose_, 0.0, &target, ctx);
      if (!s.ok()) return s.AsFault();
      return Move(target, Phase::kStart, ctx);
    }
    case Phase::kStart:
      for (std::size_t f = 0; f < kFingers; ++f) {
        stage_[f] = ((mask_ >> f) & 1u) ? ProbeStage::kCoarse : ProbeStage::kSkipped;
        travel_m_[f] = 0.0;
      }
      [[fallthrough]];
    case Phase::kProbe:  // a step done: let the arms settle before reading the pads
      phase_ = Phase::kSettle;
      settle_until_s_ = ctx.obs.now_s + ctx.calibrate.settle_s;
      return SkillOutcome::Running();
    case Phase::kSettle:
      return Probe(ctx);
    case Phase::kBack:
      return Back(ctx);
    case Phase::kHome:
      return Solve(ctx);
    case Phase::kSolve:
    case Phase::kNone:
      break;
  }
  return SkillOutcome::Running();
}

SkillOutcome CalibrateSkill::Poll(SkillContext& ctx) {
  if (phase_ != Phase::kSettle || ctx.obs.now_s < settle_until_s_) return SkillOutcome::Running();
  return Probe(ctx);
}

double CalibrateSkill::ProbeStep(std::size_t f, SkillContext& ctx) {
  // Felt at a coarse step → one step back and go on finely; felt at a fine
  // step → record, back off; else step on.
  const CalibrateConfig& cal = ctx.calibrate;
  const double volts = ctx.obs.max_volts[f];
  const bool felt = volts >= cal.threshold_v;
  if (stage_[f] == ProbeStage::kCoarse && felt) {
    stage_[f] = ProbeStage::kFine;
    travel_m_[f] -= cal.coarse_step_m;
    return -cal.coarse_step_m;
  }
  if (felt) {
    if (touch_count_ < static_cast<int>(touches_.size())) {
      CalibrationTouch& t = touches_[static_cast<std::size_t>(touch_count_++)];
      t.finger = static_cast<std::uint8_t>(f);
      t.pose = static_cast<std::uint8_t>(pose_);
      t.q_rad = ctx.obs.encoder_joints[f];
      t.max_volts = volts;
    }
    stage_[f] = ProbeStage::kFelt;
    return -cal.coarse_step_m;  // off the ball while the others go on
  }
  if (travel_m_[f] >= cal.max_travel_m) {
    stage_[f] = ProbeStage::kSkipped;
    ctx.Event("calibrate: finger %zu felt nothing at touch %d", f + 1, pose_ + 1);
    return 0.0;
  }
  const double step = stage_[f] == ProbeStage::kCoarse ? cal.coarse_step_m : cal.fine_step_m;
  travel_m_[f] += step;
  return step;
}

SkillOutcome CalibrateSkill::Probe(SkillContext& ctx) {
  BenchJoints target = ctx.obs.joints;
  bool probing = false;
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (stage_[f] == ProbeStage::kFelt || stage_[f] == ProbeStage::kSkipped) continue;
    const double along_x = ProbeStep(f, ctx);
    probing |= stage_[f] == ProbeStage::kCoarse || stage_[f] == ProbeStage::kFine;
    if (along_x == 0.0) continue;
    const HandStatus s = OffsetFingertips(ctx.acquire, 1u << f, Vector3::Zero(), along_x, &target,
                                          "calibrate: a probe pose is unreachable");
    if (!s.ok()) return s.AsFault();
  }
  if (probing) return Move(target, Phase::kProbe, ctx);
  const HandStatus s = Pose(pose_, ctx.calibrate.transit_back_m, &target, ctx);
  if (!s.ok()) return s.AsFault();
  ctx.Event("calibrate: touch %d of %d done (%d recorded)", pose_ + 1, ctx.calibrate.touches,
            touch_count_);
  return Move(target, Phase::kBack, ctx);
}

SkillOutcome CalibrateSkill::Back(SkillContext& ctx) {
  // At the transit point of this touch: the next, or in front of the ball.
  BenchJoints target = ctx.obs.joints;
  const bool last = pose_ + 1 >= ctx.calibrate.touches;
  if (!last) ++pose_;
  const HandStatus s =
      Pose(last ? 0 : pose_, last ? ctx.calibrate.return_back_m : ctx.calibrate.transit_back_m,
           &target, ctx);
  if (!s.ok()) return s.AsFault();
  return Move(target, last ? Phase::kHome : Phase::kTransit, ctx);
}

SkillOutcome CalibrateSkill::Solve(SkillContext& ctx) {
  if (touch_count_ == 0) return SkillOutcome::Done("calibration failed: no touch was felt");
  if (!ctx.RequestMove(ctx.obs.joints, CommandKind::kCalibrate))
    return SkillOutcome::Fault(kFaultPlan, "calibrate: plan queue full");
  phase_ = Phase::kSolve;
  ctx.Event("calibrate: %d touches recorded, estimating the zero offsets", touch_count_);
  return SkillOutcome::Running();
}

SkillOutcome CalibrateSkill::OnReply(const PlanReply& reply, SkillContext& ctx) {
  if (phase_ != Phase::kSolve) return Skill::OnReply(reply, ctx);  // a motion
  return SkillOutcome::Done(reply.zero_offsets != nullptr
                                ? "calibrated: zero offsets estimated and applied"
                                : "calibration failed: the estimate was refused");
}

}  // namespace tactus::control
