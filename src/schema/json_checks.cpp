#include "schema/json_checks.h"

namespace p3ds {

using nlohmann::json;

std::string JsonChecks::typeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string JsonChecks::join(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

bool JsonChecks::object(const json& v, const std::string& where) {
  if (v.is_object()) return true;
  error(where, "expected an object, got " + typeName(v));
  return false;
}

void JsonChecks::allowOnly(const json& obj, const std::string& where,
                           std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(join(where, it.key()), "unknown key (expected one of: " + list + ")");
    }
  }
}

bool JsonChecks::boolean(const json& v, const std::string& where, bool& out) {
  if (!v.is_boolean()) {
    error(where, "expected true or false, got " + typeName(v));
    return false;
  }
  out = v.get<bool>();
  return true;
}

bool JsonChecks::string(const json& v, const std::string& where, std::string& out) {
  if (!v.is_string()) {
    error(where, "expected a string, got " + typeName(v));
    return false;
  }
  out = v.get<std::string>();
  return true;
}

}  // namespace p3ds
