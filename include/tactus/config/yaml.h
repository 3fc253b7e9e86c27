#pragma once
/// @file
/// Reading YAML config with errors that name the file, the line, the field
/// path and the value; units converted to SI at this edge (`x_m` or `x_in`,
/// `x_rad` or `x_deg`; docs/notation.md). Set-up code only (throws, allocates).

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tactus/core/types.h"
#include "tactus/core/units.h"

namespace tactus::config {

/// A node of a loaded YAML document together with where it came from. Its
/// errors read e.g.
///   `config/testbed.yaml:14: stations[2].position_in: expected 3 numbers, got 2`.
class Field {
 public:
  Field(YAML::Node node, std::string file, std::string path);

  /// Loads a whole file. @throws ConfigError if it is missing or not YAML.
  static Field LoadFile(const std::string& file);
  /// Parses YAML text; `name` stands for the file in messages.
  static Field LoadString(const std::string& text, const std::string& name);

  /// Required child of a map. @throws ConfigError naming the missing key.
  Field operator[](std::string_view key) const;
  /// Child of a map, or nothing when absent.
  std::optional<Field> Find(std::string_view key) const;
  bool Has(std::string_view key) const;

  /// Element i of a sequence. @throws ConfigError if out of range.
  Field At(std::size_t i) const;
  /// Number of elements of a sequence (or entries of a map).
  std::size_t Size() const;
  bool IsSequence() const;
  bool IsMap() const;
  /// Keys of a map, in file order.
  std::vector<std::string> Keys() const;

  /// A finite number. @throws ConfigError for text, NaN or Inf.
  double Number() const;
  /// A finite number in [lo, hi].
  double NumberIn(double lo, double hi) const;
  /// A whole number.
  long long Integer() const;
  bool Bool() const;
  std::string String() const;
  /// One of `allowed`; the message lists them.
  std::string OneOf(const std::vector<std::string>& allowed) const;
  /// The index in `allowed` of the value (OneOf's check and message).
  std::size_t IndexOf(const std::vector<std::string>& allowed) const;
  /// A sequence of exactly N finite numbers.
  template <std::size_t N>
  std::array<double, N> Numbers() const;
  std::vector<double> NumberList() const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  /// @throws ConfigError "file:line: path: what".
  [[noreturn]] void Fail(std::string_view what) const;

  /// After a loader has read what it knows: @throws ConfigError naming the first key of
  /// this map, or of a map under it, that no reader asked for (by operator[], Find, Has,
  /// Keys or a unit-suffixed quantity: a misspelt or unknown field), or that is given
  /// twice. The fields made from one loaded document share what was asked for.
  void RejectUnknownKeys() const;

 private:
  Field(YAML::Node node, std::string file, std::string path,
        std::shared_ptr<std::set<std::string>> asked);
  bool Asked(const std::string& path) const;
  void CheckKeys(const YAML::Node& node, const std::string& path, std::size_t* budget) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> asked_;  ///< paths of the fields asked for
};

/// A unit suffix a field name may carry, and the factor that takes a value
/// written in that unit to SI (`{"in", 0.0254, "m"}`). An empty suffix means
/// the bare name `x` (a dimensionless value, or one already in SI).
struct UnitSuffix {
  std::string_view suffix;
  double to_si;
  std::string_view si_unit;
};

/// Lengths: `x_m`, `x_in`.
inline constexpr std::array<UnitSuffix, 2> kLengthUnits = {
    {{"m", 1.0, "m"}, {"in", units::kMetresPerInch, "m"}}};
/// Angles: `x_rad`, `x_deg`.
inline constexpr std::array<UnitSuffix, 2> kAngleUnits = {
    {{"rad", 1.0, "rad"}, {"deg", units::kRadiansPerDegree, "rad"}}};
/// Voltages: `x_v`, `x_mv`.
inline constexpr std::array<UnitSuffix, 2> kVoltageUnits = {{{"v", 1.0, "V"}, {"mv", 1e-3, "V"}}};
/// Forces: `x_n`, `x_lbf` (1 lbf = 4.4482216152605 N, exact by definition).
inline constexpr std::array<UnitSuffix, 2> kForceUnits = {
    {{"n", 1.0, "N"}, {"lbf", 4.4482216152605, "N"}}};
/// Compliances per pad volt: `x_m_per_v`, `x_mm_per_v` (the slip controller's
/// compliance input, seed 3.9.5 / 6.4.2).
inline constexpr std::array<UnitSuffix, 2> kCompliancePerVoltUnits = {
    {{"m_per_v", 1.0, "m/V"}, {"mm_per_v", 1e-3, "m/V"}}};
/// A dimensionless value: the bare name `x`.
inline constexpr std::array<UnitSuffix, 1> kNoUnit = {{{"", 1.0, ""}}};

/// A field found under one of several unit-suffixed names.
struct QuantityField {
  Field field;
  /// Factor from the written unit to SI.
  double to_si;
  /// The written suffix ("in") and the SI unit it converts to ("m").
  std::string_view suffix;
  std::string_view si_unit;
};

/// Looks for `name_<suffix>` for every suffix of every family in `families`
/// (in that order) and returns the one present, or nothing.
/// @throws ConfigError if the quantity is given twice (`x_m` and `x_in`).
std::optional<QuantityField> FindQuantity(
    const Field& parent, std::string_view name,
    std::initializer_list<std::span<const UnitSuffix>> families);

/// Length field `name_m` or `name_in` of `parent`, in metres.
double ReadLength(const Field& parent, std::string_view name);
/// Optional length; `fallback` (metres) when neither key is present.
double ReadLength(const Field& parent, std::string_view name, double fallback);
/// Angle field `name_rad` or `name_deg`, in radians.
double ReadAngle(const Field& parent, std::string_view name);
/// Three lengths `name_m: [x, y, z]` or `name_in: [...]`, in metres.
Vector3 ReadLength3(const Field& parent, std::string_view name);
/// A 3×3 matrix given as three rows of three numbers.
Matrix3 ReadMatrix3(const Field& field);

}  // namespace tactus::config
