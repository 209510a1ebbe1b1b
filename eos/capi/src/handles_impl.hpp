#pragma once
#include <shared_mutex>
#include <string>
#include <unordered_map>

#include "annsph/eos.h"
#include "status.hpp"

namespace annsph::eos::capi {

struct HandleTable {
  std::shared_mutex mutex;
  std::unordered_map<std::int64_t, std::unique_ptr<AnnEos>> live;
  std::int64_t next = 1;
};
HandleTable& handle_table();

template <class F>
int with_eos(std::int64_t handle, F&& f) {
  HandleTable& t = handle_table();
  std::shared_lock lock(t.mutex);
  const auto it = t.live.find(handle);
  if (it == t.live.end())
    return fail(ANNSPH_EOS_ERR_HANDLE, handle == 0 ? std::string("null EOS handle")
                                                   : "EOS handle " + std::to_string(handle) + " is closed or was never opened");
  return f(static_cast<const AnnEos&>(*it->second));
}

}  // namespace annsph::eos::capi
