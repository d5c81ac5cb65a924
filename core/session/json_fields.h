#pragma once
// Typed access to JSON fields with errors that name the file and the field path
// ("session.json: rig.legs[1].E: expected a number, got a string").
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace spud::jsonf {

// `source` is the file name; `path` the field path inside it.
[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& problem);

const nlohmann::json& require(const nlohmann::json& obj, const char* key, const std::string& source,
                              const std::string& path);
double number(const nlohmann::json& obj, const char* key, const std::string& source, const std::string& path);
double number(const nlohmann::json& obj, const char* key, double fallback, const std::string& source,
              const std::string& path);
// Absent or null -> nullopt (the session's "null means rigid").
std::optional<double> numberOrNull(const nlohmann::json& obj, const char* key, const std::string& source,
                                   const std::string& path);
int integer(const nlohmann::json& obj, const char* key, int fallback, const std::string& source,
            const std::string& path);
std::string string(const nlohmann::json& obj, const char* key, const std::string& fallback, const std::string& source,
                   const std::string& path);
std::string requiredString(const nlohmann::json& obj, const char* key, const std::string& source,
                           const std::string& path);
bool boolean(const nlohmann::json& obj, const char* key, bool fallback, const std::string& source,
             const std::string& path);
const nlohmann::json& array(const nlohmann::json& obj, const char* key, const std::string& source,
                            const std::string& path);  // absent -> empty array
void requireObject(const nlohmann::json& j, const std::string& source, const std::string& path);

std::string typeName(const nlohmann::json& j);

}  // namespace spud::jsonf
