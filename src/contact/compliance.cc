#include "tactus/contact/compliance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace tactus::contact {

double CapHeight(double r_o, double r_f, double p_of) { return r_o + r_f - p_of; }

double SharedSpaceFlat(double h, double r_f) {
  h = std::clamp(h, 0.0, 2.0 * r_f);
  return h * h * (3.0 * r_f - h) / (4.0 * r_f * r_f * r_f);
}

double SharedSpaceSphere(double d, double r_f, double r_o) {
  if (d >= r_f + r_o) return 0.0;
  if (d <= std::abs(r_o - r_f)) return r_f <= r_o ? 1.0 : (r_o * r_o * r_o) / (r_f * r_f * r_f);
  const double g = r_f + r_o - d;
  const double lens = std::numbers::pi * g * g *
                      (d * d + 2.0 * d * (r_f + r_o) - 3.0 * (r_f - r_o) * (r_f - r_o)) /
                      (12.0 * d);
  return lens / (4.0 / 3.0 * std::numbers::pi * r_f * r_f * r_f);
}

double ComplianceIndex(const double* force, const double* shared_space, std::size_t n) {
  if (n < 2) return 0.0;
  double mf = 0.0, ms = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mf += force[i];
    ms += shared_space[i];
  }
  mf /= static_cast<double>(n);
  ms /= static_cast<double>(n);
  double sff = 0.0, sfs = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sff += (force[i] - mf) * (force[i] - mf);
    sfs += (force[i] - mf) * (shared_space[i] - ms);
  }
  return sff > 0.0 ? sfs / sff : 0.0;
}

void GraspComplianceFit::Add(std::size_t p, double width_m, double volts_a, double volts_b,
                             double shared_space) {
  if (p >= kPairs) return;
  Sums& s = pairs_[p];
  const double x = volts_a + volts_b;
  s.x_min = s.n == 0 ? x : std::min(s.x_min, x);
  s.x_max = s.n == 0 ? x : std::max(s.x_max, x);
  ++s.n;
  s.sx += x;
  s.sy += width_m;
  s.sxx += x * x;
  s.sxy += x * width_m;
  s.ss += shared_space;
  s.sxs += x * shared_space;
}

bool GraspComplianceFit::valid() const {
  return std::any_of(pairs_.begin(), pairs_.end(), [](const Sums& s) { return s.counts(); });
}

int GraspComplianceFit::samples() const {
  int n = 0;
  for (const Sums& s : pairs_)
    if (s.counts()) n += s.n;
  return n;
}

namespace {
// Pooled within-pair least squares: Σ_p S_xy / Σ_p S_xx, each about its own means.
template <typename Y>
double PooledSlope(const std::array<GraspComplianceFit::Sums, GraspComplianceFit::kPairs>& pairs,
                   Y y_terms) {
  double sxx = 0.0, sxy = 0.0;
  for (const auto& s : pairs) {
    if (!s.counts()) continue;
    const double n = s.n;
    const auto [sy, sxy_raw] = y_terms(s);
    sxx += s.sxx - s.sx * s.sx / n;
    sxy += sxy_raw - s.sx * sy / n;
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}
}  // namespace

double GraspComplianceFit::compliance_m_per_v() const {
  // width = w₀ − c (V_a + V_b)
  return -PooledSlope(pairs_, [](const Sums& s) { return std::pair(s.sy, s.sxy); });
}

double GraspComplianceFit::seed_index_per_v() const {
  // Both fingers of a pair at the same shared space; per finger the voltage is half the sum.
  return 2.0 * PooledSlope(pairs_, [](const Sums& s) { return std::pair(s.ss, s.sxs); });
}

}  // namespace tactus::contact
