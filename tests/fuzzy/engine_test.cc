#include "tactus/fuzzy/engine.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "seed_fuzzy_ctrl.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"
#include "tactus/fuzzy/load.h"

namespace tactus::fuzzy {
namespace {

using units::InchesToMetres;
using units::MetresToInches;

std::string ConfigPath(const std::string& name) {
  return std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/" + name;
}

class SlipControllerTest : public ::testing::Test {
 protected:
  // dx in inches for force (V) and x (in).
  double Dx(const Controller& c, double force_v, double x_in, Defuzzifier d,
            EvalStatus* status = nullptr) {
    Workspace ws(c);
    const double in[2] = {force_v, InchesToMetres(x_in)};
    const EvalStatus s = Evaluate(c, in, d, ws);
    if (status) *status = s;
    last_clamped_ = {ws.input_clamped[0] != 0, ws.input_clamped[1] != 0};
    return MetresToInches(ws.outputs[0]);
  }
  Controller ball_ = LoadController(ConfigPath("slip_ball.yaml"));
  Controller cube_ = LoadController(ConfigPath("slip_cube.yaml"));
  std::pair<bool, bool> last_clamped_;
};

struct CornerCase {
  double force_v;
  double x_in;
  double dx_in;
  const char* what;
};

TEST_F(SlipControllerTest, GivesSeedValuesWhenAtTableCornersAndCentre) {
  // One rule fires fully at each corner: its output term alone, clipped at 1.
  // The exterior LP term within [-1, 1] is the right triangle 0.5..1, whose
  // centroid is 1 - 0.5/3 = 0.8333 in, both exactly and by the seed's p - s/3.
  const double k = 1.0 - 0.5 / 3.0;
  const std::vector<CornerCase> cases = {
      {0.0, 28.0, +k, "low force, small x: LP (squeeze)"},
      {4.0, 31.0, -k, "high force, large x: LN (back off)"},
      {0.0, 31.0, 0.0, "low force, large x: Z"},
      {4.0, 28.0, 0.0, "high force, small x: Z"},
      {2.0, 29.5, 0.0, "centre: Z"},
  };
  for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed}) {
    for (const CornerCase& c : cases) {
      EvalStatus status{};
      EXPECT_NEAR(Dx(ball_, c.force_v, c.x_in, d, &status), c.dx_in, 1e-12)
          << c.what << ", " << ToString(d);
      EXPECT_EQ(status, EvalStatus::kOk);
    }
  }
  // The cube's corners are at its own ranges.
  EXPECT_NEAR(Dx(cube_, 0.0, 29.0, Defuzzifier::kExactCentroid), +k, 1e-12);
  EXPECT_NEAR(Dx(cube_, 5.0, 31.0, Defuzzifier::kExactCentroid), -k, 1e-12);
}

TEST_F(SlipControllerTest, ClampsAndFlagsInputsWhenOutsideRange) {
  EvalStatus status{};
  EXPECT_NEAR(Dx(ball_, 7.0, 35.0, Defuzzifier::kExactCentroid, &status), -(1.0 - 0.5 / 3.0),
              1e-12);
  EXPECT_EQ(status, EvalStatus::kOk);
  EXPECT_TRUE(last_clamped_.first);
  EXPECT_TRUE(last_clamped_.second);
  Dx(ball_, 2.0, 29.0, Defuzzifier::kExactCentroid);
  EXPECT_FALSE(last_clamped_.first);
  EXPECT_FALSE(last_clamped_.second);
}

TEST_F(SlipControllerTest, ExactCentroidDiffersFromSeedWhenTermIsClipped) {
  // force 0.5 V: low = med = 0.5; x = 28 in: small = 1. Both firing rules
  // give LP at 0.5. Clipped LP: ramp 0.5..0.75 up to 0.5 (area 0.0625,
  // centroid 2/3 of the way), then flat to 1 (area 0.125, centroid 0.875):
  // 0.80556 in. The seed keeps the unclipped centroid 0.8333 in.
  const double expected = (0.0625 * (0.5 + 0.25 * 2.0 / 3.0) + 0.125 * 0.875) / 0.1875;
  EXPECT_NEAR(expected, 0.8055555555555556, 1e-15);
  EXPECT_NEAR(Dx(ball_, 0.5, 28.0, Defuzzifier::kExactCentroid), expected, 1e-12);
  EXPECT_NEAR(Dx(ball_, 0.5, 28.0, Defuzzifier::kSeed), 1.0 - 0.5 / 3.0, 1e-12);
}

