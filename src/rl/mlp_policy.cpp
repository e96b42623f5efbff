#include "sacnav/rl/mlp_policy.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "rl/binary_io.hpp"
#include "sacnav/core/config.hpp"

namespace sacnav {

namespace {

constexpr int kMaxActions = 8;
// Largest policy file read (docs/RELIABILITY.md); parse_policy_file refuses larger byte strings.
constexpr std::size_t kMaxPolicyBytes = std::size_t{1} << 31;
constexpr char kPolicyMagic[8] = {'S', 'A', 'C', 'N', 'A', 'V', 'P', '1'};

// Version 1 files were written with a non-standard offset basis (a digit missing); version 2
// uses FNV-1a 64 as specified.
constexpr std::uint64_t kFnvOffsetV1 = rl::kFnvOffsetLegacy;
using rl::fnv1a64;

// y[0..out) = bias + sum_i x[i] W[i][0..out) with row stride `ld`. The axpy form keeps the inner
// loop free of reductions, so it vectorizes without reassociating float additions; target_clones
// picks the widest vector unit of the running CPU without exporting -march flags.
__attribute__((target_clones("avx512f", "avx2", "default"))) void dense_strided(
    const float* __restrict x, int in, const float* __restrict weight, int ld,
    const float* __restrict bias, int out, bool relu, float* __restrict y) {
  for (int j = 0; j < out; ++j) y[j] = bias[j];
  for (int i = 0; i < in; ++i) {
    const float xi = x[i];
    const float* __restrict row = weight + static_cast<std::size_t>(i) * ld;
    for (int j = 0; j < out; ++j) y[j] += xi * row[j];
  }
  if (relu) {
    for (int j = 0; j < out; ++j) y[j] = y[j] > 0.0f ? y[j] : 0.0f;
  }
}

void check_weights(const MlpWeights& w, int action_dim, const std::string& source) {
  if (w.sizes.size() < 2 || w.weight.size() != w.sizes.size() - 1 ||
      w.bias.size() != w.weight.size()) {
    throw InputError(source + ": policy network needs at least one layer with weights and biases");
  }
  for (int s : w.sizes) {
    if (s < 1) throw InputError(source + ": layer size " + std::to_string(s) + " must be >= 1");
  }
  for (std::size_t l = 0; l + 1 < w.sizes.size(); ++l) {
    if (w.weight[l].size() != static_cast<std::size_t>(w.sizes[l]) * w.sizes[l + 1] ||
        w.bias[l].size() != static_cast<std::size_t>(w.sizes[l + 1])) {
      throw InputError(source + ": layer " + std::to_string(l) +
                       " has the wrong number of weights");
    }
  }
  if (action_dim < 1 || w.sizes.back() != 2 * action_dim) {
    throw InputError(source + ": last layer has " + std::to_string(w.sizes.back()) +
                     " outputs, expected 2 * action_dim = " + std::to_string(2 * action_dim));
  }
}

RobotConfig command_limits(const PolicyFile& file) {
  RobotConfig robot;
  robot.omega_min = file.action_low[0];
  robot.omega_max = file.action_high[0];
  robot.v_min = file.action_dim > 1 ? file.action_low[1] : 0.0;
  robot.v_max = file.action_dim > 1 ? file.action_high[1] : 0.0;
  return robot;
}

ObservationEncoder make_encoder(const PolicyFile& file) {
  return ObservationEncoder(file.observation, file.beams, file.range_max, file.distance_scale,
                            command_limits(file));
}

}  // namespace

void dense_forward(const float* x, int in, const float* weight, const float* bias, int out,
                   bool relu, float* y) {
  dense_strided(x, in, weight, out, bias, out, relu, y);
}

void save_policy_file(const std::string& path, const PolicyFile& file) {
  check_weights(file.actor, file.action_dim, path);
  nlohmann::json header;
  header["format"] = "sacnav-policy";
  header["version"] = 2;
  header["layers"] = file.actor.sizes;
  header["activation"] = "relu";
  header["action_dim"] = file.action_dim;
  const ObservationConfig& o = file.observation;
  header["observation"] = {
      {"preset", observation_preset_name(o.preset)},
      {"beams", file.beams},
      {"angle_min_deg", file.angle_min_deg},
      {"angle_max_deg", file.angle_max_deg},
      {"range_max", file.range_max},
      {"distance_scale", file.distance_scale},
      {"sectors", o.sectors > 0 ? std::min(o.sectors, file.beams) : file.beams},
      {"saturating_distance", o.saturating_distance},
      {"goal_sincos", o.goal_sincos},
      {"previous_action", o.previous_action},
      {"stacked_scans", o.stacked_scans}};
  header["action"] = {{"low", file.action_low}, {"high", file.action_high}};
  header["metadata"] = nlohmann::json::parse(file.metadata_json);
  const std::string text = header.dump();
  std::vector<char> out;
  rl::ByteWriter w(out);
  w.bytes(kPolicyMagic, sizeof(kPolicyMagic));
  w.string(text);
  for (std::size_t l = 0; l < file.actor.weight.size(); ++l) {
    w.bytes(file.actor.weight[l].data(), file.actor.weight[l].size() * sizeof(float));
    w.bytes(file.actor.bias[l].data(), file.actor.bias[l].size() * sizeof(float));
  }
  w.pod<std::uint64_t>(fnv1a64(out.data(), out.size()));
  write_file_atomic(path, std::string(out.begin(), out.end()));
}

PolicyFile parse_policy_file(const std::string& bytes, const std::string& source) {
  rl::ByteReader r(bytes.data(), bytes.size(), source);
  char magic[sizeof(kPolicyMagic)];
  r.bytes(magic, sizeof(magic));
  if (std::memcmp(magic, kPolicyMagic, sizeof(magic)) != 0) {
    throw InputError(source + ": not a sacnav policy file (bad magic; expected SACNAVP1)");
  }
  if (bytes.size() < sizeof(kPolicyMagic) + 16)
    throw InputError(source + ": truncated policy file");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (bytes.size() > kMaxPolicyBytes) {
    throw InputError(source + ": " + std::to_string(bytes.size()) +
                     " bytes is too large for a policy file (limit 2 GiB)");
  }
  const std::string text = r.string();
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(source + ": policy header is not valid JSON: " + e.what());
  }
  PolicyFile file;
  try {
    if (h.at("format") != "sacnav-policy" || (h.at("version") != 1 && h.at("version") != 2)) {
      throw InputError(source + ": unsupported policy format/version " + h.at("format").dump() +
                       " " + h.at("version").dump() + " (this sacnav reads versions 1 and 2)");
    }
    file.version = h.at("version").get<int>();
    file.actor.sizes = h.at("layers").get<std::vector<int>>();
    file.action_dim = h.at("action_dim").get<int>();
    const nlohmann::json& o = h.at("observation");
    file.beams = o.at("beams").get<int>();
    file.range_max = o.at("range_max").get<double>();
    file.distance_scale = o.at("distance_scale").get<double>();
    file.observation = ObservationConfig{};
    if (file.version >= 2) {
      const std::string preset = o.at("preset").get<std::string>();
      if (preset != "paper" && preset != "generalist") {
        throw InputError(source + ": observation.preset = '" + preset +
                         "': unknown (paper, generalist)");
      }
      file.observation.preset =
          preset == "generalist" ? ObservationPreset::kGeneralist : ObservationPreset::kPaper;
      file.sensor_known = true;
      file.angle_min_deg = o.at("angle_min_deg").get<double>();
      file.angle_max_deg = o.at("angle_max_deg").get<double>();
      file.observation.lidar_beams = file.beams;
      file.observation.range_max = file.range_max;
      file.observation.distance_scale = file.distance_scale;
      file.observation.sectors = o.at("sectors").get<int>();
      file.observation.saturating_distance = o.at("saturating_distance").get<bool>();
      file.observation.goal_sincos = o.at("goal_sincos").get<bool>();
      file.observation.previous_action = o.at("previous_action").get<bool>();
      file.observation.stacked_scans = o.at("stacked_scans").get<int>();
    }
    file.action_low = h.at("action").at("low").get<std::vector<double>>();
    file.action_high = h.at("action").at("high").get<std::vector<double>>();
    file.metadata_json = h.value("metadata", nlohmann::json::object()).dump();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": policy header: " + e.what());
  }
  if (file.actor.sizes.size() < 2) throw InputError(source + ": policy header: no layers");
  for (int s : file.actor.sizes) {
    if (s < 1 || s > 65536)
      throw InputError(source + ": policy header: bad layer size " + std::to_string(s));
  }
  // The weights must be in the file before they are allocated (a header may claim 65536^2 floats).
  std::size_t weight_bytes = 0;
  for (std::size_t l = 0; l + 1 < file.actor.sizes.size(); ++l) {
    weight_bytes += (static_cast<std::size_t>(file.actor.sizes[l]) + 1) *
                    static_cast<std::size_t>(file.actor.sizes[l + 1]) * sizeof(float);
  }
  if (weight_bytes > r.remaining()) {
    throw InputError(source +
                     ": policy file truncated: " + std::to_string(file.actor.sizes.size()) +
                     " layer sizes need " + std::to_string(weight_bytes) + " bytes of weights, " +
                     std::to_string(r.remaining()) + " left");
  }
  for (std::size_t l = 0; l + 1 < file.actor.sizes.size(); ++l) {
    std::vector<float> w(static_cast<std::size_t>(file.actor.sizes[l]) * file.actor.sizes[l + 1]);
    std::vector<float> b(static_cast<std::size_t>(file.actor.sizes[l + 1]));
    r.bytes(w.data(), w.size() * sizeof(float));
    r.bytes(b.data(), b.size() * sizeof(float));
    file.actor.weight.push_back(std::move(w));
    file.actor.bias.push_back(std::move(b));
  }
  if (r.remaining() != 8) {
    throw InputError(source + ": policy file has " + std::to_string(r.remaining()) +
                     " bytes after the weights, expected 8 (truncated or corrupted)");
  }
  const std::uint64_t offset = file.version >= 2 ? rl::kFnvOffset : kFnvOffsetV1;
  if (fnv1a64(bytes.data(), bytes.size() - 8, offset) != stored) {
    throw InputError(source + ": policy file checksum mismatch (corrupted)");
  }
  check_weights(file.actor, file.action_dim, source);
  if (file.beams < 1 || file.beams > 4096) {
    throw InputError(source + ": observation.beams = " + std::to_string(file.beams) +
                     ": must be in [1, 4096]");
  }
  const ObservationConfig& oc = file.observation;
  if (oc.sectors < 1 && file.version >= 2) {
    throw InputError(source + ": observation.sectors = " + std::to_string(oc.sectors) +
                     ": must be >= 1");
  }
  if (oc.sectors > file.beams || oc.stacked_scans < 1 || oc.stacked_scans > 16) {
    throw InputError(source + ": observation.sectors = " + std::to_string(oc.sectors) +
                     ", stacked_scans = " + std::to_string(oc.stacked_scans) +
                     ": need 1 <= sectors <= beams and 1 <= stacked_scans <= 16");
  }
  if (static_cast<int>(file.action_low.size()) != file.action_dim ||
      static_cast<int>(file.action_high.size()) != file.action_dim) {
    throw InputError(source + ": action.low/high must have action_dim entries");
  }
  for (int k = 0; k < file.action_dim; ++k) {
    if (!(file.action_low[k] <= file.action_high[k])) {
      throw InputError(source + ": action.low[" + std::to_string(k) + "] > action.high");
    }
  }
  if (!(file.range_max > 0.0) || !(file.distance_scale > 0.0)) {
    throw InputError(source + ": observation.range_max and distance_scale must be > 0");
  }
  const int inputs = make_encoder(file).size();
  if (file.actor.sizes.front() != inputs) {
    throw InputError(source + ": observation (" + observation_preset_name(oc.preset) + ", " +
                     std::to_string(file.beams) + " beams) makes " + std::to_string(inputs) +
                     " inputs but the network takes " + std::to_string(file.actor.sizes.front()));
  }
  return file;
}

