#pragma once
/// @file
/// calibrate: joint zero-offset calibration by touching the ball on its stand (seed 3.7). Control
/// thread, real-time safe; the estimate is the planner thread's. The routine: docs/calibration.md,
/// "The routine".

#include "tactus/control/hand_motion.h"
#include "tactus/control/skill.h"

namespace tactus::control {

/// The fingers of the mask touch the ball on its stand at each touch pose — transit, start,
/// guarded steps along x (coarse, one back at the first feel, then fine) until the pads feel it —
/// recording the encoders' joints there; then the planner thread estimates the offsets
/// (CalibrateConfig). Legal with nothing held; not resumable.
class CalibrateSkill : public Skill {
 public:
  Admission admission() const override { return Admission::kFreeHand; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  const char* StartText(const Command&) const override {
    return "calibrate: touching the ball on its stand";
  }
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  SkillActivity activity() const override;
  SkillOutcome OnReply(const PlanReply& reply, SkillContext& ctx) override;
  SkillOutcome Poll(SkillContext& ctx) override;
  void Interrupt() override { phase_ = Phase::kNone; }
  bool wants_encoder_joints() const override { return phase_ != Phase::kNone; }

  /// The touches recorded by the latest `calibrate`; none is written while
  /// the skill waits for the estimate (kSolve).
  int touch_count() const { return touch_count_; }
  const CalibrationTouch& touch(int i) const { return touches_[static_cast<std::size_t>(i)]; }

 private:
  enum class Phase : std::uint8_t {
    kNone,
    kTransit,  // to a touch's transit point
    kStart,    // to its start
    kProbe,    // a guarded step
    kSettle,   // waiting before the pads are read
    kBack,     // back to the transit point
    kHome,     // in front of the ball after the last touch
    kSolve     // waiting for the estimate
  };
  enum class ProbeStage : std::uint8_t { kCoarse, kFine, kFelt, kSkipped };
  // The mask's fingers to the transit point (back > 0) or the start of touch
  // pose `pose` in `*target`.
  HandStatus Pose(int pose, double back_m, BenchJoints* target, const SkillContext& ctx) const;
  SkillOutcome Move(const BenchJoints& target, Phase next, SkillContext& ctx);
  // One guarded step of each finger still probing, after the settle.
  SkillOutcome Probe(SkillContext& ctx);
  // Finger f's step after the settle along its x axis [m] (0: none).
  double ProbeStep(std::size_t f, SkillContext& ctx);
  SkillOutcome Back(SkillContext& ctx);
  SkillOutcome Solve(SkillContext& ctx);

  Phase phase_ = Phase::kNone;
  int pose_ = 0;
  std::uint8_t mask_ = 0;
  std::array<ProbeStage, kFingers> stage_{};
  std::array<double, kFingers> travel_m_{};
  double settle_until_s_ = 0.0;
  std::array<CalibrationTouch, kFingers * kMaxCalibrationTouches> touches_{};
  int touch_count_ = 0;
};

}  // namespace tactus::control