TEST_F(SlipControllerTest, SeedWeightAppliesWhenForceIsBindingMinimum) {
  // force 2.5 V: hi = xhi = 0.5; x = 29.6875 in: large = 0.75, xl = 0.25.
  // Rules (hi, large) -> Z and (xhi, large) -> N fire at 0.5 bound by force
  // (weighted); (hi, xl) -> N and (xhi, xl) -> LN fire at 0.25 bound by x.
  // Areas h(s(1-h)+s)/2: 0.375, 0.375, 0.21875, 0.109375 (LN, s = 0.5).
  auto expected = [](double w) {
    const double num =
        w * 0.375 * 0.0 + w * 0.375 * -0.5 + 0.21875 * -0.5 + 0.109375 * (-1.0 + 0.5 / 3.0);
    const double den = 2.0 * w * 0.375 + 0.21875 + 0.109375;
    return num / den;
  };
  Controller unweighted = ball_;
  unweighted.binding_weights = {1.0, 1.0};
  ASSERT_EQ(ball_.binding_weights[0], 1.5);
  EXPECT_NEAR(Dx(ball_, 2.5, 29.6875, Defuzzifier::kSeed), expected(1.5), 1e-12);
  EXPECT_NEAR(Dx(unweighted, 2.5, 29.6875, Defuzzifier::kSeed), expected(1.0), 1e-12);
  EXPECT_GT(std::abs(expected(1.5) - expected(1.0)), 0.02);
  // The weight belongs to the seed defuzzifier only.
  EXPECT_EQ(Dx(ball_, 2.5, 29.6875, Defuzzifier::kExactCentroid),
            Dx(unweighted, 2.5, 29.6875, Defuzzifier::kExactCentroid));
}

TEST_F(SlipControllerTest, SeedDefuzzifierMatchesPortOfSeedCodeWhenOnGrid) {
  for (const double wgt : {1.0, 1.5}) {
    for (const auto& [controller, object, f_max, x_lo, x_hi] :
         {std::tuple{&ball_, 0, 4.0, 28.0, 31.0}, std::tuple{&cube_, 2, 5.0, 29.0, 31.0}}) {
      Controller c = *controller;
      c.binding_weights = {wgt, 1.0};
      for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
          const double f = f_max * i / 20.0;
          const double x = x_lo + (x_hi - x_lo) * j / 20.0;
          EXPECT_NEAR(Dx(c, f, x, Defuzzifier::kSeed), seed::FuzzyController(f, x, object, wgt),
                      1e-9)
              << "object " << object << " force " << f << " V, x " << x << " in, wgt " << wgt;
        }
      }
    }
  }
}

TEST_F(SlipControllerTest, EvenlySpacedTermsEqualExplicitSeedTermsWhenSameRange) {
  // The seed's force and output arrays are themselves evenly spaced: building
  // them from the range only must give the same functions.
  const Variable& force = ball_.inputs[0];
  const auto built = EvenlySpacedTerms({"low", "med", "hi", "xhi", "xxhi"}, force.min, force.max);
  ASSERT_EQ(built.size(), force.terms.size());
  for (std::size_t t = 0; t < built.size(); ++t) {
    ASSERT_EQ(built[t].mu.size(), force.terms[t].mu.size()) << force.terms[t].name;
    for (std::size_t k = 0; k < built[t].mu.size(); ++k) {
      EXPECT_DOUBLE_EQ(built[t].mu.knot(k).x, force.terms[t].mu.knot(k).x);
      EXPECT_DOUBLE_EQ(built[t].mu.knot(k).mu, force.terms[t].mu.knot(k).mu);
    }
  }
  // x: peaks 28, 28.75, 29.5, 30.25, 31 in; the "med" triangle spans 1.5 in.
  const Variable& x = ball_.inputs[1];
  EXPECT_EQ(x.unit, "m");
  EXPECT_NEAR(MetresToInches(x.terms[1].mu.knot(0).x), 28.0, 1e-12);
  EXPECT_NEAR(MetresToInches(x.terms[1].mu.knot(1).x), 28.75, 1e-12);
  EXPECT_NEAR(MetresToInches(x.terms[1].mu.knot(2).x), 29.5, 1e-12);
  EXPECT_NEAR(MetresToInches(x.terms[4].mu.knot(0).x), 30.25, 1e-12);
  EXPECT_NEAR(MetresToInches(ball_.outputs[0].terms[4].centroid), 1.0 - 0.5 / 3.0, 1e-12);
}

