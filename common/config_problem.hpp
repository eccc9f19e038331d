#pragma once
// Internal to the configuration code (common/config*.cpp and the solvers' config.cpp): a problem
// with a configuration before it is located in a source, the values as TOML text, and the
// collector of the range and combination checks.

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string_view>
#include <string>
#include <type_traits>

#include "common/json.hpp"
#include "common/parameters.hpp"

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
template <Spelled E>
std::string toml_text(E v) {
  return json_string(name_of(v));
}

/// Collects the first failed requirement of the checks.
class Checker {
 public:
  /// Records Problem{key, what, got, expected} unless `ok`, if nothing failed before.
  /// Callers write `ok` so that NaN fails it.
  void require(bool ok, std::string_view key, const std::string& got, std::string_view what,
               std::string_view expected) {
    if (ok || first_) return;
    first_ = Problem{.key = std::string(key), .what = std::string(what), .got = got,
                     .expected = std::string(expected)};
  }
  /// The common case: a value out of its range.
  template <class T>
  void in_range(bool ok, std::string_view key, const T& value, std::string_view expected) {
    require(ok, key, toml_text(value), "out of range", expected);
  }
  const std::optional<Problem>& first() const { return first_; }

 private:
  std::optional<Problem> first_;
};

inline bool positive(double v) { return std::isfinite(v) && v > 0; }
inline bool non_negative(double v) { return std::isfinite(v) && v >= 0; }
inline bool finite(double v) { return std::isfinite(v); }
template <class Pred>
bool all(std::span<const double> v, Pred pred) {
  return std::all_of(v.begin(), v.end(), pred);
}

}  // namespace bendcap::config_detail
