#include "annsph/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ext/stdio_filebuf.h>
#include <fstream>
#include <sstream>

#include "annsph/common/error.hpp"
#include "annsph/common/temp_cleanup.hpp"

namespace annsph {
namespace fs = std::filesystem;

namespace {
std::string errno_text() { return std::strerror(errno); }

mode_t file_mode() {  // what open(..., 0666) would give: mkstemp makes 0600
  static const mode_t m = [] {
    const mode_t u = ::umask(022);
    ::umask(u);
    return static_cast<mode_t>(0666 & ~u);
  }();
  return m;
}

void fsync_dir(const fs::path& dir) {  // make the rename itself durable
  const int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d < 0) return;
  ::fsync(d);
  ::close(d);
}

// A temporary beside the target, created by mkstemp and removed unless released.
class TempFile {
 public:
  explicit TempFile(const fs::path& target) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    fd_ = ::mkstemp(tmpl.data());
    if (fd_ < 0) throw InputError(target.string() + ": cannot create a temporary file beside it: " + errno_text());
    path_ = tmpl;
    ::fchmod(fd_, file_mode());
    slot_ = remember_temp_file(path_);
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
    forget_temp_file(slot_);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  int release_fd() { return std::exchange(fd_, -1); }

  void commit(const fs::path& target) {
    // the writer may have closed and reopened the file by name (HDF5): sync through a new fd
    const int f = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (f < 0 || ::fsync(f) != 0) {
      const std::string why = errno_text();
      if (f >= 0) ::close(f);
      throw InputError(target.string() + ": cannot sync the written data: " + why);
    }
    ::close(f);
    check_output_target(target);  // again: it may have appeared while we wrote
    if (::rename(path_.c_str(), target.c_str()) != 0)
      throw InputError(target.string() + ": cannot replace it: " + errno_text());
    path_.clear();
    fsync_dir(target.has_parent_path() ? target.parent_path() : fs::path("."));
  }

 private:
  int fd_ = -1;
  std::string path_;
  int slot_ = -1;
};
}  // namespace

void check_output_target(const fs::path& target) {
  if (target.empty()) throw InputError("output path is empty");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(target.string() + ": directory " + dir.string() + " does not exist");
  const auto st = fs::status(target, ec);
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular) return;
  if (st.type() == fs::file_type::directory) throw InputError(target.string() + ": is a directory, expected a file name");
  throw InputError(target.string() + ": exists and is not a regular file (device, FIFO, socket); refusing to replace it");
}

void refuse_output_equal_to_input(const std::string& what, const fs::path& output,
                                  const std::vector<std::pair<std::string, fs::path>>& inputs) {
  std::error_code ec;
  for (const auto& [name, in] : inputs) {
    if (in.empty()) continue;
    const bool same = fs::exists(output, ec) && fs::exists(in, ec)
                          ? fs::equivalent(output, in, ec)
                          : fs::weakly_canonical(output, ec) == fs::weakly_canonical(in, ec);
    if (same)
      throw InputError(what + " " + output.string() + " is the same file as the input " + name + " " + in.string() +
                       "; refusing to overwrite an input");
  }
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  check_output_target(target);
  TempFile tmp(target);
  ::close(tmp.release_fd());  // the writer opens it by name (HDF5 truncates the empty file)
  write(tmp.path());
  tmp.commit(target);
}

void write_text_atomically(const fs::path& target, const std::function<void(std::ostream&)>& write) {
  check_output_target(target);
  TempFile tmp(target);
  {
    __gnu_cxx::stdio_filebuf<char> buf(::dup(tmp.fd()), std::ios::out | std::ios::binary);
    std::ostream out(&buf);
    if (!buf.is_open()) throw InputError(tmp.path() + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out || buf.close() == nullptr) throw InputError(tmp.path() + ": write failed (disk full?)");
  }
  tmp.commit(target);
}

namespace {
int open_nofollow(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == ELOOP) throw InputError(path.string() + ": is a symbolic link; refusing to write through it");
    throw InputError(path.string() + ": cannot open for writing: " + errno_text());
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path.string() + ": exists and is not a regular file; refusing to write to it");
  }
  return fd;
}

class FdStream : public std::ostream {
 public:
  explicit FdStream(int fd) : std::ostream(nullptr), buf_(fd, std::ios::out | std::ios::binary) { rdbuf(&buf_); }

 private:
  __gnu_cxx::stdio_filebuf<char> buf_;
};
}  // namespace

std::unique_ptr<std::ostream> open_output_stream(const fs::path& path, bool append) {
  // O_NONBLOCK: a FIFO planted at the name must not block the open; it is refused just after
  const int fd = open_nofollow(path, O_WRONLY | O_CREAT | O_NONBLOCK | (append ? O_APPEND : 0));
  if (!append && ::ftruncate(fd, 0) != 0) {
    ::close(fd);
    throw InputError(path.string() + ": cannot truncate: " + errno_text());
  }
  ::fcntl(fd, F_SETFL, append ? O_APPEND : 0);
  return std::make_unique<FdStream>(fd);
}

void prepare_output_file(const fs::path& path) {
  const int fd = open_nofollow(path, O_WRONLY | O_CREAT | O_NONBLOCK);
  const int rc = ::ftruncate(fd, 0);
  ::close(fd);
  if (rc != 0) throw InputError(path.string() + ": cannot truncate: " + errno_text());
}

std::string read_text_file(const fs::path& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw InputError(path.string() + ": no such file");
  if (st.type() == fs::file_type::directory) throw InputError(path.string() + ": is a directory, expected a file");
  if (st.type() != fs::file_type::regular)
    throw InputError(path.string() + ": not a regular file (device, FIFO, socket); expected a file");
  if (fs::file_size(path, ec) > max_bytes)
    throw InputError(path.string() + ": larger than " + std::to_string(max_bytes >> 20) + " MiB; not a config or data file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace annsph