TEST_F(SlipControllerTest, FollowsCodeSignWhenForceIsLow) {
  // Fig. 5.9 prints LN for low force at small x; the code (and this file)
  // say LP: positive dx moves the fingertip into the object.
  EXPECT_EQ(ball_.rules[0].consequent[0].term, *ball_.outputs[0].TermIndex("LP"));
  EXPECT_GT(Dx(ball_, 0.2, 28.3, Defuzzifier::kExactCentroid), 0.5);
  EXPECT_LT(Dx(ball_, 3.8, 30.8, Defuzzifier::kExactCentroid), -0.5);
}

// --- general engine --------------------------------------------------------

const char* kGappy = R"(
name: gappy
aggregation: maximum
inputs:
  - name: a
    range: [0, 10]
    terms:
      - {name: low, shape: triangle, vertices: [0, 1, 2]}
      - {name: high, shape: triangle, vertices: [8, 9, 10]}
outputs:
  - name: y
    range: [0, 1]
    terms:
      - {name: s, shape: triangle, vertices: [0, 0.25, 0.5]}
rules:
  - {if: {a: low}, then: {y: s}}
  - {if: {a: high}, then: {y: s}}
)";

TEST(EngineTest, ReportsNoRuleFiredWhenInputInGap) {
  const Controller c = ParseController(kGappy, "gappy.yaml");
  Workspace ws(c);
  const double in_gap[1] = {5.0};
  EXPECT_EQ(Evaluate(c, in_gap, Defuzzifier::kExactCentroid, ws), EvalStatus::kNoRuleFired);
  EXPECT_TRUE(std::isnan(ws.outputs[0]));
  EXPECT_EQ(ws.output_fired[0], 0);
  EXPECT_EQ(Evaluate(c, in_gap, Defuzzifier::kSeed, ws), EvalStatus::kNoRuleFired);
  const double in_low[1] = {1.0};
  EXPECT_EQ(Evaluate(c, in_low, Defuzzifier::kExactCentroid, ws), EvalStatus::kOk);
  EXPECT_NEAR(ws.outputs[0], 0.25, 1e-15);
  EXPECT_EQ(ws.output_fired[0], 1);
}

const char* kTwoOutputs = R"(
name: two_outputs
aggregation: bounded_sum
inputs:
  - name: a
    range: [0, 1]
    terms:
      - {name: lo, shape: left_shoulder, vertices: [0, 1]}
      - {name: hi, shape: right_shoulder, vertices: [0, 1]}
  - name: b
    range: [0, 1]
    terms:
      - {name: lo, shape: left_shoulder, vertices: [0, 1]}
      - {name: hi, shape: right_shoulder, vertices: [0, 1]}
outputs:
  - name: y
    range: [0, 3]
    terms:
      - {name: A, shape: triangle, vertices: [0, 1, 2]}
      - {name: B, shape: triangle, vertices: [1, 2, 3]}
  - name: z
    range: [-1, 1]
    terms:
      - {name: neg, shape: points, points: [[-1, 1], [0, 1], [0, 0]]}
      - {name: pos, shape: trapezoid, vertices: [0, 0, 1, 1]}
rules:
  - {if: {a: hi, b: hi}, connective: or, then: {y: A, z: pos}}
  - {if: {a: lo}, then: {y: B}, weight: 0.5}
  - {if: {b: lo}, then: {z: neg}}
)";

