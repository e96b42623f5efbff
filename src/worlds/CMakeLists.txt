# Procedural worlds: the generator families and world statistics (uses eval's shortest paths).
target_sources(sacnav_core PRIVATE
  generator.cpp
)
