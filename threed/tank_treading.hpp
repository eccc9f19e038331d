#pragma once
// The tank-treading measures of the 3D timeseries (section 6.1 of [Pozrikidis2001]), which depend
// on the rows before: tt_angle, the unwrapped polar angle of one material point of the z = 0
// trace about the trace centroid; tt_frequency, the reduced frequency 4 pi / (k T) from the time
// T/2 the point took for its last half revolution; tt_frequency_orbit, the same frequency from the
// turn of every trace point since the last row (threed/orbit_frequency.hpp; simple shear only).
// A recorder is fed the rows in time order and keeps the history a checkpoint must carry.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "common/checkpoint.hpp"
#include "threed/mesh.hpp"

namespace bendcap::threed {

struct TankTreading {
  double angle = 0.0;            ///< tt_angle [rad]
  double frequency = 0.0;        ///< tt_frequency (0 until the point has made a half revolution)
  double orbit_frequency = 0.0;  ///< tt_frequency_orbit (0 in the first row and without simple shear)
};

class TankTreadingRecorder {
 public:
  /// The tracked point: the node of largest x among those at z = 0 (the octahedron's +x vertex
  /// before rotation). trace_nodes: the nodes that start on z = 0. rate: k, the flow's rate, the
  /// unit of the frequencies; simple_shear: whether to measure the orbit frequency.
  TankTreadingRecorder(const TriangleMesh& mesh, std::vector<int> trace_nodes, double rate, bool simple_shear);

  /// The measures of the row at time t (after every earlier row), the trace centroid given;
  /// records the row.
  TankTreading record(double t, const Eigen::Matrix3Xd& nodes, const Eigen::Vector2d& centroid);

  /// Into / from a checkpoint's model history ("tracked_angles", "last_row_plane"); restore throws
  /// CheckpointError for a history that does not fit.
  void save(ModelHistory& history) const;
  void restore(const ModelHistory& history);

 private:
  std::vector<int> trace_nodes_;
  double rate_;
  bool simple_shear_;
  int tracked_node_ = 0;
  std::vector<std::pair<double, double>> tracked_angles_;  // (t, unwrapped angle) per row
  double last_row_t_ = 0.0;
  Eigen::Matrix2Xd last_row_plane_;  // (x, y) of the trace nodes at the last row (none before)
};

}  // namespace bendcap::threed
