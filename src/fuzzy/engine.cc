#include "tactus/fuzzy/engine.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Memberships this close count as a tie for the seed's binding weight.
constexpr double kBindingTie = 1e-9;

using Line = Workspace::Line;

// ∫ and ∫y of the upper envelope of `lines` on [a, b]. The envelope of lines
// is convex; walk it from a, switching to the line that overtakes the current
// one first. Each switch strictly increases the slope, so at most n pieces.
Moments EnvelopeMoments(const Line* lines, std::size_t n, double a, double b) {
  auto value = [&](std::size_t k, double y) { return lines[k].f_a + lines[k].slope * (y - a); };
  std::size_t cur = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (lines[k].f_a > lines[cur].f_a ||
        (lines[k].f_a == lines[cur].f_a && lines[k].slope > lines[cur].slope))
      cur = k;
  }
  Moments total;
  double t = a;
  for (std::size_t piece = 0; piece <= n && t < b; ++piece) {
    double t_next = b;
    std::size_t next = cur;
    const double f_cur = value(cur, t);
    for (std::size_t k = 0; k < n; ++k) {
      if (lines[k].slope <= lines[cur].slope) continue;
      const double tk = t + (f_cur - value(k, t)) / (lines[k].slope - lines[cur].slope);
      if (tk < t_next || (tk == t_next && next != cur && lines[k].slope > lines[next].slope)) {
        t_next = std::max(tk, t);
        next = k;
      }
    }
    const Moments m = LinearMoments(t, f_cur, t_next, value(cur, t_next));
    total.area += m.area;
    total.moment += m.moment;
    t = t_next;
    cur = next;
  }
  return total;
}

// ∫ and ∫y of min(1, f) for f linear from (a, fa) to (b, fb).
Moments CappedMoments(double a, double fa, double b, double fb) {
  if (fa <= 1.0 && fb <= 1.0) return LinearMoments(a, fa, b, fb);
  if (fa >= 1.0 && fb >= 1.0) return LinearMoments(a, 1.0, b, 1.0);
  const double c = a + (1.0 - fa) / (fb - fa) * (b - a);
  const Moments l = LinearMoments(a, std::min(fa, 1.0), c, 1.0);
  const Moments r = LinearMoments(c, 1.0, b, std::min(fb, 1.0));
  return {l.area + r.area, l.moment + r.moment};
}

// Exact centroid of the aggregated set of ws.clipped[0, n) over [lo, hi].
// Returns NaN if the set has no area.
double ExactCentroid(const Variable& out, Aggregation aggregation, std::size_t n, Workspace& ws) {
  const double lo = out.min;
  const double hi = out.max;
  // Breakpoints: the range ends, every knot and every crossing of a clip
  // level inside the range. Between two of them every clipped term is linear.
  std::size_t nb = 0;
  double* bp = ws.breakpoints.data();
  bp[nb++] = lo;
  bp[nb++] = hi;
  for (std::size_t k = 0; k < n; ++k) {
    const MembershipFunction& mu = out.terms[ws.clipped[k].term].mu;
    const double h = ws.clipped[k].height;
    for (std::size_t i = 0; i < mu.size(); ++i) {
      const Knot& p = mu.knot(i);
      if (p.x > lo && p.x < hi) bp[nb++] = p.x;
      if (i + 1 < mu.size()) {
        const Knot& q = mu.knot(i + 1);
        if ((p.mu - h) * (q.mu - h) < 0.0) {
          const double x = p.x + (h - p.mu) / (q.mu - p.mu) * (q.x - p.x);
          if (x > lo && x < hi) bp[nb++] = x;
        }
      }
    }
  }
  std::sort(bp, bp + nb);

  Moments total;
  for (std::size_t j = 0; j + 1 < nb; ++j) {
    const double a = bp[j];
    const double b = bp[j + 1];
    const double mid = 0.5 * (a + b);
    // Two breakpoints an ulp or two apart (a clip level crossing a term
    // next to a knot) leave no room for a midpoint: the slope below would
    // be 0/0 and poison the sum. Such a sliver holds no area worth having.
    if (!(mid > a && mid < b)) continue;
    // Each clipped term is linear on (a, b): its value at a⁺ and its slope
    // from the midpoint (the value at b may belong to the next piece when a
    // term jumps there).
    double sum_a = 0.0;
    double sum_mid = 0.0;
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const MembershipFunction& mu = out.terms[ws.clipped[k].term].mu;
      const double h = ws.clipped[k].height;
      const double fa = std::min(h, mu(a));
      const double fm = std::min(h, mu(mid));
      if (aggregation == Aggregation::kBoundedSum) {
        sum_a += fa;
        sum_mid += fm;
      } else {
        ws.lines[m++] = Line{fa, (fm - fa) / (mid - a)};
      }
    }
    Moments piece;
    if (aggregation == Aggregation::kBoundedSum) {
      const double sum_b = 2.0 * sum_mid - sum_a;
      piece = CappedMoments(a, sum_a, b, sum_b);
    } else {
      piece = EnvelopeMoments(ws.lines.data(), m, a, b);
    }
    total.area += piece.area;
    total.moment += piece.moment;
  }
  if (!(total.area > 0.0)) return kNaN;
  return std::clamp(total.moment / total.area, lo, hi);
}

}  // namespace

