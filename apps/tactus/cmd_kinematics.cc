// tactus fk | ik | jacobian | acquire-pose: the kinematics of one PUMA finger.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "tactus/core/error.h"
#include "tactus/core/se3.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/bench.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"

namespace tactus::cli {
namespace {

using json = nlohmann::json;
using namespace tactus::kinematics;

// Options shared by the kinematics commands.
struct KinOptions {
  std::string config;
  bool deg = false;     // angles in and out in degrees
  bool inches = false;  // lengths in and out in inches
  int finger = 0;       // 1..4: poses in the palm frame P of that finger's station
};

void AddCommon(CLI::App* cmd, KinOptions& o) {
  cmd->add_option("--config", o.config, "bench description (default: config/testbed.yaml)");
  cmd->add_flag("--deg", o.deg, "angles in and out in degrees (default radians)");
  cmd->add_flag("--inches", o.inches, "lengths in and out in inches (default metres)");
  cmd->add_option("--finger", o.finger, "poses in the palm frame P, for finger N's station")
      ->check(CLI::Range(1, 4));
}

BenchKinematics LoadBench(const GlobalOptions& g, const KinOptions& o) {
  return LoadBenchKinematics(o.config.empty() ? DataPath(g, "config/testbed.yaml") : o.config);
}

double AngleScale(const KinOptions& o) { return o.deg ? units::kRadiansPerDegree : 1.0; }
double LengthScale(const KinOptions& o) { return o.inches ? units::kMetresPerInch : 1.0; }

JointVector ParseJoints(const std::vector<double>& values, const KinOptions& o, const char* what) {
  if (values.size() != 6)
    throw UsageError(std::string(what) + ": expected 6 joint angles, got " +
                     std::to_string(values.size()));
  JointVector q;
  for (int i = 0; i < 6; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    if (!std::isfinite(v))
      throw UsageError(std::string(what) + ": joint " + std::to_string(i + 1) +
                       " is not a finite number");
    q[i] = v * AngleScale(o);
  }
  return q;
}

json PoseJson(const Pose& X, const KinOptions& o) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) {
      double v = X.matrix()(r, c);
      if (c == 3 && r < 3) v /= LengthScale(o);
      row.push_back(v);
    }
    rows.push_back(row);
  }
  return rows;
}

json JointsJson(const JointVector& q, const KinOptions& o) {
  json a = json::array();
  for (int i = 0; i < 6; ++i) a.push_back(q[i] / AngleScale(o));
  return a;
}

json UnitsJson(const KinOptions& o) {
  return {{"angle", o.deg ? "deg" : "rad"}, {"length", o.inches ? "in" : "m"}};
}

json FlagsJson(const IkSolution& s) {
  json f = json::array();
  for (int i = 0; i < 6; ++i)
    if ((s.limit_mask & (1u << i)) != 0u) f.push_back("joint" + std::to_string(i + 1) + "_limit");
  if ((s.flags & kIkShoulderSingular) != 0u) f.push_back("shoulder_singular");
  if ((s.flags & kIkElbowSingular) != 0u) f.push_back("elbow_singular");
  if ((s.flags & kIkWristSingular) != 0u) f.push_back("wrist_singular");
  return f;
}

void PrintMatrix(std::ostream& out, const Eigen::MatrixXd& M) {
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    out << "  " << std::fixed << std::setprecision(4);
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      const double v = std::abs(M(r, c)) < 5e-13 ? 0.0 : M(r, c);  // no "-0.0000" noise
      out << std::setw(11) << v;
    }
    out << '\n';
  }
}

std::string JointsText(const JointVector& q, const KinOptions& o) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(o.deg ? 3 : 6) << '[';
  for (int i = 0; i < 6; ++i) s << (i ? ", " : "") << q[i] / AngleScale(o);
  s << "] " << (o.deg ? "deg" : "rad");
  return s.str();
}

