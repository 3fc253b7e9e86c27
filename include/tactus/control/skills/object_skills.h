#pragma once
/// @file
/// The held object's plain motions: translate (one fixed-point motion keeping every contact; seed
/// 5.13) and release (lower by the lift, open the hand). Legal while an object is held; not
/// resumable. Control thread, real-time safe (docs/architecture.md).

#include "tactus/control/skill.h"

namespace tactus::control {

/// translate: the planner's fixed-point translation of the held object;
/// where the fingers end is the home grasp of the moved object.
class TranslateSkill : public Skill {
 public:
  Admission admission() const override { return Admission::kHeldObject; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  DropWatch drop_watch() const override;

 private:
  Vector3 translation_P_ = Vector3::Zero();  // the translation under way [m]
  FingerModelCode finger_model_ = FingerModelCode::kCf;
};

/// release: the hand lowers the object by the acquire's lift, then every
/// finger opens along its fingertip x axis; the object rests where it was
/// picked up.
class ReleaseSkill : public Skill {
 public:
  Admission admission() const override { return Admission::kHeldObject; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  SkillActivity activity() const override;
  void Interrupt() override { phase_ = Phase::kNone; }
  DropWatch drop_watch() const override;

 private:
  enum class Phase : std::uint8_t { kNone, kLower, kOpen };
  Phase phase_ = Phase::kNone;
};

}  // namespace tactus::control
