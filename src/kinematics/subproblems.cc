#include "tactus/kinematics/subproblems.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tactus::kinematics::pk {

double WrapPi(double a) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  // For π < |a| ≤ 4π, a ∓ 2π is exact (Sterbenz) and is the remainder.
  if (a > kPi && a <= 3.0 * kPi) {
    a -= kTwoPi;
  } else if (a < -kPi && a >= -3.0 * kPi) {
    a += kTwoPi;
  } else if (!(std::abs(a) <= kPi)) {
    a = std::remainder(a, kTwoPi);
  }
  return a <= -kPi ? a + kTwoPi : a;
}

Sp1Result Subproblem1(const Vector3& w, const Vector3& r, const Vector3& p, const Vector3& q,
                      double tol) {
  const Vector3 u = p - r;
  const Vector3 v = q - r;
  const Vector3 u_perp = u - w * w.dot(u);
  const Vector3 v_perp = v - w * w.dot(v);
  Sp1Result out;
  const double t2 = tol * tol;
  if (u_perp.squaredNorm() <= t2 * (1.0 + u.squaredNorm()) ||
      v_perp.squaredNorm() <= t2 * (1.0 + v.squaredNorm())) {
    out.degenerate = true;
    return out;
  }
  const double y = w.dot(u_perp.cross(v_perp));
  const double x = u_perp.dot(v_perp);
  const double n = std::sqrt(x * x + y * y);
  out.theta = std::atan2(y, x);
  out.cos_theta = x / n;
  out.sin_theta = y / n;
  return out;
}

Sp2Result Subproblem2Points(const Vector3& w1, const Vector3& w2, const Vector3& r,
                            const Vector3& p, const Vector3& q, double tol) {
  const Vector3 u = p - r;
  const Vector3 v = q - r;
  const double w12 = w1.dot(w2);
  const double den = w12 * w12 - 1.0;  // −|ω1 × ω2|², nonzero for non-parallel axes
  const double alpha = (w12 * w2.dot(u) - w1.dot(v)) / den;
  const double beta = (w12 * w1.dot(v) - w2.dot(u)) / den;
  const Vector3 w1xw2 = w1.cross(w2);
  double gamma2 = (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * w12) /
                  w1xw2.squaredNorm();
  Sp2Result out;
  const double scale = 1.0 + u.squaredNorm();
  if (gamma2 < -tol * scale) return out;  // the two circles do not meet
  gamma2 = std::max(gamma2, 0.0);
  const double gamma = std::sqrt(gamma2);
  const bool tangent = gamma2 <= tol * scale;
  out.count = tangent ? 1 : 2;
  for (int k = 0; k < 2; ++k) {
    const double g = (k == 0) ? gamma : -gamma;
    out.c[static_cast<std::size_t>(k)] = r + alpha * w1 + beta * w2 + g * w1xw2;
  }
  return out;
}

void Subproblem2Angles(const Vector3& w1, const Vector3& w2, const Vector3& r, const Vector3& p,
                       const Vector3& q, int k, Sp2Result* sol, double theta1_if_degenerate,
                       double tol) {
  const auto i = static_cast<std::size_t>(k);
  const Vector3& c = sol->c[i];
  const Sp1Result s2 = Subproblem1(w2, r, p, c, tol);
  const Sp1Result s1 = Subproblem1(w1, r, c, q, tol);
  if (s1.degenerate) {
    sol->theta[i][0] = theta1_if_degenerate;
    sol->cos_theta[i][0] = std::cos(theta1_if_degenerate);
    sol->sin_theta[i][0] = std::sin(theta1_if_degenerate);
  } else {
    sol->theta[i][0] = s1.theta;
    sol->cos_theta[i][0] = s1.cos_theta;
    sol->sin_theta[i][0] = s1.sin_theta;
  }
  sol->theta[i][1] = s2.theta;
  sol->cos_theta[i][1] = s2.cos_theta;
  sol->sin_theta[i][1] = s2.sin_theta;
  sol->degenerate1[i] = s1.degenerate;
}

Sp2Result Subproblem2(const Vector3& w1, const Vector3& w2, const Vector3& r, const Vector3& p,
                      const Vector3& q, double theta1_if_degenerate, double tol) {
  Sp2Result out = Subproblem2Points(w1, w2, r, p, q, tol);
  if (out.count == 0) return out;
  for (int k = 0; k < 2; ++k)
    Subproblem2Angles(w1, w2, r, p, q, k, &out, theta1_if_degenerate, tol);
  return out;
}

Sp3Result Subproblem3(const Vector3& w, const Vector3& r, const Vector3& p, const Vector3& q,
                      double delta, double tol) {
  const Vector3 u = p - r;
  const Vector3 v = q - r;
  const Vector3 u_perp = u - w * w.dot(u);
  const Vector3 v_perp = v - w * w.dot(v);
  const double axial = w.dot(p - q);
  const double delta_perp2 = delta * delta - axial * axial;
  Sp3Result out;
  const double nu = u_perp.norm();
  const double nv = v_perp.norm();
  if (nu <= tol || nv <= tol) return out;  // distance independent of θ: not this subproblem
  const double y0 = w.dot(u_perp.cross(v_perp));
  const double x0 = u_perp.dot(v_perp);
  const double n0 = std::sqrt(x0 * x0 + y0 * y0);
  const double theta0 = std::atan2(y0, x0);
  const double c0 = x0 / n0, s0 = y0 / n0;
  double cos_phi = (nu * nu + nv * nv - delta_perp2) / (2.0 * nu * nv);
  if (std::abs(cos_phi) > 1.0 + tol) return out;
  cos_phi = std::clamp(cos_phi, -1.0, 1.0);
  const double phi = std::acos(cos_phi);
  const double sin_phi = std::sqrt(std::max(0.0, 1.0 - cos_phi * cos_phi));
  out.count = (1.0 - std::abs(cos_phi) <= tol) ? 1 : 2;
  out.theta = {WrapPi(theta0 + phi), WrapPi(theta0 - phi)};
  out.cos_theta = {c0 * cos_phi - s0 * sin_phi, c0 * cos_phi + s0 * sin_phi};
  out.sin_theta = {s0 * cos_phi + c0 * sin_phi, s0 * cos_phi - c0 * sin_phi};
  return out;
}

}  // namespace tactus::kinematics::pk