Workspace::Workspace(const Controller& c) {
  const std::size_t n_in = c.inputs.size();
  const std::size_t n_out = c.outputs.size();
  const std::size_t n_rules = c.rules.size();
  outputs.assign(n_out, kNaN);
  output_fired.assign(n_out, 0);
  inputs_used.assign(n_in, kNaN);
  input_clamped.assign(n_in, 0);
  activation.assign(n_rules, 0.0);
  binding_input.assign(n_rules, 0);
  area_weight.assign(n_rules, 1.0);
  term_offset.assign(n_in, 0);
  std::size_t n_terms = 0;
  for (std::size_t i = 0; i < n_in; ++i) {
    term_offset[i] = n_terms;
    n_terms += c.inputs[i].terms.size();
  }
  membership.assign(n_terms, 0.0);
  std::size_t max_out_terms = 0;
  std::size_t max_knots = 0;
  for (const Variable& v : c.outputs) {
    max_out_terms = std::max(max_out_terms, v.terms.size());
    for (const Term& t : v.terms) max_knots = std::max(max_knots, t.mu.size());
  }
  // Max aggregation merges by term, bounded sum keeps one set per rule.
  const std::size_t max_sets = std::max(max_out_terms, n_rules);
  clipped.assign(max_sets, Clipped{0, 0.0});
  lines.assign(max_sets, Line{0.0, 0.0});
  term_height.assign(max_out_terms, 0.0);
  // Per set: its knots plus one level crossing per segment; plus the ends.
  breakpoints.assign(2 + max_sets * (2 * max_knots), 0.0);
}

