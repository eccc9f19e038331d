#pragma once
// The columns every timeseries.csv begins with, in both solvers: t, then the shape diagnostics
// volume, area, a, b, D (common/diagnostics.hpp), then the shape-mode amplitudes mode_2 .. mode_6
// (common/shape_modes.hpp). Each solver appends its own columns after them.

#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/shape_modes.hpp"

namespace bendcap {

std::vector<std::string> shape_columns();

/// The values of shape_columns() at time t for a shape with diagnostics d and surface `surface`.
std::vector<double> shape_row(double t, const ShapeDiagnostics& d, const SurfaceQuadrature& surface);

}  // namespace bendcap