Pose ScaledForOutput(const Pose& X, const KinOptions& o) {
  Pose Y = X;
  Y.translation() /= LengthScale(o);
  return Y;
}

// --- fk -------------------------------------------------------------------

void RunFk(const GlobalOptions& g, const KinOptions& o, const std::vector<double>& joints) {
  const BenchKinematics bench = LoadBench(g, o);
  const JointVector q = ParseJoints(joints, o, "--joints");
  Pose X = ForwardKinematics(bench.model, q);
  const char* frame = "S";
  if (o.finger > 0) {
    X = bench.X_PS[static_cast<std::size_t>(o.finger - 1)] * X;
    frame = "P";
  }
  if (g.json) {
    std::cout << json{{"pose", PoseJson(X, o)}, {"frame", frame}, {"units", UnitsJson(o)}}.dump()
              << '\n';
    return;
  }
  std::cout << "fingertip pose X_" << frame << "f (" << (o.inches ? "in" : "m") << "):\n";
  PrintMatrix(std::cout, ScaledForOutput(X, o).matrix());
}

// --- jacobian ---------------------------------------------------------------

void RunJacobian(const GlobalOptions& g, const KinOptions& o, const std::vector<double>& joints) {
  const BenchKinematics bench = LoadBench(g, o);
  const JointVector q = ParseJoints(joints, o, "--joints");
  Pose X;
  Jacobian6 Js, Jb;
  Kinematics(bench.model, q, &X, &Js, &Jb);
  // Linear rows in the output length unit per radian.
  Js.topRows<3>() /= LengthScale(o);
  Jb.topRows<3>() /= LengthScale(o);
  auto rows = [](const Jacobian6& J) {
    json out = json::array();
    for (int r = 0; r < 6; ++r) {
      json row = json::array();
      for (int c = 0; c < 6; ++c) row.push_back(J(r, c));
      out.push_back(row);
    }
    return out;
  };
  if (g.json) {
    std::cout << json{{"spatial", rows(Js)}, {"body", rows(Jb)}, {"units", UnitsJson(o)}}.dump()
              << '\n';
    return;
  }
  std::cout << "spatial Jacobian (rows v; w, columns joints 1..6):\n";
  PrintMatrix(std::cout, Js);
  std::cout << "body Jacobian (fingertip frame):\n";
  PrintMatrix(std::cout, Jb);
}

// --- ik -------------------------------------------------------------------

struct IkArgs {
  std::vector<double> pose;
  std::vector<double> near;
  bool orthonormalize = false;
  double tolerance = 1e-6;
  bool seed_rule = false;
};