TEST(EngineTest, ReportsInvalidInputWhenNotFiniteOrWrongCount) {
  const Controller c = ParseController(kGappy, "gappy.yaml");
  Workspace ws(c);
  const double nan_in[1] = {std::nan("")};
  EXPECT_EQ(Evaluate(c, nan_in, Defuzzifier::kExactCentroid, ws), EvalStatus::kInvalidInput);
  EXPECT_TRUE(std::isnan(ws.outputs[0]));
  const double two[2] = {1.0, 1.0};
  EXPECT_EQ(Evaluate(c, two, Defuzzifier::kExactCentroid, ws), EvalStatus::kInvalidInput);
  // A workspace of another controller is refused, not overrun.
  const Controller other = ParseController(kTwoOutputs, "two.yaml");
  Workspace wrong(other);
  const double one[1] = {1.0};
  EXPECT_EQ(Evaluate(c, one, Defuzzifier::kExactCentroid, wrong), EvalStatus::kInvalidInput);
}

TEST(EngineTest, EvaluatesOrRulesWeightsAndSeveralOutputsWhenHandComputed) {
  const Controller c = ParseController(kTwoOutputs, "two.yaml");
  Workspace ws(c);
  // a = 1, b = 0: rule 0 fires at max(1, 0) = 1 (bound by a), rule 1 at
  // 0.5 * 0 = 0, rule 2 at 1. y = A alone -> 1; z: neg on [-1, 0) and pos on
  // [0, 1], both full -> centroid 0.
  const double in[2] = {1.0, 0.0};
  ASSERT_EQ(Evaluate(c, in, Defuzzifier::kExactCentroid, ws), EvalStatus::kOk);
  EXPECT_DOUBLE_EQ(ws.activation[0], 1.0);
  EXPECT_EQ(ws.binding_input[0], 0u);
  EXPECT_DOUBLE_EQ(ws.activation[1], 0.0);
  EXPECT_NEAR(ws.outputs[0], 1.0, 1e-14);
  EXPECT_NEAR(ws.outputs[1], 0.0, 1e-14);
  // a = 0, b = 1: rule 0 at 1, rule 1 at 0.5, rule 2 at 0. y: bounded sum of
  // A (full) and B clipped at 0.5: on [1, 2] A falls 1 -> 0 while B rises
  // to 0.5 at 1.5 and stays: the sum stays <= 1. Hand integral:
  // A area 1 moment 1; B clipped: ramp 1..1.5 (area 0.125, moment 0.1666...)
  // + flat 1.5..2.5 (0.5, 1.0) + ramp 2.5..3 (0.125, 0.34375).
  const double in2[2] = {0.0, 1.0};
  ASSERT_EQ(Evaluate(c, in2, Defuzzifier::kExactCentroid, ws), EvalStatus::kOk);
  const double area = 1.0 + 0.125 + 0.5 + 0.125;
  const double moment =
      1.0 + 0.125 * (1.0 + 2.0 * 0.5 / 3.0) + 0.5 * 2.0 + 0.125 * (3.0 - 2.0 * 0.5 / 3.0);
  EXPECT_NEAR(ws.outputs[0], moment / area, 1e-12);
  EXPECT_NEAR(ws.outputs[1], 0.5, 1e-14);  // pos alone, a unit square on [0, 1]
}

// Reference: dense midpoint quadrature of the aggregated set.
double QuadratureCentroid(const Controller& c, const Workspace& ws, std::size_t o) {
  const Variable& out = c.outputs[o];
  const int cells = 100000;
  const double dy = (out.max - out.min) / cells;
  double area = 0.0, moment = 0.0;
  for (int i = 0; i < cells; ++i) {
    const double y = out.min + (i + 0.5) * dy;
    double agg = 0.0;
    for (std::size_t r = 0; r < c.rules.size(); ++r)
      for (const Clause& cl : c.rules[r].consequent) {
        if (cl.variable != o) continue;
        const double v = std::min(ws.activation[r], out.terms[cl.term].mu(y));
        agg = c.aggregation == Aggregation::kMaximum ? std::max(agg, v) : std::min(1.0, agg + v);
      }
    area += agg * dy;
    moment += y * agg * dy;
  }
  return moment / area;
}

