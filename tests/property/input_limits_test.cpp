// Resource limits on input (docs/RELIABILITY.md): oversized or hostile files are refused with a
// clear InputError in well under a second or two, never an out-of-memory kill or a long hang.
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

const std::string kHead =
    "name: limits\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0}\n"
    "goal: {x: 1.0, y: 0.0}\n";

// Sanitizer builds (the asan preset) run the parsers several times slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlowdown = 5.0;
#else
constexpr double kSlowdown = 1.0;
#endif

// Runs `load`, expects an InputError whose text holds `needle`, within `seconds` (times the
// sanitizer slowdown).
void expect_refused(const std::function<void()>& load, const std::string& needle,
                    double seconds = 5.0) {
  seconds *= kSlowdown;
  const auto start = std::chrono::steady_clock::now();
  try {
    load();
    ADD_FAILURE() << "accepted; expected an error containing '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(took, seconds) << "refusing took " << took << " s";
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/input_limits_" + std::to_string(::getpid()) + "_" + name;
}

TEST(InputLimits, MillionObstacleScenarioFileIsRefusedBySize) {
  const std::string path = temp_path("million.yaml");
  {
    std::ofstream out(path);
    out << kHead << "obstacles:\n";
    for (int i = 0; i < 1000000; ++i) out << "  - circle: {x: 1.5, y: 1.5, radius: 0.01}\n";
  }
  expect_refused([&] { load_scenario(path); }, "larger than the limit");
  std::remove(path.c_str());
}

TEST(InputLimits, ObstacleCountCap) {
  // 100001 aliases of one circle: small text, few nodes, but more obstacles than the cap.
  std::string text = kHead + "c: &c {circle: {x: 1.5, y: 1.5, radius: 0.01}}\nobstacles: [*c";
  for (int i = 0; i < 100000; ++i) text += ", *c";
  text += "]\n";
  expect_refused([&] { parse_scenario(text, "many.yaml"); }, "more than the limit of 100000");
}

TEST(InputLimits, TenMillionPointPolygonIsRefused) {
  std::string text = kHead + "obstacles:\n  - polygon: {points: [";
  text.reserve(70000000);
  for (int i = 0; i < 10000000; ++i) text += "[1,1],";
  text += "[1,2]]}\n";
  expect_refused([&] { parse_scenario(text, "huge_polygon.yaml"); }, "too large for a YAML file");
}

TEST(InputLimits, PolygonPointCap) {
  std::string text = kHead + "obstacles:\n  - polygon: {points: [";
  for (int i = 0; i <= 10000; ++i) text += "[1.5, " + std::to_string(i * 1e-5) + "], ";
  text += "[1.6, 0.0]]}\n";
  expect_refused([&] { parse_scenario(text, "points.yaml"); }, "more than the limit of 10000");
}

// Nine levels of nine references each: 9^9 (387 million) nodes once expanded.
std::string alias_bomb() {
  std::string text = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 9; ++k) text += prev + (k < 8 ? ", " : "");
    text += "]\n";
  }
  return text;
}

TEST(InputLimits, AliasBombInAScenarioIsRefused) {
  expect_refused([] { parse_scenario(alias_bomb() + kHead, "bomb.yaml"); }, "aliases");
  // The same under a key that is read: the error message must not expand the value either.
  expect_refused([] { parse_scenario(alias_bomb() + "name: *a8\n" + kHead.substr(13), "b.yaml"); },
                 "aliases");
}

TEST(InputLimits, AliasBombInAConfigIsRefused) {
  expect_refused([] { config_from_yaml_text<EnvConfig>(alias_bomb(), "bomb_config.yaml"); },
                 "aliases");
}

TEST(InputLimits, TooManyNodesIsRefusedWhileParsing) {
  std::string text = "x: [";
  for (int i = 0; i < 1100000; ++i) text += "1,";
  text += "1]\n";
  expect_refused([&] { config_from_yaml_text<EnvConfig>(text, "nodes.yaml"); }, "nodes (limit)");
}

TEST(InputLimits, TenGigabyteFileNamedAsAPolicyOrScenario) {
  const std::string path = temp_path("ten_gb.sacnav");
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, off_t{10} << 30), 0) << std::strerror(errno);  // sparse
  ::close(fd);
  expect_refused([&] { load_policy_file(path); }, "larger than the limit");
  expect_refused([&] { load_scenario(path); }, "larger than the limit");
  ::unlink(path.c_str());
}

TEST(InputLimits, EndlessDeviceNamedAsAScenario) {
  expect_refused([] { load_scenario("/dev/zero"); }, "larger than the limit");
}

TEST(InputLimits, FolderNamedAsAScenario) {
  expect_refused([] { load_scenario(::testing::TempDir()); }, "is a folder");
}

// A policy header claiming layers of 65536 x 65536 floats (16 GiB) in a file of a few bytes.
TEST(InputLimits, PolicyHeaderClaimingHugeLayersIsRefusedBeforeAllocating) {
  const std::string bytes =
      read_text_file(std::string(SACNAV_SOURCE_DIR) + "/models/obstacle_free.sacnav");
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data() + 8, 8);
  nlohmann::json header = nlohmann::json::parse(bytes.substr(16, length));
  header["layers"] = {12, 65536, 65536, 65536, 4};
  const std::string text = header.dump();
  std::string forged(bytes.data(), 8);
  const std::uint64_t size = text.size();
  forged.append(reinterpret_cast<const char*>(&size), 8);
  forged += text;
  forged += std::string(64, '\0');
  expect_refused([&] { parse_policy_file(forged, "forged.sacnav"); }, "truncated", 1.0);
}

}  // namespace
}  // namespace sacnav
