#pragma once
// The training loop's public header lives in the train room: sacnav/rl/train/trainer.hpp. This
// path is kept for the includes of the experiment runner.
#include "sacnav/rl/train/trainer.hpp"