TEST(EngineTest, ExactCentroidMatchesQuadratureWhenRandomControllers) {
  const std::uint32_t seed = 4242;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    Controller c;
    c.name = "random";
    c.aggregation = trial % 2 == 0 ? Aggregation::kMaximum : Aggregation::kBoundedSum;
    c.inputs.push_back(
        Variable{"a", "", 0.0, 1.0, EvenlySpacedTerms({"t0", "t1", "t2", "t3"}, 0.0, 1.0)});
    Variable y{"y", "", -1.0, 2.0, {}};
    for (int t = 0; t < 5; ++t) {
      std::vector<Knot> k;
      double x = -1.5 + 3.0 * unit(rng);
      for (int i = 0; i < 4; ++i) {
        k.push_back({x, i == 0 || i == 3 ? 0.0 : unit(rng)});
        x += 0.8 * unit(rng);
      }
      if (trial % 3 == 0) k[1].mu = 1.0;
      y.terms.push_back(
          Term{"o" + std::to_string(t), MembershipFunction::FromKnots(k.data(), k.size()), 0.0});
    }
    c.outputs.push_back(y);
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t t = 0; t < 5; ++t)
        if (unit(rng) < 0.5)
          c.rules.push_back(Rule{{{0, a}}, {{0, t}}, Connective::kAnd, 0.3 + 0.7 * unit(rng), ""});
    if (c.rules.empty()) continue;
    try {
      c.Finalize();
    } catch (const InvalidArgument&) {
      continue;  // a random term fell outside the range
    }
    Workspace ws(c);
    const double in[1] = {unit(rng)};
    if (Evaluate(c, in, Defuzzifier::kExactCentroid, ws) != EvalStatus::kOk) continue;
    EXPECT_NEAR(ws.outputs[0], QuadratureCentroid(c, ws, 0), 2e-5)
        << "seed " << seed << " trial " << trial << " input " << in[0];
  }
}

}  // namespace
}  // namespace tactus::fuzzy

namespace tactus::fuzzy {
namespace {

// Every input in range gives an output, and a reused workspace gives what a
// fresh one does. Found when the depth-input cube controller closed on an
// edge: at (0 V, 0.01229 m) two breakpoints of the clipped output sets fell
// an ulp apart, their midpoint rounded onto one of them, and the slope 0/0
// made the centroid NaN ("no rule fired" with two rules firing).
TEST(EngineTest, GivesAnOutputEverywhereInRangeAndAReusedWorkspaceAgrees) {
  {
    const Controller c = LoadController(ConfigPath("slip_cube_depth.yaml"));
    Workspace ws(c);
    const double in[2] = {0.0, 0.012291626492493768};
    ASSERT_EQ(Evaluate(c, in, Defuzzifier::kExactCentroid, ws), EvalStatus::kOk);
    // Rules P (0.782) and Z (0.218): between their centroids, nearer P.
    EXPECT_GT(ws.outputs[0], InchesToMetres(0.25));
    EXPECT_LT(ws.outputs[0], InchesToMetres(0.5));
  }
  for (const char* file : {"slip_cube_depth.yaml", "slip_ball_depth.yaml", "slip_cube.yaml",
                           "slip_ball.yaml"}) {
    const Controller c = LoadController(ConfigPath(file));
    const Variable& p = c.inputs[1];
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> force(-0.5, 6.0), pos(p.min - 0.005, p.max + 0.005);
    Workspace reused(c);
    for (int k = 0; k < 2000; ++k) {
      const double in[2] = {k % 3 == 0 ? 0.0 : force(rng), pos(rng)};
      Workspace fresh(c);
      const EvalStatus s_fresh = Evaluate(c, in, Defuzzifier::kExactCentroid, fresh);
      const EvalStatus s_reused = Evaluate(c, in, Defuzzifier::kExactCentroid, reused);
      ASSERT_EQ(s_fresh, EvalStatus::kOk) << file << " at " << in[0] << ", " << in[1];
      ASSERT_EQ(s_reused, s_fresh) << file << " at " << in[0] << ", " << in[1];
      ASSERT_EQ(reused.outputs[0], fresh.outputs[0]) << file << " at " << in[0] << ", " << in[1];
    }
  }
}

// The weight input (seed 6.4.2, slip_ball_weight.yaml): for a light object
// (the 0.3 kg ball, 2.94 N) the controller is the seed's exactly, both
// defuzzifiers, over the whole range; for a heavy one (3 kg) it never asks
// for less pressing and somewhere asks for more.
TEST(EngineTest, TheWeightControllerIsTheSeedsForALightObjectAndPressesHarderForAHeavyOne) {
  const Controller seed = LoadController(ConfigPath("slip_ball.yaml"));
  const Controller weighed = LoadController(ConfigPath("slip_ball_weight.yaml"));
  ASSERT_EQ(weighed.inputs.size(), 3u);
  ASSERT_EQ(weighed.inputs[2].name, "weight");
  Workspace ws_seed(seed), ws_weighed(weighed);
  const Variable& f = seed.inputs[0];
  const Variable& x = seed.inputs[1];
  int firmer = 0;
  for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed})
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double force = f.min + (f.max - f.min) * i / 40.0;
        const double pos = x.min + (x.max - x.min) * j / 40.0;
        const double in2[2] = {force, pos};
        ASSERT_EQ(Evaluate(seed, in2, d, ws_seed), EvalStatus::kOk);
        const double light[3] = {force, pos, 0.3 * 9.80665};
        ASSERT_EQ(Evaluate(weighed, light, d, ws_weighed), EvalStatus::kOk);
        EXPECT_EQ(ws_weighed.outputs[0], ws_seed.outputs[0]) << force << " V, " << pos << " m";
        const double heavy[3] = {force, pos, 3.0 * 9.80665};
        ASSERT_EQ(Evaluate(weighed, heavy, d, ws_weighed), EvalStatus::kOk);
        // (Where both ask for the most, LP, the centroids differ by rounding.)
        EXPECT_GE(ws_weighed.outputs[0], ws_seed.outputs[0] - 1e-9) << force << " V, " << pos;
        firmer += ws_weighed.outputs[0] > ws_seed.outputs[0] + InchesToMetres(0.05);
      }
  EXPECT_GT(firmer, 100);
}

