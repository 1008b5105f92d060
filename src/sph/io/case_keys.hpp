#pragma once
// The one table of case-file keys. Each dotted key of a case file (`fluid.density`) has one
// entry here: its type, unit, description, what values are allowed, and how to read it from
// and write it into a CaseConfig. The loader, the --set overrides, the resolved-config writer
// and the reference table of docs/config.md are all driven by this table, so a key added here
// is loadable, writable and documented at once (and a test fails until docs/config.md shows it).
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sph/simulation/case_config.hpp"

namespace sph {

// ---- the words that name enum values in case files ----

std::string_view to_string(KernelType value);
std::string_view to_string(EosType value);
std::string_view to_string(IntegratorType value);
std::string_view to_string(WallPressure value);
std::string_view to_string(LatticePlacement value);
std::string_view to_string(SceneType value);
std::string_view to_string(LatticeType value);
std::string_view to_string(DensityMethod value);
std::string_view to_string(ShiftingType value);

/// The enum value a case-file word names, or nothing if the word is not one of its words.
std::optional<KernelType> parse_kernel_type(std::string_view word);
std::optional<EosType> parse_eos_type(std::string_view word);
std::optional<IntegratorType> parse_integrator_type(std::string_view word);
std::optional<WallPressure> parse_wall_pressure(std::string_view word);
std::optional<LatticePlacement> parse_lattice_placement(std::string_view word);
std::optional<SceneType> scene_type_of_word(std::string_view word);
std::optional<LatticeType> parse_lattice_type(std::string_view word);

// ---- the key table ----

enum class KeyType {
  number,   ///< a float (an integer is accepted and converted)
  integer,  ///< a non-negative integer
  vector2,  ///< an array of two numbers
  word,     ///< a string from a fixed list of choices
  boolean,  ///< true or false
};

/// What a key holds, one alternative per KeyType (in that order).
using KeyValue = std::variant<double, std::uint64_t, std::array<double, 2>, std::string, bool>;

/// The allowed interval of a number key (and of each component of a vector2 key). NaN is
/// never allowed; an infinity only where `infinity_allowed` (and then only +inf).
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< true: value > min; false: value >= min
  double max = std::numeric_limits<double>::infinity();
  bool max_open = false;  ///< true: value < max; false: value <= max
  bool infinity_allowed = false;
};

struct CaseKey {
  std::string name;  ///< dotted key, "<table>.<key>"; equals the CaseConfig member path
  KeyType type;
  std::string unit;                  ///< in the paper's reduced units; empty if dimensionless
  std::string description;           ///< one line
  Bounds bounds;                     ///< number and vector2 keys
  std::vector<std::string> choices;  ///< word keys, in the enum's order
  std::function<KeyValue(const CaseConfig&)> get;
  /// Stores a value already accepted by check_value (and of this key's type).
  std::function<void(CaseConfig&, const KeyValue&)> set;

  std::string_view table() const;  ///< "fluid" for "fluid.density"
  std::string_view leaf() const;   ///< "density" for "fluid.density"
};

/// Every key, grouped by table in the order tables appear in CaseConfig.
const std::vector<CaseKey>& case_keys();

/// The tables ("domain", "fluid", ...) in order, and all key names in order.
const std::vector<std::string>& case_tables();
const std::vector<std::string>& case_key_names();

/// The key with this dotted name, or nullptr.
const CaseKey* find_case_key(std::string_view name);

/// What a key allows, as a phrase that reads after "must be": "> 0", "in [0, 0.5)",
/// ">= 1 or inf", "one of \"euler\", \"symplectic_euler\"", "an integer >= 0".
std::string allowed_values(const CaseKey& key);

/// Checks a value of the key's type against its bounds or choices. Returns the problem,
/// phrased to follow the key name ("must be > 0, got -1.0"), or nothing when it is allowed.
std::optional<std::string> check_value(const CaseKey& key, const KeyValue& value);

/// A value as TOML text that reads back to exactly the same value: shortest round-trip
/// decimal for doubles with ".0" added to integral ones so that they stay floats, `inf`,
/// `[a, b]`, quoted strings.
std::string toml_value_text(const KeyValue& value);
std::string toml_number_text(double value);

/// The reference table of docs/config.md (Markdown), one row per key with its default taken
/// from CaseConfig{}.
std::string case_keys_markdown();

}  // namespace sph
