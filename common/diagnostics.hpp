#pragma once
// Shape diagnostics shared by both solvers: the timeseries.csv columns volume, area, a, b, D.

namespace bendcap {

/// volume, area, a = half the extent along x, b = largest distance from the x-axis,
/// D = |a - b| / (a + b) (Taylor deformation parameter, section 5 of [Pozrikidis2001]).
struct ShapeDiagnostics {
  double volume = 0.0;
  double area = 0.0;
  double a = 0.0;
  double b = 0.0;
  double D = 0.0;
};

/// Taylor deformation parameter |a - b| / (a + b).
inline double taylor_deformation(double a, double b) { return (a > b ? a - b : b - a) / (a + b); }

}  // namespace bendcap
