#include "threed/load_smoothing.hpp"

#include <algorithm>

namespace bendcap::threed {

std::vector<std::vector<int>> element_neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(mesh.node_count()));
  for (int i = 0; i < mesh.node_count(); ++i) {
    std::vector<int>& around = neighbours[static_cast<size_t>(i)];
    for (const auto& [e, l] : mesh.node_elements[i])
      for (int k = 0; k < 6; ++k)
        if (k != l) around.push_back(mesh.elements[e][k]);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
  }
  return neighbours;
}

Eigen::MatrixXd smooth_over_neighbours(const std::vector<std::vector<int>>& neighbours, double alpha,
                                       const Eigen::MatrixXd& f) {
  const int n = static_cast<int>(f.cols());
  Eigen::MatrixXd out(f.rows(), n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    // The neighbours' mean, summed in place (no temporary per node).
    auto mean = out.col(i);
    mean.setZero();
    for (int j : neighbours[static_cast<size_t>(i)]) mean += f.col(j);
    mean /= static_cast<double>(neighbours[static_cast<size_t>(i)].size());
    mean = f.col(i) + alpha * (mean - f.col(i));
  }
  return out;
}

}  // namespace bendcap::threed
