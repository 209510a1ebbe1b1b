#include "annsph/common/provenance.hpp"

#include <openssl/evp.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include "annsph/common/error.hpp"
#include "annsph/common/isa.hpp"

#include "annsph_git_commit.h"  // generated at build time (cmake/git_commit.cmake)

namespace annsph {

std::string git_commit() { return ANNSPH_GIT_COMMIT; }

std::string host_description() {
  char host[256] = {0};
  ::gethostname(host, sizeof(host) - 1);
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  return std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " cores, " + cpu;
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream ss;
  ss << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return ss.str();
}

namespace {
struct Sha256 {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  Sha256() { EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr); }
  ~Sha256() { EVP_MD_CTX_free(ctx); }
  void add(const char* p, std::size_t n) { EVP_DigestUpdate(ctx, p, n); }
  std::string hex() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx, md, &len);
    std::ostringstream h;
    for (unsigned i = 0; i < len; ++i) h << std::hex << std::setw(2) << std::setfill('0') << int(md[i]);
    return h.str();
  }
};
}  // namespace

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open to compute its checksum");
  Sha256 h;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof(buf));
    h.add(buf, static_cast<std::size_t>(in.gcount()));
  }
  return h.hex();
}

std::string sha256_text(const std::string& text) {
  Sha256 h;
  h.add(text.data(), text.size());
  return h.hex();
}

nlohmann::json provenance_record(const std::string& tool) {
  return {{"tool", tool}, {"annsph_commit", git_commit()}, {"host", host_description()},
          {"created_utc", utc_timestamp()}, {"kernels_isa", isa::describe()}};
}

}  // namespace annsph
