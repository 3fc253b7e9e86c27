#pragma once
/// @file
/// Ground-truth probes of a scenario run, fed the bench's truth (frame P, SI) after every tick via
/// `Observe`, read at the end; no ODE or daemon, so tests feed them synthetic samples. Not
/// real-time: the runner's thread. docs/scenarios.md, "Measurements".

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tactus/app/scenario.h"
#include "tactus/core/types.h"
#include "tactus/sim/sim_bench.h"

namespace tactus::planning {
class CubeGeometry;
}

namespace tactus::app {

/// The axis a run's rotation is measured about: the report's
/// (`report.rotation_axis`), else the axis the `rotate` steps share; and, when
/// there is an axis and the run rotates, the commanded rotation about it,
/// Σ angle × (step axis · axis) [rad].
struct MeasurementAxis {
  std::optional<Vector3> axis_P;  ///< unit; unset: the steps' axes differ, or none
  const char* source = nullptr;   ///< "report" | "command"; null without an axis
  std::optional<double> commanded_rad;
};
MeasurementAxis ChooseMeasurementAxis(const Scenario& sc);

/// The object's rotation about a fixed axis a: ∫ ω·a dt, unwrapped (it counts
/// whole turns), and the norm of the perpendicular part |∫ (ω − (ω·a)a) dt|,
/// from the angular velocity ω (palm frame) by the trapezoid rule over each
/// control tick.
class RotationProbe {
 public:
  /// `axis_unit_P` unit; `period_s` the tick [s]; `w0_P` ω at the start [rad/s].
  RotationProbe(const Vector3& axis_unit_P, double period_s, const Vector3& w0_P);
  /// After each tick, with ω then [rad/s].
  void Observe(const Vector3& w_P);
  double about_axis_rad() const { return about_axis_rad_; }
  double off_axis_rad() const { return off_axis_P_.norm(); }

 private:
  Vector3 axis_P_;
  double period_s_;
  Vector3 w_prev_P_;
  double about_axis_rad_ = 0.0;
  Vector3 off_axis_P_ = Vector3::Zero();
};

/// The three drop cues (docs/scenarios.md "Measurements").
struct DropCriteria {
  double below_seat_m = 0.0;     ///< centre z under this: "below-seat" [m]
  double below_lifted_m = 0.05;  ///< once held, this far under its highest held height [m]
  int min_fingers = 2;           ///< off its support with fewer fingers touching ...
  double grace_s = 0.1;          ///< ... for this long: "fingers-lost" [s]
};

/// Whether, when and why the object left the fingers, and the highest its
/// centre was while held off its support (by at least `min_fingers`).
class DropProbe {
 public:
  struct Result {
    bool dropped = false;
    double at_s = -1.0;  ///< sim time; fingers-lost: when the fingers were lost
    std::string cause;   ///< below-seat | below-lifted | fingers-lost; empty: not dropped
    std::string reason;
    std::optional<double> lifted_height_m;
  };

  explicit DropProbe(const DropCriteria& criteria) : criteria_(criteria) {}
  /// After each tick at sim time `t_s`; `releasing`: a release was sent, so the
  /// object goes down on purpose (no below-lifted). Nothing changes once
  /// dropped. Returns true on the tick it drops.
  bool Observe(double t_s, const sim::GroundTruth& truth, bool releasing);
  const Result& result() const { return result_; }

 private:
  void Drop(const char* cause, double at_s, const std::string& why);

  DropCriteria criteria_;
  double unsupported_since_s_ = -1.0;
  Result result_;
};

/// The largest true load on one pad and the largest object normal force on
/// one fingertip over the run [N].
class PeakForceProbe {
 public:
  void Observe(const sim::GroundTruth& truth);
  double max_pad_force_n() const { return max_pad_force_n_; }
  double max_finger_normal_force_n() const { return max_finger_normal_force_n_; }

