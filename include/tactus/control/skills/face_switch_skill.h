#pragma once
/// @file
/// switch-face: one finger of the hand holding the cube goes over an edge onto the next face while
/// three hold (seed 6.3.2). Control thread, real-time safe. The sequence and why:
/// docs/manipulation.md, "Face switching on the cube".

#include "tactus/control/monitors.h"
#include "tactus/control/skill.h"

namespace tactus::control {

/// One finger of the hand holding the cube goes over an edge onto the next face while three hold
/// (seed 6.3.2): the perpendicular pair presses in; then the planner's legs — place near the edge,
/// roll to it until the pads feel it, pivot, roll on the new face — with the seed's Lie-bracket
/// motions along the edge on both faces if asked (Figs. 6.16–6.17); the pair relaxes. Not
/// resumable.
class FaceSwitchSkill : public Skill {
 public:
  Admission admission() const override { return Admission::kHeldObject; }
  SkillStart Start(const Command& c, SkillContext& ctx) override;
  void Announce(SkillContext& ctx) override;
  SkillOutcome OnMotionDone(SkillContext& ctx) override;
  SkillActivity activity() const override;
  bool ObserveEdges(const std::array<bool, kFingers>& at_edge,
                    const std::array<bool, kFingers>& on_face, double now_s,
                    SkillContext& ctx) override;
  void Interrupt() override { phase_ = Phase::kNone; }
  DropWatch drop_watch() const override;

  /// Face switches completed since start-up.
  int switches() const { return switches_; }
  /// The last switch's roll was stopped by the pads feeling the edge.
  bool edge_detected() const { return edge_.detected(); }
  /// Approaches of the last switch that ended on the face and went on.
  int edge_retries() const { return retries_; }
  /// The Lie-bracket motion in flight: 1 on the first face, 2 on the new face, 0 none.
  int bracket_in_flight() const;

 private:
  enum class Phase : std::uint8_t {
    kNone,
    kSqueeze,        // the perpendicular pair presses in
    kBracketBefore,  // the Lie-bracket motion on the first face (a bracket was asked for)
    kPlace,          // back off, to the start near the edge, press in
    kToEdge,         // roll toward the edge until the pads feel it
    kPivot,          // over the edge
    kRollOn,         // roll on the new face
    kOppositePress,  // the opposite finger presses in for the bracket on the new face
    kBracketAfter,   // ... and the bracket there
    kRelax,          // the pair relaxes
  };
  // The next leg (planning::FaceSwitchLeg: 0 place, 1 to the edge, 2 pivot,
  // 3 roll on, 4 bracket on the first face, 5 bracket on the new face).
  SkillOutcome Leg(std::uint8_t leg, Phase next, SkillContext& ctx);
  // The first leg after the squeeze: the bracket on the first face if one
  // was asked for, else the placement.
  SkillOutcome StartLegs(SkillContext& ctx);
  SkillOutcome ToEdgeDone(SkillContext& ctx);
  SkillOutcome RollOnDone(SkillContext& ctx);
  // The bracket on the new face if the finger's pads feel that face; else
  // an event and the end.
  SkillOutcome BracketOnNewFace(SkillContext& ctx);
  SkillOutcome Relax(SkillContext& ctx);
  bool has_bracket() const { return bracket_P_.squaredNorm() > 0.0; }
  // With brackets, the opposite finger presses in for the one on the new face.
  bool OppositePresses(const SkillContext& ctx) const;

  Phase phase_ = Phase::kNone;
  std::size_t finger_ = 0;    // the switching finger (0-based)
  std::uint8_t to_face_ = 0;  // the face it goes to
  Vector3 bracket_P_ = Vector3::Zero();  // the brackets beside it (zero: none)
  EdgeDetector edge_;
  int retries_ = 0;  // approaches of this switch that ended short of the edge
  int switches_ = 0;
};

}  // namespace tactus::control
