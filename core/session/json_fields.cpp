#include "core/session/json_fields.h"

#include <climits>
#include <cmath>
#include <cstdint>

#include "core/util/error.h"

namespace spud::jsonf {
namespace {
std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }
const nlohmann::json& emptyArray() {
  static const nlohmann::json a = nlohmann::json::array();
  return a;
}
}  // namespace

std::string typeName(const nlohmann::json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

void fail(const std::string& source, const std::string& path, const std::string& problem) {
  throw InputError(source.empty() ? path : source + ": " + path, problem);
}

void requireObject(const nlohmann::json& j, const std::string& source, const std::string& path) {
  if (!j.is_object()) fail(source, path.empty() ? "(top level)" : path, "expected an object, got " + typeName(j));
}

const nlohmann::json& require(const nlohmann::json& obj, const char* key, const std::string& source,
                              const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end()) fail(source, join(path, key), "required field is missing");
  return *it;
}

static double asNumber(const nlohmann::json& v, const std::string& source, const std::string& p) {
  if (!v.is_number()) fail(source, p, "expected a number, got " + typeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(source, p, "expected a finite number");
  return d;
}

double number(const nlohmann::json& obj, const char* key, const std::string& source, const std::string& path) {
  return asNumber(require(obj, key, source, path), source, join(path, key));
}

double number(const nlohmann::json& obj, const char* key, double fallback, const std::string& source,
              const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return fallback;
  return asNumber(*it, source, join(path, key));
}

std::optional<double> numberOrNull(const nlohmann::json& obj, const char* key, const std::string& source,
                                   const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return std::nullopt;
  return asNumber(*it, source, join(path, key));
}

int integer(const nlohmann::json& obj, const char* key, int fallback, const std::string& source,
            const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return fallback;
  if (!it->is_number_integer()) fail(source, join(path, key), "expected an integer, got " + typeName(*it));
  const bool fits = it->is_number_unsigned() ? it->get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                                             : it->get<std::int64_t>() >= INT_MIN && it->get<std::int64_t>() <= INT_MAX;
  if (!fits) fail(source, join(path, key), "integer " + it->dump() + " is out of range");
  return it->get<int>();
}

std::string string(const nlohmann::json& obj, const char* key, const std::string& fallback, const std::string& source,
                   const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return fallback;
  if (!it->is_string()) fail(source, join(path, key), "expected a string, got " + typeName(*it));
  return it->get<std::string>();
}

std::string requiredString(const nlohmann::json& obj, const char* key, const std::string& source,
                           const std::string& path) {
  const nlohmann::json& v = require(obj, key, source, path);
  if (!v.is_string()) fail(source, join(path, key), "expected a string, got " + typeName(v));
  return v.get<std::string>();
}

bool boolean(const nlohmann::json& obj, const char* key, bool fallback, const std::string& source,
             const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return fallback;
  if (!it->is_boolean()) fail(source, join(path, key), "expected true or false, got " + typeName(*it));
  return it->get<bool>();
}

const nlohmann::json& array(const nlohmann::json& obj, const char* key, const std::string& source,
                            const std::string& path) {
  requireObject(obj, source, path);
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return emptyArray();
  if (!it->is_array()) fail(source, join(path, key), "expected an array, got " + typeName(*it));
  return *it;
}

}  // namespace spud::jsonf
