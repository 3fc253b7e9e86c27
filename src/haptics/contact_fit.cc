#include "tactus/haptics/contact_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "tactus/haptics/contact.h"

namespace tactus::haptics {
namespace {

// Each pad's disc by three equal-area rings of eight points (radii at the
// rings' area midpoints), every point carrying 1/24 of the pad's area.
constexpr int kRings = 3;
constexpr int kPointsPerRing = 8;
constexpr int kSamples = kRings * kPointsPerRing;
constexpr int kMaxIterations = 12;
// The contact must lie within this angle of the tip (the pads span ±16° along
// v on the 1.375 in tip): farther out the fit extrapolates.
constexpr double kMaxContactAngleRad = 35.0 * std::numbers::pi / 180.0;
// A squeeze-law fit whose RMS misfit exceeds this fraction of the largest pad
// force is not believed (a wrong local minimum, or a tip off its law).
constexpr double kMaxLawMisfit = 0.02;

// Unit direction on the tip sphere at arc offsets (a_u, a_v) from the tip:
// the chart point (a_u / r, a_v / r) of contact.h on the unit sphere.
Vector3 Direction(double a_u, double a_v, double r) {
  return SpherePoint_F(Eigen::Vector2d(a_u, a_v) / r, 1.0);
}

bool BeyondThePads(const Vector3& n_F) {
  return std::acos(std::clamp(n_F.x(), -1.0, 1.0)) > kMaxContactAngleRad;
}

using Samples = std::array<std::array<Vector3, kSamples>, kPadsPerFingertip>;

Samples PadSamples(const FingertipSensorConfig& sensor, double r) {
  Samples d{};
  for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
    const PadConfig& pad = sensor.pads[k];
    for (int i = 0; i < kRings; ++i) {
      const double rho = sensor.pad_radius_m * std::sqrt((i + 0.5) / kRings);
      for (int j = 0; j < kPointsPerRing; ++j) {
        // Rings staggered by half a step so no two line up radially.
        const double beta = 2.0 * std::numbers::pi * (j + 0.5 * i) / kPointsPerRing;
        d[k][static_cast<std::size_t>(i * kPointsPerRing + j)] =
            Direction(pad.u_m + rho * std::cos(beta), pad.v_m + rho * std::sin(beta), r);
      }
    }
  }
  return d;
}

// The modelled load of pad k for x = (A, b), in units of the sample weight.
double Modelled(const std::array<Vector3, kSamples>& d, const Eigen::Vector4d& x) {
  double f = 0.0;
  for (const Vector3& ds : d) f += std::max(0.0, x[0] + x.tail<3>().dot(ds));
  return f;
}

// Which pads count, and the force an unloaded live pad may still carry.
struct PadUse {
  std::array<bool, kPadsPerFingertip> live{}, loaded{};
  std::array<double, kPadsPerFingertip> below{};
  int live_pads = 0, loaded_pads = 0;

  // Measured less modelled for live pad k: a loaded pad's force, and for an
  // unloaded one only what the model puts above its threshold.
  double Residual(const FingertipReading& reading, std::size_t k, double modelled) const {
    return loaded[k] ? reading.force_n[k] - modelled : std::min(0.0, below[k] - modelled);
  }
};

PadUse Use(const FingertipSensorConfig& sensor, const FingertipReading& reading) {
  PadUse u;
  for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
    const PadState s = reading.state[k];
    u.live[k] = s == PadState::kLoaded || s == PadState::kUnloaded;  // saturated: a bound only
    u.loaded[k] = s == PadState::kLoaded;
    u.below[k] = sensor.calibration.NewtonsFromVolts(sensor.pads[k].threshold_v);
    u.live_pads += u.live[k] ? 1 : 0;
    u.loaded_pads += u.loaded[k] ? 1 : 0;
  }
  return u;
}

