// Tests of threed/vtk_output: the .vtu of small meshes (one hand-built six-node element; the
// octahedron unit_sphere_mesh(0): 8 elements, 18 nodes, node 0 at (1, 0, 0)) read back with string
// searches: counts, cell type 22, connectivity, offsets, points, field arrays, well-formed tags;
// bad fields throw.

#include "threed/vtk_output.hpp"

#include <gtest/gtest.h>

#include "common/tests/scratch_files.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "threed/mesh.hpp"

namespace bendcap::threed {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() { return testing_support::scratch_dir("vtk_output_test"); }
using testing_support::read_all;

/// One curved six-node element, its nodes listed out of order (so connectivity is not 0..5).
TriangleMesh single_element_mesh() {
  TriangleMesh mesh;
  mesh.nodes.resize(3, 6);
  mesh.nodes << 0.5, 0.0, 1.0, 0.0, 0.5, 0.0,  //
      0.0, 0.0, 0.0, 1.0, 0.5, 0.5,              //
      0.1, 0.0, 0.0, 0.0, 0.1, 0.1;
  mesh.elements = {{1, 2, 3, 0, 4, 5}};
  mesh.node_elements = {{{0, 3}}, {{0, 0}}, {{0, 1}}, {{0, 2}}, {{0, 4}}, {{0, 5}}};
  return mesh;
}

/// The value of attribute `name` in the start tag that begins at `tag_pos`.
std::string attribute(const std::string& doc, std::size_t tag_pos, const std::string& name) {
  const std::size_t tag_end = doc.find('>', tag_pos);
  const std::string key = " " + name + "=\"";
  const std::size_t at = doc.find(key, tag_pos);
  if (at == std::string::npos || at > tag_end) return "<missing>";
  const std::size_t begin = at + key.size();
  return doc.substr(begin, doc.find('"', begin) - begin);
}

/// Position of the DataArray start tag whose Name attribute is `name` (npos if none).
std::size_t find_array(const std::string& doc, const std::string& name) {
  const std::size_t at = doc.find(" Name=\"" + name + "\"");
  return at == std::string::npos ? at : doc.rfind("<DataArray", at);
}

/// The whitespace-separated numbers inside the DataArray whose start tag is at `tag_pos`.
template <class T>
std::vector<T> array_values(const std::string& doc, std::size_t tag_pos) {
  const std::size_t begin = doc.find('>', tag_pos) + 1;
  const std::size_t end = doc.find("</DataArray>", begin);
  std::istringstream in(doc.substr(begin, end - begin));
  std::vector<T> out;
  for (T v; in >> v;) out.push_back(v);
  return out;
}

/// Whether every start tag has its end tag, properly nested (self-closing tags and the XML
/// declaration aside), with one root element VTKFile, and no stray '<', '>' or '&' in text.
bool tags_match(const std::string& doc, std::string* why) {
  std::vector<std::string> open;
  std::size_t roots = 0;
  std::size_t pos = 0;
  while (true) {
    const std::size_t lt = doc.find('<', pos);
    const std::string text = doc.substr(pos, lt == std::string::npos ? std::string::npos : lt - pos);
    if (text.find_first_of(">&") != std::string::npos) {
      *why = "stray '>' or '&' in text before offset " + std::to_string(lt);
      return false;
    }
    if (lt == std::string::npos) break;
    const std::size_t gt = doc.find('>', lt);
    if (gt == std::string::npos) {
      *why = "unterminated tag";
      return false;
    }
    const std::string tag = doc.substr(lt + 1, gt - lt - 1);
    if (tag.find('<') != std::string::npos) {
      *why = "'<' inside tag " + tag;
      return false;
    }
    pos = gt + 1;
    if (tag.front() == '?') {
      if (lt != 0 || tag.back() != '?') {
        *why = "misplaced declaration";
        return false;
      }
      continue;
    }
    const bool closing = tag.front() == '/';
    const bool self_closing = tag.back() == '/';
    const std::string name = tag.substr(closing ? 1 : 0, tag.find_first_of(" /", 1) - (closing ? 1 : 0));
    if (closing) {
      if (open.empty() || open.back() != name) {
        *why = "</" + name + "> closes " + (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
        return false;
      }
      open.pop_back();
    } else {
      if (open.empty()) ++roots;
      if (!self_closing) open.push_back(name);
    }
  }
  if (!open.empty()) {
    *why = "<" + open.back() + "> never closed";
    return false;
  }
  if (roots != 1 || doc.find("<VTKFile") == std::string::npos) {
    *why = "not one VTKFile root";
    return false;
  }
  return true;
}

/// Fields of every supported shape for a mesh of n nodes: scalar = node index, vector =
/// (i, 2i, 3i) / 7, tensor = row-major entries 9i + k.
std::vector<NodeField> sample_fields(int n) {
  NodeField scalar{"tension", 1, {}};
  NodeField vector{"velocity", 3, {}};
  NodeField tensor{"stress", 9, {}};
  for (int i = 0; i < n; ++i) {
    scalar.values.push_back(i);
    for (int c = 1; c <= 3; ++c) vector.values.push_back(c * i / 7.0);
    for (int k = 0; k < 9; ++k) tensor.values.push_back(9 * i + k);
  }
  return {scalar, vector, tensor};
}

TEST(WriteVtu, CountsCellTypesConnectivityAndOffsetsReadBack) {
  const TriangleMesh mesh = unit_sphere_mesh(0);
  ASSERT_EQ(mesh.node_count(), 18);
  const fs::path file = scratch_dir() / "shape_0001.vtu";
  write_vtu(file, mesh, sample_fields(mesh.node_count()));
  const std::string doc = read_all(file);

  const std::size_t piece = doc.find("<Piece");
  ASSERT_NE(piece, std::string::npos);
  EXPECT_EQ(attribute(doc, piece, "NumberOfPoints"), "18");
  EXPECT_EQ(attribute(doc, piece, "NumberOfCells"), "8");
  EXPECT_EQ(attribute(doc, doc.find("<VTKFile"), "type"), "UnstructuredGrid");

  const std::vector<long> connectivity = array_values<long>(doc, find_array(doc, "connectivity"));
  ASSERT_EQ(connectivity.size(), 8u * 6u);
  for (std::size_t e = 0; e < 8; ++e) {
    for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(connectivity[6 * e + k], mesh.elements[e][k]);
  }
  const std::vector<long> offsets = array_values<long>(doc, find_array(doc, "offsets"));
  ASSERT_EQ(offsets.size(), 8u);
  for (std::size_t e = 0; e < 8; ++e) EXPECT_EQ(offsets[e], static_cast<long>(6 * (e + 1)));
  const std::size_t types_at = find_array(doc, "types");
  EXPECT_EQ(attribute(doc, types_at, "type"), "UInt8");
  const std::vector<int> types = array_values<int>(doc, types_at);
  ASSERT_EQ(types.size(), 8u);
  for (const int t : types) EXPECT_EQ(t, 22);  // VTK_QUADRATIC_TRIANGLE
}

TEST(WriteVtu, PointsAndFieldsReadBackExactly) {
  const TriangleMesh mesh = unit_sphere_mesh(0);
  const std::vector<NodeField> fields = sample_fields(mesh.node_count());
  const std::string doc = vtu_document(mesh, fields);

  const std::size_t points_at = doc.find("<DataArray", doc.find("<Points>"));
  EXPECT_EQ(attribute(doc, points_at, "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(doc, points_at, "type"), "Float64");
  const std::vector<double> points = array_values<double>(doc, points_at);
  ASSERT_EQ(points.size(), 3u * 18u);
  for (int i = 0; i < 18; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(points[static_cast<std::size_t>(3 * i + c)], mesh.nodes(c, i));
  }
  // The fields sit in PointData, each with its component count and values in node order.
  const std::size_t point_data = doc.find("<PointData");
  const std::size_t point_data_end = doc.find("</PointData>");
  for (const NodeField& f : fields) {
    const std::size_t at = find_array(doc, f.name);
    ASSERT_NE(at, std::string::npos) << f.name;
    EXPECT_GT(at, point_data);
    EXPECT_LT(at, point_data_end);
    EXPECT_EQ(attribute(doc, at, "NumberOfComponents"), std::to_string(f.components)) << f.name;
    EXPECT_EQ(array_values<double>(doc, at), f.values) << f.name;  // shortest round-trip text
  }
  std::string why;
  EXPECT_TRUE(tags_match(doc, &why)) << why;
  // The checker itself catches a missing end tag and a stray '&'.
  std::string broken = doc;
  broken.erase(broken.find("</Cells>"), 8);
  EXPECT_FALSE(tags_match(broken, &why));
  broken = doc;
  broken.insert(broken.find("</Points>"), "&");
  EXPECT_FALSE(tags_match(broken, &why));
}

TEST(WriteVtu, SingleElementWithoutFieldsIsWellFormed) {
  const TriangleMesh mesh = single_element_mesh();
  const fs::path file = scratch_dir() / "one.vtu";
  write_vtu(file, mesh, {});
  const std::string doc = read_all(file);
  std::string why;
  EXPECT_TRUE(tags_match(doc, &why)) << why;
  EXPECT_EQ(attribute(doc, doc.find("<Piece"), "NumberOfPoints"), "6");
  EXPECT_EQ(attribute(doc, doc.find("<Piece"), "NumberOfCells"), "1");
  EXPECT_EQ(array_values<long>(doc, find_array(doc, "connectivity")), (std::vector<long>{1, 2, 3, 0, 4, 5}));
  EXPECT_EQ(array_values<long>(doc, find_array(doc, "offsets")), std::vector<long>{6});
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));  // written atomically
}

// A field name with XML special characters is escaped in its attribute; the file stays
// well-formed.
TEST(WriteVtu, FieldNamesAreEscaped) {
  const TriangleMesh mesh = single_element_mesh();
  const std::string doc = vtu_document(mesh, {{"p<q & \"r\"", 1, std::vector<double>(6, 1.0)}});
  EXPECT_NE(doc.find("Name=\"p&lt;q &amp; &quot;r&quot;\""), std::string::npos);
  std::string why;
  EXPECT_TRUE(tags_match(doc, &why)) << why;
}

// Deformed positions with the mesh's connectivity: the Points array holds them.
TEST(WriteVtu, DeformedNodesOverloadWritesThosePositions) {
  const TriangleMesh mesh = unit_sphere_mesh(0);
  const Eigen::Matrix3Xd moved = 2.0 * mesh.nodes;
  const std::string doc = vtu_document(mesh, moved, {});
  const std::vector<double> points = array_values<double>(doc, doc.find("<DataArray", doc.find("<Points>")));
  ASSERT_EQ(points.size(), 54u);
  EXPECT_EQ(points[0], 2.0);  // node 0 = 2 * (1, 0, 0)
  EXPECT_THROW(vtu_document(mesh, Eigen::Matrix3Xd::Zero(3, 4), {}), std::invalid_argument);
}

/// The message of the std::invalid_argument that f throws ("" if none).
template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WriteVtu, BadFieldsThrowNamingTheField) {
  const TriangleMesh mesh = unit_sphere_mesh(0);
  const fs::path file = scratch_dir() / "bad.vtu";
  // One value short of 3 per node.
  const std::string short_msg = invalid_argument_message(
      [&] { write_vtu(file, mesh, {{"velocity", 3, std::vector<double>(3 * 18 - 1, 0.0)}}); });
  EXPECT_NE(short_msg.find("'velocity'"), std::string::npos) << short_msg;
  EXPECT_NE(short_msg.find("expected 54"), std::string::npos) << short_msg;
  EXPECT_FALSE(fs::exists(file));  // nothing written
  const std::string comp_msg =
      invalid_argument_message([&] { vtu_document(mesh, {{"q", 2, std::vector<double>(36, 0.0)}}); });
  EXPECT_NE(comp_msg.find("'q'"), std::string::npos) << comp_msg;
  const NodeField ok{"t", 1, std::vector<double>(18, 0.0)};
  EXPECT_NE(invalid_argument_message([&] { vtu_document(mesh, {ok, ok}); }).find("'t'"), std::string::npos);
  EXPECT_THROW(vtu_document(mesh, {{"", 1, std::vector<double>(18, 0.0)}}), std::invalid_argument);
  TriangleMesh broken = mesh;
  broken.elements[3][4] = 18;
  EXPECT_THROW(vtu_document(broken, {}), std::invalid_argument);
}

// Non-finite values (a diverging run) are refused, naming the field and the node: VTK's ASCII
// reader parses with istream >> double, which stops at "nan".
TEST(WriteVtu, NonFiniteValuesThrowNamingFieldAndNode) {
  TriangleMesh mesh = single_element_mesh();
  std::vector<double> v(6, 0.5);
  v[2] = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = invalid_argument_message([&] { vtu_document(mesh, {{"tension", 1, v}}); });
  EXPECT_NE(msg.find("'tension'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("node 2"), std::string::npos) << msg;
  mesh.nodes(1, 4) = std::numeric_limits<double>::infinity();
  const std::string pos_msg = invalid_argument_message([&] { vtu_document(mesh, {}); });
  EXPECT_NE(pos_msg.find("node 4"), std::string::npos) << pos_msg;
}

// The collection lists the snapshots by the time in their names, not alphabetically (t10 after
// t9.5), with that time, and nothing else of the folder.
TEST(SnapshotCollection, ListsTheSnapshotsInTimeOrder) {
  const fs::path dir = scratch_dir();
  for (const char* file : {"capsule_t9.5000.vtu", "capsule_t10.0000.vtu", "capsule_t0.2500.vtu", "capsule_tx.vtu",
                           "other_t1.0000.vtu", "trace_z0_t0.2500.csv"})
    std::ofstream(dir / file) << "x\n";
  write_snapshot_collection(dir, "capsule");
  std::ifstream in(dir / "capsule.pvd");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t a = doc.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"capsule_t0.2500.vtu\"");
  const std::size_t b = doc.find("timestep=\"9.5\" group=\"\" part=\"0\" file=\"capsule_t9.5000.vtu\"");
  const std::size_t c = doc.find("timestep=\"10\" group=\"\" part=\"0\" file=\"capsule_t10.0000.vtu\"");
  ASSERT_NE(a, std::string::npos) << doc;
  ASSERT_NE(b, std::string::npos) << doc;
  ASSERT_NE(c, std::string::npos) << doc;
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  EXPECT_EQ(doc.find("other_t"), std::string::npos);
  EXPECT_EQ(doc.find("capsule_tx"), std::string::npos);
}

// The snapshot's time as the field data TimeValue that ParaView shows.
TEST(WriteVtu, TheTimeIsFieldDataTimeValue) {
  const TriangleMesh mesh = unit_sphere_mesh(0);
  const std::string doc = vtu_document(mesh, mesh.nodes, {}, 0.125);
  EXPECT_NE(doc.find("<FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                     "format=\"ascii\">0.125</DataArray>"),
            std::string::npos)
      << doc.substr(0, 400);
  EXPECT_EQ(vtu_document(mesh, mesh.nodes, {}).find("TimeValue"), std::string::npos);
}

}  // namespace
}  // namespace bendcap::threed
