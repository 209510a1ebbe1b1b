#include "handles.hpp"

#include <mutex>

namespace annsph::eos::capi {

HandleTable& handle_table() {
  static HandleTable table;
  return table;
}

std::int64_t register_eos(std::unique_ptr<AnnEos> eos) {
  HandleTable& t = handle_table();
  std::unique_lock lock(t.mutex);
  const std::int64_t h = t.next++;
  t.live.emplace(h, std::move(eos));
  return h;
}

bool unregister_eos(std::int64_t handle) {
  HandleTable& t = handle_table();
  std::unique_ptr<AnnEos> doomed;
  std::unique_lock lock(t.mutex);
  const auto it = t.live.find(handle);
  if (it == t.live.end()) return false;
  doomed = std::move(it->second);
  t.live.erase(it);
  return true;
}

}  // namespace annsph::eos::capi
