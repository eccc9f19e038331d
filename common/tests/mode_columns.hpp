#pragma once
// For the shape-mode tests of both solvers: a shape.kind = "modes" capsule under bending, and the
// value of one timeseries column of a model's row at t = 0.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/parameters.hpp"

namespace bendcap::test {

/// In the parameters P of either solver.
template <class P>
P bending_modes(std::vector<ShapeMode> modes) {
  P p;
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.shape.kind = ShapeKind::modes;
  p.shape.modes = std::move(modes);
  return p;
}

template <class Model>
double initial_column(const Model& model, const std::string& name) {
  const std::vector<std::string> columns = model.timeseries_columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::runtime_error("no column " + name);
  return model.timeseries_row(0.0, model.initial_state())[static_cast<size_t>(it - columns.begin())];
}

}  // namespace bendcap::test