EvalStatus Evaluate(const Controller& c, std::span<const double> inputs, Defuzzifier defuzzifier,
                    Workspace& ws) {
  const std::size_t n_in = c.inputs.size();
  auto fail = [&] {
    std::fill(ws.outputs.begin(), ws.outputs.end(), kNaN);
    std::fill(ws.output_fired.begin(), ws.output_fired.end(), std::uint8_t{0});
    return EvalStatus::kInvalidInput;
  };
  // A workspace built for another controller would be written out of bounds.
  if (ws.inputs_used.size() != n_in || ws.outputs.size() != c.outputs.size() ||
      ws.activation.size() != c.rules.size() || ws.membership.size() < ws.term_offset.size())
    return fail();
  if (inputs.size() != n_in) return fail();

  // Fuzzify.
  for (std::size_t i = 0; i < n_in; ++i) {
    const Variable& v = c.inputs[i];
    const double x = inputs[i];
    if (!std::isfinite(x)) return fail();
    const double used = std::clamp(x, v.min, v.max);
    ws.inputs_used[i] = used;
    ws.input_clamped[i] = used != x ? 1 : 0;
    double* mu = ws.membership.data() + ws.term_offset[i];
    for (std::size_t t = 0; t < v.terms.size(); ++t) mu[t] = v.terms[t].mu(used);
  }

  // Fire the rules.
  for (std::size_t r = 0; r < c.rules.size(); ++r) {
    const Rule& rule = c.rules[r];
    const bool is_and = rule.connective == Connective::kAnd;
    double strength = is_and ? 1.0 : 0.0;
    std::size_t binding = rule.antecedent.front().variable;
    for (const Clause& cl : rule.antecedent) {
      const double mu = ws.membership[ws.term_offset[cl.variable] + cl.term];
      if (is_and ? mu < strength : mu > strength) {
        strength = mu;
        binding = cl.variable;
      }
    }
    // The seed weighted a rule when the weighted input's membership *equals*
    // the implication (fuzzy_ctrl.c: `if (implication == mu_force)`), so a
    // tie counts as binding. Exact float equality made the seed's ties depend
    // on rounding (and here on the unit the input is computed in), so a tie
    // is taken to within kBindingTie.
    double area_weight = 1.0;
    for (const Clause& cl : rule.antecedent) {
      const double mu = ws.membership[ws.term_offset[cl.variable] + cl.term];
      if (std::abs(mu - strength) <= kBindingTie && c.binding_weights[cl.variable] > area_weight) {
        area_weight = c.binding_weights[cl.variable];
        binding = cl.variable;
      }
    }
    ws.activation[r] = rule.weight * strength;
    ws.binding_input[r] = binding;
    ws.area_weight[r] = area_weight;
  }

  // Defuzzify each output.
  EvalStatus status = EvalStatus::kOk;
  for (std::size_t o = 0; o < c.outputs.size(); ++o) {
    const Variable& out = c.outputs[o];
    double value = kNaN;
    if (defuzzifier == Defuzzifier::kSeed) {
      double num = 0.0;
      double den = 0.0;
      for (std::size_t r = 0; r < c.rules.size(); ++r) {
        const double h = ws.activation[r];
        if (!(h > 0.0)) continue;
        for (const Clause& cl : c.rules[r].consequent) {
          if (cl.variable != o) continue;
          const Term& term = out.terms[cl.term];
          const double area = ws.area_weight[r] * term.mu.ClippedMoments(h, out.min, out.max).area;
          num += area * term.centroid;
          den += area;
        }
      }
      if (den > 0.0) value = num / den;
    } else {
      std::size_t n = 0;
      if (c.aggregation == Aggregation::kMaximum) {
        std::fill(ws.term_height.begin(), ws.term_height.end(), 0.0);
        for (std::size_t r = 0; r < c.rules.size(); ++r)
          for (const Clause& cl : c.rules[r].consequent)
            if (cl.variable == o)
              ws.term_height[cl.term] = std::max(ws.term_height[cl.term], ws.activation[r]);
        for (std::size_t t = 0; t < out.terms.size(); ++t)
          if (ws.term_height[t] > 0.0) ws.clipped[n++] = Workspace::Clipped{t, ws.term_height[t]};
      } else {
        for (std::size_t r = 0; r < c.rules.size(); ++r) {
          if (!(ws.activation[r] > 0.0)) continue;
          for (const Clause& cl : c.rules[r].consequent)
            if (cl.variable == o) ws.clipped[n++] = Workspace::Clipped{cl.term, ws.activation[r]};
        }
      }
      if (n > 0) value = ExactCentroid(out, c.aggregation, n, ws);
    }
    ws.outputs[o] = value;
    ws.output_fired[o] = std::isnan(value) ? 0 : 1;
    if (std::isnan(value)) status = EvalStatus::kNoRuleFired;
  }
  return status;
}

const char* ToString(EvalStatus status) {
  switch (status) {
    case EvalStatus::kOk:
      return "ok";
    case EvalStatus::kNoRuleFired:
      return "no_rule_fired";
    case EvalStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

const char* ToString(Defuzzifier defuzzifier) {
  switch (defuzzifier) {
    case Defuzzifier::kExactCentroid:
      return "exact";
    case Defuzzifier::kSeed:
      return "seed";
  }
  return "unknown";
}

}  // namespace tactus::fuzzy
