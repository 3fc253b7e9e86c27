#include "tactus/sim/pads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tactus::sim {
namespace {

// Unit direction on the fingertip sphere at arc offsets (a_u, a_v) from the
// fingertip point (+x of F): latitude a_u / r towards z, longitude a_v / r
// towards y (seed 5.4: u = asin(z/r), v = atan2(y, x)).
Vector3 Direction(double a_u, double a_v, double r) {
  const double phi = a_u / r;
  const double lambda = a_v / r;
  return Vector3(std::cos(phi) * std::cos(lambda), std::cos(phi) * std::sin(lambda), std::sin(phi));
}

}  // namespace

double ObjectGeometry::SignedDistance(const Vector3& p_P) const {
  const Vector3 p_O = X_PO.linear().transpose() * (p_P - X_PO.translation());
  if (shape == ObjectShape::kSphere) return p_O.norm() - radius_m;
  const Vector3 q = p_O.cwiseAbs() - half_extents_m;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

PadPatch::PadPatch(const PadModel& pads, double tip_radius_m) : r_f_(tip_radius_m) {
  pad_area_m2_ = std::numbers::pi * pads.pad_radius_m * pads.pad_radius_m;
  // Seven-point disc rule: the centre and six points at 0.6 ρ, equal weights.
  const double ring = 0.6 * pads.pad_radius_m;
  for (std::size_t k = 0; k < kPadsPerFinger; ++k) {
    pad_points_F_[k][0] = Direction(pads.du_m[k], pads.dv_m[k], r_f_);
    for (std::size_t s = 1; s < kSamplesPerPad; ++s) {
      const double beta = 2.0 * std::numbers::pi * static_cast<double>(s - 1) / 6.0;
      pad_points_F_[k][s] = Direction(pads.du_m[k] + ring * std::cos(beta),
                                      pads.dv_m[k] + ring * std::sin(beta), r_f_);
    }
  }
}

PadForces PadPatch::Split(const Pose& X_PF, const ObjectGeometry& object,
                          const Vector3& p_contact_P, double normal_force_n,
                          double patch_depth_m) const {
  PadForces out{};
  if (!(normal_force_n > 0.0)) return out;
  Vector3 c = X_PF.translation();
  Vector3 n = p_contact_P - c;
  if (n.norm() < 1e-9 * r_f_) n = object.X_PO.translation() - c;
  if (n.norm() < 1e-12) return out;
  n.normalize();
  const auto interference = [&](const Vector3& d_P) {
    return std::max(0.0, -object.SignedDistance(c + r_f_ * d_P));
  };
  double depth = interference(n);
  if (!(depth > 0.0)) return out;
  if (patch_depth_m > 0.0) {
    // Shift along n to the requested depth (one Newton-free step: the
    // surface is locally flat at this scale), then re-measure.
    c += (patch_depth_m - depth) * n;
    depth = interference(n);
    if (!(depth > 0.0)) return out;
  }

  // Contact cap: polar grid around n out to 1.5× the footprint the same
  // depth would make against a plane (the widest of any convex object).
  const double footprint = std::sqrt(2.0 * r_f_ * depth);
  const double alpha_max = std::min(1.2, 1.5 * footprint / r_f_);
  const double d_alpha = alpha_max / kCapRings;
  Vector3 e1 = n.unitOrthogonal();
  Vector3 e2 = n.cross(e1);
  const double r2 = r_f_ * r_f_;
  double cap = std::numbers::pi * 0.25 * d_alpha * d_alpha * r2 * depth;
  for (int i = 1; i <= kCapRings; ++i) {
    const double alpha = d_alpha * i;
    const double cell =
        r2 * std::sin(alpha) * d_alpha * (2.0 * std::numbers::pi / kCapPointsPerRing);
    for (int j = 0; j < kCapPointsPerRing; ++j) {
      const double beta = 2.0 * std::numbers::pi * j / kCapPointsPerRing;
      const Vector3 d =
          std::cos(alpha) * n + std::sin(alpha) * (std::cos(beta) * e1 + std::sin(beta) * e2);
      cap += cell * interference(d);
    }
  }
  if (!(cap > 0.0)) return out;

  const Matrix3& R = X_PF.linear();
  const double sample_area = pad_area_m2_ / kSamplesPerPad;
  double sum = 0.0;
  for (std::size_t k = 0; k < kPadsPerFinger; ++k) {
    double w = 0.0;
    for (const Vector3& d_F : pad_points_F_[k]) w += interference(R * d_F);
    out[k] = normal_force_n * sample_area * w / cap;
    sum += out[k];
  }
  if (sum > normal_force_n)  // quadrature overshoot: the pads cannot carry more than F_N
    for (double& f : out) f *= normal_force_n / sum;
  return out;
}

double PadVolts(const PadModel& pads, double force_n) {
  if (!(force_n > 0.0)) return 0.0;
  return std::min(pads.sensitivity_v * std::pow(force_n, pads.exponent), pads.saturation_v);
}

std::int16_t AdcCode(const PadModel& pads, double volts) {
  const double full = std::ldexp(1.0, pads.adc_bits - 1);  // 2^(bits-1)
  const double lsb = pads.adc_range_v / full;
  const double code = std::clamp(std::round(volts / lsb), -full, full - 1.0);
  return static_cast<std::int16_t>(code);
}

double AdcVolts(const PadModel& pads, std::int16_t code) {
  return code * (pads.adc_range_v / std::ldexp(1.0, pads.adc_bits - 1));
}

namespace {
std::uint64_t SplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

NoiseSource::NoiseSource(std::uint64_t seed) {
  for (auto& s : s_) s = SplitMix64(seed);
}

std::uint64_t NoiseSource::NextU64() {
  // xoshiro256** (Blackman and Vigna, 2018).
  const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

double NoiseSource::Gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box–Muller on (0, 1] × [0, 1).
  const double u1 = (static_cast<double>(NextU64() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(NextU64() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(theta);
  has_spare_ = true;
  return r * std::cos(theta);
}

PadTruth::PadTruth(const PadTruthModel& truth, const PadModel& pads, double sample_time_s,
                   std::uint64_t seed)
    : truth_(truth), pads_(pads), dt_(sample_time_s), on_(!truth.nominal()) {
  for (auto& f : gain_) f.fill(1.0);
  if (!on_) return;
  NoiseSource draws(seed ^ 0x7061647472757468ULL);  // "padtruth": not the per-sample noise
  for (std::size_t a = 0; a < kNumArms; ++a)
    for (std::size_t k = 0; k < kPadsPerFinger; ++k) {
      gain_[a][k] = std::max(0.2, 1.0 + truth.gain_spread * draws.Gaussian());
      offset_[a][k] = truth.offset_spread_v * draws.Gaussian();
    }
  for (const auto& p : truth.dead_pads) dead_[Index(p.finger)][Index(p.pad)] = true;
  for (const auto& p : truth.saturated_pads) saturated_[Index(p.finger)][Index(p.pad)] = true;
  const auto dist = [&](std::size_t i, std::size_t j) {
    return std::hypot(pads.du_m[i] - pads.du_m[j], pads.dv_m[i] - pads.dv_m[j]);
  };
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kPadsPerFinger; ++i)
    for (std::size_t j = i + 1; j < kPadsPerFinger; ++j) closest = std::min(closest, dist(i, j));
  for (std::size_t i = 0; i < kPadsPerFinger; ++i)
    for (std::size_t j = 0; j < kPadsPerFinger; ++j)
      if (i != j && dist(i, j) <= 1.05 * closest) neighbours_[i] |= 1u << j;
  peak_decay_ = std::exp(-dt_ / truth.hysteresis_time_s);
}

double PadTruth::Volts(int a, int k, const PadForces& forces) {
  const std::size_t i = Index(a), p = Index(k);
  if (!on_) return PadVolts(pads_, forces[p]);
  double f = forces[p];
  for (std::size_t j = 0; j < kPadsPerFinger; ++j)
    if (neighbours_[p] & (1u << j)) f += truth_.crosstalk * forces[j];
  double& peak = peak_[i][p];
  peak = std::max(f, peak * peak_decay_);
  const double f_read = f + truth_.hysteresis * (peak - f);
  double& loaded = loaded_s_[i][p];
  loaded = f > 0.05 ? loaded + dt_ : 0.0;  // 50 mN: under it the pad is unloaded
  const double creep = 1.0 + truth_.creep_per_decade * std::log10(1.0 + loaded / truth_.creep_time_s);
  if (saturated_[i][p]) return pads_.saturation_v;
  if (dead_[i][p]) return offset_[i][p];
  return std::min(gain_[i][p] * creep * PadVolts(pads_, f_read), pads_.saturation_v) + offset_[i][p];
}

}  // namespace tactus::sim