// The weight and compliance inputs (decision 58, slip_ball_object.yaml,
// written by scripts/slip_object_rules.py): for a stiff object (the bench's
// ball measures about 4 mm/V) it is slip_ball_weight.yaml to the bit, light
// or heavy, both defuzzifiers. Soft (24 mm/V) and light, its table is the
// seed's moved one force term along the other way, which over 0..3 V is the
// seed's controller read 1 V higher (its terms are 1 V apart); very soft
// (60 mm/V), two terms: over 0..2 V the seed's read 2 V higher. Heavy, each
// is one term firmer: soft and heavy is the seed's, very soft and heavy the
// seed's read 1 V higher.
TEST(EngineTest, TheObjectControllerIsTheWeightsWhenStiffAndReadsMoreVoltsWhenSoft) {
  const Controller seed = LoadController(ConfigPath("slip_ball.yaml"));
  const Controller weighed = LoadController(ConfigPath("slip_ball_weight.yaml"));
  const Controller object = LoadController(ConfigPath("slip_ball_object.yaml"));
  ASSERT_EQ(object.inputs.size(), 4u);
  ASSERT_EQ(object.inputs[2].name, "weight");
  ASSERT_EQ(object.inputs[3].name, "compliance");
  EXPECT_NEAR(object.inputs[3].max, 0.2, 1e-15);  // range_mm_per_v: [0, 200] in SI
  Workspace ws_seed(seed), ws_weighed(weighed), ws_object(object);
  const Variable& f = seed.inputs[0];
  const Variable& x = seed.inputs[1];
  constexpr double kStiff = 3e-3, kSoft = 24e-3, kVerySoft = 60e-3;
  constexpr double kLight = 0.3 * 9.80665, kHeavy = 4.0 * 9.80665;
  // The seed's controller at (force + shift, pos), or nothing past its range.
  const auto seed_at = [&](double force, double pos, double shift, Defuzzifier d) {
    const double in[2] = {force + shift, pos};
    EXPECT_EQ(Evaluate(seed, in, d, ws_seed), EvalStatus::kOk);
    return ws_seed.outputs[0];
  };
  const auto object_at = [&](double force, double pos, double w, double c, Defuzzifier d) {
    const double in[4] = {force, pos, w, c};
    EXPECT_EQ(Evaluate(object, in, d, ws_object), EvalStatus::kOk);
    return ws_object.outputs[0];
  };
  int softer = 0;
  for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed})
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double force = f.min + (f.max - f.min) * i / 40.0;
        const double pos = x.min + (x.max - x.min) * j / 40.0;
        for (const double w : {kLight, kHeavy}) {
          const double in3[3] = {force, pos, w};
          ASSERT_EQ(Evaluate(weighed, in3, d, ws_weighed), EvalStatus::kOk);
          EXPECT_EQ(object_at(force, pos, w, kStiff, d), ws_weighed.outputs[0])
              << force << " V, " << pos << " m";
        }
        const double seed_out = seed_at(force, pos, 0.0, d);
        const double soft = object_at(force, pos, kLight, kSoft, d);
        const double very_soft = object_at(force, pos, kLight, kVerySoft, d);
        EXPECT_LE(soft, seed_out + 1e-9) << force << " V, " << pos;  // never presses more
        EXPECT_LE(very_soft, soft + 1e-9) << force << " V, " << pos;
        softer += soft < seed_out - InchesToMetres(0.05);
        if (force <= 3.0)
          EXPECT_NEAR(soft, seed_at(force, pos, 1.0, d), 1e-12) << force << " V, " << pos;
        if (force <= 2.0)
          EXPECT_NEAR(very_soft, seed_at(force, pos, 2.0, d), 1e-12) << force << " V, " << pos;
        EXPECT_EQ(object_at(force, pos, kHeavy, kSoft, d), seed_out) << force << " V, " << pos;
        if (force <= 3.0)
          EXPECT_NEAR(object_at(force, pos, kHeavy, kVerySoft, d), seed_at(force, pos, 1.0, d),
                      1e-12)
              << force << " V, " << pos;
      }
  EXPECT_GT(softer, 100);
}

