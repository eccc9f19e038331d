#pragma once
// What a solver gives the configuration reader (common/config.hpp): every key of its parameters,
// bound to the member that holds it (ConfigField), and its checks, built from the shared ones
// below. The shared keys and checks are those of RunParams; a solver adds its [discretization]
// and whatever else only it reads.

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/config_problem.hpp"
#include "common/parameters.hpp"

namespace bendcap {

/// An enum member, seen through its spellings.
struct EnumField {
  std::vector<std::string_view> names;           ///< every spelling, in declaration order
  std::function<std::string_view()> get;         ///< the spelling of the value
  std::function<bool(std::string_view)> set;     ///< false for a name that is no spelling
};

/// The member a key is read into.
using FieldTarget = std::variant<double*, int*, bool*, std::array<double, 3>*, std::vector<ShapeMode>*,
                                 std::vector<double>*, EnumField>;

/// One configuration key, [section] key, bound to a member of one parameters object.
struct ConfigField {
  std::string_view section;
  std::string_view key;
  FieldTarget target;
  std::string path() const { return std::string(section) + "." + std::string(key); }
};

template <class T>
FieldTarget field_target(T& member) {
  if constexpr (Spelled<T>) {
    EnumField f;
    for (const auto& s : spellings(member)) f.names.push_back(s.name);
    f.get = [&member] { return name_of(member); };
    f.set = [&member](std::string_view name) {
      for (const auto& s : spellings(member)) {
        if (s.name == name) {
          member = s.value;
          return true;
        }
      }
      return false;
    };
    return f;
  } else {
    return &member;
  }
}

/// The key section.key of `params`, named after its member so that the two cannot drift apart.
#define BENDCAP_CONFIG_FIELD(params, section, key) \
  ::bendcap::ConfigField { #section, #key, ::bendcap::field_target((params).section.key) }

namespace config_detail {

/// The sections in the order to_toml writes them; a solver's keys join their section's end.
inline constexpr std::string_view kSectionOrder[] = {"fluid", "shape",          "membrane", "bending",
                                                     "flow",  "discretization", "time",     "output"};

/// The keys of RunParams, bound to p, in the order of parameters.hpp.
std::vector<ConfigField> shared_fields(RunParams& p);

/// The first failed check of a solver's parameters p, if any: the shared checks
/// (common/config_validate.cpp) around the solver's own, in this order: physics, the solver's
/// `discretization` checks, time and output, the solver's `combination` checks, and last that
/// something moves the capsule.
std::optional<Problem> first_problem(const RunParams& p, const std::function<void(Checker&)>& discretization,
                                     const std::function<void(Checker&)>& combination);

}  // namespace config_detail
}  // namespace bendcap
