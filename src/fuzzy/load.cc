#include "tactus/fuzzy/load.h"

#include <algorithm>
#include <sstream>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"

namespace tactus::fuzzy {
namespace {

using config::Field;

std::string List(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Typos in a key would otherwise be silently ignored.
void CheckKeys(const Field& f, const std::vector<std::string>& allowed) {
  if (!f.IsMap()) f.Fail("expected a map");
  for (const std::string& key : f.Keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      f[key].Fail("unknown field '" + key + "' (allowed: " + List(allowed) + ")");
    }
  }
}

// A variable's range key fixes its unit: `range` (dimensionless), `range_m` /
// `range_in`, `range_rad` / `range_deg`, `range_v`, `range_n` / `range_lbf`,
// `range_m_per_v` / `range_mm_per_v`.
// Every other number of the variable is written in that same unit.
struct Scale {
  double to_si = 1.0;
  std::string si_unit;
  std::string key;
};

const std::vector<std::string> kRangeKeys = {"range",     "range_m",   "range_in",
                                             "range_rad", "range_deg", "range_v",
                                             "range_mv",  "range_n",   "range_lbf",
                                             "range_m_per_v", "range_mm_per_v"};

Scale ReadRange(const Field& v, double* min, double* max) {
  auto q = config::FindQuantity(v, "range",
                                {config::kNoUnit, config::kLengthUnits, config::kAngleUnits,
                                 config::kVoltageUnits, config::kForceUnits,
                                 config::kCompliancePerVoltUnits});
  if (!q)
    v.Fail(
        "missing range: give 'range' (dimensionless) or a unit form (range_m, range_in, range_v, "
        "...)");
  const auto r = q->field.Numbers<2>();
  if (!(r[0] < r[1])) {
    std::ostringstream msg;
    msg << "empty range [" << r[0] << ", " << r[1]
        << "]: the first number must be below the second";
    q->field.Fail(msg.str());
  }
  Scale s{q->to_si, std::string(q->si_unit), q->field.path()};
  *min = r[0] * s.to_si;
  *max = r[1] * s.to_si;
  return s;
}

const std::vector<std::string> kShapes = {"triangle", "trapezoid", "left_shoulder",
                                          "right_shoulder", "points"};

MembershipFunction ReadShape(const Field& t, const Scale& scale) {
  const std::string shape = t["shape"].OneOf(kShapes);
  const bool peak_span = t.Has("peak") || t.Has("span");
  auto peak = [&] { return t["peak"].Number() * scale.to_si; };
  auto span = [&] {
    const double s = t["span"].Number();
    if (!(s > 0.0)) t["span"].Fail("span must be positive");
    return s * scale.to_si;
  };
  auto vertices = [&](std::size_t n) {
    const Field v = t["vertices"];
    std::vector<double> x;
    if (n == 2) {
      const auto a = v.Numbers<2>();
      x.assign(a.begin(), a.end());
    } else if (n == 3) {
      const auto a = v.Numbers<3>();
      x.assign(a.begin(), a.end());
    } else {
      const auto a = v.Numbers<4>();
      x.assign(a.begin(), a.end());
    }
    for (std::size_t i = 1; i < n; ++i)
      if (x[i] < x[i - 1]) v.Fail("vertices must not decrease");
    for (double& xi : x) xi *= scale.to_si;
    return x;
  };
  try {
    if (shape == "points") {
      const Field p = t["points"];
      if (!p.IsSequence() || p.Size() == 0) p.Fail("expected a list of [x, membership] pairs");
      std::vector<Knot> knots;
      for (std::size_t i = 0; i < p.Size(); ++i) {
        const auto xy = p.At(i).Numbers<2>();
        knots.push_back({xy[0] * scale.to_si, xy[1]});
      }
      if (knots.size() > kMaxKnots) p.Fail("at most " + std::to_string(kMaxKnots) + " points");
      return MembershipFunction::FromKnots(knots.data(), knots.size());
    }
    if (shape == "trapezoid") {
      const auto x = vertices(4);
      return MembershipFunction::Trapezoid(x[0], x[1], x[2], x[3]);
    }
    if (shape == "triangle") {
      if (peak_span) return MembershipFunction::SeedInterior(peak(), span());
      const auto x = vertices(3);
      return MembershipFunction::Triangle(x[0], x[1], x[2]);
    }
    if (shape == "left_shoulder") {
      if (peak_span) return MembershipFunction::SeedLeftExterior(peak(), span());
      const auto x = vertices(2);
      if (!(x[0] < x[1])) t["vertices"].Fail("a shoulder needs two different vertices");
      return MembershipFunction::LeftShoulder(x[0], x[1]);
    }
    // right_shoulder
    if (peak_span) return MembershipFunction::SeedRightExterior(peak(), span());
    const auto x = vertices(2);
    if (!(x[0] < x[1])) t["vertices"].Fail("a shoulder needs two different vertices");
    return MembershipFunction::RightShoulder(x[0], x[1]);
  } catch (const InvalidArgument& e) {
    t.Fail(e.what());
  }
}

std::vector<std::string> ReadNames(const Field& f) {
  if (!f.IsSequence() || f.Size() == 0) f.Fail("expected a list of term names");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < f.Size(); ++i) names.push_back(f.At(i).String());
  return names;
}

Variable ReadVariable(const Field& v) {
  CheckKeys(v, [] {
    std::vector<std::string> keys = {"name", "terms", "evenly_spaced"};
    keys.insert(keys.end(), kRangeKeys.begin(), kRangeKeys.end());
    return keys;
  }());
  Variable var;
  var.name = v["name"].String();
  const Scale scale = ReadRange(v, &var.min, &var.max);
  var.unit = scale.si_unit;
  const bool has_terms = v.Has("terms");
  const bool has_even = v.Has("evenly_spaced");
  if (has_terms == has_even)
    v.Fail(
        "give exactly one of 'terms' (explicit shapes) or 'evenly_spaced' (term names, built from "
        "the range)");
  if (has_even) {
    const Field e = v["evenly_spaced"];
    const auto names = ReadNames(e);
    if (names.size() < 2) e.Fail("need at least 2 terms");
    try {
      var.terms = EvenlySpacedTerms(names, var.min, var.max);
    } catch (const InvalidArgument& err) {
      e.Fail(err.what());
    }
  } else {
    const Field terms = v["terms"];
    if (!terms.IsSequence() || terms.Size() == 0) terms.Fail("expected a non-empty list of terms");
    for (std::size_t i = 0; i < terms.Size(); ++i) {
      const Field t = terms.At(i);
      CheckKeys(t, {"name", "shape", "peak", "span", "vertices", "points"});
      Term term{t["name"].String(), ReadShape(t, scale), 0.0};
      if (var.TermIndex(term.name)) t["name"].Fail("term '" + term.name + "' given twice");
      var.terms.push_back(std::move(term));
    }
  }
  return var;
}

std::vector<std::string> TermNames(const Variable& v) {
  std::vector<std::string> names;
  for (const Term& t : v.terms) names.push_back(t.name);
  return names;
}

std::vector<std::string> VariableNames(const std::vector<Variable>& vs) {
  std::vector<std::string> names;
  for (const Variable& v : vs) names.push_back(v.name);
  return names;
}

std::size_t FindVariable(const std::vector<Variable>& vars, const Field& name_field,
                         const char* role) {
  const std::string name = name_field.String();
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == name) return i;
  name_field.Fail(std::string("unknown ") + role + " '" + name + "' (" + role +
                  "s: " + List(VariableNames(vars)) + ")");
}

