#pragma once
/// @file
/// Fingertip force pads from a contact: ODE's normal force [N] split among the six pads by an
/// elastic-foundation patch model, then volts and ADC codes. Allocation-free, real-time safe. The
/// model, its numbers and why: docs/sim.md, "Pads".

#include <array>
#include <cstdint>

#include "tactus/core/types.h"
#include "tactus/sim/sim_model.h"

namespace tactus::sim {

/// The object's surface as a signed distance (negative inside).
struct ObjectGeometry {
  ObjectShape shape = ObjectShape::kSphere;
  Pose X_PO = Pose::Identity();              ///< object pose in the palm frame
  double radius_m = 0.0;                     ///< sphere
  Vector3 half_extents_m = Vector3::Zero();  ///< box

  /// Signed distance of palm-frame point p from the surface [m].
  double SignedDistance(const Vector3& p_P) const;
};

using PadForces = std::array<double, kPadsPerFinger>;

/// Precomputed pad and cap sample directions in the fingertip-sphere frame
/// (centre F, axes of f). Build once per model.
class PadPatch {
 public:
  static constexpr int kSamplesPerPad = 7;
  static constexpr int kCapRings = 5;
  static constexpr int kCapPointsPerRing = 12;

  PadPatch() = default;
  PadPatch(const PadModel& pads, double tip_radius_m);

  /// Splits normal force `normal_force_n` [N] among the pads.
  /// @param X_PF   fingertip-sphere centre pose (axes of f) in the palm frame
  /// @param p_contact_P  ODE's contact point, palm frame
  /// @param patch_depth_m  depth at which the patch is evaluated: the ball
  ///   is moved along the contact normal until its deepest interference is
  ///   this (≤ 0: ODE's geometric overlap as it is). The bench passes a
  ///   Hertz-scaled depth, δ = δ_ref (F/F_ref)^(2/3), because ODE's normal
  ///   law is linear (F ∝ δ), with which any patch normalised to F would keep
  ///   its centre pressure constant as the squeeze grows.
  /// Pads get zero when nothing interferes (e.g. a contact off the pads).
  PadForces Split(const Pose& X_PF, const ObjectGeometry& object, const Vector3& p_contact_P,
                  double normal_force_n, double patch_depth_m = 0.0) const;

  /// Unit direction of pad k's centre in the sphere frame.
  const Vector3& pad_centre_F(int k) const { return pad_points_F_[static_cast<std::size_t>(k)][0]; }
  double tip_radius_m() const { return r_f_; }

 private:
  double r_f_ = 0.0;
  double pad_area_m2_ = 0.0;
  std::array<std::array<Vector3, kSamplesPerPad>, kPadsPerFinger> pad_points_F_{};
};

/// FlexiForce-like sensor curve: V = min(s F^p, V_sat) for F ≥ 0 [V].
double PadVolts(const PadModel& pads, double force_n);

/// 16-bit ADC over ±range: returns the code (clamped to the int16 range).
std::int16_t AdcCode(const PadModel& pads, double volts);
/// Volts of an ADC code.
double AdcVolts(const PadModel& pads, std::int16_t code);

/// The bench's pads as a profile has them (docs/sim.md, "Pad truth
/// profiles"): each pad's reading before noise and the ADC, with cross-talk
/// from its neighbours, hysteresis (it lags the recent peak on the way down),
/// creep (it rises under a steady load), its own gain and offset (drawn once
/// from the seed, on a stream of their own), or dead (its offset) or
/// saturated. The nominal profile is `PadVolts` as it is. Volts() keeps
/// per-pad state: call it once per pad per sample. Real-time safe.
class PadTruth {
 public:
  PadTruth() = default;
  PadTruth(const PadTruthModel& truth, const PadModel& pads, double sample_time_s,
           std::uint64_t seed);
  /// Pad k of finger a, from the true loads of that finger's pads [V].
  double Volts(int a, int k, const PadForces& forces);
  double gain(int a, int k) const { return gain_[Index(a)][Index(k)]; }
  double offset_v(int a, int k) const { return offset_[Index(a)][Index(k)]; }
  /// Pad k's neighbours as a bit mask (bit j: pad j; centres within 1.05 × the closest spacing).
  unsigned neighbours(int k) const { return neighbours_[Index(k)]; }

 private:
  static std::size_t Index(int i) { return static_cast<std::size_t>(i); }
  using PerPad = std::array<std::array<double, kPadsPerFinger>, kNumArms>;
  PadTruthModel truth_;
  PadModel pads_;
  double dt_ = 1e-3;
  bool on_ = false;
  PerPad gain_{}, offset_{}, peak_{}, loaded_s_{};
  std::array<std::array<bool, kPadsPerFinger>, kNumArms> dead_{}, saturated_{};
  std::array<unsigned, kPadsPerFinger> neighbours_{};
  double peak_decay_ = 1.0;
};

/// Seeded Gaussian noise with a portable, specified algorithm (64-bit
/// xoshiro256** and Box–Muller), so that runs are bit-identical across
/// standard libraries.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed = 0);
  /// Standard normal sample.
  double Gaussian();
  std::uint64_t NextU64();

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tactus::sim
