#include "common/solver_main.hpp"

namespace bendcap {
namespace {

JsonObject diagnostics_json(const ShapeDiagnostics& d) {
  JsonObject j;
  j.set("volume", d.volume).set("area", d.area).set("a", d.a).set("b", d.b).set("D", d.D);
  return j;
}

JsonObject groups_json(const DerivedGroups& g) {
  JsonObject j;
  j.set("G", g.capillary_G).set("kappa_hat", g.kappa_hat).set("lambda", g.lambda).set("bending_time", g.bending_time);
  return j;
}

}  // namespace

std::string run_summary_json(const RunParams& params, SolverKind solver, const TimeLoopReport& report) {
  JsonObject summary;
  summary.set("version", version_string())
      .set("solver", name_of(solver))
      .set_raw("config", to_json(params))
      .set("derived", groups_json(derived_groups(params)))
      .set("steps", static_cast<long long>(report.steps))
      .set("dt", report.dt)
      .set("velocity_evaluations", static_cast<long long>(report.evaluations))
      .set("wall_seconds", report.wall_seconds)
      .set("initial", diagnostics_json(report.initial))
      .set("final", diagnostics_json(report.final))
      .set("max_volume_change", report.max_volume_change);
  return summary.dump(2) + "\n";
}

void print_dry_run(const RunParams& params, SolverKind solver) {
  const DerivedGroups g = derived_groups(params);
  std::printf("# resolved configuration (%s)\n%s\n", std::string(name_of(solver)).c_str(), to_toml(params).c_str());
  std::printf("# derived groups: G = %.6g, kappa_hat = %.6g, lambda = %.6g, bending time mu a^3/kappa_B = %.6g\n",
              g.capillary_G, g.kappa_hat, g.lambda, g.bending_time);
  std::printf("# %ld steps of dt = %.6g to t_end = %.6g\n", step_count(params.time.t_end, params.time.dt),
              params.time.t_end / double(step_count(params.time.t_end, params.time.dt)), params.time.t_end);
}

}  // namespace bendcap
