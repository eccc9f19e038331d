#pragma once
// The 3D solver's configuration schema and checks (the reader is common/config.hpp:
// parse_config<threed::Params>, load_config<threed::Params>, ...).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "common/config.hpp"
#include "threed/parameters.hpp"

namespace bendcap::threed {

/// Every key of the 3D solver, bound to p.
std::vector<ConfigField> config_fields(Params& p);
/// The first failed range or combination check, if any.
std::optional<config_detail::Problem> first_problem(const Params& p);
/// The axisym keys that bendcap wrote into every run's configuration before the solvers had their
/// own discretizations: skipped when reading a configuration bendcap wrote.
std::span<const std::string_view> former_keys(const Params& p);

}  // namespace bendcap::threed
