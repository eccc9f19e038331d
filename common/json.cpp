#include "common/json.hpp"

#include <nlohmann/json.hpp>

namespace bendcap {

std::string json_text(const Json& j, int indent) {
  return j.dump(indent < 0 ? -1 : indent, ' ', false, Json::error_handler_t::replace);
}

std::string json_string(std::string_view s) { return json_text(Json(std::string(s)), -1); }

}  // namespace bendcap
