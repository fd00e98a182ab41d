#pragma once
// Bad-input tests: the error a loader must throw.
#include <gtest/gtest.h>

#include "config/load_error.h"

namespace sim::test {

// Runs `load` and returns the config::LoadError it must throw; a test
// failure (and an empty error) when it throws none.
template <class F>
config::LoadError expect_load_error(F&& load) {
  try {
    load();
  } catch (const config::LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a config::LoadError";
  return config::LoadError("", 0, "", "none");
}

}  // namespace sim::test
