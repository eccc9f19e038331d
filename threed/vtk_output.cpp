#include "threed/vtk_output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

#include "common/output.hpp"

namespace bendcap::threed {

namespace {

/// VTK's cell type id of the six-node (quadratic) triangle, VTK_QUADRATIC_TRIANGLE.
constexpr int kVtkQuadraticTriangle = 22;

/// Appends finite v as the shortest text that reads back exactly.
void append_number(std::string& out, double v) {
  char buf[32];
  const std::to_chars_result res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

/// Throws std::invalid_argument unless every value is finite: VTK reads ASCII arrays with
/// `istream >> double`, which stops at "nan" or "inf" and loses the rest of the array.
void check_finite(const std::string& what, const double* values, std::size_t count, int components) {
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument("write_vtu: " + what + " has a non-finite value (" +
                                  std::to_string(values[i]) + ") at node " +
                                  std::to_string(i / static_cast<std::size_t>(components)) +
                                  "; VTK cannot read it from an ASCII file");
    }
  }
}


/// Throws std::invalid_argument (naming the field) unless every field fits the mesh.
void validate_fields(const TriangleMesh& mesh, const std::vector<NodeField>& fields) {
  std::set<std::string> names;
  const std::size_t n_nodes = static_cast<std::size_t>(mesh.node_count());
  for (const NodeField& f : fields) {
    if (f.name.empty()) throw std::invalid_argument("write_vtu: a field has an empty name");
    if (!names.insert(f.name).second) {
      throw std::invalid_argument("write_vtu: field '" + f.name + "' appears twice");
    }
    if (f.components != 1 && f.components != 3 && f.components != 9) {
      throw std::invalid_argument("write_vtu: field '" + f.name + "' has components = " +
                                  std::to_string(f.components) + " (must be 1, 3 or 9)");
    }
    const std::size_t expected = static_cast<std::size_t>(f.components) * n_nodes;
    if (f.values.size() != expected) {
      throw std::invalid_argument("write_vtu: field '" + f.name + "' has " +
                                  std::to_string(f.values.size()) + " values, expected " +
                                  std::to_string(expected) + " (" + std::to_string(f.components) +
                                  " per node x " + std::to_string(n_nodes) + " nodes)");
    }
    check_finite("field '" + f.name + "'", f.values.data(), f.values.size(), f.components);
  }
}

/// Appends one ASCII DataArray of doubles, `components` per tuple, one tuple per line.
void append_float_array(std::string& out, const std::string& name_attribute, int components,
                        const double* values, std::size_t tuples) {
  out += "        <DataArray type=\"Float64\"" + name_attribute + " NumberOfComponents=\"" +
         std::to_string(components) + "\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < tuples; ++t) {
    out += "         ";
    for (int c = 0; c < components; ++c) {
      out += ' ';
      append_number(out, values[t * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)]);
    }
    out += '\n';
  }
  out += "        </DataArray>\n";
}

}  // namespace

std::string vtu_document(const TriangleMesh& mesh, const std::vector<NodeField>& fields) {
  return vtu_document(mesh, mesh.nodes, fields);
}

std::string vtu_document(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes,
                         const std::vector<NodeField>& fields, std::optional<double> time) {
  if (nodes.cols() != mesh.node_count()) {
    throw std::invalid_argument("write_vtu: nodes has " + std::to_string(nodes.cols()) +
                                " columns, the mesh " + std::to_string(mesh.node_count()) + " nodes");
  }
  validate_fields(mesh, fields);
  check_finite("the node positions", nodes.data(), static_cast<std::size_t>(nodes.size()), 3);
  const int n_nodes = mesh.node_count();
  const int n_cells = mesh.element_count();
  for (int e = 0; e < n_cells; ++e) {
    for (const int node : mesh.elements[static_cast<std::size_t>(e)]) {
      if (node < 0 || node >= n_nodes) {
        throw std::invalid_argument("write_vtu: element " + std::to_string(e) + " holds node " +
                                    std::to_string(node) + ", outside [0, " +
                                    std::to_string(n_nodes) + ")");
      }
    }
  }

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <UnstructuredGrid>\n";
  if (time) {
    if (!std::isfinite(*time)) throw std::invalid_argument("write_vtu: the time is not finite");
    out += "    <FieldData>\n";
    out += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
    append_number(out, *time);
    out += "</DataArray>\n";
    out += "    </FieldData>\n";
  }
  out += "    <Piece NumberOfPoints=\"" + std::to_string(n_nodes) + "\" NumberOfCells=\"" +
         std::to_string(n_cells) + "\">\n";

  out += "      <PointData>\n";
  for (const NodeField& f : fields) {
    append_float_array(out, " Name=\"" + xml_escape(f.name) + "\"", f.components, f.values.data(),
                       static_cast<std::size_t>(n_nodes));
  }
  out += "      </PointData>\n";

  // Eigen's Matrix3Xd is column-major: column j holds node j, so the data is node-major xyz.
  out += "      <Points>\n";
  append_float_array(out, " Name=\"Points\"", 3, nodes.data(), static_cast<std::size_t>(n_nodes));
  out += "      </Points>\n";

  out += "      <Cells>\n";
  out += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const std::array<int, 6>& element : mesh.elements) {
    out += "         ";
    for (const int node : element) out += ' ' + std::to_string(node);
    out += '\n';
  }
  out += "        </DataArray>\n";
  out += "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int e = 0; e < n_cells; ++e) {
    out += (e % 12 == 0 ? "          " : " ") + std::to_string(6 * (e + 1));
    if (e % 12 == 11 || e + 1 == n_cells) out += '\n';
  }
  out += "        </DataArray>\n";
  out += "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int e = 0; e < n_cells; ++e) {
    out += (e % 24 == 0 ? "          " : " ") + std::to_string(kVtkQuadraticTriangle);
    if (e % 24 == 23 || e + 1 == n_cells) out += '\n';
  }
  out += "        </DataArray>\n";
  out += "      </Cells>\n";

  out += "    </Piece>\n";
  out += "  </UnstructuredGrid>\n";
  out += "</VTKFile>\n";
  return out;
}

void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh,
               const std::vector<NodeField>& fields) {
  write_file_atomic(path, vtu_document(mesh, fields));
}

void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh,
               const Eigen::Matrix3Xd& nodes, const std::vector<NodeField>& fields, std::optional<double> time) {
  write_file_atomic(path, vtu_document(mesh, nodes, fields, time));
}

std::string pvd_document(const std::vector<std::pair<double, std::string>>& steps) {
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const auto& [t, file] : steps) {
    out += "    <DataSet timestep=\"";
    append_number(out, t);
    out += "\" group=\"\" part=\"0\" file=\"" + xml_escape(file) + "\"/>\n";
  }
  out += "  </Collection>\n";
  out += "</VTKFile>\n";
  return out;
}

void write_snapshot_collection(const std::filesystem::path& dir, const std::string& name) {
  const std::string prefix = name + "_t", suffix = ".vtu";
  std::vector<std::pair<double, std::string>> steps;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (!file.starts_with(prefix) || !file.ends_with(suffix)) continue;
    const std::string_view stamp = std::string_view(file).substr(prefix.size(), file.size() - prefix.size() - suffix.size());
    double t = 0.0;
    const auto [end, error] = std::from_chars(stamp.data(), stamp.data() + stamp.size(), t);
    if (error == std::errc() && end == stamp.data() + stamp.size()) steps.emplace_back(t, file);
  }
  std::sort(steps.begin(), steps.end());
  write_file_atomic(dir / (name + ".pvd"), pvd_document(steps));
}

}  // namespace bendcap::threed
