#include "tactus/planning/steering.h"

#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include <Eigen/Dense>

#include "tactus/core/error.h"

namespace tactus::planning {
namespace {

std::string VectorText(const StateVector& x) {
  std::ostringstream s;
  s << '(';
  for (Eigen::Index i = 0; i < x.size(); ++i) s << (i ? ", " : "") << x[i];
  s << ')';
  return s.str();
}

void CheckState(const DriftlessSystem& system, const StateVector& x, const char* what) {
  if (x.size() != system.state_dim())
    throw InvalidArgument(std::string(what) + " has " + std::to_string(x.size()) +
                          " coordinates; system " + system.name() + " has " +
                          std::to_string(system.state_dim()));
  if (!x.allFinite())
    throw InvalidArgument(std::string(what) + " " + VectorText(x) + " is not finite");
  if (!system.InDomain(x))
    throw InvalidArgument(std::string(what) + " " + VectorText(x) +
                          " is outside the chart of system " + system.name());
}

Eigen::MatrixXd Columns(const Eigen::MatrixXd& all, const std::vector<int>& which) {
  Eigen::MatrixXd out(all.rows(), static_cast<Eigen::Index>(which.size()));
  for (std::size_t j = 0; j < which.size(); ++j)
    out.col(static_cast<Eigen::Index>(j)) = all.col(which[j]);
  return out;
}

// Fictitious inputs of the kept elements, embedded in the full basis.
Eigen::VectorXd FictitiousInputs(const Eigen::MatrixXd& basis_at_x, const Elimination& elim,
                                 const StateVector& xdot) {
  const Eigen::MatrixXd b = Columns(basis_at_x, elim.kept);
  const Eigen::VectorXd v_kept = b.completeOrthogonalDecomposition().solve(Eigen::VectorXd(xdot));
  Eigen::VectorXd v = Eigen::VectorXd::Zero(basis_at_x.cols());
  for (std::size_t j = 0; j < elim.kept.size(); ++j)
    v[elim.kept[j]] = v_kept[static_cast<Eigen::Index>(j)];
  return v;
}

// A P. Hall basis depends only on (m, k); building one (shared Lie words)
// costs about as much as evaluating it, and a pass may try several lengths.
const PhilipHallBasis& CachedBasis(int m, int k) {
  thread_local std::map<std::pair<int, int>, std::unique_ptr<PhilipHallBasis>> cache;
  std::unique_ptr<PhilipHallBasis>& slot = cache[{m, k}];
  if (!slot) slot = std::make_unique<PhilipHallBasis>(m, k);
  return *slot;
}

// The algebra depends only on (m, k); building it (expansions, least squares,
// structure constants) costs more than a pass, so each planner thread keeps
// the few it has used.
const FreeNilpotentAlgebra& CachedAlgebra(const PhilipHallBasis& basis) {
  thread_local std::map<std::pair<int, int>, std::unique_ptr<FreeNilpotentAlgebra>> cache;
  std::unique_ptr<FreeNilpotentAlgebra>& slot = cache[{basis.num_generators(), basis.max_length()}];
  if (!slot) slot = std::make_unique<FreeNilpotentAlgebra>(basis);
  return *slot;
}

}  // namespace

Eigen::MatrixXd EvaluateBasis(const DriftlessSystem& system, const PhilipHallBasis& basis,
                              const StateVector& x) {
  Eigen::MatrixXd b(system.state_dim(), basis.size());
  for (int j = 0; j < basis.size(); ++j) b.col(j) = system.Evaluate(basis.word(j), x);
  return b;
}

int NumericalRank(const Eigen::MatrixXd& columns, double tol) {
  if (columns.cols() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(columns);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double threshold = tol * std::max(1.0, sv.size() > 0 ? sv[0] : 0.0);
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > threshold) ++rank;
  return rank;
}

namespace {

// EliminateDependent; `rank` is NumericalRank(basis_at_x0, tol) when the
// caller has computed it, < 0 when not.
Elimination Eliminate(const Eigen::MatrixXd& basis_at_x0, double tol, int rank) {
  Elimination e;
  // Every element is kept when all columns together have full column rank:
  // deleting columns raises no singular value above σ_max and lowers none
  // below σ_min (interlacing), so each greedy trial passes too. One SVD
  // instead of one per element.
  if (basis_at_x0.cols() <= basis_at_x0.rows() &&
      (rank >= 0 ? rank : NumericalRank(basis_at_x0, tol)) == basis_at_x0.cols()) {
    for (Eigen::Index j = 0; j < basis_at_x0.cols(); ++j) e.kept.push_back(static_cast<int>(j));
    e.rank = static_cast<int>(e.kept.size());
    e.fold = Eigen::MatrixXd(e.rank, 0);
    return e;
  }
  for (Eigen::Index j = 0; j < basis_at_x0.cols(); ++j) {
    std::vector<int> trial = e.kept;
    trial.push_back(static_cast<int>(j));
    if (NumericalRank(Columns(basis_at_x0, trial), tol) > static_cast<int>(e.kept.size()))
      e.kept = trial;
    else
      e.eliminated.push_back(static_cast<int>(j));
  }
  e.rank = static_cast<int>(e.kept.size());
  const Eigen::MatrixXd kept = Columns(basis_at_x0, e.kept);
  e.fold = kept.completeOrthogonalDecomposition().solve(Columns(basis_at_x0, e.eliminated));
  return e;
}

}  // namespace

Elimination EliminateDependent(const Eigen::MatrixXd& basis_at_x0, double tol) {
  return Eliminate(basis_at_x0, tol, -1);
}

double StateNorm::operator()(const StateVector& dx) const {
  if (weights.empty()) return dx.norm();
  if (static_cast<Eigen::Index>(weights.size()) != dx.size())
    throw InvalidArgument("StateNorm: " + std::to_string(weights.size()) +
                          " weights for a state of " + std::to_string(dx.size()) + " coordinates");
  double sum = 0.0;
  for (Eigen::Index i = 0; i < dx.size(); ++i) {
    const double w = weights[static_cast<std::size_t>(i)];
    sum += w * w * dx[i] * dx[i];
  }
  return std::sqrt(sum);
}

void AppendMerged(std::vector<Segment>& segments, const Segment& s) {
  if (s.duration_s == 0.0 || s.value == 0.0) return;
  if (!segments.empty() && segments.back().input == s.input) {
    // Same input: signed durations add (flows of ±g commute with each other).
    Segment& last = segments.back();
    const double net = last.value * last.duration_s + s.value * s.duration_s;
    if (net == 0.0) {
      segments.pop_back();
    } else {
      last.value = net > 0.0 ? 1.0 : -1.0;
      last.duration_s = std::abs(net);
    }
    return;
  }
  segments.push_back(s);
}

namespace {

void AppendSequence(const LieWord& word, double epsilon, bool negative, std::vector<Segment>& out) {
  if (word.IsGenerator()) {
    out.push_back({word.generator(), negative ? -1.0 : 1.0, epsilon});
    return;
  }
  const LieWord& a = negative ? word.right() : word.left();
  const LieWord& b = negative ? word.left() : word.right();
  std::vector<Segment> sa, sb;
  AppendSequence(a, epsilon, false, sa);
  AppendSequence(b, epsilon, false, sb);
  out.insert(out.end(), sa.begin(), sa.end());
  out.insert(out.end(), sb.begin(), sb.end());
  for (auto it = sa.rbegin(); it != sa.rend(); ++it)
    out.push_back({it->input, -it->value, it->duration_s});
  for (auto it = sb.rbegin(); it != sb.rend(); ++it)
    out.push_back({it->input, -it->value, it->duration_s});
}

}  // namespace

std::vector<Segment> BracketSequence(const LieWord& word, double epsilon, bool negative) {
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw InvalidArgument("BracketSequence: elementary flow time " + std::to_string(epsilon) +
                          " must be finite and >= 0");
  std::vector<Segment> raw;
  AppendSequence(word, epsilon, negative, raw);
  return raw;
}

Plan PlanPass(const DriftlessSystem& system, const StateVector& x0, const StateVector& xf,
              const SteeringOptions& options) {
  CheckState(system, x0, "start state");
  CheckState(system, xf, "goal state");
  const int n = system.state_dim();
  const int m = system.num_inputs();
  if (options.max_length < 0 || options.max_length > kMaxBracketLength)
    throw InvalidArgument("steering: max_length " + std::to_string(options.max_length) +
                          " outside [0, " + std::to_string(kMaxBracketLength) + "]");
  if (options.h_steps < 1)
    throw InvalidArgument("steering: h_steps " + std::to_string(options.h_steps) + " < 1");

  Plan plan;
  Eigen::MatrixXd b0;
  int rank = -1;  // NumericalRank(b0) where the length search computed it
  if (options.max_length > 0) {
    plan.basis = CachedBasis(m, options.max_length);
    b0 = EvaluateBasis(system, plan.basis, x0);
  } else {
    // The basis of length ≤ L is the first elements of that of length ≤ L + 1
    // (built in order of length), so each length only evaluates its new
    // elements; fewer columns than n cannot have rank n.
    const PhilipHallBasis* basis = nullptr;
    for (int len = 1; len <= kMaxBracketLength; ++len) {
      basis = &CachedBasis(m, len);
      const Eigen::Index known = b0.cols();
      b0.conservativeResize(n, basis->size());
      for (int j = static_cast<int>(known); j < basis->size(); ++j)
        b0.col(j) = system.Evaluate(basis->word(j), x0);
      rank = basis->size() >= n ? NumericalRank(b0, options.rank_tolerance) : -1;
      if (rank == n) break;
    }
    plan.basis = *basis;
  }
  plan.elimination = Eliminate(b0, options.rank_tolerance, rank);
  if (plan.elimination.rank < n)
    throw InvalidArgument("system " + system.name() + " at " + VectorText(x0) +
                          ": brackets of length <= " + std::to_string(plan.basis.max_length()) +
                          " span only " + std::to_string(plan.elimination.rank) + " of " +
                          std::to_string(n) + " directions");

  const FreeNilpotentAlgebra& algebra = CachedAlgebra(plan.basis);
  const StateVector xdot = xf - x0;
  auto v_at = [&](double t) -> Eigen::VectorXd {
    if (options.nominal == NominalInputs::kAtStart || t == 0.0)
      return FictitiousInputs(b0, plan.elimination, xdot);
    const StateVector x = x0 + t * xdot;
    return FictitiousInputs(EvaluateBasis(system, plan.basis, x), plan.elimination, xdot);
  };
  plan.v = v_at(0.0);

  Eigen::VectorXd hf;
  if (options.h_integration == HIntegration::kExact && options.nominal == NominalInputs::kAtStart) {
    // Constant v: S(1) = e^{Σ v_i B_i}, both coordinate sets in closed form.
    if (options.backward_coordinates) plan.h = algebra.BackwardOfExp(plan.v);
    hf = algebra.ForwardOfExp(plan.v);
  } else {
    // ḣ = Q(h) v(t), h(0) = 0, on t ∈ [0, 1] (RK4).
    Eigen::VectorXd h = Eigen::VectorXd::Zero(plan.basis.size());
    const double dt = 1.0 / options.h_steps;
    for (int step = 0; step < options.h_steps; ++step) {
      const double t = step * dt;
      const Eigen::VectorXd v0 = v_at(t), vm = v_at(t + 0.5 * dt), v1 = v_at(t + dt);
      const Eigen::VectorXd k1 = algebra.BackwardRate(h, v0);
      const Eigen::VectorXd k2 = algebra.BackwardRate(h + 0.5 * dt * k1, vm);
      const Eigen::VectorXd k3 = algebra.BackwardRate(h + 0.5 * dt * k2, vm);
      const Eigen::VectorXd k4 = algebra.BackwardRate(h + dt * k3, v1);
      h += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    plan.h = h;
    hf = algebra.ForwardFromBackward(h);
  }
  const Elimination& e = plan.elimination;
  if (options.eliminated != EliminatedTreatment::kExecute) {
    for (std::size_t c = 0; c < e.eliminated.size(); ++c) {
      const int j = e.eliminated[c];
      if (options.eliminated == EliminatedTreatment::kFold)
        for (std::size_t r = 0; r < e.kept.size(); ++r)
          hf[e.kept[r]] +=
              hf[j] * e.fold(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
      hf[j] = 0.0;
    }
  }
  plan.h_forward = hf;

  // Execute in forward order: B_1 first (seed eq. 3.8).
  for (int j = 0; j < plan.basis.size(); ++j) {
    const double c = hf[j];
    if (std::abs(c) < 1e-15) continue;
    const int len = plan.basis.length(j);
    const double eps = std::pow(std::abs(c), 1.0 / len);
    // Mirror: flipping every generator's sign maps word to (−1)^len · word.
    const bool negative = options.mirror_brackets ? ((c < 0.0) != (len % 2 == 1)) : c < 0.0;
    for (Segment s : BracketSequence(plan.basis.word(j), eps, negative)) {
      if (options.mirror_brackets) s.value = -s.value;
      if (options.merge_segments)
        AppendMerged(plan.segments, s);
      else
        plan.segments.push_back(s);
    }
  }
  return plan;
}

namespace {

template <typename F>
StateVector Rk4(const DriftlessSystem& system, F&& rate, StateVector x, double duration,
                double step_s) {
  if (!(step_s > 0.0))
    throw InvalidArgument("integration step " + std::to_string(step_s) + " must be > 0");
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / step_s)));
  const double dt = duration / steps;
  for (int i = 0; i < steps; ++i) {
    const StateVector k1 = rate(x);
    const StateVector k2 = rate(StateVector(x + 0.5 * dt * k1));
    const StateVector k3 = rate(StateVector(x + 0.5 * dt * k2));
    const StateVector k4 = rate(StateVector(x + dt * k3));
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!x.allFinite() || !system.InDomain(x))
      throw Error("system " + system.name() + " left its chart at " + VectorText(x));
  }
  return x;
}

}  // namespace

