#pragma once
// Status codes and the thread-local last error message of the C interface, and the one place
// where C++ exceptions are turned into status codes (nothing may unwind into C or Fortran).
#include <string>

namespace annsph::eos::capi {

// Records msg as this thread's last error and returns status.
int fail(int status, const std::string& msg);

// Runs body (returning a status) and maps any exception to a status; `input_status` is what an
// InputError means in this call (ANNSPH_EOS_ERR_FILE while opening, ..._ARGUMENT otherwise).
template <class F>
int guarded(int input_status, F&& body) noexcept;

}  // namespace annsph::eos::capi

#include "status_impl.hpp"
