#pragma once
/// @file
/// The skills that move the arms by joints: home and move (point to point), and acquire (approach,
/// close under the slip controller, lift; seed 5.3, C.8). Legal from idle or a hold, resumable
/// after one. Control thread, real-time safe (docs/architecture.md).

#include "tactus/control/skill.h"

namespace tactus::control {

/// home (the config's zero offsets) and move (joint targets of the mask).
class MoveSkill : public Skill {
 public:
  Admission admission() const override { return Admission::kArms; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext&) override { return SkillOutcome::Done("motion complete"); }
  bool Resume(SkillContext& ctx) override { return ctx.RequestMove(target_, kind_); }
  bool resumable() const override { return true; }

 protected:
  /// The command's joint target (home, move, acquire's approach) checked
  /// against the joint limits and requested; the hand no longer holds.
  RejectCode StartJointMove(const Command& c, SkillContext& ctx);

 private:
  CommandKind kind_ = CommandKind::kNone;
  BenchJoints target_{};
};

/// acquire: the approach to the acquisition pose, then (with a slip
/// controller) each finger of the hand closes by its Δ until every |Δ| is
/// below the tolerance, measuring the object's compliance on the way, and the
/// hand lifts the object. The grasp it leaves is every later skill's home.
class AcquireSkill : public MoveSkill {
 public:
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  SkillActivity activity() const override;

 private:
  enum class Phase : std::uint8_t { kNone, kApproach, kClose, kLift };
  // The acquire's closing: one sample per opposite pair for the compliance
  // fit, and the compliance input updated from it once it is valid.
  void MeasureCompliance(SkillContext& ctx);
  Phase phase_ = Phase::kNone;
};

}  // namespace tactus::control