// The fit with the tip's squeeze law fixing the scale: unknowns the chart
// angles (u, v) of n and the depth h; F_N = F_ref (h / h_ref)^(3/2) spread
// as the pressure c (h − r_f (1 − n·d)) with c = F_N / (π r_f h²) (the
// plane's paraboloid cap carries π r_f h² c). Levenberg–Marquardt on the
// pads' residuals, numeric Jacobian.
FlatContactFit LawFit(const FingertipSensorConfig& sensor, const FingertipReading& reading,
                      double r, const Samples& d, const PadUse& use) {
  FlatContactFit fit;
  const double h_ref = sensor.squeeze_at_reference_m;
  const double f_ref = sensor.squeeze_reference_force_n;
  const double w = std::numbers::pi * sensor.pad_radius_m * sensor.pad_radius_m / kSamples;
  using P = Eigen::Vector3d;  // (u, v, h)
  using R = Eigen::Matrix<double, kPadsPerFingertip, 1>;
  const auto residuals = [&](const P& p) {
    const double h = std::max(p[2], 1e-6);
    const Vector3 n = Direction(p[0] * r, p[1] * r, r);
    const double c = f_ref * std::pow(h / h_ref, 1.5) / (std::numbers::pi * r * h * h);
    R e = R::Zero();
    for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
      if (!use.live[k]) continue;
      double m = 0.0;
      for (const Vector3& ds : d[k]) m += std::max(0.0, h - r * (1.0 - n.dot(ds)));
      e[static_cast<Eigen::Index>(k)] = use.Residual(reading, k, m * (c * w));
    }
    return e;
  };
  const auto solve = [&](P p, int* iterations) {
    R e = residuals(p);
    double cost = e.squaredNorm();
    double lambda = 1e-3;
    const P step(1e-6, 1e-6, 1e-8);
    for (int it = 1; it <= 40; ++it) {
      *iterations += 1;
      Eigen::Matrix<double, kPadsPerFingertip, 3> J;
      for (int i = 0; i < 3; ++i) {
        P a = p, b = p;
        a[i] += step[i];
        b[i] -= step[i];
        J.col(i) = (residuals(a) - residuals(b)) / (2.0 * step[i]);
      }
      const Eigen::Matrix3d H = J.transpose() * J;
      const Eigen::Vector3d g = J.transpose() * e;
      bool improved = false, converged = false;
      for (int tries = 0; tries < 10 && !improved; ++tries) {
        Eigen::Matrix3d A = H;
        A.diagonal() *= 1.0 + lambda;
        const P q = p - A.ldlt().solve(g);
        const R eq = residuals(q);
        if (eq.squaredNorm() < cost) {
          converged = cost - eq.squaredNorm() < 1e-14 * (1.0 + cost);
          p = q;
          e = eq;
          cost = eq.squaredNorm();
          lambda = std::max(lambda * 0.3, 1e-9);
          improved = true;
        } else {
          lambda *= 10.0;
        }
      }
      if (!improved || converged) break;
    }
    return std::pair<P, double>(p, cost);
  };
  double total = 0.0;
  for (std::size_t k = 0; k < kPadsPerFingertip; ++k) total += reading.force_n[k];
  const double h0 = h_ref * std::pow(std::max(total, 1e-3) / f_ref, 2.0 / 3.0);
  // Start where the centroid points, and twice as far (it falls about half
  // short); keep the better. Two columns alone have a second, wrong minimum
  // beyond the loaded ones.
  const Eigen::Vector2d c = reading.centroid_m / r;
  auto [p, cost] = solve(P(c.x(), c.y(), h0), &fit.iterations);
  const auto [p2, cost2] = solve(P(2.0 * c.x(), 2.0 * c.y(), h0), &fit.iterations);
  if (cost2 < cost) {
    p = p2;
    cost = cost2;
  }
  fit.n_F = Direction(p[0] * r, p[1] * r, r);
  fit.depth_m = p[2];
  fit.pads_used = use.live_pads;
  fit.by_squeeze_law = true;
  fit.rms_residual_n = std::sqrt(cost / use.live_pads);
  if (!(p[2] > 0.0) || !fit.n_F.allFinite()) {
    fit.why = "the squeeze-law fit found no contact on the tip";
    return fit;
  }
  if (fit.rms_residual_n > kMaxLawMisfit * reading.max_force_n) {
    fit.why = "the squeeze law does not explain the pads' loads";
    return fit;
  }
  fit.ok = true;
  return fit;
}

