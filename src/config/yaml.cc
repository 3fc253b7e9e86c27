#include "tactus/config/yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tactus/core/error.h"
#include "tactus/core/units.h"

namespace tactus::config {
namespace {

std::string Join(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  std::string out(path);
  out += '.';
  out += key;
  return out;
}

// A node as short flow text for messages, e.g. "[1, 2]". Bounded: it stops at 60 characters,
// so a node shared through aliases (a "billion laughs") costs no more than a plain one.
void AppendFlow(const YAML::Node& node, std::string* out) {
  constexpr std::size_t kLimit = 60;
  if (out->size() > kLimit) return;
  if (node.IsScalar()) {
    *out += node.Scalar();
  } else if (node.IsSequence() || node.IsMap()) {
    *out += node.IsSequence() ? '[' : '{';
    bool first = true;
    for (const auto& item : node) {
      if (out->size() > kLimit) return;
      if (!first) *out += ", ";
      first = false;
      if (node.IsSequence()) {
        AppendFlow(item, out);
      } else {
        AppendFlow(item.first, out);
        *out += ": ";
        AppendFlow(item.second, out);
      }
    }
    *out += node.IsSequence() ? ']' : '}';
  }
}

std::string ValueText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(nothing)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  std::string text;
  AppendFlow(node, &text);
  for (char& c : text)
    if (c == '\n') c = ' ';
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// yaml-cpp 0.7 falls over on some hostile input before it can say so: flow collections nested
// 50,000 deep (100 KB) take 2.4 GB and 3 s, 200,000 deep 15 GB and then std::bad_alloc. So the
// text is checked first: at most kMaxYamlBytes, flow collections at most kMaxFlowDepth deep
// (block nesting yaml-cpp refuses by itself, fast). Quotes and comments are skipped roughly;
// the bounds are far above any real file, so a rough count cannot refuse one.
constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 20;
constexpr int kMaxFlowDepth = 64;

void GuardBeforeParsing(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw ConfigError(name + ": " + std::to_string(text.size()) +
                      " bytes: a config file may be at most 1 MiB (refused before parsing)");
  int depth = 0;
  int line = 1;
  char quote = 0;
  bool comment = false;
  char previous = '\n';
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      comment = false;
      if (quote == '\'') quote = 0;  // a plain scalar's apostrophe: not really a quote
    } else if (comment) {
    } else if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '#' && (previous == ' ' || previous == '\t' || previous == '\n')) {
      comment = true;
    } else if ((c == '"' || c == '\'') &&
               (previous == ' ' || previous == '\n' || previous == '[' || previous == '{' ||
                previous == ',' || previous == ':')) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth)
        throw ConfigError(name + ":" + std::to_string(line) + ": lists or maps nested more than " +
                          std::to_string(kMaxFlowDepth) + " deep (refused before parsing)");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    previous = c;
  }
}

}  // namespace

Field::Field(YAML::Node node, std::string file, std::string path)
    : Field(std::move(node), std::move(file), std::move(path),
            std::make_shared<std::set<std::string>>()) {}

Field::Field(YAML::Node node, std::string file, std::string path,
             std::shared_ptr<std::set<std::string>> asked)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      asked_(std::move(asked)) {}

Field Field::LoadFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file + ": cannot open file");
  std::string text(kMaxYamlBytes + 1, '\0');  // one byte more than allowed: the guard's cue
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return LoadString(text, file);
}

Field Field::LoadString(const std::string& text, const std::string& name) {
  GuardBeforeParsing(text, name);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(name + ": top level must be a map of fields");
    return Field(root, name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

void Field::Fail(std::string_view what) const {
  std::ostringstream msg;
  msg << file_;
  if (node_.IsDefined() && node_.Mark().line >= 0) msg << ':' << node_.Mark().line + 1;
  msg << ": " << (path_.empty() ? std::string("(top level)") : path_) << ": " << what;
  throw ConfigError(msg.str());
}

Field Field::operator[](std::string_view key) const {
  if (!node_.IsMap()) Fail("expected a map with field '" + std::string(key) + "'");
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) Fail("missing required field '" + std::string(key) + "'");
  std::string path = Join(path_, key);
  asked_->insert(path);
  return Field(child, file_, std::move(path), asked_);
}

std::optional<Field> Field::Find(std::string_view key) const {
  if (!node_.IsMap()) return std::nullopt;
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) return std::nullopt;
  std::string path = Join(path_, key);
  asked_->insert(path);
  return Field(child, file_, std::move(path), asked_);
}

