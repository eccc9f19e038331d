#include "common/config.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <deque>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "common/bounded_input.hpp"
#include "common/config_problem.hpp"
#include "common/output.hpp"

namespace bendcap {
namespace {

using config_detail::first_problem;
using config_detail::Problem;
using config_detail::toml_text;

// ---------------------------------------------------------------------------------------------
// Enum spellings: the enumerator names themselves (the macro stringizes them).

template <class E>
struct Spelling {
  E value;
  std::string_view name;
};

#define BENDCAP_SPELL(E, v) Spelling<E>{E::v, #v}
constexpr Spelling<ShapeKind> shape_kinds[] = {
    BENDCAP_SPELL(ShapeKind, sphere), BENDCAP_SPELL(ShapeKind, spheroid),
    BENDCAP_SPELL(ShapeKind, biconcave), BENDCAP_SPELL(ShapeKind, modes)};
constexpr Spelling<MembraneLawKind> membrane_laws[] = {
    BENDCAP_SPELL(MembraneLawKind, pozrikidis2001), BENDCAP_SPELL(MembraneLawKind, neo_hookean),
    BENDCAP_SPELL(MembraneLawKind, skalak), BENDCAP_SPELL(MembraneLawKind, none)};
constexpr Spelling<BendingLawKind> bending_laws[] = {
    BENDCAP_SPELL(BendingLawKind, cartesian), BENDCAP_SPELL(BendingLawKind, zarda),
    BENDCAP_SPELL(BendingLawKind, zarda_reduced)};
constexpr Spelling<BendingReference> bending_references[] = {
    BENDCAP_SPELL(BendingReference, flat), BENDCAP_SPELL(BendingReference, sphere),
    BENDCAP_SPELL(BendingReference, initial)};
constexpr Spelling<FlowKind> flow_kinds[] = {
    BENDCAP_SPELL(FlowKind, quiescent), BENDCAP_SPELL(FlowKind, simple_shear),
    BENDCAP_SPELL(FlowKind, uniaxial_extension), BENDCAP_SPELL(FlowKind, planar_extension)};
constexpr Spelling<IntegratorKind> integrators[] = {
    BENDCAP_SPELL(IntegratorKind, euler), BENDCAP_SPELL(IntegratorKind, rk2),
    BENDCAP_SPELL(IntegratorKind, rk4), BENDCAP_SPELL(IntegratorKind, rkc)};
constexpr Spelling<LinearSolverKind> linear_solvers[] = {
    BENDCAP_SPELL(LinearSolverKind, gmres), BENDCAP_SPELL(LinearSolverKind, successive_substitution)};
constexpr Spelling<SymmetryKind> symmetries[] = {BENDCAP_SPELL(SymmetryKind, none), BENDCAP_SPELL(SymmetryKind, z0)};
constexpr Spelling<NodeMotion> node_motions[] = {BENDCAP_SPELL(NodeMotion, material), BENDCAP_SPELL(NodeMotion, normal)};
constexpr Spelling<BendingOperator> bending_operators[] = {BENDCAP_SPELL(BendingOperator, nodal),
                                                           BENDCAP_SPELL(BendingOperator, weak),
                                                           BENDCAP_SPELL(BendingOperator, spectral)};
constexpr Spelling<EllipticIntegrals> elliptic_integrals[] = {BENDCAP_SPELL(EllipticIntegrals, agm),
                                                              BENDCAP_SPELL(EllipticIntegrals, gsl)};
constexpr Spelling<SolverKind> solvers[] = {BENDCAP_SPELL(SolverKind, axisym),
                                            BENDCAP_SPELL(SolverKind, threed)};
#undef BENDCAP_SPELL

// The spelling table of each enum type (the argument only selects the overload).
std::span<const Spelling<ShapeKind>> spellings(ShapeKind) { return shape_kinds; }
std::span<const Spelling<MembraneLawKind>> spellings(MembraneLawKind) { return membrane_laws; }
std::span<const Spelling<BendingLawKind>> spellings(BendingLawKind) { return bending_laws; }
std::span<const Spelling<BendingReference>> spellings(BendingReference) { return bending_references; }
std::span<const Spelling<FlowKind>> spellings(FlowKind) { return flow_kinds; }
std::span<const Spelling<IntegratorKind>> spellings(IntegratorKind) { return integrators; }
std::span<const Spelling<LinearSolverKind>> spellings(LinearSolverKind) { return linear_solvers; }
std::span<const Spelling<SymmetryKind>> spellings(SymmetryKind) { return symmetries; }
std::span<const Spelling<NodeMotion>> spellings(NodeMotion) { return node_motions; }
std::span<const Spelling<BendingOperator>> spellings(BendingOperator) { return bending_operators; }
std::span<const Spelling<EllipticIntegrals>> spellings(EllipticIntegrals) { return elliptic_integrals; }
std::span<const Spelling<SolverKind>> spellings(SolverKind) { return solvers; }

template <class E>
std::string_view spelling_of(E v) {
  for (const auto& s : spellings(v)) {
    if (s.value == v) return s.name;
  }
  return "(invalid)";  // only for a value cast from an out-of-range integer
}

// ---------------------------------------------------------------------------------------------
// Suggestions for problems (config_detail::Problem, common/config_problem.hpp).

/// Levenshtein distance: the fewest single-character insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i + 1;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::size_t above = row[j + 1];
      row[j + 1] = std::min({above + 1, row[j] + 1, diagonal + (a[i] == b[j] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The candidate closest to `word`, if it is within 2 edits. Lengths that differ by more than 2
/// are more than 2 edits apart: skipping them keeps a huge word linear, not quadratic.
std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (const std::string& c : candidates) {
    if (word.size() > c.size() + 2 || c.size() > word.size() + 2) continue;
    if (const std::size_t d = edit_distance(word, c); d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view s) { return "did you mean '" + std::string(s) + "'?"; }

std::string join(const std::vector<std::string>& items, std::string_view separator = ", ") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : std::string(separator)) + s;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Readers: one TOML node -> one field value. They throw a Problem without key or value; the
// caller adds both, and the location.

double read_number(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  throw Problem{.key = {}, .what = "wrong type", .expected = "a number"};
}

void read_value(const toml::node& n, double& out) { out = read_number(n); }

void read_value(const toml::node& n, int& out) {
  const auto* i = n.as_integer();
  if (!i) throw Problem{.key = {}, .what = "wrong type", .expected = "an integer"};
  // Saturated, not wrapped, so that the range check rejects a huge value.
  out = static_cast<int>(std::clamp<std::int64_t>(i->get(), INT_MIN, INT_MAX));
}

void read_value(const toml::node& n, bool& out) {
  const auto* b = n.as_boolean();
  if (!b) throw Problem{.key = {}, .what = "wrong type", .expected = "true or false"};
  out = b->get();
}

template <class E>
  requires std::is_enum_v<E>
void read_value(const toml::node& n, E& out) {
  std::vector<std::string> names;
  for (const auto& s : spellings(out)) names.emplace_back(s.name);
  const std::string expected = "one of " + join(names);
  const auto* s = n.as_string();
  if (!s) throw Problem{.key = {}, .what = "wrong type", .expected = "a string, " + expected};
  for (const auto& sp : spellings(out)) {
    if (sp.name == s->get()) {
      out = sp.value;
      return;
    }
  }
  const auto close = nearest(s->get(), names);
  throw Problem{.key = {}, .what = "unknown value", .expected = expected,
                .hint = close ? did_you_mean(*close) : ""};
}

/// The numbers of a TOML array, or a Problem naming `expected`.
std::vector<double> read_numbers(const toml::node& n, const std::string& expected) {
  const auto* a = n.as_array();
  if (!a) throw Problem{.key = {}, .what = "wrong type", .expected = expected};
  std::vector<double> values;
  for (const toml::node& entry : *a) {
    if (!entry.is_number()) throw Problem{.key = {}, .what = "wrong type", .expected = expected};
    values.push_back(read_number(entry));
  }
  return values;
}

void read_value(const toml::node& n, std::array<double, 3>& out) {
  const std::vector<double> values = read_numbers(n, "an array of 3 numbers");
  if (values.size() != 3) {
    throw Problem{.key = {}, .what = "wrong length", .expected = "an array of 3 numbers"};
  }
  std::copy(values.begin(), values.end(), out.begin());
}

/// shape.modes: an array of [l, m, amplitude] triples, l and m integers.
void read_value(const toml::node& n, std::vector<ShapeMode>& out) {
  const std::string expected = "an array of [l, m, amplitude] triples, l and m integers";
  const auto* a = n.as_array();
  if (!a) throw Problem{.key = {}, .what = "wrong type", .expected = expected};
  out.clear();
  for (const toml::node& entry : *a) {
    const auto* triple = entry.as_array();
    if (!triple || triple->size() != 3 || !(*triple)[0].is_integer() || !(*triple)[1].is_integer() ||
        !(*triple)[2].is_number()) {
      throw Problem{.key = {}, .what = "wrong type", .expected = expected};
    }
    ShapeMode mode;
    read_value((*triple)[0], mode.degree);
    read_value((*triple)[1], mode.order);
    mode.amplitude = read_number((*triple)[2]);
    out.push_back(mode);
  }
}

/// A list of times (the only list is output.snapshots): any order, stored ascending.
void read_value(const toml::node& n, std::vector<double>& out) {
  out = read_numbers(n, "an array of numbers");
  std::sort(out.begin(), out.end());
}

// JSON for each field type.
template <class T>
Json json_value(const T& v) {
  return v;
}
template <class E>
  requires std::is_enum_v<E>
Json json_value(const E& v) {
  return std::string(spelling_of(v));
}
template <class T, std::size_t N>
Json json_value(const std::array<T, N>& v) {
  return std::vector<T>(v.begin(), v.end());
}
Json json_value(const std::vector<ShapeMode>& modes) {
  Json list = Json::array();
  for (const ShapeMode& m : modes) list.push_back({m.degree, m.order, m.amplitude});
  return list;
}

// ---------------------------------------------------------------------------------------------
// The schema: one Field per configuration key, in the order of parameters.hpp. The macro takes
// the section and key names from the struct members themselves, so they cannot drift apart.

struct Field {
  std::string_view section;
  std::string_view key;
  void (*read)(const toml::node&, RunParams&);
  std::string (*toml)(const RunParams&);
  Json (*json)(const RunParams&);

  std::string path() const { return std::string(section) + "." + std::string(key); }
};

#define BENDCAP_FIELD(section, key)                                                      \
  Field {                                                                                \
    #section, #key,                                                                      \
        [](const toml::node& n, RunParams& p) { read_value(n, p.section.key); },         \
        [](const RunParams& p) { return toml_text(p.section.key); },                     \
        [](const RunParams& p) { return json_value(p.section.key); }                     \
  }
const Field fields[] = {
    BENDCAP_FIELD(fluid, viscosity),
    BENDCAP_FIELD(fluid, viscosity_ratio),
    BENDCAP_FIELD(shape, kind),
    BENDCAP_FIELD(shape, axes),
    BENDCAP_FIELD(shape, modes),
    BENDCAP_FIELD(shape, equivalent_radius),
    BENDCAP_FIELD(shape, rotation),
    BENDCAP_FIELD(membrane, law),
    BENDCAP_FIELD(membrane, elastic_modulus),
    BENDCAP_FIELD(membrane, skalak_c),
    BENDCAP_FIELD(membrane, surface_tension),
    BENDCAP_FIELD(bending, modulus),
    BENDCAP_FIELD(bending, reference),
    BENDCAP_FIELD(bending, law),
    BENDCAP_FIELD(bending, poisson_ratio),
    BENDCAP_FIELD(flow, kind),
    BENDCAP_FIELD(flow, rate),
    BENDCAP_FIELD(discretization, level),
    BENDCAP_FIELD(discretization, elements),
    BENDCAP_FIELD(discretization, quadrature_points),
    BENDCAP_FIELD(discretization, filter),
    BENDCAP_FIELD(discretization, elliptic_integrals),
    BENDCAP_FIELD(discretization, linear_solver),
    BENDCAP_FIELD(discretization, symmetry),
    BENDCAP_FIELD(discretization, node_motion),
    BENDCAP_FIELD(discretization, bending_operator),
    BENDCAP_FIELD(discretization, load_smoothing),
    BENDCAP_FIELD(discretization, harmonic_degree),
    BENDCAP_FIELD(time, integrator),
    BENDCAP_FIELD(time, dt),
    BENDCAP_FIELD(time, t_end),
    BENDCAP_FIELD(time, volume_change_limit),
    BENDCAP_FIELD(output, every),
    BENDCAP_FIELD(output, snapshots),
    BENDCAP_FIELD(output, vtk),
    BENDCAP_FIELD(output, checkpoint_every),
};
#undef BENDCAP_FIELD

const Field* find_field(std::string_view path) {
  for (const Field& f : fields) {
    if (f.path() == path) return &f;
  }
  return nullptr;
}

/// The section names, in schema order.
std::vector<std::string> section_names() {
  std::vector<std::string> names;
  for (const Field& f : fields) {
    if (names.empty() || names.back() != f.section) names.emplace_back(f.section);
  }
  return names;
}

/// "section.key" of the first field called `key` in any section.
std::optional<std::string> path_of_key(std::string_view key) {
  for (const Field& f : fields) {
    if (f.key == key) return f.path();
  }
  return std::nullopt;
}

/// A top-level name that is not a section: suggests the section or section.key meant.
Problem unknown_section(const std::string& name, bool is_table) {
  Problem pr{.key = name, .what = is_table ? "unknown section" : "key outside any section"};
  const std::vector<std::string> sections = section_names();
  if (const auto path = path_of_key(name)) {
    pr.hint = did_you_mean(*path);
  } else if (const auto s = nearest(name, sections)) {
    pr.hint = did_you_mean(*s);
  } else {
    pr.expected = "one of " + join(sections);
  }
  return pr;
}

/// A "section.key" that is not in the schema: suggests the key meant.
Problem unknown_key(const std::string& path) {
  Problem pr{.key = path, .what = "unknown key"};
  std::vector<std::string> paths;
  for (const Field& f : fields) paths.push_back(f.path());
  const std::size_t dot = path.find('.');
  const std::string section = path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  std::vector<std::string> section_keys;
  for (const Field& f : fields) {
    if (f.section == section) section_keys.emplace_back(f.key);
  }
  if (const auto close = nearest(path, paths)) {
    pr.hint = did_you_mean(*close);
  } else if (const auto elsewhere = path_of_key(key)) {
    pr.hint = did_you_mean(*elsewhere);
  } else if (!section_keys.empty()) {
    pr.expected = "one of " + join(section_keys);
  } else {
    pr.expected = "a section among " + join(section_names());
  }
  return pr;
}

// ---------------------------------------------------------------------------------------------
// Sources: the configuration file and each --set value are parsed as TOML documents; every
// setting remembers its document, for line numbers and for quoting values as written.

struct Document {
  std::string name;  ///< the source in messages: the file name, or "--set"
  std::string text;  ///< the TOML text that was parsed
  bool has_lines;    ///< whether messages give line numbers (not for --set)
  toml::table table;
};

/// The message prefix for a region of a document: "name:LINE: ", or "name: ".
std::string where(const Document& d, const toml::source_region& r) {
  if (d.has_lines && r.begin.line > 0) return d.name + ":" + std::to_string(r.begin.line) + ": ";
  return d.name + ": ";
}

/// Parses `d.text` into `d.table`; a syntax error is a ConfigError with toml++'s message.
void parse_document(Document& d) {
  try {
    d.table = toml::parse(d.text, d.name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(where(d, e.source()) + std::string(e.description()));
  }
}

/// The text of a region exactly as written (toml++ counts lines and columns from 1, columns in
/// code points, and ends a region just past its last character).
std::string as_written(std::string_view text, const toml::source_region& r) {
  const auto offset = [&](const toml::source_position& pos) {
    std::size_t i = 0;
    for (toml::source_index line = 1; line < pos.line && i < text.size(); ++i) {
      if (text[i] == '\n') ++line;
    }
    for (toml::source_index column = 1; column < pos.column && i < text.size(); ++column) {
      ++i;
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
    }
    return i;
  };
  if (r.begin.line == 0) return {};
  const std::size_t begin = offset(r.begin);
  return std::string(text.substr(begin, offset(r.end) - begin));
}

/// One value set by the user: its TOML node and the document it came from.
struct Setting {
  const toml::node* node;
  const Document* doc;
};
using Settings = std::map<std::string, Setting>;  // by "section.key"; a later setting wins

/// Records every key of the file; an unknown section or key, or a section that is not a table,
/// is a ConfigError.
void collect_settings(const Document& d, Settings& settings) {
  const std::vector<std::string> sections = section_names();
  for (const auto& [name, node] : d.table) {
    const std::string section(name.str());
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      throw ConfigError(where(d, name.source()) + unknown_section(section, node.is_table()).message());
    }
    const toml::table* table = node.as_table();
    if (!table) {
      const Problem pr{.key = section, .what = "wrong type", .got = as_written(d.text, node.source()),
                       .expected = "a table [" + section + "]"};
      throw ConfigError(where(d, node.source()) + pr.message());
    }
    for (const auto& [key, value] : *table) {
      const std::string path = section + "." + std::string(key.str());
      if (!find_field(path)) throw ConfigError(where(d, key.source()) + unknown_key(path).message());
      settings[path] = {&value, &d};
    }
  }
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

/// Parses one "section.key=value" override into a new document of `docs` and records it.
void add_override(std::string_view text, std::deque<Document>& docs, Settings& settings) {
  const std::size_t eq = text.find('=');
  const std::string path = trim(text.substr(0, eq));
  const std::size_t dot = path.find('.');
  if (eq == std::string_view::npos || dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
    throw ConfigError("--set: '" + config_detail::abbreviated(text) + "' is not of the form section.key=value");
  }
  if (!find_field(path)) throw ConfigError("--set: " + unknown_key(path).message());
  const std::string value = trim(text.substr(eq + 1));

  Document& d = docs.emplace_back(Document{"--set", "value = " + value, false, {}});
  bool is_toml = false;
  try {
    d.table = toml::parse(d.text, d.name);
    is_toml = d.table.size() == 1 && d.table.contains("value");
  } catch (const toml::parse_error&) {
    // not a TOML value: taken as a string below
  }
  if (!is_toml) {  // a bare word such as kind=sphere: the text itself, as a string
    d.text = "value = " + json_string(value);
    parse_document(d);
  }
  settings[path] = {d.table.get("value"), &d};
}

}  // namespace

// ---------------------------------------------------------------------------------------------

RunParams parse_config(std::string_view toml_text, std::string_view source_name,
                       const std::vector<std::string>& overrides, SolverKind solver) {
  std::deque<Document> docs;  // a deque: settings point into its elements
  Document& file = docs.emplace_back(Document{std::string(source_name), std::string(toml_text), true, {}});
  parse_document(file);
  Settings settings;
  collect_settings(file, settings);
  for (const std::string& o : overrides) add_override(o, docs, settings);

  // Read every setting in schema order; remember where each came from and how it was written.
  struct Origin {
    std::string where;
    std::string written;
  };
  std::map<std::string, Origin> origins;
  RunParams p;
  for (const Field& f : fields) {
    const auto it = settings.find(f.path());
    if (it == settings.end()) continue;
    const auto [node, doc] = it->second;
    const Origin origin{where(*doc, node->source()), as_written(doc->text, node->source())};
    try {
      f.read(*node, p);
    } catch (Problem& pr) {
      pr.key = f.path();
      pr.got = origin.written;
      // No field is a table: a dotted key (dt.x = 1) or a header [time.dt] made it one.
      if (const toml::table* t = node->as_table()) {
        pr.got = "a table";
        if (!t->empty()) pr.got += ", from '" + f.path() + "." + std::string(t->begin()->first.str()) + "'";
      }
      throw ConfigError(origin.where + pr.message());
    }
    origins[f.path()] = origin;
  }

  if (auto problem = first_problem(p, solver)) {
    const auto it = origins.find(problem->key);
    if (it == origins.end()) throw ConfigError(file.name + ": " + problem->message());
    problem->got = it->second.written;
    throw ConfigError(it->second.where + problem->message());
  }
  return p;
}

RunParams load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                      SolverKind solver) {
  const BoundedInput input =
      read_bounded_input(file, {"a TOML file", "no such file", "a configuration file", kMaxConfigBytes});
  if (!input.problem.empty()) throw ConfigError(input.problem);
  return parse_config(input.bytes, file.string(), overrides, solver);
}

std::string to_toml(const RunParams& p) {
  std::string out;
  std::string_view section;
  for (const Field& f : fields) {
    if (f.section != section) {
      section = f.section;
      out += (out.empty() ? "[" : "\n[") + std::string(section) + "]\n";
    }
    out += std::string(f.key) + " = " + f.toml(p) + "\n";
  }
  return out;
}

Json to_json(const RunParams& p) {
  Json root = Json::object();
  for (const Field& f : fields) root[std::string(f.section)][std::string(f.key)] = f.json(p);
  return root;
}

std::vector<ConfigDifference> config_differences(const RunParams& before, const RunParams& after) {
  std::vector<ConfigDifference> out;
  for (const Field& f : fields) {  // schema order
    std::string a = f.toml(before), b = f.toml(after);
    if (a != b) out.push_back({f.path(), std::move(a), std::move(b)});
  }
  return out;
}

std::string_view name_of(ShapeKind v) { return spelling_of(v); }
std::string_view name_of(MembraneLawKind v) { return spelling_of(v); }
std::string_view name_of(BendingLawKind v) { return spelling_of(v); }
std::string_view name_of(BendingReference v) { return spelling_of(v); }
std::string_view name_of(FlowKind v) { return spelling_of(v); }
std::string_view name_of(IntegratorKind v) { return spelling_of(v); }
std::string_view name_of(LinearSolverKind v) { return spelling_of(v); }
std::string_view name_of(SymmetryKind v) { return spelling_of(v); }
std::string_view name_of(NodeMotion v) { return spelling_of(v); }
std::string_view name_of(BendingOperator v) { return spelling_of(v); }
std::string_view name_of(EllipticIntegrals v) { return spelling_of(v); }
std::string_view name_of(SolverKind v) { return spelling_of(v); }

// ---------------------------------------------------------------------------------------------
// Values as TOML text (declared in common/config_problem.hpp).

namespace config_detail {

std::string toml_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string text = csv_number(v);  // the shortest form that reads back exactly
  if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a float, not an integer
  return text;
}
std::string toml_text(int v) { return std::to_string(v); }
std::string toml_text(bool v) { return v ? "true" : "false"; }
std::string toml_text(std::span<const double> v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i > 0 ? ", " : "") + toml_text(v[i]);
  return out + "]";
}
std::string toml_text(const std::vector<ShapeMode>& modes) {
  std::string out = "[";
  for (std::size_t i = 0; i < modes.size(); ++i) {
    out += (i > 0 ? ", [" : "[") + std::to_string(modes[i].degree) + ", " + std::to_string(modes[i].order) + ", " +
           toml_text(modes[i].amplitude) + "]";
  }
  return out + "]";
}

}  // namespace config_detail

}  // namespace bendcap
