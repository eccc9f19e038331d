#include "common/timeseries_columns.hpp"

namespace bendcap {

std::vector<std::string> shape_columns() {
  std::vector<std::string> names = {"t", "volume", "area", "a", "b", "D"};
  for (int l = kFirstReportedMode; l <= kLastReportedMode; ++l) names.push_back("mode_" + std::to_string(l));
  return names;
}

std::vector<double> shape_row(double t, const ShapeDiagnostics& d, const SurfaceQuadrature& surface) {
  std::vector<double> row = {t, d.volume, d.area, d.a, d.b, d.D};
  const std::vector<double> amplitudes = degree_amplitudes(surface, kLastReportedMode);
  row.insert(row.end(), amplitudes.begin() + kFirstReportedMode, amplitudes.end());
  return row;
}

}  // namespace bendcap
