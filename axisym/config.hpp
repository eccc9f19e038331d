#pragma once
// The axisymmetric solver's configuration schema and checks (the reader is common/config.hpp:
// parse_config<axisym::Params>, load_config<axisym::Params>, ...).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "axisym/parameters.hpp"
#include "common/config.hpp"

namespace bendcap::axisym {

/// Every key of the axisymmetric solver, bound to p.
std::vector<ConfigField> config_fields(Params& p);
/// The first failed range or combination check, if any.
std::optional<config_detail::Problem> first_problem(const Params& p);
/// The 3D keys that bendcap wrote into every run's configuration before the solvers had their
/// own discretizations: skipped when reading a configuration bendcap wrote.
std::span<const std::string_view> former_keys(const Params& p);

}  // namespace bendcap::axisym