std::size_t FindTerm(const Variable& v, const Field& term_field) {
  const std::string name = term_field.String();
  if (auto t = v.TermIndex(name)) return *t;
  term_field.Fail("unknown term '" + name + "' of '" + v.name + "' (terms: " + List(TermNames(v)) +
                  ")");
}

// Clauses "variable: term" of a map, e.g. {force: low, x: small}.
std::vector<Clause> ReadClauses(const Field& f, const std::vector<Variable>& vars,
                                const char* role) {
  if (!f.IsMap() || f.Size() == 0) f.Fail(std::string("expected a map of ") + role + ": term");
  std::vector<Clause> clauses;
  for (const std::string& key : f.Keys()) {
    const Field term = f[key];
    std::size_t var = 0;
    bool found = false;
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (vars[i].name == key) {
        var = i;
        found = true;
      }
    if (!found)
      term.Fail(std::string("unknown ") + role + " '" + key + "' (" + role +
                "s: " + List(VariableNames(vars)) + ")");
    clauses.push_back(Clause{var, FindTerm(vars[var], term)});
  }
  return clauses;
}

void ReadRuleTable(const Field& table, Controller* c) {
  CheckKeys(table, {"rows", "columns", "output", "cells", "weight"});
  const Field rows_f = table["rows"];
  const Field cols_f = table["columns"];
  const std::size_t rows = FindVariable(c->inputs, rows_f, "input");
  const std::size_t cols = FindVariable(c->inputs, cols_f, "input");
  if (rows == cols) cols_f.Fail("rows and columns must be two different inputs");
  const std::size_t out = FindVariable(c->outputs, table["output"], "output");
  const double weight = table.Has("weight") ? table["weight"].NumberIn(0.0, 1.0) : 1.0;
  const Variable& row_var = c->inputs[rows];
  const Variable& col_var = c->inputs[cols];
  const Field cells = table["cells"];
  if (!cells.IsMap()) cells.Fail("expected a map: one row per term of '" + row_var.name + "'");
  for (const std::string& key : cells.Keys())
    if (!row_var.TermIndex(key))
      cells[key].Fail("row '" + key + "' is not a term of '" + row_var.name +
                      "' (terms: " + List(TermNames(row_var)) + ")");
  for (std::size_t r = 0; r < row_var.terms.size(); ++r) {
    const std::string& row_name = row_var.terms[r].name;
    auto row = cells.Find(row_name);
    if (!row)
      cells.Fail("missing table row '" + row_name + "' (one row per term of '" + row_var.name +
                 "')");
    if (!row->IsSequence() || row->Size() != col_var.terms.size())
      row->Fail("expected " + std::to_string(col_var.terms.size()) + " cells, one per term of '" +
                col_var.name + "' (" + List(TermNames(col_var)) + "), got " +
                (row->IsSequence() ? std::to_string(row->Size()) : std::string("no list")));
    for (std::size_t k = 0; k < col_var.terms.size(); ++k) {
      const Field cell = row->At(k);
      if (cell.node().IsNull()) cell.Fail("missing table cell (write 'none' for no rule)");
      if (cell.String() == "none") continue;
      Rule rule;
      rule.antecedent = {Clause{rows, r}, Clause{cols, k}};
      rule.consequent = {Clause{out, FindTerm(c->outputs[out], cell)}};
      rule.weight = weight;
      rule.source = "rule_table[" + row_name + "][" + col_var.terms[k].name + "]";
      c->rules.push_back(std::move(rule));
    }
  }
}

