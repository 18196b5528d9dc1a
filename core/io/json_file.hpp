#pragma once
// JSON files: atomic writes (temporary file + rename, so an existing file is never left half-written) and
// reads whose parse errors name the file.
#include <nlohmann/json.hpp>
#include <string>

namespace mvp {

void writeJsonFile(const std::string& path, const nlohmann::json& value);
nlohmann::json readJsonFile(const std::string& path);
// Writes `text` to `path` atomically.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace mvp
