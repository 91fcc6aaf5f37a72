// Shared by the tests of every module: the InputError that a call must throw.
#pragma once

#include <catch2/catch.hpp>
#include <functional>
#include <stdexcept>

#include "graintwin/core/error.h"

namespace graintwin::testing {

// Runs `f`, which must throw InputError; returns it (a test failure if it throws nothing).
inline InputError inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError");
  throw std::logic_error("unreachable");
}

}  // namespace graintwin::testing