void ReadRuleList(const Field& list, Controller* c) {
  if (!list.IsSequence()) list.Fail("expected a list of rules");
  for (std::size_t i = 0; i < list.Size(); ++i) {
    const Field r = list.At(i);
    CheckKeys(r, {"if", "then", "connective", "weight"});
    Rule rule;
    rule.antecedent = ReadClauses(r["if"], c->inputs, "input");
    rule.consequent = ReadClauses(r["then"], c->outputs, "output");
    if (r.Has("connective"))
      rule.connective =
          r["connective"].OneOf({"and", "or"}) == "and" ? Connective::kAnd : Connective::kOr;
    rule.weight = r.Has("weight") ? r["weight"].NumberIn(0.0, 1.0) : 1.0;
    rule.source = r.path();
    c->rules.push_back(std::move(rule));
  }
}

Controller Read(const Field& root) {
  CheckKeys(root, {"name", "description", "aggregation", "inputs", "outputs", "rule_table", "rules",
                   "seed_defuzzifier"});
  Controller c;
  c.name = root["name"].String();
  c.aggregation = root["aggregation"].OneOf({"maximum", "bounded_sum"}) == "maximum"
                      ? Aggregation::kMaximum
                      : Aggregation::kBoundedSum;
  for (const char* role : {"inputs", "outputs"}) {
    const Field vars = root[role];
    if (!vars.IsSequence() || vars.Size() == 0) vars.Fail("expected a non-empty list of variables");
    auto& out = std::string(role) == "inputs" ? c.inputs : c.outputs;
    for (std::size_t i = 0; i < vars.Size(); ++i) {
      Variable v = ReadVariable(vars.At(i));
      if (c.InputIndex(v.name) || c.OutputIndex(v.name))
        vars.At(i)["name"].Fail("variable '" + v.name + "' given twice");
      out.push_back(std::move(v));
    }
  }
  if (!root.Has("rule_table") && !root.Has("rules"))
    root.Fail("no rules: give 'rule_table', 'rules' or both");
  if (auto t = root.Find("rule_table")) ReadRuleTable(*t, &c);
  if (auto l = root.Find("rules")) ReadRuleList(*l, &c);
  if (c.rules.empty()) root.Fail("the rule table and list define no rule");

  c.binding_weights.assign(c.inputs.size(), 1.0);
  if (auto sd = root.Find("seed_defuzzifier")) {
    CheckKeys(*sd, {"binding_weights"});
    const Field bw = (*sd)["binding_weights"];
    if (!bw.IsMap()) bw.Fail("expected a map input: weight");
    for (const std::string& key : bw.Keys()) {
      const Field w = bw[key];
      const auto idx = c.InputIndex(key);
      if (!idx)
        w.Fail("unknown input '" + key + "' (inputs: " + List(VariableNames(c.inputs)) + ")");
      const double value = w.Number();
      if (!(value > 0.0)) w.Fail("a binding weight must be positive");
      c.binding_weights[*idx] = value;
    }
  }
  try {
    c.Finalize();
  } catch (const InvalidArgument& e) {
    root.Fail(e.what());
  }
  return c;
}

}  // namespace

Controller LoadController(const std::string& file) { return Read(Field::LoadFile(file)); }

Controller ParseController(const std::string& text, const std::string& name) {
  return Read(Field::LoadString(text, name));
}

}  // namespace tactus::fuzzy