PolicyFile load_policy_file(const std::string& path) {
  return parse_policy_file(read_text_file(path, kMaxPolicyBytes), path);
}

std::unique_ptr<Policy> load_policy(const std::string& path) {
  return std::make_unique<MlpPolicy>(load_policy_file(path));
}

MlpPolicy::MlpPolicy(PolicyFile file) : file_(std::move(file)) {
  check_weights(file_.actor, file_.action_dim, "policy");
  if (file_.action_dim > kMaxActions) throw InputError("policy: at most 8 action dimensions");
  encoder_ = make_encoder(file_);
  if (encoder_.size() != file_.actor.sizes.front()) {
    throw InputError("policy: the observation makes " + std::to_string(encoder_.size()) +
                     " inputs but the network takes " + std::to_string(file_.actor.sizes.front()));
  }
  const int widest = *std::max_element(file_.actor.sizes.begin(), file_.actor.sizes.end());
  input_.assign(static_cast<std::size_t>(file_.actor.sizes.front()), 0.0f);
  buffer_a_.assign(static_cast<std::size_t>(widest), 0.0f);
  buffer_b_.assign(static_cast<std::size_t>(widest), 0.0f);
}

void MlpPolicy::act_normalized(const float* obs, float* action) {
  const MlpWeights& w = file_.actor;
  const int layers = static_cast<int>(w.sizes.size()) - 1;
  const float* x = obs;
  float* y = buffer_a_.data();
  for (int l = 0; l < layers; ++l) {
    const bool last = l + 1 == layers;
    // The last layer only needs the mean columns.
    const int out = last ? file_.action_dim : w.sizes[l + 1];
    dense_strided(x, w.sizes[l], w.weight[l].data(), w.sizes[l + 1], w.bias[l].data(), out, !last,
                  y);
    x = y;
    y = (y == buffer_a_.data()) ? buffer_b_.data() : buffer_a_.data();
  }
  for (int k = 0; k < file_.action_dim; ++k) action[k] = std::tanh(x[k]);
}

