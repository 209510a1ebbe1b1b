#pragma once
// Every file any annsph tool writes goes through here. Nothing a user made is lost, and a root
// run cannot be steered onto another file:
//  - outputs are written to a fresh temporary beside the target (mkstemp: O_CREAT|O_EXCL, an
//    unpredictable name, never a planted symlink), fsync'ed, then renamed over the target, so
//    an interrupted run leaves the old file intact;
//  - a target that exists and is not a regular file (/dev/null, a directory, a FIFO) is refused;
//  - SIGINT/SIGTERM remove the temporaries in flight (temp_cleanup.hpp);
//  - files reopened by name (append logs) are opened with O_NOFOLLOW.
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace annsph {

// Calls `write` with a path to fill (a new, empty file of its own); on success fsyncs it and
// renames it onto `target` (same directory, so the rename is atomic). On exception the
// temporary is removed and `target` is untouched. Throws InputError for a target that cannot
// be replaced (see check_output_target).
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Convenience for text files: the stream writes to the temporary's descriptor.
void write_text_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream&)>& write);

// Throws InputError unless `target` is absent or a regular file (following symlinks: a link
// to /dev/null is refused too), and its directory exists.
void check_output_target(const std::filesystem::path& target);

// Throws InputError when `output` is the same file as one of the named inputs (also through
// links); `what` names the output's option, e.g. "--out".
void refuse_output_equal_to_input(const std::string& what, const std::filesystem::path& output,
                                  const std::vector<std::pair<std::string, std::filesystem::path>>& inputs);

// A text file written in place over a run (a time series), opened with O_NOFOLLOW so a symlink
// planted at its name is refused rather than followed; truncated unless `append`.
std::unique_ptr<std::ostream> open_output_stream(const std::filesystem::path& path, bool append);

// Creates (or truncates) `path` as a regular file without following a symlink there, for a
// library that opens the file by name itself (LAMMPS's log).
void prepare_output_file(const std::filesystem::path& path);

// Reads a whole regular file (not a device, FIFO or directory: /dev/zero would never end), at
// most `max_bytes`.
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = std::size_t(1) << 30);

}  // namespace annsph
