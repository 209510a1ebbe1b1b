#pragma once
// Nothing a user made is lost: outputs are written to a temporary file beside the target and
// renamed over it only once complete, so an interrupted run leaves the old file intact.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace annsph {

// Calls `write` with a path to fill; on success renames it onto `target` (same directory,
// so the rename is atomic). On exception the temporary is removed and `target` is untouched.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Convenience for text files.
void write_text_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream&)>& write);

std::string read_text_file(const std::filesystem::path& path);

}  // namespace annsph
