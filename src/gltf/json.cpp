// The JSON values the writer adds to tinygltf's document, and the text of names and URIs.
#include <cstdint>
#include <set>

#include "gltf/builder.h"
#include "schema/json_text.h"

using nlohmann::json;

namespace p3ds::gltf {

std::string utf8(const std::string& s) { return jsonText(s); }

namespace {

bool isAscii(const std::string& s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) >= 0x80) return false;
  return true;
}

}  // namespace

// What storing `j` as a tinygltf::Value and tinygltf's own Value → JSON step (ValueToJson)
// would make of it, done in place in one pass. The material extras are large (the whole
// source_3ds reading) and that round trip deep-copied every level several times (measured: most
// of the JSON time of a 5-material file). Same result, rule by rule: strings and keys through
// utf8(); integers in int32 range stay integers, others become doubles; nulls (and anything
// else tinygltf cannot hold) are dropped — returns false — but still take their key (a map
// emplace: the first key wins after utf8()). One rule differs: an array or object left empty
// stays empty ([] or {}; tinygltf would write null), because the readers of extras.phong need
// `maps` to be an object even when the material has none.
// Done in place (no copy of a level): utf8() leaves valid UTF-8 as it is, so an ASCII string or
// key needs no work, and an object whose keys are all unchanged keeps its order and cannot have
// two keys made equal; only an object with a key utf8() changes is rebuilt.
bool asTinygltfWritesIt(json& j) {
  switch (j.type()) {
    case json::value_t::boolean:
    case json::value_t::number_float:
      return true;
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: {
      const auto v = j.get<int64_t>();
      if (v >= INT32_MIN && v <= INT32_MAX)
        j = static_cast<int>(v);
      else
        j = static_cast<double>(v);
      return true;
    }
    case json::value_t::string: {
      const std::string& s = j.get_ref<const std::string&>();
      if (!isAscii(s)) j = utf8(s);
      return true;
    }
    case json::value_t::array: {
      json::array_t& a = j.get_ref<json::array_t&>();
      size_t kept = 0;
      for (size_t i = 0; i < a.size(); ++i)
        if (asTinygltfWritesIt(a[i])) {
          if (kept != i) a[kept] = std::move(a[i]);
          ++kept;
        }
      a.erase(a.begin() + static_cast<std::ptrdiff_t>(kept), a.end());
      return true;
    }
    case json::value_t::object: {
      json::object_t& o = j.get_ref<json::object_t&>();
      bool keys_kept = true;
      for (const auto& kv : o)
        if (!isAscii(kv.first) && utf8(kv.first) != kv.first) keys_kept = false;
      if (keys_kept) {
        for (auto it = o.begin(); it != o.end();) {
          if (asTinygltfWritesIt(it->second))
            ++it;
          else
            it = o.erase(it);
        }
        return true;
      }
      json out = json::object();
      std::set<std::string> taken;
      for (auto it = j.begin(); it != j.end(); ++it) {
        std::string key = utf8(it.key());
        if (!taken.insert(key).second) continue;
        if (asTinygltfWritesIt(it.value())) out[key] = std::move(it.value());
      }
      j = std::move(out);
      return true;
    }
    default:
      return false;
  }
}

json fromValue(const tinygltf::Value& v) {
  switch (v.Type()) {
    case tinygltf::BOOL_TYPE:
      return v.Get<bool>();
    case tinygltf::INT_TYPE:
      return v.Get<int>();
    case tinygltf::REAL_TYPE:
      return v.Get<double>();
    case tinygltf::STRING_TYPE:
      return v.Get<std::string>();
    case tinygltf::ARRAY_TYPE: {
      json a = json::array();
      for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(fromValue(v.Get(static_cast<int>(i))));
      return a;
    }
    case tinygltf::OBJECT_TYPE: {
      json o = json::object();
      for (const std::string& k : v.Keys()) o[k] = fromValue(v.Get(k));
      return o;
    }
    default:
      return nullptr;
  }
}

tinygltf::Value numArray(std::initializer_list<double> xs) {
  tinygltf::Value::Array a;
  for (double x : xs) a.emplace_back(x);
  return tinygltf::Value(std::move(a));
}

std::string uriEncode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string o;
  for (unsigned char c : s) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~') {
      o.push_back(static_cast<char>(c));
    } else {
      o.push_back('%');
      o.push_back(hex[c >> 4]);
      o.push_back(hex[c & 15]);
    }
  }
  return o;
}

}  // namespace p3ds::gltf
