#pragma once
// A trained SAC actor as a torch-free sacnav::Policy: plain float weights, a hand-written forward
// pass (no allocation per call), and the observation normalization and action scaling it was
// trained with. Library sacnav::policy (no LibTorch), used by `sacnav eval` and the ROS node.
//
// Policy file format (version 2; version 1 files keep loading), all little-endian:
//   8 bytes   magic "SACNAVP1"
//   u64       length of the JSON header, then the header (UTF-8):
//             {"format": "sacnav-policy", "version": 2, "layers": [12, 512, 512, 512, 4],
//              "activation": "relu", "action_dim": 2,
//              "observation": {"preset": "paper", "beams": 10, "angle_min_deg": -90,
//                              "angle_max_deg": 90, "range_max": 3.5, "distance_scale": 5.657,
//                              "sectors": 10, "saturating_distance": false,
//                              "goal_sincos": false, "previous_action": false,
//                              "stacked_scans": 1},
//              "action": {"low": [-2, 0], "high": [2, 0.34]}, "metadata": {...}}
//             (version 1: observation holds only beams, range_max, distance_scale: the paper
//             preset on the scene's own sensor)
//   per layer l: float32 weights [layers[l]][layers[l+1]] row-major ([in][out]), float32 bias
//   u64       FNV-1a 64 hash of every byte before it (version 2: the standard offset basis
//             14695981039346656037; version 1 files used 1469598103934665603)
// The network's last layer has 2 * action_dim outputs (mean, raw log std); the deterministic
// action is low + (tanh(mean) + 1) / 2 * (high - low).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/env/observation.hpp"
#include "sacnav/env/policy.hpp"

namespace sacnav {

/// Fully connected ReLU network, layer l maps sizes[l] -> sizes[l+1]; weights row-major [in][out].
struct MlpWeights {
  std::vector<int> sizes;
  std::vector<std::vector<float>> weight;  ///< per layer, sizes[l] * sizes[l+1]
  std::vector<std::vector<float>> bias;    ///< per layer, sizes[l+1]
};

/// Everything a deployed policy needs.
struct PolicyFile {
  MlpWeights actor;
  int action_dim{2};
  int beams{10};               ///< range readings (rays) in the raw observation
  double range_max{3.5};       ///< metres, ranges are divided by it
  double distance_scale{1.0};  ///< metres, goal distance is divided by it (clipped to 1)
  /// The observation preset it was trained with (sectors, memory, extra inputs).
  ObservationConfig observation;
  bool sensor_known{false};                    ///< angle_min/max recorded (version 2)
  double angle_min_deg{-90.0};                 ///< degrees, first ray (version 2)
  double angle_max_deg{90.0};                  ///< degrees, last ray (version 2)
  int version{2};                              ///< format version it was read from
  std::vector<double> action_low{-2.0, 0.0};   ///< per action (omega rad/s, v m/s)
  std::vector<double> action_high{2.0, 0.34};  ///< per action
  std::string metadata_json{"{}"};             ///< free-form JSON object (algorithm, run, ...)
};

/// Writes `file` atomically to `path`.
void save_policy_file(const std::string& path, const PolicyFile& file);
/// Reads and checks a policy file; throws InputError naming the path on a missing, truncated,
/// corrupted or foreign file.
PolicyFile load_policy_file(const std::string& path);
/// Same from bytes in memory (`source` names them in errors).
PolicyFile parse_policy_file(const std::string& bytes, const std::string& source);

class MlpPolicy : public Policy {
 public:
  explicit MlpPolicy(PolicyFile file);
  /// Deterministic action in network units [-1, 1]^A for a normalized observation. No allocation.
  void act_normalized(const float* obs, float* action);
  /// Normalizes the raw observation, runs the network, scales to (omega, v). No allocation.
  Action act(const Observation& obs) override;
  std::string name() const override { return "sac-mlp"; }
  /// Forgets the observation memory (stacked scans, previous command).
  void reset() override;
  /// The command actually sent becomes the previous command of the next observation.
  void executed(const Action& command) override { previous_ = command; }
  /// The sensor it was trained with (version 2 files).
  bool required_lidar(LidarConfig& lidar) const override;
  const PolicyFile& file() const { return file_; }
  int obs_dim() const { return file_.actor.sizes.front(); }

 private:
  PolicyFile file_;
  ObservationEncoder encoder_;
  Action previous_;
  bool fresh_{true};
  std::vector<float> input_, buffer_a_, buffer_b_;
};

/// Loads a policy file as a ready sacnav::Policy (for the evaluator and tools); throws InputError
/// like load_policy_file.
std::unique_ptr<Policy> load_policy(const std::string& path);

/// y[0..out) = bias + x[0..in) W (W row-major [in][out]), then ReLU if `relu`. Vectorized for the
/// running CPU (AVX-512 / AVX2 / baseline chosen at load time).
void dense_forward(const float* x, int in, const float* weight, const float* bias, int out,
                   bool relu, float* y);

}  // namespace sacnav
