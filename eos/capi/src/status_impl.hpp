#pragma once
#include <exception>
#include <new>

#include "annsph/eos.h"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/inverse.hpp"

namespace annsph::eos::capi {

template <class F>
int guarded(int input_status, F&& body) noexcept {
  try {
    return body();
  } catch (const OutOfRangeError& e) {
    return fail(ANNSPH_EOS_ERR_OUT_OF_RANGE, e.what());
  } catch (const NoSolutionError& e) {
    return fail(ANNSPH_EOS_ERR_NO_SOLUTION, e.what());
  } catch (const InputError& e) {
    return fail(input_status, e.what());
  } catch (const std::bad_alloc&) {
    return fail(ANNSPH_EOS_ERR_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return fail(ANNSPH_EOS_ERR_INTERNAL, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(ANNSPH_EOS_ERR_INTERNAL, "internal error: unknown exception");
  }
}

}  // namespace annsph::eos::capi
