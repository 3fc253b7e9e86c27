#include "tactus/kinematics/zero_offset_calibration.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "tactus/core/error.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::kinematics {
namespace {

constexpr int kOffsets = 6 * kNumFingers;
constexpr int kCentre = kOffsets;        // c: 3 parameters
constexpr int kDistance = kOffsets + 3;  // ρ: 1 parameter
constexpr int kParameters = kOffsets + 4;
using ParamVector = Eigen::Matrix<double, kParameters, 1>;
using ParamMatrix = Eigen::Matrix<double, kParameters, kParameters>;

// F_P and ∂F_P/∂q (3×6) for one arm: the point velocity of F is v + ω × F
// for each spatial-Jacobian column [v; ω] (station frame), rotated to P.
void FingerCentreAndJacobian(const BenchKinematics& bench, int arm, const JointVector& q,
                             Vector3* F_P, Eigen::Matrix<double, 3, 6>* dF_dq) {
  Pose X_Sf;
  Jacobian6 Js, Jb;
  Kinematics(bench.model, q, &X_Sf, &Js, &Jb);
  const Vector3 F_S = (X_Sf * bench.X_fF(arm)).translation();
  const Pose& X_PS = bench.X_PS[static_cast<std::size_t>(arm)];
  *F_P = X_PS * F_S;
  for (int i = 0; i < 6; ++i)
    dF_dq->col(i) =
        X_PS.linear() * (Js.col(i).head<3>() + Js.col(i).tail<3>().cross(F_S));
}

}  // namespace

void ApplyJointZeroOffsets(ArmDrive* drive, const JointVector& delta_rad) {
  // counts = s·k·m + z and θ = C m: reading δ further at the joints is reading
  // C⁻¹δ further at the motors, i.e. a zero s·k·(C⁻¹δ) counts lower.
  const Vector6 dm = drive->coupling.MotorFromJoint() * delta_rad;
  auto& enc = drive->encoders;
  for (std::size_t j = 0; j < 6; ++j)
    enc.zero_counts[j] -= enc.sign[j] * enc.counts_per_rad[j] * dm[static_cast<int>(j)];
}

std::array<double, kNumFingers> GraspShapeErrors(const std::array<Vector3, kNumFingers>& p,
                                                 const std::array<Vector3, kNumFingers>& e) {
  Vector3 mean = Vector3::Zero();
  for (const Vector3& x : p) mean += x / kNumFingers;
  Matrix6 AtA = Matrix6::Zero();
  Vector6 Atb = Vector6::Zero();
  std::array<Eigen::Matrix<double, 3, 6>, kNumFingers> A;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector3 r = p[i] - mean;
    Matrix3 hat;  // w × r = −[r]× w
    hat << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
    A[i] << Matrix3::Identity(), hat;
    AtA += A[i].transpose() * A[i];
    Atb += A[i].transpose() * e[i];
  }
  const Vector6 tw = AtA.completeOrthogonalDecomposition().solve(Atb);
  std::array<double, kNumFingers> out{};
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = (e[i] - A[i] * tw).norm();
  return out;
}

Vector3 FingerCentreInPalm(const BenchKinematics& bench, int arm, const JointVector& q) {
  return bench.X_PS[static_cast<std::size_t>(arm)] *
         ForwardKinematics(bench.model, q, bench.X_fF(arm)).translation();
}

