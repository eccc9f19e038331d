#include "validation/solver_configs.hpp"

#include "axisym/config.hpp"
#include "threed/config.hpp"

namespace bendcap::validation {
namespace {

SolverConfig of(const axisym::Params& p) { return {p, p.discretization.elements}; }
SolverConfig of(const threed::Params& p) { return {p, p.discretization.level}; }

}  // namespace

SolverConfig load_case(SolverKind solver, const std::filesystem::path& file, const std::vector<std::string>& sets) {
  if (solver == SolverKind::axisym) return of(load_config<axisym::Params>(file, sets));
  return of(load_config<threed::Params>(file, sets));
}

SolverConfig parse_run_config(SolverKind solver, std::string_view text, const std::string& source) {
  if (solver == SolverKind::axisym) return of(parse_saved_config<axisym::Params>(text, source));
  return of(parse_saved_config<threed::Params>(text, source));
}

SolverKind solver_kind(const std::string& name) { return name == "axisym" ? SolverKind::axisym : SolverKind::threed; }

}  // namespace bendcap::validation
