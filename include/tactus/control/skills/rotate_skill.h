#pragma once
/// @file
/// rotate: the held object turned in fixed-point steps, each finger regrasping or rolling back to
/// its home contact between them (seed 5.12, 5.13). Control thread, real-time safe. Why and the
/// numbers: docs/manipulation.md.

#include "tactus/control/skill.h"

namespace tactus::control {

/// The held object turned in fixed-point steps of at most the command's max step (seed 5.13,
/// Figs. 5.27–5.29), each finger of the hand reconfigured back to its home contact between steps —
/// by a regrasp (back off, return, close under the slip controller) or by rolling (the planner's
/// Lie-bracket reconfiguration, seed 5.12) — as ManipulateConfig says. Not resumable.
class RotateSkill : public Skill {
 public:
  /// Reconfigurations since start-up: fingers rolled home, fingers regrasped,
  /// rolling plans the planner refused that a regrasp then replaced, and
  /// regrasps left out (the home pose would meet the turned object obliquely).
  struct Counts {
    int rolled = 0;
    int regrasped = 0;
    int rolls_refused = 0;
    int regrasps_skipped = 0;
  };

  Admission admission() const override { return Admission::kHeldObject; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  SkillActivity activity() const override;
  SkillOutcome OnReply(const PlanReply& reply, SkillContext& ctx) override;
  void Interrupt() override { phase_ = Phase::kNone; }
  DropWatch drop_watch() const override;

  /// Of the current (or last) command: the completed steps as planned [rad],
  /// their count, and the fingers reconfigured.
  double rotated_rad() const { return rotated_rad_; }
  int steps() const { return steps_; }
  int regrasps() const { return regrasps_; }
  const Counts& counts() const { return counts_; }

 private:
  enum class Phase : std::uint8_t {
    kNone,
    kStep,          // a fixed-point step
    kSlipCheck,     // every finger closes after the step (slip_check_after_step)
    kSecure,        // holders that lost the object close before a finger lets go
    kRetract,       // regrasp: back off
    kReturn,        // ... to the home contact, backed off
    kRegraspClose,  // ... and close under the slip controller
    kRelax,         // the perpendicular pair relaxes
    kRoll,          // rolling reconfiguration of the group
  };
  SkillOutcome RequestStep(SkillContext& ctx);
  SkillOutcome StepDone(SkillContext& ctx);
  SkillOutcome SlipCheck(SkillContext& ctx);
  SkillOutcome ReconfigureHand(SkillContext& ctx);
  SkillOutcome ReconfigureFrom(std::size_t from, SkillContext& ctx);
  SkillOutcome StartReconfiguring(std::size_t f, SkillContext& ctx);
  // Holders that lost the object close first; true when that gave `*out`.
  bool Secure(SkillContext& ctx, SkillOutcome* out);
  SkillOutcome ReconfigureFinger(SkillContext& ctx);
  SkillOutcome BackOff(SkillContext& ctx);
  SkillOutcome Roll(SkillContext& ctx);
  SkillOutcome RollDone(SkillContext& ctx);
  SkillOutcome Returned(SkillContext& ctx);
  SkillOutcome Close(SkillContext& ctx);
  SkillOutcome Reconfigured(SkillContext& ctx);
  SkillOutcome Move(const BenchJoints& target, Phase next, SkillContext& ctx);
  // The fingers that move with f: f, or its group (ManipulateConfig::RollGroup)
  // less those reconfigured since the step.
  std::uint32_t MovingGroup(std::size_t f, const SkillContext& ctx) const;
  // The hand's fingers other than the moving ones that do not feel the object.
  std::uint32_t UnfeltHolders(const SkillContext& ctx) const;
  std::uint32_t Reconfiguring() const { return rolled_ ? roll_mask_ : 1u << finger_; }
  // The angle between the approach of finger f's home pose and the nearest
  // face normal of the object as turned since the acquire (regrasp_at).
  double HomeObliquity(std::size_t f, const SkillContext& ctx) const;

  Phase phase_ = Phase::kNone;
  RotateArgs rotate_;           // the command being carried out
  double remaining_rad_ = 0.0;  // of the command, after the completed steps
  double step_rad_ = 0.0;       // the step in flight
  double rotated_rad_ = 0.0;
  int steps_ = 0;
  int regrasps_ = 0;
  Counts counts_;
  bool roll_refused_ = false;   // the planner refused the rolling plan in flight
  bool rolled_ = false;         // the finger in reconfiguration rolls (not regrasps)
  std::uint32_t roll_mask_ = 0;     // the fingers rolling together (finger_ among them)
  std::uint32_t reconfigured_ = 0;  // the hand's fingers reconfigured since the last step
  std::size_t finger_ = 0;          // the finger in reconfiguration
  std::array<double, kFingers> roll_start_distance_m_{};  // |F − c| when the roll began
};

}  // namespace tactus::control
