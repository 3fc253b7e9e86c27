// SUPCI machinery: elimination, bracket sequences, exactness on nilpotent
// systems (which ties together Q(h), the forward conversion, the flow order
// and the bracket sign), treatments of eliminated elements, the iterative method.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "tactus/core/error.h"
#include "tactus/planning/steering.h"
#include "tactus/planning/systems.h"

namespace tactus::planning {
namespace {

constexpr unsigned kSeed = 31337;  // any; printed on failure

// Chained form ẋ1 = u1, ẋ2 = u2, ẋ3 = x2 u1, ẋ4 = x3 u1: nilpotent of order 3,
// [g1,g2] = −∂3, [g1,[g1,g2]] = ∂4, [g2,[g1,g2]] = 0.
struct ChainedFormModel {
  static constexpr int kStateDim = 4;
  static constexpr int kNumInputs = 2;
  std::string name() const { return "chained"; }
  std::vector<std::string> state_names() const { return {"x1", "x2", "x3", "x4"}; }
  std::vector<std::string> input_names() const { return {"u1", "u2"}; }
  std::vector<SystemParam> params() const { return {}; }
  bool InDomain(const StateVector&) const { return true; }
  template <typename T>
  void Field(int i, const StateVectorT<T>& x, StateVectorT<T>& g) const {
    g.resize(4);
    g[0] = Constant<T>(i == 0 ? 1.0 : 0.0);
    g[1] = Constant<T>(i == 0 ? 0.0 : 1.0);
    g[2] = i == 0 ? T(x[1]) : Constant<T>(0.0);
    g[3] = i == 0 ? T(x[2]) : Constant<T>(0.0);
  }
};

// g1 = ∂1, g2 = ∂2 + (x1 + x1²) ∂3: nilpotent of order 3 with
// [g1,g2] = (1 + 2x1) ∂3 and [g1,[g1,g2]] = 2 ∂3 dependent at every point,
// but not a constant multiple of [g1,g2]: folding it is only approximate.
struct DependentBracketModel {
  static constexpr int kStateDim = 3;
  static constexpr int kNumInputs = 2;
  std::string name() const { return "dependent"; }
  std::vector<std::string> state_names() const { return {"x1", "x2", "x3"}; }
  std::vector<std::string> input_names() const { return {"u1", "u2"}; }
  std::vector<SystemParam> params() const { return {}; }
  bool InDomain(const StateVector&) const { return true; }
  template <typename T>
  void Field(int i, const StateVectorT<T>& x, StateVectorT<T>& g) const {
    g.resize(3);
    g[0] = Constant<T>(i == 0 ? 1.0 : 0.0);
    g[1] = Constant<T>(i == 0 ? 0.0 : 1.0);
    g[2] = i == 0 ? Constant<T>(0.0) : T(x[0] + x[0] * x[0]);
  }
};

// Executes a plan's forward coordinates with the exact flows of the basis
// fields (no piecewise-constant approximation): B_1 first.
StateVector ExecuteExactly(const DriftlessSystem& sys, const Plan& plan, const StateVector& x0) {
  StateVector x = x0;
  for (int j = 0; j < plan.basis.size(); ++j)
    if (plan.h_forward[j] != 0.0)
      x = FlowAlong(sys, plan.basis.word(j), x, plan.h_forward[j], 1e-3);
  return x;
}

StateVector Vec(std::initializer_list<double> v) {
  StateVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

TEST(EliminationTest, KeepsLowerOrderBracketsOfTheCar) {
  const double phi0 = 0.3, l = 0.8;
  const auto car = MakeSystem("car", {{"wheelbase_m", l}});
  const PhilipHallBasis basis(2, 3);
  const Elimination e =
      EliminateDependent(EvaluateBasis(*car, basis, Vec({0, 0, 0.4, phi0})), 1e-9);
  EXPECT_EQ(e.rank, 4);
  EXPECT_EQ(e.kept, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(e.eliminated, (std::vector<int>{4}));
  // g5 = [g2,g3] = 2 tan φ · g3 (Appendix B, with the 1/l restored).
  ASSERT_EQ(e.fold.rows(), 4);
  EXPECT_NEAR(e.fold(2, 0), 2.0 * std::tan(phi0), 1e-12);
  EXPECT_NEAR(e.fold(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(e.fold(3, 0), 0.0, 1e-12);
}

// The shortcut for a basis of full column rank (one SVD, all kept) against
// the greedy trials it replaces, and a dependent column still eliminated.
TEST(EliminationTest, KeepsEveryIndependentColumnAndDropsADependentOne) {
  std::mt19937 rng(kSeed);
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd b(5, 1 + trial % 5);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = u(rng);
    const Elimination e = EliminateDependent(b, 1e-9);
    std::vector<int> all(static_cast<std::size_t>(b.cols()));
    for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
    EXPECT_EQ(e.kept, all);
    EXPECT_TRUE(e.eliminated.empty());
    EXPECT_EQ(e.rank, b.cols());
    EXPECT_EQ(e.fold.rows(), b.cols());
    EXPECT_EQ(e.fold.cols(), 0);
    // Column 2 := 2 col 0 − col 1: the greedy trials keep 0, 1 and drop it.
    if (b.cols() >= 3) {
      b.col(2) = 2.0 * b.col(0) - b.col(1);
      const Elimination d = EliminateDependent(b, 1e-9);
      EXPECT_EQ(d.eliminated, std::vector<int>{2});
      EXPECT_EQ(d.rank, b.cols() - 1);
      EXPECT_NEAR(d.fold(0, 0), 2.0, 1e-9);
      EXPECT_NEAR(d.fold(1, 0), -1.0, 1e-9);
    }
  }
}

TEST(BracketSequenceTest, RealisesTheSeedsDecompositions) {
  auto text = [](const std::vector<Segment>& s) {
    std::string out;
    for (const Segment& g : s)
      out += (g.value > 0 ? "+" : "-") + std::to_string(g.input + 1) + "*" +
             std::to_string(static_cast<int>(std::lround(g.duration_s * 10))) + " ";
    return out;
  };
  auto merged = [](const std::vector<Segment>& raw) {
    std::vector<Segment> out;
    for (const Segment& s : raw) AppendMerged(out, s);
    return out;
  };
  // Eq. 3.9: [g1,g2] = g1, g2, −g1, −g2 (first to last); negative: swapped.
  EXPECT_EQ(text(BracketSequence(LieWord::Parse("[1,2]"), 0.1, false)), "+1*1 +2*1 -1*1 -2*1 ");
  EXPECT_EQ(text(BracketSequence(LieWord::Parse("[1,2]"), 0.1, true)), "+2*1 +1*1 -2*1 -1*1 ");
  // Seed 5.5, read right to left, with every elementary flow ε (the seed's t and √t).
  EXPECT_EQ(text(merged(BracketSequence(LieWord::Parse("[1,[1,2]]"), 0.1, false))),
            "+1*2 +2*1 -1*1 -2*1 -1*1 +2*1 +1*1 -2*1 -1*1 ");
  EXPECT_EQ(text(merged(BracketSequence(LieWord::Parse("[1,[1,2]]"), 0.1, true))),
            "+1*1 +2*1 -1*1 -2*1 +1*1 +2*1 +1*1 -2*1 -1*2 ");
  EXPECT_EQ(text(merged(BracketSequence(LieWord::Parse("[2,[1,2]]"), 0.1, false))),
            "+2*1 +1*1 +2*1 -1*1 -2*1 +1*1 -2*1 -1*1 ");
  EXPECT_EQ(text(merged(BracketSequence(LieWord::Parse("[2,[1,2]]"), 0.1, true))),
            "+1*1 +2*1 -1*1 +2*1 +1*1 -2*1 -1*1 -2*1 ");
  EXPECT_EQ(text(BracketSequence(LieWord::Parse("2"), 0.3, true)), "-2*3 ");
}

TEST(BracketSequenceTest, MovesEpsilonToTheLengthAlongTheBracket) {
  // Net motion ε^L V_w(x0) + O(ε^{L+1}): halving ε must cut the residual by ~2^{L+1}.
  const auto car = MakeSystem("car", {{"wheelbase_m", 1.0}});
  const StateVector x0 = Vec({0.1, -0.2, 0.5, 0.2});
  for (const char* w : {"[1,2]", "[1,[1,2]]", "[2,[1,2]]"}) {
    const LieWord word = LieWord::Parse(w);
    double previous = 0.0;
    for (double eps : {0.04, 0.02, 0.01}) {
      for (bool negative : {false, true}) {
        const StateVector x = Simulate(*car, x0, BracketSequence(word, eps, negative), 1e-4);
        const double sign = negative ? -1.0 : 1.0;
        const StateVector expected =
            x0 + sign * std::pow(eps, word.length()) * car->Evaluate(word, x0);
        const double residual = (x - expected).norm();
        EXPECT_LT(residual, 0.5 * std::pow(eps, word.length())) << w << " eps " << eps;
        if (!negative && previous > 0.0) {
          EXPECT_LT(residual / previous, 0.7 * std::pow(0.5, word.length())) << w;
        }
        if (!negative) previous = residual;
      }
    }
  }
}

TEST(PlanPassTest, LandsExactlyOnANilpotentSystemWithExactFlows) {
  const AdDriftlessSystem<ChainedFormModel> sys{ChainedFormModel{}};
  SteeringOptions o;
  o.nominal = NominalInputs::kAlongTrajectory;
  o.max_length = 3;
  for (const StateVector& xf : {Vec({0.5, 0.3, -0.4, 0.2}), Vec({-0.7, 0.2, 0.6, -0.5})}) {
    const StateVector x0 = Vec({0.1, -0.2, 0.3, 0.0});
    const Plan plan = PlanPass(sys, x0, xf, o);
    EXPECT_LT((ExecuteExactly(sys, plan, x0) - xf).norm(), 1e-9) << xf.transpose();
  }
}

TEST(PlanPassTest, ExactFlowsMissWhenInputsAreFrozenAtTheStart) {
  // The seed's default (B at x0) is not exact when B varies along the line.
  const AdDriftlessSystem<ChainedFormModel> sys{ChainedFormModel{}};
  SteeringOptions o;
  o.max_length = 3;
  const StateVector x0 = Vec({0.1, -0.2, 0.3, 0.0}), xf = Vec({0.5, 0.3, -0.4, 0.2});
  EXPECT_GT((ExecuteExactly(sys, PlanPass(sys, x0, xf, o), x0) - xf).norm(), 1e-3);
}

TEST(PlanPassTest, ExecutingEliminatedFlowsIsExactAndFoldingErrsByTheFieldsVariation) {
  // B4 = [1,[1,2]] = 2∂3 is eliminated (B4(x0) = 2 B3(x0) at x1 = 0), B5 = 0.
  // Execute: exact. Ignore: misses by |h̃4 B4| = 2|h̃4|. Fold: h̃3 += 2h̃4, flown
  // along B3 = (1 + 2x1)∂3 after B1 moved x1 to h̃1, so it misses by 4|h̃1 h̃4|.
  const AdDriftlessSystem<DependentBracketModel> sys{DependentBracketModel{}};
  const StateVector x0 = Vec({0.0, 0.0, 0.0}), xf = Vec({0.6, 0.5, 0.2});
  SteeringOptions o;
  o.nominal = NominalInputs::kAlongTrajectory;
  o.max_length = 3;
  double err[3];
  Eigen::VectorXd hf;
  for (auto t :
       {EliminatedTreatment::kExecute, EliminatedTreatment::kFold, EliminatedTreatment::kIgnore}) {
    o.eliminated = t;
    const Plan plan = PlanPass(sys, x0, xf, o);
    ASSERT_EQ(plan.elimination.eliminated, (std::vector<int>{3, 4}));
    EXPECT_GT(std::abs(plan.h[3]), 0.01);  // h of [1,[1,2]] evolves although v4 = 0
    if (t == EliminatedTreatment::kExecute) hf = plan.h_forward;
    err[static_cast<int>(t)] = (ExecuteExactly(sys, plan, x0) - xf).norm();
  }
  EXPECT_LT(err[0], 1e-9);
  EXPECT_NEAR(err[1], 4.0 * std::abs(hf[0] * hf[3]), 1e-9);
  EXPECT_NEAR(err[2], 2.0 * std::abs(hf[3]), 1e-9);
}

TEST(PlanPassTest, TreatsTheCarsEliminatedCoordinateAsStated) {
  const double l = 1.0, phi0 = 0.3;
  const auto car = MakeSystem("car", {{"wheelbase_m", l}});
  const StateVector x0 = Vec({0, 0, 0, phi0}), xf = Vec({0.3, 0.2, 0.3, phi0 - 0.2});
  SteeringOptions o;
  o.eliminated = EliminatedTreatment::kExecute;
  const Plan ex = PlanPass(*car, x0, xf, o);
  // Constant v: h5(1) = ½ v2 v3 + ⅓ v1 v2² (integrating ḣ5 = v5 + h2v3 + h1h2v2).
  const Eigen::VectorXd& v = ex.v;
  EXPECT_NEAR(ex.h[4], 0.5 * v[1] * v[2] + v[0] * v[1] * v[1] / 3.0, 1e-12);
  EXPECT_GT(std::abs(ex.h_forward[4]), 1e-3);
  o.eliminated = EliminatedTreatment::kFold;
  const Plan fold = PlanPass(*car, x0, xf, o);
  EXPECT_EQ(fold.h_forward[4], 0.0);
  EXPECT_NEAR(fold.h_forward[2], ex.h_forward[2] + 2.0 * std::tan(phi0) * ex.h_forward[4], 1e-12);
  EXPECT_GT(ex.segments.size(), fold.segments.size());
  // Both converge under iteration.
  IterativeOptions it;
  it.tolerance = 1e-8;
  for (auto t : {EliminatedTreatment::kExecute, EliminatedTreatment::kFold}) {
    o.eliminated = t;
    const SteeringResult r = Steer(*car, x0, xf, o, it);
    EXPECT_TRUE(r.converged) << static_cast<int>(t) << " error " << r.error;
  }
}

TEST(PlanPassTest, ExactCoordinatesEqualTheRk4PathOnTheCarAndTheSpheres) {
  // The closed form (coordinates of exp(Σ v_i B_i)) against the old path,
  // RK4 on ḣ = Q(h)v with P(h) from matrix exponentials, finely stepped.
  struct Case {
    std::unique_ptr<DriftlessSystem> system;
    StateVector x0, xf;
  };
  std::vector<Case> cases;
  {
    StateVector x0 = StateVector::Zero(4), xf(4);
    xf << 1, 1, 0, 0;
    cases.push_back({MakeSystem("car", {{"wheelbase_m", 0.594}}), x0, xf});
    StateVector y0(4), yf(4);
    y0 << 0.1, -0.2, 0.4, 0.3;
    yf << 0.5, 0.3, 0.2, -0.1;
    cases.push_back({MakeSystem("car", {{"wheelbase_m", 0.594}}), y0, yf});
  }
  StateVector s0(5), sf(5);
  s0 << 0.1, -0.05, 0.05, 0.2, 0.1;
  sf << 0.0, 0.0, 0.0, 0.45, 0.0;
  cases.push_back(
      {MakeSystem("sphere-sphere", {{"object_radius_m", 0.10795}, {"finger_radius_m", 0.034925}}),
       s0, sf});
  cases.push_back({MakeSystem("sphere-plane", {{"finger_radius_m", 1.0}}), s0, sf});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.system->name());
    SteeringOptions exact, rk4;
    rk4.h_integration = HIntegration::kRk4;
    rk4.h_steps = 2000;
    const Plan a = PlanPass(*c.system, c.x0, c.xf, exact);
    const Plan b = PlanPass(*c.system, c.x0, c.xf, rk4);
    EXPECT_LT((a.h - b.h).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((a.h_forward - b.h_forward).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      EXPECT_EQ(a.segments[k].input, b.segments[k].input);
      EXPECT_NEAR(a.segments[k].duration_s, b.segments[k].duration_s, 1e-10);
    }
    // For k = 3 each h_j is a polynomial of degree <= 3 in t, so RK4 was
    // exact already (to rounding) with a single step: the configs' 50 and 200
    // steps bought nothing but time.
    rk4.h_steps = 1;
    EXPECT_LT((PlanPass(*c.system, c.x0, c.xf, rk4).h - a.h).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PlanPassTest, FindsTheSameBasisAndSegmentsWithoutTheLengthOrTheBackwardRecord) {
  // The shortest full-rank length (found a length at a time, the new
  // elements only) against the length given; backward_coordinates = false
  // leaves the record h empty and the segments as they were.
  const auto sys =
      MakeSystem("sphere-sphere", {{"object_radius_m", 0.10795}, {"finger_radius_m", 0.034925}});
  StateVector x0(5), xf(5);
  x0 << 0.1, -0.05, 0.05, 0.2, 0.1;
  xf << 0.0, 0.0, 0.0, 0.45, 0.0;
  SteeringOptions automatic, given, no_record;
  given.max_length = 3;
  no_record.backward_coordinates = false;
  const Plan a = PlanPass(*sys, x0, xf, automatic), b = PlanPass(*sys, x0, xf, given),
             c = PlanPass(*sys, x0, xf, no_record);
  EXPECT_EQ(a.basis.max_length(), 3);
  EXPECT_EQ(a.elimination.kept, b.elimination.kept);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.h_forward, b.h_forward);
  EXPECT_EQ(c.h.size(), 0);
  EXPECT_EQ(a.h_forward, c.h_forward);
  for (const Plan* p : {&b, &c}) {
    ASSERT_EQ(a.segments.size(), p->segments.size());
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      EXPECT_EQ(a.segments[k].input, p->segments[k].input);
      EXPECT_EQ(a.segments[k].value, p->segments[k].value);
      EXPECT_EQ(a.segments[k].duration_s, p->segments[k].duration_s);
    }
  }
}

TEST(PlanPassTest, MirroredBracketsNegateEveryInputAndReachTheSameGoal) {
  // Same forward coordinates; the mirror-image sequences.
  const AdDriftlessSystem<ChainedFormModel> sys(ChainedFormModel{});
  StateVector x0 = StateVector::Zero(4), xf(4);
  xf << 0.0, 0.0, 0.0, 0.3;
  SteeringOptions plain, mirror;
  plain.max_length = mirror.max_length = 3;
  plain.merge_segments = mirror.merge_segments = false;  // merging depends on the signs
  mirror.mirror_brackets = true;
  const Plan a = PlanPass(sys, x0, xf, plain), b = PlanPass(sys, x0, xf, mirror);
  EXPECT_EQ(a.h_forward, b.h_forward);
  // Each flow is BracketSequence(word, ε, negative XOR odd length) with every
  // input negated: the same durations, in mirrored order for odd lengths.
  std::vector<Segment> expected;
  for (int j = 0; j < a.basis.size(); ++j) {
    const double c = a.h_forward[j];
    if (std::abs(c) < 1e-15) continue;
    const int len = a.basis.length(j);
    for (Segment s : BracketSequence(a.basis.word(j), std::pow(std::abs(c), 1.0 / len),
                                     (c < 0.0) != (len % 2 == 1))) {
      s.value = -s.value;
      expected.push_back(s);
    }
  }
  ASSERT_EQ(b.segments.size(), expected.size());
  double roll_a = 0.0, roll_b = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(b.segments[k].input, expected[k].input);
    EXPECT_EQ(b.segments[k].value, expected[k].value);
    EXPECT_EQ(b.segments[k].duration_s, expected[k].duration_s);
    roll_a += a.segments[k].duration_s;
    roll_b += b.segments[k].duration_s;
  }
  EXPECT_DOUBLE_EQ(roll_a, roll_b);
  EXPECT_GT(expected.size(), 4u);
  // Both realise the bracket flow to leading order: both move x4 most of the way.
  const StateVector ea = Simulate(sys, x0, a.segments, 1e-3),
                    eb = Simulate(sys, x0, b.segments, 1e-3);
  EXPECT_NEAR(ea[3], 0.3, 0.1);
  EXPECT_NEAR(eb[3], 0.3, 0.1);
}

TEST(SteerTest, NoPassAimsFartherThanTheCriticalDistance) {
  const auto car = MakeSystem("car", {{"wheelbase_m", 1.0}});
  const StateVector x0 = Vec({0, 0, 0, 0}), xf = Vec({1, 1, 0, 0});
  IterativeOptions it;
  it.tolerance = 1e-6;
  it.critical_distance = 0.3;
  const SteeringResult r = Steer(*car, x0, xf, SteeringOptions{}, it);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.iterations(), 5);  // √2 / 0.3 > 4
  for (const Pass& p : r.passes) EXPECT_LE((p.goal - p.from).norm(), 0.3 + 1e-12);
}

TEST(SteerTest, APassExecutorReplacesSimulateAndCanStopSteering) {
  const auto car = MakeSystem("car", {{"wheelbase_m", 1.0}});
  const StateVector x0 = Vec({0, 0, 0, 0}), xf = Vec({1, 1, 0, 0});
  IterativeOptions it;
  it.tolerance = 1e-6;
  it.critical_distance = 0.3;
  const SteeringOptions o;
  const SteeringResult plain = Steer(*car, x0, xf, o, it);
  // An executor that simulates as the default does: the same passes, each
  // started where the executor said the last one ended.
  int calls = 0;
  const PassExecutor same = [&](const StateVector& from, const std::vector<Segment>& segs) {
    ++calls;
    return std::optional<StateVector>(Simulate(*car, from, segs, o.flow_step_s));
  };
  const SteeringResult r = Steer(*car, x0, xf, o, it, &same);
  ASSERT_EQ(r.iterations(), plain.iterations());
  EXPECT_EQ(calls, r.iterations());
  EXPECT_FALSE(r.aborted);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.final_state - plain.final_state).norm(), 1e-12);
  for (std::size_t k = 1; k < r.passes.size(); ++k)
    EXPECT_EQ(r.passes[k].from, r.passes[k - 1].end);
  // One that refuses the second pass: steering stops there, not converged.
  calls = 0;
  const PassExecutor refuse = [&](const StateVector& from,
                                  const std::vector<Segment>& segs) -> std::optional<StateVector> {
    if (++calls == 2) return std::nullopt;
    return Simulate(*car, from, segs, o.flow_step_s);
  };
  const SteeringResult stopped = Steer(*car, x0, xf, o, it, &refuse);
  EXPECT_TRUE(stopped.aborted);
  EXPECT_FALSE(stopped.converged);
  EXPECT_EQ(stopped.iterations(), 2);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(stopped.final_state, stopped.passes[1].from);  // where the refused pass began
}