void RunIk(const GlobalOptions& g, const KinOptions& o, const IkArgs& a) {
  const BenchKinematics bench = LoadBench(g, o);
  if (a.pose.size() != 16)
    throw UsageError("--pose: expected 16 numbers (a 4x4 matrix, row-major), got " +
                     std::to_string(a.pose.size()));
  Matrix4 T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = a.pose[static_cast<std::size_t>(4 * r + c)];
  T.topRightCorner<3, 1>() *= LengthScale(o);
  const double tol = a.orthonormalize ? std::max(a.tolerance, 5e-3) : a.tolerance;
  Pose X = PoseFromMatrix(T, tol, a.orthonormalize);
  if (o.finger > 0) X = InverseSE3(bench.X_PS[static_cast<std::size_t>(o.finger - 1)]) * X;

  const IkSolutions sols = SolveIk(bench.model, X, bench.ik);
  if (sols.status == IkStatus::kUnreachable) {
    std::ostringstream msg;
    msg << "pose unreachable: the wrist centre is out of the arm's reach (fingertip at "
        << (X.translation() / LengthScale(o)).transpose() << (o.inches ? " in" : " m")
        << " in the station frame)";
    throw UsageError(msg.str());
  }
  std::optional<JointVector> nearest;
  if (!a.near.empty()) {
    const JointVector q_ref = ParseJoints(a.near, o, "--near");
    JointVector q;
    IkOptions ik = bench.ik;
    ik.theta4_if_singular = q_ref[3];
    const IkSolutions near_sols = SolveIk(bench.model, X, ik);
    if (NearestSolution(bench.model, near_sols, q_ref, bench.continuity, &q)) nearest = q;
  }
  std::optional<int> seed;
  if (a.seed_rule) seed = SeedRuleSolution(sols);

  if (g.json) {
    json solutions = json::array(), branches = json::array(), flags = json::array();
    for (int k = 0; k < sols.count; ++k) {
      const IkSolution& s = sols.solutions[static_cast<std::size_t>(k)];
      solutions.push_back(JointsJson(s.q, o));
      branches.push_back(BranchName(s.branch));
      flags.push_back(FlagsJson(s));
    }
    json out{{"solutions", solutions},
             {"branches", branches},
             {"flags", flags},
             {"nearest", nearest ? JointsJson(*nearest, o) : json(nullptr)},
             {"units", UnitsJson(o)}};
    if (a.seed_rule)
      out["seed_rule"] = seed ? json(BranchName(sols.solutions[*seed].branch)) : json(nullptr);
    std::cout << out.dump() << '\n';
    return;
  }
  std::cout << sols.count << " solutions:\n";
  for (int k = 0; k < sols.count; ++k) {
    const IkSolution& s = sols.solutions[static_cast<std::size_t>(k)];
    std::cout << "  " << std::left << std::setw(18) << BranchName(s.branch) << JointsText(s.q, o)
              << "  " << FlagsJson(s).dump() << '\n';
  }
  if (!a.near.empty())
    std::cout << "nearest: "
              << (nearest ? JointsText(*nearest, o)
                          : std::string("none within the continuity limit"))
              << '\n';
  if (a.seed_rule)
    std::cout << "seed rule: " << (seed ? BranchName(sols.solutions[*seed].branch) : "none")
              << '\n';
}

// --- acquire-pose -------------------------------------------------------------

void RunAcquire(const GlobalOptions& g, KinOptions o, const std::string& object) {
  const BenchKinematics bench = LoadBench(g, o);
  const FingertipTarget& target = bench.Acquisition(object);
  json arms = json::array();
  if (!g.json) {
    std::cout << "Acquisition pose for the " << object << " (seed C.8): fingertip at "
              << (target.X_Sf.translation() / units::kMetresPerInch).transpose()
              << " in, R = I, in each station frame.\n"
              << "Branch: the continuous one from the zero configuration (nearest solution).\n\n";
  }
  for (int i = 0; i < kNumFingers; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const IkSolutions sols = SolveIk(bench.model, target.X_Sf, bench.ik);
    JointVector q;
    const auto idx = NearestSolution(bench.model, sols, JointVector::Zero(), {}, &q);
    if (!idx)
      throw tactus::Error("arm " + std::to_string(i + 1) + ": no solution within joint limits");
    const IkSolution& s = sols.solutions[static_cast<std::size_t>(*idx)];
    const Pose X_Sf = ForwardKinematics(bench.model, q);
    const Pose X_Pf = bench.X_PS[k] * X_Sf;
    const Vector6 counts = bench.drive[k].CountsFromJoints(q);
    const auto seed = SeedRuleSolution(sols);
    const PoseDistance err = Distance(target.X_Sf, X_Sf);
    if (g.json) {
      json c = json::array();
      for (int j = 0; j < 6; ++j) c.push_back(std::llround(counts[j]));
      arms.push_back(
          {{"arm", i + 1},
           {"joints", JointsJson(q, o)},
           {"branch", BranchName(s.branch)},
           {"flags", FlagsJson(s)},
           {"seed_rule_branch",
            seed ? json(BranchName(sols.solutions[*seed].branch)) : json(nullptr)},
           {"motor_counts", c},
           {"X_Pf", PoseJson(X_Pf, o)},
           {"residual", {{"position_m", err.position_m}, {"rotation_rad", err.rotation_rad}}}});
      continue;
    }
    o.deg = true;
    std::cout << "arm " << i + 1 << "  " << BranchName(s.branch) << "  joints " << JointsText(q, o)
              << "  " << FlagsJson(s).dump() << '\n'
              << "       motor counts [";
    for (int j = 0; j < 6; ++j) std::cout << (j ? ", " : "") << std::llround(counts[j]);
    std::cout << "]  seed rule picks " << (seed ? BranchName(sols.solutions[*seed].branch) : "none")
              << "\n       fingertip in the palm frame X_Pf (in):\n";
    Pose Y = X_Pf;
    Y.translation() /= units::kMetresPerInch;
    PrintMatrix(std::cout, Y.matrix().topRows<3>());
  }
  if (g.json)
    std::cout << json{{"object", object}, {"arms", arms}, {"units", UnitsJson(o)}}.dump() << '\n';
}

}  // namespace