// The depth-input controllers (seed 6.4.2) are the seed's with the input
// shifted to the contact: ball touched at station x 28.75 in (stations 33
// in out, r_o 4.25 in), cube's face at 30.125 in (a = 2.875 in). At the
// acquisition, depth = x − contact, and the outputs agree.
TEST(EngineTest, DepthControllersAreTheSeedsShiftedToTheContact) {
  const struct {
    const char* seed;
    const char* depth;
    double contact_in;
  } pairs[] = {{"slip_ball.yaml", "slip_ball_depth.yaml", 28.75},
               {"slip_cube.yaml", "slip_cube_depth.yaml", 30.125}};
  for (const auto& p : pairs) {
    const Controller seed = LoadController(ConfigPath(p.seed));
    const Controller depth = LoadController(ConfigPath(p.depth));
    ASSERT_EQ(depth.inputs[1].name, "depth");
    EXPECT_NEAR(depth.inputs[1].min, seed.inputs[1].min - InchesToMetres(p.contact_in), 1e-12);
    EXPECT_NEAR(depth.inputs[1].max, seed.inputs[1].max - InchesToMetres(p.contact_in), 1e-12);
    Workspace ws_seed(seed), ws_depth(depth);
    const Variable& f = seed.inputs[0];
    const Variable& x = seed.inputs[1];
    for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed})
      for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) {
          const double force = f.min + (f.max - f.min) * i / 40.0;
          const double x_m = x.min + (x.max - x.min) * j / 40.0;
          const double in_seed[2] = {force, x_m};
          const double in_depth[2] = {force, x_m - InchesToMetres(p.contact_in)};
          ASSERT_EQ(Evaluate(seed, in_seed, d, ws_seed), EvalStatus::kOk);
          ASSERT_EQ(Evaluate(depth, in_depth, d, ws_depth), EvalStatus::kOk);
          EXPECT_NEAR(ws_depth.outputs[0], ws_seed.outputs[0], 1e-9)
              << p.depth << " at " << force << " V, x " << MetresToInches(x_m) << " in";
        }
  }
}

}  // namespace
}  // namespace tactus::fuzzy
