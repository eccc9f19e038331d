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

using config_detail::Problem;
using config_detail::toml_text;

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

void read_value(const toml::node& n, const EnumField& out) {
  std::vector<std::string> names(out.names.begin(), out.names.end());
  const std::string expected = "one of " + join(names);
  const auto* s = n.as_string();
  if (!s) throw Problem{.key = {}, .what = "wrong type", .expected = "a string, " + expected};
  if (out.set(s->get())) return;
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

// JSON and TOML text for each field type.
template <class T>
Json json_value(const T& v) {
  return v;
}
Json json_value(const EnumField& v) { return std::string(v.get()); }
template <class T, std::size_t N>
Json json_value(const std::array<T, N>& v) {
  return std::vector<T>(v.begin(), v.end());
}
Json json_value(const std::vector<ShapeMode>& modes) {
  Json list = Json::array();
  for (const ShapeMode& m : modes) list.push_back({m.degree, m.order, m.amplitude});
  return list;
}
std::string toml_value(const EnumField& v) { return json_string(v.get()); }
template <class T>
std::string toml_value(const T& v) {
  return toml_text(v);
}

// A field's member, whatever its type: f(value) with value the member itself (or the EnumField).
template <class F>
decltype(auto) visit_member(const ConfigField& field, F&& f) {
  return std::visit(
      [&](const auto& target) -> decltype(auto) {
        if constexpr (std::is_same_v<std::decay_t<decltype(target)>, EnumField>)
          return f(target);
        else
          return f(*target);
      },
      field.target);
}

// ---------------------------------------------------------------------------------------------
// The schema: the fields a solver binds (config_fields), in its order.

using Fields = std::vector<ConfigField>;

const ConfigField* find_field(const Fields& fields, std::string_view path) {
  for (const ConfigField& f : fields) {
    if (f.path() == path) return &f;
  }
  return nullptr;
}

/// The section names, in schema order.
std::vector<std::string> section_names(const Fields& fields) {
  std::vector<std::string> names;
  for (const std::string_view section : config_detail::kSectionOrder) {
    if (std::any_of(fields.begin(), fields.end(), [&](const ConfigField& f) { return f.section == section; }))
      names.emplace_back(section);
  }
  return names;
}

/// The fields in the order to_toml writes them: by section (kSectionOrder), then as bound.
std::vector<const ConfigField*> in_section_order(const Fields& fields) {
  std::vector<const ConfigField*> ordered;
  for (const std::string_view section : config_detail::kSectionOrder)
    for (const ConfigField& f : fields)
      if (f.section == section) ordered.push_back(&f);
  return ordered;
}

/// "section.key" of the first field called `key` in any section.
std::optional<std::string> path_of_key(const Fields& fields, std::string_view key) {
  for (const ConfigField& f : fields) {
    if (f.key == key) return f.path();
  }
  return std::nullopt;
}

/// A top-level name that is not a section: suggests the section or section.key meant.
Problem unknown_section(const Fields& fields, const std::string& name, bool is_table) {
  Problem pr{.key = name, .what = is_table ? "unknown section" : "key outside any section"};
  const std::vector<std::string> sections = section_names(fields);
  if (const auto path = path_of_key(fields, name)) {
    pr.hint = did_you_mean(*path);
  } else if (const auto s = nearest(name, sections)) {
    pr.hint = did_you_mean(*s);
  } else {
    pr.expected = "one of " + join(sections);
  }
  return pr;
}

/// A "section.key" that is not in the schema: suggests the key meant.
Problem unknown_key(const Fields& fields, const std::string& path) {
  Problem pr{.key = path, .what = "unknown key"};
  std::vector<std::string> paths;
  for (const ConfigField& f : fields) paths.push_back(f.path());
  const std::size_t dot = path.find('.');
  const std::string section = path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  std::vector<std::string> section_keys;
  for (const ConfigField& f : fields) {
    if (f.section == section) section_keys.emplace_back(f.key);
  }
  if (const auto close = nearest(path, paths)) {
    pr.hint = did_you_mean(*close);
  } else if (const auto elsewhere = path_of_key(fields, key)) {
    pr.hint = did_you_mean(*elsewhere);
  } else if (!section_keys.empty()) {
    pr.expected = "one of " + join(section_keys);
  } else {
    pr.expected = "a section among " + join(section_names(fields));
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

/// Records every key of the file but those in `skipped`; an unknown section or key, or a section
/// that is not a table, is a ConfigError.
void collect_settings(const Fields& fields, std::span<const std::string_view> skipped, const Document& d,
                      Settings& settings) {
  const std::vector<std::string> sections = section_names(fields);
  for (const auto& [name, node] : d.table) {
    const std::string section(name.str());
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      throw ConfigError(where(d, name.source()) + unknown_section(fields, section, node.is_table()).message());
    }
    const toml::table* table = node.as_table();
    if (!table) {
      const Problem pr{.key = section, .what = "wrong type", .got = as_written(d.text, node.source()),
                       .expected = "a table [" + section + "]"};
      throw ConfigError(where(d, node.source()) + pr.message());
    }
    for (const auto& [key, value] : *table) {
      const std::string path = section + "." + std::string(key.str());
      if (std::find(skipped.begin(), skipped.end(), path) != skipped.end()) continue;
      if (!find_field(fields, path)) throw ConfigError(where(d, key.source()) + unknown_key(fields, path).message());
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
void add_override(const Fields& fields, std::string_view text, std::deque<Document>& docs, Settings& settings) {
  const std::size_t eq = text.find('=');
  const std::string path = trim(text.substr(0, eq));
  const std::size_t dot = path.find('.');
  if (eq == std::string_view::npos || dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
    throw ConfigError("--set: '" + config_detail::abbreviated(text) + "' is not of the form section.key=value");
  }
  if (!find_field(fields, path)) throw ConfigError("--set: " + unknown_key(fields, path).message());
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

namespace config_detail {

std::vector<ConfigField> shared_fields(RunParams& p) {
  return {
      BENDCAP_CONFIG_FIELD(p, fluid, viscosity),
      BENDCAP_CONFIG_FIELD(p, fluid, viscosity_ratio),
      BENDCAP_CONFIG_FIELD(p, shape, kind),
      BENDCAP_CONFIG_FIELD(p, shape, axes),
      BENDCAP_CONFIG_FIELD(p, shape, modes),
      BENDCAP_CONFIG_FIELD(p, shape, equivalent_radius),
      BENDCAP_CONFIG_FIELD(p, shape, rotation),
      BENDCAP_CONFIG_FIELD(p, membrane, law),
      BENDCAP_CONFIG_FIELD(p, membrane, elastic_modulus),
      BENDCAP_CONFIG_FIELD(p, membrane, skalak_c),
      BENDCAP_CONFIG_FIELD(p, membrane, surface_tension),
      BENDCAP_CONFIG_FIELD(p, bending, modulus),
      BENDCAP_CONFIG_FIELD(p, bending, reference),
      BENDCAP_CONFIG_FIELD(p, bending, law),
      BENDCAP_CONFIG_FIELD(p, bending, poisson_ratio),
      BENDCAP_CONFIG_FIELD(p, flow, kind),
      BENDCAP_CONFIG_FIELD(p, flow, rate),
      BENDCAP_CONFIG_FIELD(p, time, integrator),
      BENDCAP_CONFIG_FIELD(p, time, dt),
      BENDCAP_CONFIG_FIELD(p, time, t_end),
      BENDCAP_CONFIG_FIELD(p, time, tolerance),
      BENDCAP_CONFIG_FIELD(p, time, volume_change_limit),
      BENDCAP_CONFIG_FIELD(p, output, every),
      BENDCAP_CONFIG_FIELD(p, output, snapshots),
      BENDCAP_CONFIG_FIELD(p, output, checkpoint_every),
  };
}

void read_config(std::string_view toml_text, std::string_view source_name, const std::vector<std::string>& overrides,
                 const std::vector<ConfigField>& fields, std::span<const std::string_view> skipped,
                 const std::function<std::optional<Problem>()>& check) {
  std::deque<Document> docs;  // a deque: settings point into its elements
  Document& file = docs.emplace_back(Document{std::string(source_name), std::string(toml_text), true, {}});
  parse_document(file);
  Settings settings;
  collect_settings(fields, skipped, file, settings);
  for (const std::string& o : overrides) add_override(fields, o, docs, settings);

  // Read every setting in schema order; remember where each came from and how it was written.
  struct Origin {
    std::string where;
    std::string written;
  };
  std::map<std::string, Origin> origins;
  for (const ConfigField* f : in_section_order(fields)) {
    const auto it = settings.find(f->path());
    if (it == settings.end()) continue;
    const auto [node, doc] = it->second;
    const Origin origin{where(*doc, node->source()), as_written(doc->text, node->source())};
    try {
      visit_member(*f, [node = node](auto& member) { read_value(*node, member); });
    } catch (Problem& pr) {
      pr.key = f->path();
      pr.got = origin.written;
      // No field is a table: a dotted key (dt.x = 1) or a header [time.dt] made it one.
      if (const toml::table* t = node->as_table()) {
        pr.got = "a table";
        if (!t->empty()) pr.got += ", from '" + f->path() + "." + std::string(t->begin()->first.str()) + "'";
      }
      throw ConfigError(origin.where + pr.message());
    }
    origins[f->path()] = origin;
  }

  if (auto problem = check()) {
    const auto it = origins.find(problem->key);
    if (it == origins.end()) throw ConfigError(file.name + ": " + problem->message());
    problem->got = it->second.written;
    throw ConfigError(it->second.where + problem->message());
  }
}

std::string read_config_file(const std::filesystem::path& file) {
  BoundedInput input =
      read_bounded_input(file, {"a TOML file", "no such file", "a configuration file", kMaxConfigBytes});
  if (!input.problem.empty()) throw ConfigError(input.problem);
  return std::move(input.bytes);
}

std::string fields_toml(const std::vector<ConfigField>& fields) {
  std::string out;
  std::string_view section;
  for (const ConfigField* f : in_section_order(fields)) {
    if (f->section != section) {
      section = f->section;
      out += (out.empty() ? "[" : "\n[") + std::string(section) + "]\n";
    }
    out += std::string(f->key) + " = " + visit_member(*f, [](const auto& v) { return toml_value(v); }) + "\n";
  }
  return out;
}

Json fields_json(const std::vector<ConfigField>& fields) {
  Json root = Json::object();
  for (const ConfigField* f : in_section_order(fields))
    root[std::string(f->section)][std::string(f->key)] = visit_member(*f, [](const auto& v) { return json_value(v); });
  return root;
}

std::vector<ConfigDifference> fields_differences(const std::vector<ConfigField>& before,
                                                 const std::vector<ConfigField>& after) {
  std::vector<ConfigDifference> out;
  const std::vector<const ConfigField*> a = in_section_order(before), b = in_section_order(after);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {  // the same schema: the same keys in the same order
    std::string x = visit_member(*a[i], [](const auto& v) { return toml_value(v); });
    std::string y = visit_member(*b[i], [](const auto& v) { return toml_value(v); });
    if (x != y) out.push_back({a[i]->path(), std::move(x), std::move(y)});
  }
  return out;
}

}  // namespace config_detail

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
