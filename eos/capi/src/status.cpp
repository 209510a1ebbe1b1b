#include "status.hpp"

#include "annsph/eos.h"

namespace annsph::eos::capi {
namespace {
thread_local std::string last_error;
}

int fail(int status, const std::string& msg) {
  try {
    last_error = msg;
  } catch (...) {
    // keep the status; the message is lost only when memory is exhausted
  }
  return status;
}

}  // namespace annsph::eos::capi

using namespace annsph::eos::capi;

extern "C" const char* annsph_eos_last_error(void) { return last_error.c_str(); }

extern "C" int annsph_eos_set_last_error(int status, const char* msg) {
  return fail(status, msg ? msg : "");
}

extern "C" const char* annsph_eos_version(void) { return "0.1.0"; }

extern "C" const char* annsph_eos_status_name(int status) {
  switch (status) {
    case ANNSPH_EOS_OK: return "ANNSPH_EOS_OK";
    case ANNSPH_EOS_ERR_HANDLE: return "ANNSPH_EOS_ERR_HANDLE";
    case ANNSPH_EOS_ERR_ARGUMENT: return "ANNSPH_EOS_ERR_ARGUMENT";
    case ANNSPH_EOS_ERR_FILE: return "ANNSPH_EOS_ERR_FILE";
    case ANNSPH_EOS_ERR_OUT_OF_RANGE: return "ANNSPH_EOS_ERR_OUT_OF_RANGE";
    case ANNSPH_EOS_ERR_NO_SOLUTION: return "ANNSPH_EOS_ERR_NO_SOLUTION";
    case ANNSPH_EOS_ERR_INTERNAL: return "ANNSPH_EOS_ERR_INTERNAL";
  }
  return "unknown annsph_eos status";
}
