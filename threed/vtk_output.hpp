#pragma once
// ParaView output of the 3D capsule: a VTK XML UnstructuredGrid (.vtu, ASCII) of the six-node
// curved triangles of mesh.hpp as VTK_QUADRATIC_TRIANGLE cells, with nodal fields as PointData
// and the snapshot's time as the field data TimeValue; and the collection (.pvd) that lists a
// run's snapshots with their times, so that ParaView plays them as a time series.
//
// VTK_QUADRATIC_TRIANGLE (cell type 22) orders its points as the 3 vertices, then the mid-edge
// nodes of edges 0-1, 1-2, 2-0: the local node order of mesh.hpp, so element connectivity is
// written unchanged. ParaView draws the cells curved (raise "Nonlinear Subdivision Level").

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// One nodal field: `components` values per node, node-major
/// (values[node * components + c]); components is 1 (scalar), 3 (vector) or 9 (a 3 x 3 tensor,
/// row-major, which ParaView reads as a tensor).
struct NodeField {
  std::string name;            ///< array name shown by ParaView; non-empty, unique per file
  int components = 1;          ///< 1, 3 or 9
  std::vector<double> values;  ///< [components * n_nodes], node-major
};

/// The .vtu document (XML text) of the mesh and its fields; what write_vtu writes.
/// Throws std::invalid_argument naming the field when a field has an empty or repeated name,
/// a component count other than 1, 3, 9, or values.size() != components * mesh.node_count();
/// when a field value or node position is not finite (VTK's ASCII reader cannot read nan or
/// inf: it would drop the rest of the array), naming the field and node; and when an element
/// holds a node index outside [0, node_count). Numbers are written as the shortest text that
/// reads back exactly.
std::string vtu_document(const TriangleMesh& mesh, const std::vector<NodeField>& fields);

/// Writes vtu_document(mesh, fields) to `path` atomically (common/output.hpp
/// write_file_atomic; an OutputError names the path on failure). Throws as vtu_document.
void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh,
               const std::vector<NodeField>& fields);

/// The same for the mesh's connectivity with other node positions `nodes` [3 x n_nodes]
/// (a deformed capsule), with the time as field data TimeValue when given; throws
/// std::invalid_argument unless nodes.cols() == mesh.node_count().
std::string vtu_document(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes,
                         const std::vector<NodeField>& fields, std::optional<double> time = {});
void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh,
               const Eigen::Matrix3Xd& nodes, const std::vector<NodeField>& fields,
               std::optional<double> time = {});

/// A ParaView collection (.pvd): the data sets `steps` (time, file name relative to the .pvd).
std::string pvd_document(const std::vector<std::pair<double, std::string>>& steps);

/// Rewrites DIR/NAME.pvd atomically to list every DIR/NAME_tT.vtu in the order of the time T
/// in its name (snapshot_stamp), each with that time: called after each snapshot, so the
/// collection also holds the snapshots of earlier invocations of a restarted run.
void write_snapshot_collection(const std::filesystem::path& dir, const std::string& name);

}  // namespace bendcap::threed
