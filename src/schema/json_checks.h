#pragma once
// The checks every JSON reader of the project makes (the scene file, docs/SCENE.md, and
// extras.phong, docs/GLTF.md §3), each reporting to a Diagnostics under the value's path ("camera.eye",
// "lights.0.color"): a type mismatch says what was found instead, an unknown key lists the
// keys allowed there. Readers derive from JsonChecks and add their own typed, ranged getters.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "core/diag.h"

namespace p3ds {

class JsonChecks {
 public:
  explicit JsonChecks(Diagnostics& diag) : diag_(diag) {}

  // "null", "a boolean", "a number", "a string", "an array", "an object".
  static std::string typeName(const nlohmann::json& v);
  // where + "." + key (key alone at the top level).
  static std::string join(const std::string& where, const std::string& key);

  bool ok() const { return ok_; }  // no error reported yet
  Diagnostics& diag() { return diag_; }
  void error(const std::string& where, const std::string& msg) {
    diag_.error(where, msg);
    ok_ = false;
  }

  bool object(const nlohmann::json& v, const std::string& where);
  // Reports every key of obj not in `allowed`, at where.key.
  void allowOnly(const nlohmann::json& obj, const std::string& where,
                 std::initializer_list<const char*> allowed);
  bool boolean(const nlohmann::json& v, const std::string& where, bool& out);
  bool string(const nlohmann::json& v, const std::string& where, std::string& out);

 protected:
  Diagnostics& diag_;
  bool ok_ = true;
};

}  // namespace p3ds