TEST(SteerTest, WeightedNormChangesTheStoppingPoint) {
  StateNorm norm;
  EXPECT_DOUBLE_EQ(norm(Vec({3, 4})), 5.0);
  norm.weights = {2.0, 0.0};
  EXPECT_DOUBLE_EQ(norm(Vec({3, 4})), 6.0);
  norm.weights = {1.0};
  EXPECT_THROW(norm(Vec({3, 4})), InvalidArgument);
}

TEST(SteerTest, ThrowsWhenSetupIsInvalid) {
  const auto car = MakeSystem("car", {{"wheelbase_m", 1.0}});
  const StateVector x0 = Vec({0, 0, 0, 0});
  IterativeOptions it;
  EXPECT_THROW(PlanPass(*car, Vec({0, 0, 0}), x0, {}), InvalidArgument);
  EXPECT_THROW(PlanPass(*car, x0, Vec({0, 0, 0, 2.0}), {}), InvalidArgument);  // |φ| ≥ π/2
  EXPECT_THROW(PlanPass(*car, x0, Vec({0, 0, 0, NAN}), {}), InvalidArgument);
  it.tolerance = 0.0;
  EXPECT_THROW(Steer(*car, x0, Vec({1, 1, 0, 0}), {}, it), InvalidArgument);
  it.tolerance = 0.01;
  it.critical_distance = -1.0;
  EXPECT_THROW(Steer(*car, x0, Vec({1, 1, 0, 0}), {}, it), InvalidArgument);
  SteeringOptions o;
  o.max_length = 1;  // g1, g2 alone span 2 of 4 directions
  EXPECT_THROW(PlanPass(*car, x0, Vec({1, 1, 0, 0}), o), InvalidArgument);
}

}  // namespace
}  // namespace tactus::planning