 private:
  double max_pad_force_n_ = 0.0;
  double max_finger_normal_force_n_ = 0.0;
};

/// Every arm link contact of the run, per pair (docs/sim.md, "Link
/// collisions"): when it was first and last seen, on how many ticks, and the
/// deepest penetration.
class LinkContactProbe {
 public:
  using Pair = ScenarioResult::LinkContactOutcome;
  /// After each tick at sim time `t_s`.
  void Observe(double t_s, const sim::SimModel& model, const sim::GroundTruth& truth);
  const std::vector<Pair>& pairs() const { return pairs_; }
  int ticks() const { return ticks_; }  ///< ticks with any link contact

 private:
  std::vector<Pair> pairs_;
  int ticks_ = 0;
};

/// How far touching moved the object while a `calibrate` step was in flight:
/// the largest distance of its centre from where it was when the step was sent [m].
class CalibrationDisplacementProbe {
 public:
  /// A calibrate step was sent with the centre at `p_PO_P`.
  void Start(const Vector3& p_PO_P);
  /// After each tick; `in_flight`: a calibrate step is still running.
  void Observe(const Vector3& p_PO_P, bool in_flight);
  double max_displacement_m() const { return max_displacement_m_; }

 private:
  bool active_ = false;
  Vector3 start_P_ = Vector3::Zero();
  double max_displacement_m_ = 0.0;
};

/// A face switch's Lie-bracket motions (ScenarioResult::FaceSwitchOutcome::
/// Bracket): the switching finger's contact on the cube (object frame) when
/// the supervisor's bracket phase begins and when it ends, split along the
/// edge between the switch's faces (+e = n_from × n_to) and off it.
class BracketProbe {
 public:
  using Bracket = ScenarioResult::FaceSwitchOutcome::Bracket;
  explicit BracketProbe(double half_width_m) : half_width_m_(half_width_m) {}

  /// After each tick: `phase` is Supervisor::face_bracket_in_flight() (0:
  /// none, 1: the first face's, 2: the second's), `step` the switch-face
  /// step in flight (an index into `sc.steps`).
  void Observe(int phase, std::optional<std::size_t> step, const Scenario& sc,
               const sim::GroundTruth& truth);
  /// The brackets measured during step `step`, in order.
  std::vector<Bracket> Of(std::size_t step) const;

 private:
  struct InFlight {
    std::size_t step = 0;
    int finger = 0;  // 0-based
    int face = 0;
    int from_face = 0;
    Vector3 p_O = Vector3::Zero();
  };
  void Measure(const planning::CubeGeometry& cube, const Scenario& sc,
               const sim::GroundTruth& truth);
  void Begin(const planning::CubeGeometry& cube, int phase, std::size_t step, const Scenario& sc,
             const sim::GroundTruth& truth);

  double half_width_m_;
  int phase_ = 0;
  int from_face_ = 0;
  std::optional<InFlight> now_;
  std::vector<std::pair<std::size_t, Bracket>> done_;
};

/// The cube face (1..6, planning/cube.h) each fingertip touches, from the
/// ground-truth contact point (the face whose outward normal is most along
/// it in the object frame); 0 for a fingertip touching nothing.
std::array<int, 4> ContactFaces(const sim::GroundTruth& truth, double half_width_m);

/// The finger (0-based) a switch-face command moves: the lowest bit of its mask.
int SwitchingFinger(const control::Command& command);

/// One outcome per `switch-face` step, judged from the final `faces`
/// (ContactFaces): the finger ends on `to_face` and the object was not
/// dropped. `edge_felt`, `approach_retries`: the supervisor's, for the last
/// switch of the run; `brackets` gives each step's measured brackets.
std::vector<ScenarioResult::FaceSwitchOutcome> FaceSwitchOutcomes(const Scenario& sc,
                                                                  const std::array<int, 4>& faces,
                                                                  bool dropped, bool edge_felt,
                                                                  int approach_retries,
                                                                  const BracketProbe& brackets);

}  // namespace tactus::app