bool Field::Has(std::string_view key) const { return Find(key).has_value(); }

Field Field::At(std::size_t i) const {
  if (!node_.IsSequence()) Fail("expected a list, got " + ValueText(node_));
  if (i >= node_.size())
    Fail("index " + std::to_string(i) + " out of range (" + std::to_string(node_.size()) +
         " elements)");
  std::string path = path_ + "[" + std::to_string(i) + "]";
  asked_->insert(path);
  return Field(node_[i], file_, std::move(path), asked_);
}

std::size_t Field::Size() const { return node_.size(); }
bool Field::IsSequence() const { return node_.IsSequence(); }
bool Field::IsMap() const { return node_.IsMap(); }

std::vector<std::string> Field::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) {
    // A complex key ("? [a, b]") is YAML, not a field name (yaml-cpp would throw its own type).
    if (!kv.first.IsScalar())
      Field(kv.first, file_, path_, asked_).Fail("a key must be a plain name, got " +
                                                  ValueText(kv.first));
    keys.push_back(kv.first.Scalar());
    asked_->insert(Join(path_, keys.back()));  // the caller reads them all
  }
  return keys;
}

bool Field::Asked(const std::string& path) const {
  // The path itself, or anything under it (a map's field, a list's element).
  const auto it = asked_->lower_bound(path);
  if (it == asked_->end()) return false;
  if (*it == path) return true;
  return it->size() > path.size() && it->compare(0, path.size(), path) == 0 &&
         ((*it)[path.size()] == '.' || (*it)[path.size()] == '[');
}

void Field::CheckKeys(const YAML::Node& node, const std::string& path,
                      std::size_t* budget) const {
  // Aliases share nodes, so a small file can describe an exponentially large tree.
  if ((*budget)-- == 0)
    Fail("more than 100,000 nodes to check (aliases nested into a huge tree?)");
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      if (node[i].IsMap()) CheckKeys(node[i], path + "[" + std::to_string(i) + "]", budget);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : ValueText(kv.first);
    const std::string child = Join(path, key);
    const Field at(kv.first, file_, child, asked_);
    if (!seen.insert(key).second) at.Fail("given twice");
    if (!Asked(child)) {
      at.Fail(path.empty() ? "unknown field (not read by this program: misspelt?)"
                           : "unknown field of '" + path + "' (not read by this program: misspelt?)");
    }
    CheckKeys(kv.second, child, budget);
  }
}

void Field::RejectUnknownKeys() const {
  std::size_t budget = 100'000;
  CheckKeys(node_, path_, &budget);
}

double Field::Number() const {
  if (!node_.IsScalar()) Fail("expected a number, got " + ValueText(node_));
  double value = 0.0;
  try {
    value = node_.as<double>();
  } catch (const YAML::Exception&) {
    Fail("expected a number, got " + ValueText(node_));
  }
  if (!std::isfinite(value)) Fail("expected a finite number, got " + ValueText(node_));
  return value;
}

double Field::NumberIn(double lo, double hi) const {
  const double value = Number();
  if (value < lo || value > hi) {
    std::ostringstream msg;
    msg << "value " << value << " is outside the allowed range [" << lo << ", " << hi << "]";
    Fail(msg.str());
  }
  return value;
}

long long Field::Integer() const {
  if (!node_.IsScalar()) Fail("expected a whole number, got " + ValueText(node_));
  try {
    return node_.as<long long>();
  } catch (const YAML::Exception&) {
    Fail("expected a whole number, got " + ValueText(node_));
  }
}

bool Field::Bool() const {
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    Fail("expected true or false, got " + ValueText(node_));
  }
}