StateVector Simulate(const DriftlessSystem& system, const StateVector& x0,
                     const std::vector<Segment>& segments, double step_s) {
  CheckState(system, x0, "start state");
  StateVector x = x0;
  for (const Segment& s : segments) {
    if (s.input < 0 || s.input >= system.num_inputs())
      throw InvalidArgument("segment input " + std::to_string(s.input) + " outside [0, " +
                            std::to_string(system.num_inputs()) + ")");
    if (s.duration_s <= 0.0) continue;
    x = Rk4(
        system,
        [&](const StateVector& y) -> StateVector { return s.value * system.Field(s.input, y); }, x,
        s.duration_s, step_s);
  }
  return x;
}

StateVector FlowAlong(const DriftlessSystem& system, const LieWord& word, const StateVector& x0,
                      double t, double step_s) {
  CheckState(system, x0, "start state");
  const double sign = t < 0.0 ? -1.0 : 1.0;
  return Rk4(
      system, [&](const StateVector& y) -> StateVector { return sign * system.Evaluate(word, y); },
      x0, std::abs(t), step_s);
}

SteeringResult Steer(const DriftlessSystem& system, const StateVector& x0, const StateVector& xf,
                     const SteeringOptions& steering, const IterativeOptions& iterative,
                     const PassExecutor* execute) {
  if (!(iterative.tolerance > 0.0))
    throw InvalidArgument("steering: tolerance " + std::to_string(iterative.tolerance) +
                          " must be > 0");
  if (!(iterative.critical_distance > 0.0))
    throw InvalidArgument("steering: critical distance " +
                          std::to_string(iterative.critical_distance) + " must be > 0");
  if (iterative.max_iterations < 1)
    throw InvalidArgument("steering: max_iterations " + std::to_string(iterative.max_iterations) +
                          " < 1");
  CheckState(system, x0, "start state");
  CheckState(system, xf, "goal state");
  SteeringResult result;
  StateVector x = x0;
  double error = iterative.norm(StateVector(xf - x));
  while (error > iterative.tolerance && result.iterations() < iterative.max_iterations) {
    Pass pass;
    pass.from = x;
    pass.goal = xf;
    if (error > iterative.critical_distance)
      pass.goal = x + (iterative.critical_distance / error) * StateVector(xf - x);
    pass.plan = PlanPass(system, x, pass.goal, steering);
    if (execute != nullptr) {
      const std::optional<StateVector> end = (*execute)(x, pass.plan.segments);
      if (!end) {
        pass.end = x;
        pass.error = error;
        result.passes.push_back(std::move(pass));
        result.aborted = true;
        break;
      }
      pass.end = *end;
    } else {
      pass.end = Simulate(system, x, pass.plan.segments, steering.flow_step_s);
    }
    pass.error = iterative.norm(StateVector(pass.end - xf));
    x = pass.end;
    error = pass.error;
    result.passes.push_back(std::move(pass));
  }
  result.final_state = x;
  result.error = error;
  result.converged = error <= iterative.tolerance;
  return result;
}

}  // namespace tactus::planning
