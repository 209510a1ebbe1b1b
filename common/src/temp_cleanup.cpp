#include "annsph/common/temp_cleanup.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

namespace annsph {

namespace {
// Fixed storage: the handler may only call async-signal-safe functions (unlink), so the paths
// live in plain arrays rather than in a container that allocates.
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_claimed[kSlots];  // slot allocation
std::atomic<bool> g_live[kSlots];     // what the handler reads: set only once the path is in place
std::once_flag g_installed;

extern "C" void on_stop_signal(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_live[i].load()) ::unlink(g_paths[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
      struct sigaction sa {};
      sa.sa_handler = on_stop_signal;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  }
}
}  // namespace

int remember_temp_file(const std::string& path) {
  std::call_once(g_installed, install_handlers);
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_claimed[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_live[i].store(true);
    return i;
  }
  return -1;
}

void forget_temp_file(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  g_live[slot].store(false);
  g_claimed[slot].store(false);
}

}  // namespace annsph
