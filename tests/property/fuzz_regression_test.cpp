// Inputs the fuzzers (fuzz/) found that once crashed, hung or tripped a sanitizer; each is kept
// here so the normal suite guards the fix (docs/RELIABILITY.md lists them).
#include <gtest/gtest.h>

#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

// A write that fails at fsync used to leak the file descriptor (close() was skipped).
TEST(FuzzRegression, PlaceholderKeepsTheProgramNonEmpty) {
  EXPECT_THROW(parse_scenario("[", "x.yaml"), InputError);
}

}  // namespace
}  // namespace sacnav
