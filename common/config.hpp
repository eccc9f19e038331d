#pragma once
// Configuration: TOML text -> bendcap::RunParams, strictly checked. The schema mirrors
// common/parameters.hpp one to one: section [fluid] <-> RunParams::fluid, key viscosity <->
// FluidParams::viscosity, enum values spelled as the enumerators. Every key is optional.
// Unknown sections or keys, wrong types, out-of-range values and combinations that make no sense
// for the chosen solver are ConfigErrors; nothing is silently ignored or clamped.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/json.hpp"
#include "common/parameters.hpp"

namespace bendcap {

/// A user-facing configuration error. what() is already formatted as
/// "SOURCE:LINE: section.key: what is wrong (got VALUE, expected ...)", LINE omitted when unknown
/// (for --set overrides the source is "--set").
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses TOML text (source_name is used in messages), applies overrides of the form
/// "section.key=value" (value in TOML syntax; bare words that are not TOML values, e.g.
/// kind=sphere, are taken as strings), validates for `solver` and returns the resolved
/// parameters. output.snapshots comes back sorted ascending. Throws ConfigError.
RunParams parse_config(std::string_view toml_text, std::string_view source_name,
                       const std::vector<std::string>& overrides, SolverKind solver);

/// The largest configuration file load_config reads.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

/// Same, reading a file; a missing or unreadable file, one that is not a regular file (after
/// following symbolic links) or one over kMaxConfigBytes is a ConfigError naming the path.
RunParams load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                      SolverKind solver);

/// Range and combination checks (also called by parse_config). Throws ConfigError
/// "section.key: what is wrong (got VALUE, expected ...)" for the first problem found.
void validate(const RunParams& p, SolverKind solver);

/// The resolved configuration as TOML text (every key, the same schema; reads back exactly).
std::string to_toml(const RunParams& p);

/// One key whose resolved value differs between two configurations, the values as to_toml writes them.
struct ConfigDifference {
  std::string key;  ///< "section.key"
  std::string before, after;
};
/// Every key in which `after` differs from `before`, in key order.
std::vector<ConfigDifference> config_differences(const RunParams& before, const RunParams& after);
/// The resolved configuration as a JSON object, {"fluid": {"viscosity": ...}, ...}.
Json to_json(const RunParams& p);

/// Enum -> text, the spellings of the schema ("pozrikidis2001", "simple_shear", ...).
std::string_view name_of(ShapeKind v);
std::string_view name_of(MembraneLawKind v);
std::string_view name_of(BendingLawKind v);
std::string_view name_of(BendingReference v);
std::string_view name_of(FlowKind v);
std::string_view name_of(IntegratorKind v);
std::string_view name_of(LinearSolverKind v);
std::string_view name_of(SymmetryKind v);
std::string_view name_of(NodeMotion v);
std::string_view name_of(BendingOperator v);
std::string_view name_of(EllipticIntegrals v);
std::string_view name_of(SolverKind v);

}  // namespace bendcap
