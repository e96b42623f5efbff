#pragma once
// The small interface through which the evaluator, the classical planners and the ROS node use a
// controller, learned or not. No LibTorch here.
#include <string>

#include "sacnav/env/nav_env.hpp"

namespace sacnav {

class Policy {
 public:
  virtual ~Policy() = default;
  /// Called at the start of every episode (planners with memory reset it here).
  virtual void reset() {}
  /// Chooses (omega, v) from the raw observation. Must not allocate for learned policies.
  virtual Action act(const Observation& obs) = 0;
  virtual std::string name() const = 0;
  /// Told after act() what the robot was actually sent when a layer after the policy (the
  /// safety shield) changed the command; policies whose observation includes their previous
  /// command use it instead of their own output.
  virtual void executed(const Action& command) { (void)command; }
  /// A policy trained with its own sensor (beams, field of view, range) writes it to `lidar` and
  /// returns true: the evaluator then runs every scene with that sensor (the simulator can fit any
  /// lidar). False: the scene's own sensor is used.
  virtual bool required_lidar(LidarConfig& lidar) const {
    (void)lidar;
    return false;
  }
};

}  // namespace sacnav