std::string Field::String() const {
  if (!node_.IsScalar()) Fail("expected text, got " + ValueText(node_));
  return node_.Scalar();
}

std::string Field::OneOf(const std::vector<std::string>& allowed) const {
  const std::string value = String();
  for (const auto& a : allowed)
    if (a == value) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail("value '" + value + "' is not one of: " + list);
}

std::size_t Field::IndexOf(const std::vector<std::string>& allowed) const {
  const std::string value = OneOf(allowed);
  return static_cast<std::size_t>(std::find(allowed.begin(), allowed.end(), value) -
                                  allowed.begin());
}

std::vector<double> Field::NumberList() const {
  if (!node_.IsSequence()) Fail("expected a list of numbers, got " + ValueText(node_));
  std::vector<double> values;
  for (std::size_t i = 0; i < node_.size(); ++i) values.push_back(At(i).Number());
  return values;
}

template <std::size_t N>
std::array<double, N> Field::Numbers() const {
  if (!node_.IsSequence() || node_.size() != N)
    Fail("expected " + std::to_string(N) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) : ValueText(node_)));
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) values[i] = At(i).Number();
  return values;
}

template std::array<double, 2> Field::Numbers<2>() const;
template std::array<double, 3> Field::Numbers<3>() const;
template std::array<double, 4> Field::Numbers<4>() const;
template std::array<double, 6> Field::Numbers<6>() const;

std::optional<QuantityField> FindQuantity(
    const Field& parent, std::string_view name,
    std::initializer_list<std::span<const UnitSuffix>> families) {
  std::optional<QuantityField> found;
  for (const auto& family : families) {
    for (const UnitSuffix& unit : family) {
      std::string key(name);
      if (!unit.suffix.empty()) key += "_" + std::string(unit.suffix);
      if (auto f = parent.Find(key)) {
        if (found)
          parent.Fail("give '" + std::string(name) + "' once, in one unit, not as both '" +
                      found->field.path() + "' and '" + f->path() + "'");
        found.emplace(QuantityField{*f, unit.to_si, unit.suffix, unit.si_unit});
      }
    }
  }
  return found;
}

namespace {

// Finds `name_<suffix>` for exactly one of the given unit suffixes.
std::optional<std::pair<Field, double>> FindWithUnit(const Field& parent, std::string_view name,
                                                     std::span<const UnitSuffix> units) {
  auto f = FindQuantity(parent, name, {units});
  if (!f) return std::nullopt;
  return std::make_pair(f->field, f->to_si);
}

}  // namespace

double ReadLength(const Field& parent, std::string_view name) {
  auto f = FindWithUnit(parent, name, kLengthUnits);
  if (!f)
    parent.Fail("missing length '" + std::string(name) + "_m' (or '" + std::string(name) + "_in')");
  return f->first.Number() * f->second;
}

double ReadLength(const Field& parent, std::string_view name, double fallback) {
  auto f = FindWithUnit(parent, name, kLengthUnits);
  return f ? f->first.Number() * f->second : fallback;
}

double ReadAngle(const Field& parent, std::string_view name) {
  auto f = FindWithUnit(parent, name, kAngleUnits);
  if (!f)
    parent.Fail("missing angle '" + std::string(name) + "_rad' (or '" + std::string(name) +
                "_deg')");
  return f->first.Number() * f->second;
}

Vector3 ReadLength3(const Field& parent, std::string_view name) {
  auto f = FindWithUnit(parent, name, kLengthUnits);
  if (!f)
    parent.Fail("missing position '" + std::string(name) + "_m' (or '" + std::string(name) +
                "_in')");
  const auto v = f->first.Numbers<3>();
  return Vector3(v[0], v[1], v[2]) * f->second;
}

Matrix3 ReadMatrix3(const Field& field) {
  if (!field.IsSequence() || field.Size() != 3) field.Fail("expected 3 rows of 3 numbers");
  Matrix3 M;
  for (std::size_t r = 0; r < 3; ++r) {
    const auto row = field.At(r).Numbers<3>();
    for (std::size_t c = 0; c < 3; ++c)
      M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
  }
  return M;
}

}  // namespace tactus::config