ZeroOffsetEstimate EstimateZeroOffsets(const BenchKinematics& bench,
                                       const std::vector<SphereTouch>& touches,
                                       const ZeroOffsetPrior& prior, int max_iterations) {
  if (touches.empty()) throw InvalidArgument("zero-offset calibration: no touches");
  if (!(prior.offset_sigma_rad > 0.0))
    throw InvalidArgument("zero-offset calibration: offset_sigma_rad must be positive, got " +
                          std::to_string(prior.offset_sigma_rad));
  if (!(prior.touch_sigma_m > 0.0))
    throw InvalidArgument("zero-offset calibration: touch_sigma_m must be positive, got " +
                          std::to_string(prior.touch_sigma_m));
  for (const SphereTouch& t : touches)
    if (t.arm < 0 || t.arm >= kNumFingers)
      throw InvalidArgument("zero-offset calibration: arm index " + std::to_string(t.arm) +
                            " outside 0.." + std::to_string(kNumFingers - 1));

  // The prior: information (1/σ²) per parameter; held parameters get a huge
  // weight, which keeps them at their nominal values without changing the
  // size of the system.
  const bool free_centre = prior.centre_sigma_m > 0.0;
  const bool free_distance = prior.distance_sigma_m > 0.0;
  ParamVector x0 = ParamVector::Zero(), info = ParamVector::Zero();
  x0.segment<3>(kCentre) = prior.centre_P;
  x0[kDistance] = prior.distance_m;
  info.head<kOffsets>().setConstant(1.0 / (prior.offset_sigma_rad * prior.offset_sigma_rad));
  info.segment<3>(kCentre).setConstant(
      free_centre ? 1.0 / (prior.centre_sigma_m * prior.centre_sigma_m) : 1e16);
  info[kDistance] = free_distance ? 1.0 / (prior.distance_sigma_m * prior.distance_sigma_m) : 1e16;
  const double w = 1.0 / (prior.touch_sigma_m * prior.touch_sigma_m);

  const auto n = static_cast<int>(touches.size());
  std::vector<double> r(static_cast<std::size_t>(n));
  std::vector<Eigen::Matrix<double, 1, kParameters>> J(static_cast<std::size_t>(n));
  // Residuals and their gradients at x.
  const auto linearise = [&](const ParamVector& x) {
    double cost = 0.0;
    for (int k = 0; k < n; ++k) {
      const SphereTouch& t = touches[static_cast<std::size_t>(k)];
      const JointVector delta = x.segment<6>(6 * t.arm);
      Vector3 F;
      Eigen::Matrix<double, 3, 6> dF;
      FingerCentreAndJacobian(bench, t.arm, t.q_rad + delta, &F, &dF);
      const Vector3 d = F - x.segment<3>(kCentre);
      const double dist = d.norm();
      const Vector3 u = d / dist;
      auto& row = J[static_cast<std::size_t>(k)];
      row.setZero();
      row.segment<6>(6 * t.arm) = u.transpose() * dF;
      row.segment<3>(kCentre) = -u.transpose();
      row[kDistance] = -1.0;
      r[static_cast<std::size_t>(k)] = dist - x[kDistance];
      cost += w * r[static_cast<std::size_t>(k)] * r[static_cast<std::size_t>(k)];
    }
    const ParamVector dx = x - x0;
    return cost + dx.dot(info.cwiseProduct(dx));
  };
  const auto rms = [&] {
    double s = 0.0;
    for (double v : r) s += v * v;
    return std::sqrt(s / n);
  };

  ZeroOffsetEstimate est;
  ParamVector x = x0;
  double cost = linearise(x);
  est.rms_residual_before_m = rms();
  ParamMatrix H;
  for (int it = 0; it < max_iterations; ++it) {
    H = info.asDiagonal();
    ParamVector g = info.cwiseProduct(x - x0);
    for (int k = 0; k < n; ++k) {
      const auto& row = J[static_cast<std::size_t>(k)];
      H.noalias() += w * row.transpose() * row;
      g.noalias() += w * row.transpose() * r[static_cast<std::size_t>(k)];
    }
    const ParamVector step = -H.ldlt().solve(g);
    // Gauss–Newton with step halving: the problem is nearly linear for
    // offsets of a degree, so the full step is taken almost always.
    double scale = 1.0;
    ParamVector trial = x + step;
    double trial_cost = linearise(trial);
    while (trial_cost > cost && scale > 1e-3) {
      scale *= 0.5;
      trial = x + scale * step;
      trial_cost = linearise(trial);
    }
    est.iterations = it + 1;
    if (trial_cost > cost) {  // no decrease along the step: x is the minimum
      linearise(x);
      est.converged = true;
      break;
    }
    x = trial;
    cost = trial_cost;
    if ((scale * step).head<kOffsets>().cwiseAbs().maxCoeff() < 1e-9) {
      est.converged = true;
      break;
    }
  }
  // The posterior covariance at the estimate.
  H = info.asDiagonal();
  for (int k = 0; k < n; ++k) {
    const auto& row = J[static_cast<std::size_t>(k)];
    H.noalias() += w * row.transpose() * row;
  }
  const ParamMatrix cov = H.ldlt().solve(ParamMatrix::Identity());
  for (int a = 0; a < kNumFingers; ++a)
    for (int j = 0; j < 6; ++j) {
      est.offsets_rad[static_cast<std::size_t>(a)][j] = x[6 * a + j];
      est.sigma_rad[static_cast<std::size_t>(a)][j] = std::sqrt(cov(6 * a + j, 6 * a + j));
    }
  est.centre_P = x.segment<3>(kCentre);
  est.distance_m = x[kDistance];
  est.residuals_m = r;
  est.rms_residual_m = rms();
  return est;
}

}  // namespace tactus::kinematics
