#pragma once
// Generated dense worlds shared by the benchmarks: a default cellular world (BARN-style, ~300
// circles) and a clutter world with ~300 mixed shapes, both from generator seed 900000.
#include <string>
#include <vector>

#include "sacnav/worlds/generator.hpp"

namespace sacnav::bench {

/// World `index` (0: cellular, 1: clutter), generated once.
inline const Scenario& dense_world(int index) {
  static const std::vector<Scenario> worlds = [] {
    std::vector<Scenario> list;
    GeneratorConfig c;
    list.push_back(generate_world(c, 900000));
    c.family = "clutter";
    c.clutter.width = 10.0;
    c.clutter.height = 6.0;
    c.clutter.density = 0.2;
    c.clutter.size_min = 0.06;
    c.clutter.size_max = 0.16;
    c.clutter.circle_weight = 0.6;
    c.clutter.box_weight = 0.25;
    c.clutter.convex_weight = 0.1;
    c.clutter.concave_weight = 0.05;
    list.push_back(generate_world(c, 900000));
    return list;
  }();
  return worlds[static_cast<std::size_t>(index)];
}

constexpr int kDenseWorldCount = 2;

}  // namespace sacnav::bench