FlatContactFit LinearFit(const FingertipReading& reading, double tip_radius_m, const Samples& d,
                         const PadUse& use) {
  FlatContactFit fit;
  const auto& live = use.live;
  const auto& loaded = use.loaded;
  const auto& below = use.below;

  // The pad force per unit of modelled load is absorbed into (A, b): fit
  // F_k = Σ_s max(0, A + b·d_s) directly in newtons.
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  bool have_x = false;
  std::array<std::array<bool, kSamples>, kPadsPerFingertip> active{};
  for (std::size_t k = 0; k < kPadsPerFingertip; ++k) active[k].fill(loaded[k]);
  for (int it = 1; it <= kMaxIterations; ++it) {
    fit.iterations = it;
    Eigen::Matrix<double, kPadsPerFingertip, 4> M = Eigen::Matrix<double, 6, 4>::Zero();
    Eigen::Matrix<double, kPadsPerFingertip, 1> F = Eigen::Matrix<double, 6, 1>::Zero();
    int rows = 0;
    for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
      if (!live[k]) continue;
      double target = reading.force_n[k];
      if (!loaded[k]) {
        // Below its threshold a pad reads nothing, but may carry up to the
        // threshold's force: it constrains only a model that loads it more.
        if (!have_x || Modelled(d[k], x) <= below[k]) continue;
        target = below[k];
      }
      int n = 0;
      Vector3 sum = Vector3::Zero();
      for (std::size_t s = 0; s < d[k].size(); ++s)
        if (active[k][s]) {
          ++n;
          sum += d[k][s];
        }
      if (n == 0) continue;
      M(static_cast<Eigen::Index>(k), 0) = n;
      M.row(static_cast<Eigen::Index>(k)).tail<3>() = sum.transpose();
      F[static_cast<Eigen::Index>(k)] = target;
      ++rows;
    }
    fit.pads_used = rows;
    if (rows < 4) {
      fit.why = "fewer than four pads in contact";
      return fit;
    }
    const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 4>> qr(M);
    if (qr.rank() < 4) {
      fit.why = "the loaded pads cannot tell the contact's place from its squeeze";
      return fit;
    }
    x = qr.solve(F);
    have_x = true;
    bool changed = false;
    for (std::size_t k = 0; k < kPadsPerFingertip; ++k)
      for (std::size_t s = 0; s < d[k].size(); ++s) {
        const bool a = live[k] && x[0] + x.tail<3>().dot(d[k][s]) > 0.0;
        changed |= a != active[k][s];
        active[k][s] = a;
      }
    if (!changed) break;
  }

  const Vector3 b = x.tail<3>();
  const double nb = b.norm();
  if (!(nb > 0.0) || !std::isfinite(nb) || !(x[0] + nb > 0.0)) {
    fit.why = "the fitted pressure does not peak on the tip";
    return fit;
  }
  fit.n_F = b / nb;
  fit.depth_m = tip_radius_m * (x[0] + nb) / nb;
  if (BeyondThePads(fit.n_F)) {  // FitFlatContact then tries the squeeze law
    fit.why = "the fitted contact lies beyond the pads";
    return fit;
  }
  double sq = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < kPadsPerFingertip; ++k) {
    if (!live[k]) continue;
    const double e = use.Residual(reading, k, Modelled(d[k], x));
    sq += e * e;
    ++n;
  }
  fit.rms_residual_n = std::sqrt(sq / n);
  fit.ok = true;
  return fit;
}

}  // namespace

FlatContactFit FitFlatContact(const FingertipSensorConfig& sensor, const FingertipReading& reading,
                              double tip_radius_m) {
  FlatContactFit fit;
  if (!(tip_radius_m > 0.0) || !(sensor.pad_radius_m > 0.0)) {
    fit.why = "no tip or pad radius";
    return fit;
  }
  if (!reading.in_contact) {
    fit.why = "not in contact";
    return fit;
  }
  const PadUse use = Use(sensor, reading);
  if (use.live_pads < 4) {
    fit.why = "fewer than four live, unsaturated pads";
    return fit;
  }
  const Samples d = PadSamples(sensor, tip_radius_m);
  fit = LinearFit(reading, tip_radius_m, d, use);
  if (fit.ok || !(sensor.squeeze_at_reference_m > 0.0) || use.loaded_pads < 3) return fit;
  // Two pad columns (or fewer): the pressure's curvature, hence its scale,
  // is not seen; the tip's squeeze law gives it.
  FlatContactFit law = LawFit(sensor, reading, tip_radius_m, d, use);
  if (law.ok && BeyondThePads(law.n_F)) {
    law.ok = false;
    law.why = "the fitted contact lies beyond the pads";
  }
  return law;
}

}  // namespace tactus::haptics
