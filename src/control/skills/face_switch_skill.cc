#include "tactus/control/skills/face_switch_skill.h"

#include "tactus/control/hand_motion.h"

namespace tactus::control {

SkillStart FaceSwitchSkill::Start(const Command& c, SkillContext& ctx) {
  std::size_t f = 0;
  while (f < kFingers && ((c.finger_mask >> f) & 1u) == 0) ++f;
  if (f >= kFingers || !ctx.grasp.in_hand(f)) return SkillStart::Refuse(RejectCode::kOutOfRange);
  if (ctx.grasp.hand_size() < 4)  // three must hold while one moves
    return SkillStart::Refuse(RejectCode::kUnsupported);
  finger_ = f;
  to_face_ = c.to_face;
  bracket_P_ = c.displacement_m;
  edge_.ClearDetection();
  retries_ = 0;
  const std::uint32_t pair = PerpendicularPair(ctx, f);
  if (ctx.manipulate.regrasp_squeeze_m > 0.0 && pair != 0) {
    BenchJoints target = ctx.obs.joints;
    const HandStatus s =
        OffsetFingertips(ctx.acquire, pair, Vector3::Zero(), ctx.manipulate.regrasp_squeeze_m,
                         &target, "face switch: the squeeze pose is unreachable");
    if (!s.ok()) return SkillStart::Accept(s.AsFault());
    if (!ctx.RequestMove(target)) return SkillStart::Refuse(RejectCode::kBusy);
    phase_ = Phase::kSqueeze;
  } else if (!StartLegs(ctx).running()) {
    return SkillStart::Refuse(RejectCode::kBusy);
  }
  return SkillStart::Accept();
}

void FaceSwitchSkill::Announce(SkillContext& ctx) {
  ctx.Event("face switch: finger %zu to face %u", finger_ + 1, static_cast<unsigned>(to_face_));
}

SkillOutcome FaceSwitchSkill::Leg(std::uint8_t leg, Phase next, SkillContext& ctx) {
  const auto queue_full = SkillOutcome::Fault(kFaultPlan, kManipulationQueueFull);
  if (!ctx.obs.have_records) return queue_full;
  PlanRequest r = ctx.NewRequest(CommandKind::kSwitchFace);
  r.fingers = ctx.grasp.hand_mask;
  r.face_leg = leg;
  r.face_finger = static_cast<std::uint8_t>(finger_);
  r.to_face = to_face_;
  r.displacement_m = bracket_P_;
  r.face_retry = static_cast<std::uint8_t>(retries_);
  if (leg >= 4) r.roll_mask = static_cast<std::uint8_t>(1u << finger_);  // it rolls
  if (!ctx.Submit(r)) return queue_full;
  phase_ = next;
  return SkillOutcome::Running();
}

SkillOutcome FaceSwitchSkill::StartLegs(SkillContext& ctx) {
  return has_bracket() ? Leg(4, Phase::kBracketBefore, ctx) : Leg(0, Phase::kPlace, ctx);
}

SkillActivity FaceSwitchSkill::activity() const {
  switch (phase_) {
    case Phase::kSqueeze: return {"squeeze"};
    case Phase::kBracketBefore: return {"bracket before"};
    case Phase::kPlace: return {"place"};
    case Phase::kToEdge: return {"roll to edge"};
    case Phase::kPivot: return {"pivot"};
    case Phase::kRollOn: return {"roll on"};
    case Phase::kOppositePress: return {"opposite press"};
    case Phase::kBracketAfter: return {"bracket after"};
    case Phase::kRelax: return {"relax"};
    case Phase::kNone: break;
  }
  return {};
}

SkillOutcome FaceSwitchSkill::OnMotionDone(SkillContext& ctx) {
  const unsigned finger = static_cast<unsigned>(finger_ + 1);
  switch (phase_) {
    case Phase::kSqueeze:
      return StartLegs(ctx);
    case Phase::kBracketBefore:
      ctx.Event("face switch finger %u: bracket on the first face done, placing", finger);
      return Leg(0, Phase::kPlace, ctx);
    case Phase::kPlace:
      edge_.Reset();
      ctx.Event("face switch finger %u: placed near the edge, going to it", finger);
      return Leg(1, Phase::kToEdge, ctx);
    case Phase::kToEdge:
      return ToEdgeDone(ctx);
    case Phase::kPivot:
      ctx.Event("face switch finger %u: over the edge, rolling on face %u", finger,
                static_cast<unsigned>(to_face_));
      return Leg(3, Phase::kRollOn, ctx);
    case Phase::kRollOn:
      return RollOnDone(ctx);
    case Phase::kOppositePress:
      return BracketOnNewFace(ctx);
    case Phase::kBracketAfter:
      return Relax(ctx);
    case Phase::kRelax:
      return SkillOutcome::Done("face switch complete");
    case Phase::kNone:
      break;
  }
  return SkillOutcome::Running();
}

SkillOutcome FaceSwitchSkill::ToEdgeDone(SkillContext& ctx) {
  const int allowed = ctx.manipulate.edge_approach_retries;
  if (!edge_.detected() && ctx.obs.contacts[finger_] && retries_ < allowed) {
    // Still on the face and no edge: it lies higher than planned.
    ++retries_;
    ctx.Event("face switch finger %zu: the approach ended on the face, no edge felt: "
              "going on (%d of %d)", finger_ + 1, retries_, allowed);
    return Leg(1, Phase::kToEdge, ctx);
  }
  if (!edge_.detected())
    return SkillOutcome::Fault(kFaultEdge,
                               "face switch: the approach ended and the pads never felt the edge");
  return Leg(2, Phase::kPivot, ctx);
}

SkillOutcome FaceSwitchSkill::RollOnDone(SkillContext& ctx) {
  ++switches_;
  if (!has_bracket()) return Relax(ctx);
  // On the new face, near the edge, the finger's press and its rolling
  // friction turn the cube about the perpendicular pair's axis; only the
  // opposite finger's friction holds that. It presses in as the pair did,
  // for the bracket (docs/manipulation.md).
  if (!OppositePresses(ctx)) return BracketOnNewFace(ctx);
  BenchJoints target = ctx.obs.joints;
  const HandStatus s = OffsetFingertips(ctx.acquire, OppositeInHand(ctx, finger_),
                                        Vector3::Zero(), ctx.manipulate.regrasp_squeeze_m,
                                        &target, "face switch: the opposite's press is unreachable");
  if (!s.ok()) return s.AsFault();
  return MoveThen(ctx, target, &phase_, Phase::kOppositePress);
}

SkillOutcome FaceSwitchSkill::BracketOnNewFace(SkillContext& ctx) {
  if (ctx.obs.contacts[finger_]) return Leg(5, Phase::kBracketAfter, ctx);
  ctx.Event("face switch finger %zu: its pads do not feel face %u: no bracket there", finger_ + 1,
            static_cast<unsigned>(to_face_));
  return Relax(ctx);
}

SkillOutcome FaceSwitchSkill::Relax(SkillContext& ctx) {
  // The end of a face switch: the pair (and the opposite, if it pressed) relax.
  const double squeeze_m = ctx.manipulate.regrasp_squeeze_m;
  const std::uint32_t pair = PerpendicularPair(ctx, finger_) |
                             (OppositePresses(ctx) ? OppositeInHand(ctx, finger_) : 0u);
  if (!(squeeze_m > 0.0 && pair != 0)) return SkillOutcome::Done("face switch complete");
  BenchJoints relaxed = ctx.obs.joints;
  const HandStatus s = OffsetFingertips(ctx.acquire, pair, Vector3::Zero(), -squeeze_m, &relaxed,
                                        "face switch: the relaxed pose is unreachable");
  if (!s.ok()) return s.AsFault();
  return MoveThen(ctx, relaxed, &phase_, Phase::kRelax);
}

bool FaceSwitchSkill::OppositePresses(const SkillContext& ctx) const {
  return has_bracket() && ctx.manipulate.regrasp_squeeze_m > 0.0 &&
         OppositeInHand(ctx, finger_) != 0;
}

bool FaceSwitchSkill::ObserveEdges(const std::array<bool, kFingers>& at_edge,
                                   const std::array<bool, kFingers>& on_face, double now_s,
                                   SkillContext& ctx) {
  if (phase_ != Phase::kToEdge) return false;
  if (!edge_.Observe(at_edge[finger_], on_face[finger_], ctx.manipulate.edge_confirm_s, now_s))
    return false;
  ctx.events.Note(now_s, ctx.state,
                  "face switch finger %zu: the pads feel the edge (top row unloaded): stop, pivot",
                  finger_ + 1);
  return true;
}

DropWatch FaceSwitchSkill::drop_watch() const {
  DropWatch w;
  switch (phase_) {
    case Phase::kPlace:
    case Phase::kToEdge:
    case Phase::kPivot:
    case Phase::kRollOn:
    case Phase::kBracketBefore:
    case Phase::kBracketAfter:
      w.moving = 1u << finger_;  // the switching finger is on the move
      break;
    default:
      break;
  }
  return w;
}

int FaceSwitchSkill::bracket_in_flight() const {
  return phase_ == Phase::kBracketBefore ? 1 : phase_ == Phase::kBracketAfter ? 2 : 0;
}

}  // namespace tactus::control
