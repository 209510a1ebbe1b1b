#pragma once
// What every file we write records about how it was made.
#include <nlohmann/json.hpp>
#include <string>

namespace annsph {

std::string git_commit();       // commit the binaries were built from
std::string host_description();  // hostname, cores, CPU model
std::string utc_timestamp();     // ISO 8601
std::string sha256_file(const std::string& path);  // hex digest; throws InputError if unreadable
std::string sha256_text(const std::string& text);  // hex digest of the bytes

nlohmann::json provenance_record(const std::string& tool);

}  // namespace annsph
