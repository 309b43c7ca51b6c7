// The refusal (service::Error) a use case throws, for the tests of service/.
#pragma once

#include <gtest/gtest.h>

#include <functional>

#include "service/error.hpp"

namespace repose::service {

// The Error `f` throws; fails the test when it throws none.
inline Error refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no service::Error";
  return Error(ErrorKind::kMalformed, "none");
}

inline ErrorKind kind_of(const std::function<void()>& f) { return refusal(f).kind(); }

}  // namespace repose::service
