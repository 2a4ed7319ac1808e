// Reading and writing mrcr-instance/1 files (MODEL.md "Instance file"), with validation that
// names the file and the field or object. Every error is an InputError (exit code 2).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "engine/model/Instance.hpp"

namespace mrcr {

// Parses and validates; `source` names the file in messages.
Instance parseInstance(const nlohmann::json& j, const std::string& source);
// Reads `path`: malformed JSON is reported with line and column.
Instance loadInstance(const std::string& path);
nlohmann::json instanceToJson(const Instance& instance);
// The file text saveInstance writes: one line per top-level field and per object. The same
// instance always gives the same bytes.
std::string formatInstance(const Instance& instance);
// Writes atomically (temporary file + rename): a failed write leaves nothing behind.
void saveInstance(const Instance& instance, const std::string& path);

}  // namespace mrcr
