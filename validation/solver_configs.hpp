#pragma once
// The two solvers' configuration readers (axisym/config.hpp, threed/config.hpp) for the harness,
// which runs the solvers as processes and reads their cases and their runs' config.toml.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/parameters.hpp"

namespace bendcap::validation {

/// A configuration as one solver resolves it: the shared parameters, and the size of its mesh.
struct SolverConfig {
  RunParams params;
  int mesh_resolution = 0;  ///< axisym: discretization.elements; 3D: discretization.level
};

/// load_config of the solver's parameters: a case file with overrides. Throws ConfigError.
SolverConfig load_case(SolverKind solver, const std::filesystem::path& file, const std::vector<std::string>& sets);

/// parse_saved_config of the solver's parameters: a run's config.toml. Throws ConfigError.
SolverConfig parse_run_config(SolverKind solver, std::string_view text, const std::string& source);

/// "axisym" or "3d", as the harness names the solvers, as a SolverKind.
SolverKind solver_kind(const std::string& name);

}  // namespace bendcap::validation
