#pragma once
// The C interface's handle table: integer handles that are never reused, so a closed or
// invented handle is detected instead of dereferenced. Evaluations hold a shared lock, close
// an exclusive one, so closing waits for evaluations still running on other threads.
#include <cstdint>
#include <memory>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos::capi {

std::int64_t register_eos(std::unique_ptr<AnnEos> eos);
bool unregister_eos(std::int64_t handle);  // false when unknown

// Calls f(const AnnEos&) under the shared lock; returns f's status, or ANNSPH_EOS_ERR_HANDLE.
template <class F>
int with_eos(std::int64_t handle, F&& f);

}  // namespace annsph::eos::capi

#include "handles_impl.hpp"
