#pragma once
// Configuration: TOML text -> a solver's parameters (axisym::Params, threed::Params), strictly
// checked. The schema mirrors the parameter structs one to one: section [fluid] <->
// RunParams::fluid, key viscosity <-> FluidParams::viscosity, enum values spelled as the
// enumerators; the shared sections are common/parameters.hpp's, [discretization] the solver's.
// Every key is optional. Unknown sections or keys (a key of the other solver among them), wrong
// types, out-of-range values and combinations that make no sense for the solver are
// ConfigErrors; nothing is silently ignored or clamped.
//
// A solver's parameters P name their solver (P::solver) and the key that refines their mesh
// (P::resolution_key), and provide, beside P (found by argument-dependent lookup):
//   std::vector<ConfigField> config_fields(P&)              every key, bound (config_schema.hpp)
//   std::optional<config_detail::Problem> first_problem(const P&)   the range and combination checks
//   std::span<const std::string_view> former_keys(const P&)  keys that bendcap versions before the
//       solvers had their own discretizations wrote into every config.toml and checkpoint, which
//       this solver does not read: skipped when reading what bendcap wrote (parse_saved_config).

#include <concepts>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config_schema.hpp"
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

/// One key whose resolved value differs between two configurations, the values as to_toml writes them.
struct ConfigDifference {
  std::string key;  ///< "section.key"
  std::string before, after;
};

/// The largest configuration file load_config reads.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

template <class P>
concept SolverParams = std::derived_from<P, RunParams> && std::default_initializable<P> && requires(P& p, const P& c) {
  { P::solver } -> std::convertible_to<SolverKind>;
  { P::resolution_key } -> std::convertible_to<std::string_view>;
  { config_fields(p) } -> std::same_as<std::vector<ConfigField>>;
  { first_problem(c) } -> std::same_as<std::optional<config_detail::Problem>>;
  { former_keys(c) } -> std::convertible_to<std::span<const std::string_view>>;
};

namespace config_detail {

/// Reads `text` (named source_name in messages) and the overrides into `fields`, keys in `skipped`
/// left out, then runs `check`; the first problem is a ConfigError located in its source.
void read_config(std::string_view text, std::string_view source_name, const std::vector<std::string>& overrides,
                 const std::vector<ConfigField>& fields, std::span<const std::string_view> skipped,
                 const std::function<std::optional<Problem>()>& check);
/// The text of a configuration file; a missing or unreadable file, one that is not a regular file
/// (after following symbolic links) or one over kMaxConfigBytes is a ConfigError naming the path.
std::string read_config_file(const std::filesystem::path& file);
std::string fields_toml(const std::vector<ConfigField>& fields);
Json fields_json(const std::vector<ConfigField>& fields);
std::vector<ConfigDifference> fields_differences(const std::vector<ConfigField>& before,
                                                 const std::vector<ConfigField>& after);

}  // namespace config_detail

/// Parses TOML text (source_name is used in messages), applies overrides of the form
/// "section.key=value" (value in TOML syntax; bare words that are not TOML values, e.g.
/// kind=sphere, are taken as strings), validates for the solver of P and returns the resolved
/// parameters. output.snapshots comes back sorted ascending. Throws ConfigError.
template <SolverParams P>
P parse_config(std::string_view toml_text, std::string_view source_name, const std::vector<std::string>& overrides = {}) {
  P p;
  config_detail::read_config(toml_text, source_name, overrides, config_fields(p), {}, [&p] { return first_problem(p); });
  return p;
}

/// The same for a configuration bendcap wrote (a run's config.toml, a checkpoint's): also reads
/// those of earlier versions, which held the keys of both solvers (former_keys).
template <SolverParams P>
P parse_saved_config(std::string_view toml_text, std::string_view source_name,
                     const std::vector<std::string>& overrides = {}) {
  P p;
  config_detail::read_config(toml_text, source_name, overrides, config_fields(p), former_keys(p),
                             [&p] { return first_problem(p); });
  return p;
}

/// parse_config of a file.
template <SolverParams P>
P load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  return parse_config<P>(config_detail::read_config_file(file), file.string(), overrides);
}

/// parse_saved_config of a file.
template <SolverParams P>
P load_saved_config(const std::filesystem::path& file) {
  return parse_saved_config<P>(config_detail::read_config_file(file), file.string());
}

/// Range and combination checks (also run by parse_config). Throws ConfigError
/// "section.key: what is wrong (got VALUE, expected ...)" for the first problem found.
template <SolverParams P>
void validate(const P& p) {
  if (const auto problem = first_problem(p)) throw ConfigError(problem->message());
}

/// The resolved configuration as TOML text (every key, the same schema; reads back exactly).
template <SolverParams P>
std::string to_toml(const P& p) {
  P bound = p;
  return config_detail::fields_toml(config_fields(bound));
}

/// The resolved configuration as a JSON object, {"fluid": {"viscosity": ...}, ...}.
template <SolverParams P>
Json to_json(const P& p) {
  P bound = p;
  return config_detail::fields_json(config_fields(bound));
}

/// Every key in which `after` differs from `before`, in key order.
template <SolverParams P>
std::vector<ConfigDifference> config_differences(const P& before, const P& after) {
  P a = before, b = after;
  return config_detail::fields_differences(config_fields(a), config_fields(b));
}

}  // namespace bendcap
