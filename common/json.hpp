#pragma once
// JSON for every file bendcap writes (summary.json, results.json, the report's figure data) and
// reads (the harness), through nlohmann-json. Objects keep their keys in insertion order, so a
// summary reads top-down as it was built. Include <nlohmann/json.hpp> where values are built.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace bendcap {

using Json = nlohmann::ordered_json;

/// j as text: indent >= 0 puts one member per line, indented by `indent` spaces per level;
/// indent < 0 gives one line. Numbers in the shortest form that reads back exactly (1.0 stays a
/// float), non-finite numbers as null; invalid UTF-8 in a string (a path, say) is replaced by
/// U+FFFD rather than failing the write.
std::string json_text(const Json& j, int indent = 2);

/// s as a JSON string literal, quoted and escaped (also a valid TOML basic string).
std::string json_string(std::string_view s);

}  // namespace bendcap
