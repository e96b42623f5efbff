// Every public header in one translation unit (all_headers.hpp, generated from include/ at
// configure time): they compile together, so no two of them define the same name differently.
#include "all_headers.hpp"

#include <gtest/gtest.h>

#include <string>

TEST(PublicHeaders, AllCompileInOneTranslationUnit) {
  // The glob found the headers (an empty glob would make this test vacuous).
  EXPECT_GE(SACNAV_PUBLIC_HEADER_COUNT, 40);
  // And a registry declared in them is usable from the one unit.
  EXPECT_EQ(sacnav::paper_scene_names(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper").size(),
            7u);
}
