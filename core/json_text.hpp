#pragma once
// JSON as text and back, where a file's two JSON types meet.
#include <string>

#include <nlohmann/json.hpp>

namespace walker {

// One line; invalid UTF-8 (e.g. in an exception message) is replaced, never a throw.
template <typename Json>
std::string dump_lenient(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// An ordered document as a plain one (keys sorted), value for value.
inline nlohmann::json plain_json(const nlohmann::ordered_json& j) { return nlohmann::json::parse(j.dump()); }

}  // namespace walker