Action MlpPolicy::act(const Observation& obs) {
  if (static_cast<int>(obs.ranges.size()) != file_.beams) {
    throw InputError("policy expects " + std::to_string(file_.beams) + " range readings, got " +
                     std::to_string(obs.ranges.size()));
  }
  if (fresh_) encoder_.reset();
  encoder_.push(obs, fresh_ ? Action{} : previous_);
  fresh_ = false;
  encoder_.write(input_.data());
  float a[kMaxActions];
  act_normalized(input_.data(), a);
  Action action;
  auto scale = [&](int k) {
    return file_.action_low[k] +
           0.5 * (static_cast<double>(a[k]) + 1.0) * (file_.action_high[k] - file_.action_low[k]);
  };
  action.omega = scale(0);
  action.v = file_.action_dim > 1 ? scale(1) : 0.0;
  previous_ = action;
  return action;
}

void MlpPolicy::reset() {
  fresh_ = true;
  previous_ = Action{};
}

bool MlpPolicy::required_lidar(LidarConfig& lidar) const {
  if (!file_.sensor_known) return false;
  lidar.beams = file_.beams;
  lidar.angle_min_deg = file_.angle_min_deg;
  lidar.angle_max_deg = file_.angle_max_deg;
  lidar.range_max = file_.range_max;
  return true;
}

}  // namespace sacnav