void RegisterKinematicsCommands(CLI::App& app, GlobalOptions& g) {
  auto fk_opts = std::make_shared<KinOptions>();
  auto fk_joints = std::make_shared<std::vector<double>>();
  CLI::App* fk = app.add_subcommand("fk", "forward kinematics: fingertip pose for joint angles");
  fk->add_option("--joints", *fk_joints, "six joint angles, comma-separated")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  AddCommon(fk, *fk_opts);
  fk->callback([&g, fk_opts, fk_joints] { RunFk(g, *fk_opts, *fk_joints); });

  auto jac_opts = std::make_shared<KinOptions>();
  auto jac_joints = std::make_shared<std::vector<double>>();
  CLI::App* jac = app.add_subcommand("jacobian", "spatial and body Jacobians at joint angles");
  jac->add_option("--joints", *jac_joints, "six joint angles, comma-separated")
      ->required()
      ->delimiter(',');
  AddCommon(jac, *jac_opts);
  jac->callback([&g, jac_opts, jac_joints] { RunJacobian(g, *jac_opts, *jac_joints); });

  auto ik_opts = std::make_shared<KinOptions>();
  auto ik_args = std::make_shared<IkArgs>();
  CLI::App* ik =
      app.add_subcommand("ik", "inverse kinematics: all joint solutions for a fingertip pose");
  ik->add_option("--pose", ik_args->pose,
                 "4x4 fingertip pose, 16 numbers row-major, comma-separated")
      ->required()
      ->delimiter(',');
  ik->add_option("--near", ik_args->near, "current joint angles: also report the nearest solution")
      ->delimiter(',');
  ik->add_flag("--orthonormalize", ik_args->orthonormalize,
               "accept a rounded rotation (tolerance 5e-3) and project it onto SO(3)");
  ik->add_option("--tolerance", ik_args->tolerance, "rigidity tolerance of --pose (default 1e-6)")
      ->check(CLI::PositiveNumber);
  ik->add_flag("--seed-rule", ik_args->seed_rule, "also report the seed's branch rule (5.11, C.5)");
  AddCommon(ik, *ik_opts);
  ik->callback([&g, ik_opts, ik_args] { RunIk(g, *ik_opts, *ik_args); });

  auto acq_opts = std::make_shared<KinOptions>();
  auto object = std::make_shared<std::string>("ball");
  CLI::App* acq = app.add_subcommand(
      "acquire-pose",
      "solve the seed's acquisition pose (C.8) for each arm and show it in the palm frame");
  acq->add_option("--object", *object,
                  "an acquisition of config/testbed.yaml: ball, cube, cube_edge "
                  "(the cube turned 45 deg)");
  AddCommon(acq, *acq_opts);
  acq->callback([&g, acq_opts, object] { RunAcquire(g, *acq_opts, *object); });
}

}  // namespace tactus::cli
