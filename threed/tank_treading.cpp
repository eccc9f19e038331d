#include "threed/tank_treading.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "threed/orbit_frequency.hpp"

namespace bendcap::threed {

TankTreadingRecorder::TankTreadingRecorder(const TriangleMesh& mesh, std::vector<int> trace_nodes, double rate,
                                           bool simple_shear)
    : trace_nodes_(std::move(trace_nodes)), rate_(rate), simple_shear_(simple_shear) {
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d p = mesh.nodes.col(i);
    if (std::abs(p(2)) < 1e-12 && p(0) > mesh.nodes(0, tracked_node_)) tracked_node_ = i;
  }
}

TankTreading TankTreadingRecorder::record(double t, const Eigen::Matrix3Xd& nodes, const Eigen::Vector2d& centroid) {
  TankTreading out;
  // Unwrap the tracked point's polar angle about the centroid by continuity with the last row.
  const Eigen::Vector2d r = nodes.col(tracked_node_).head<2>() - centroid;
  const double previous = tracked_angles_.empty() ? 0.0 : tracked_angles_.back().second;
  const double angle = previous + std::remainder(std::atan2(r(1), r(0)) - previous, 2.0 * std::numbers::pi);
  tracked_angles_.emplace_back(t, angle);
  out.angle = angle;
  // The last half revolution: the time t* when the point was at angle +- pi, interpolated between
  // rows. A stationary shape in simple shear is symmetric under x -> -x, so a half revolution takes
  // T/2 exactly from any starting point: 4 pi / (k T) = 2 pi / (k (t - t*)).
  for (size_t j = tracked_angles_.size() - 1; j-- > 0;) {
    const double swept = std::abs(angle - tracked_angles_[j].second);
    if (swept < std::numbers::pi) continue;
    const auto& [t_j, angle_j] = tracked_angles_[j];
    const auto& [t_k, angle_k] = tracked_angles_[j + 1];
    const double swept_k = std::abs(angle - angle_k);  // < pi
    const double t_star = t_k + (t_j - t_k) * (std::numbers::pi - swept_k) / (swept - swept_k);
    out.frequency = 2.0 * std::numbers::pi / (rate_ * (t - t_star));
    break;
  }
  // The same frequency from the motion of every trace point since the last row (simple shear only).
  Eigen::Matrix2Xd plane(2, static_cast<Eigen::Index>(trace_nodes_.size()));
  for (size_t i = 0; i < trace_nodes_.size(); ++i) plane.col(static_cast<Eigen::Index>(i)) = nodes.col(trace_nodes_[i]).head<2>();
  if (simple_shear_ && last_row_plane_.cols() == plane.cols())
    out.orbit_frequency = orbit_frequency(last_row_plane_, plane, t - last_row_t_, centroid, rate_);
  last_row_t_ = t;
  last_row_plane_ = plane;
  return out;
}

void TankTreadingRecorder::save(ModelHistory& h) const {
  std::vector<double>& angles = h["tracked_angles"];
  for (const auto& [t, angle] : tracked_angles_) angles.insert(angles.end(), {t, angle});
  std::vector<double>& plane = h["last_row_plane"];
  if (last_row_plane_.cols() > 0) {
    plane.push_back(last_row_t_);
    plane.insert(plane.end(), last_row_plane_.data(), last_row_plane_.data() + last_row_plane_.size());
  }
}

void TankTreadingRecorder::restore(const ModelHistory& history) {
  const auto angles = history.find("tracked_angles");
  if (angles == history.end()) throw CheckpointError("the checkpoint holds no 3D model history 'tracked_angles'");
  if (angles->second.size() % 2 != 0) throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
  // Checkpoints written before tt_frequency_orbit have no last row: the first row after it reads 0.
  const auto plane = history.find("last_row_plane");
  const Eigen::Index plane_size = 2 * static_cast<Eigen::Index>(trace_nodes_.size());
  if (plane != history.end() && !plane->second.empty()) {
    if (plane->second.size() != 1 + static_cast<size_t>(plane_size))
      throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
    last_row_t_ = plane->second[0];
    last_row_plane_ = Eigen::Map<const Eigen::Matrix2Xd>(plane->second.data() + 1, 2, plane_size / 2);
  } else {
    last_row_plane_.resize(2, 0);
  }
  tracked_angles_.clear();
  for (std::size_t i = 0; i < angles->second.size(); i += 2) tracked_angles_.emplace_back(angles->second[i], angles->second[i + 1]);
}

}  // namespace bendcap::threed
