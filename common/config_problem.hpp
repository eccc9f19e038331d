#pragma once
// Internal to the configuration code (config.cpp, config_validate.cpp): a problem with a
// configuration before it is located in a source, the values as TOML text, and the range and
// combination checks.

#include <optional>
#include <span>
#include <string_view>
#include <string>
#include <type_traits>

#include "common/config.hpp"
#include "common/output.hpp"

namespace bendcap::config_detail {

/// Text echoed in a message, at most kMaxEchoed characters: a longer one keeps its start and
/// says how long it was ("abc... (5000000 characters)").
inline constexpr std::size_t kMaxEchoed = 80;
inline std::string abbreviated(std::string_view s) {
  if (s.size() <= kMaxEchoed) return std::string(s);
  std::size_t cut = kMaxEchoed;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return std::string(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " characters)";
}

/// One thing wrong with a configuration, not yet located in a source. message() gives
/// "key: what (got G, expected E; did you mean 'X'?)", leaving out the empty parts.
/// Thrown by the value readers below (and caught in this file only).
struct Problem {
  std::string key;       ///< "section.key", or the bare name of a section
  std::string what;      ///< what is wrong
  std::string got = {};       ///< the offending value as text
  std::string expected = {};  ///< what would be right
  std::string hint = {};      ///< "did you mean 'X'?"

  std::string message() const {
    std::string details;
    if (!got.empty()) details = "got " + abbreviated(got);
    if (!expected.empty()) details += (details.empty() ? "" : ", ") + ("expected " + expected);
    if (!hint.empty()) details += (details.empty() ? "" : "; ") + hint;
    return abbreviated(key) + ": " + what + (details.empty() ? "" : " (" + details + ")");
  }
};

/// Values as TOML text (for to_toml and for messages about values not written by the user).
std::string toml_text(double v);
std::string toml_text(int v);
std::string toml_text(bool v);
std::string toml_text(std::span<const double> v);
std::string toml_text(const std::vector<ShapeMode>& modes);
template <class E>
  requires std::is_enum_v<E>
std::string toml_text(E v) {
  return json_string(name_of(v));
}

/// The first failed range or combination check of p for `solver`, if any.
std::optional<Problem> first_problem(const RunParams& p, SolverKind solver);

}  // namespace bendcap::config_detail
