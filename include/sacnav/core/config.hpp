#pragma once
// One description per config struct, used for reading, writing and (later) ROS parameters.
// Each config struct has a member `void visit(FieldVisitor& v)` listing its fields with units;
// the YAML reader rejects unknown keys and non-finite numbers, naming the source and key path.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/core/error.hpp"

namespace sacnav {

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void field(const char* key, double& value, const char* unit) = 0;
  virtual void field(const char* key, int& value, const char* unit) = 0;
  virtual void field(const char* key, std::int64_t& value, const char* unit) = 0;
  virtual void field(const char* key, bool& value) = 0;
  virtual void field(const char* key, std::string& value) = 0;
  virtual void field(const char* key, std::vector<int>& value, const char* unit) = 0;
  virtual void field(const char* key, std::vector<double>& value, const char* unit) = 0;
  /// Enter a nested mapping. Returns false when a reader finds no such key (keep defaults).
  virtual bool begin_section(const char* key) = 0;
  virtual void end_section() = 0;
  /// A string field restricted to `allowed` values.
  virtual void choice(const char* key, std::string& value,
                      const std::vector<std::string>& allowed) = 0;

  template <class T>
  void section(const char* key, T& value) {
    if (begin_section(key)) {
      value.visit(*this);
      end_section();
    }
  }

  /// An enum stored as one of the named strings.
  template <class E>
  void enumeration(const char* key, E& value,
                   std::initializer_list<std::pair<const char*, E>> names) {
    std::vector<std::string> allowed;
    std::string current;
    for (const auto& [name, option] : names) {
      allowed.emplace_back(name);
      if (option == value) current = name;
    }
    choice(key, current, allowed);
    for (const auto& [name, option] : names) {
      if (current == name) value = option;
    }
  }
};

/// Reads `text` (YAML, a mapping) into a struct through `visit`; `source` names the file in errors.
/// Throws InputError on a parse error, unknown key, wrong type or non-finite number.
void read_yaml_text(const std::string& text, const std::string& source,
                    const std::function<void(FieldVisitor&)>& visit);
/// Reads the YAML file at `path` (see read_yaml_text). A missing file is an InputError.
void read_yaml_file(const std::string& path, const std::function<void(FieldVisitor&)>& visit);
/// Writes every field, nested sections as nested mappings, with units as comments.
std::string write_yaml_text(const std::function<void(FieldVisitor&)>& visit);
/// Writes every field as one JSON object (nested sections as nested objects), e.g. for the
/// config records of eval.json and policy metadata.
std::string write_json_text(const std::function<void(FieldVisitor&)>& visit);

template <class T>
T config_from_yaml_text(const std::string& text, const std::string& source, T defaults = T{}) {
  read_yaml_text(text, source, [&](FieldVisitor& v) { defaults.visit(v); });
  return defaults;
}
template <class T>
T config_from_yaml_file(const std::string& path, T defaults = T{}) {
  read_yaml_file(path, [&](FieldVisitor& v) { defaults.visit(v); });
  return defaults;
}
template <class T>
std::string config_to_yaml(const T& config) {
  T copy = config;
  return write_yaml_text([&](FieldVisitor& v) { copy.visit(v); });
}
template <class T>
std::string config_to_json(const T& config) {
  T copy = config;
  return write_json_text([&](FieldVisitor& v) { copy.visit(v); });
}

/// Input limits (docs/RELIABILITY.md): larger input is an InputError, never an out-of-memory kill
/// or a multi-minute parse.
/// Bytes of YAML text (scenario, config): generated worlds are under 100 kB.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;
/// YAML nodes (scalars, sequences, mappings) in one document, counted as parsed and again with
/// every alias expanded (an alias bomb is refused without being expanded).
inline constexpr std::size_t kMaxYamlNodes = 1000000;
/// Nesting levels a YAML document may have once its aliases are expanded (an alias inside its own
/// anchor makes it endless).
inline constexpr int kMaxYamlDepth = 200;
/// Bytes read_text_file reads unless told otherwise (checkpoints are the largest files).
inline constexpr std::size_t kMaxReadBytes = std::size_t{4} << 30;

/// Reads the whole file, or throws InputError naming it; a file (or stream) longer than
/// `max_bytes` is an InputError, detected before reading where the size is known.
std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxReadBytes);
/// Writes `contents` atomically: a temporary file beside `path`, fsync, rename, fsync of the
/// folder. On failure throws std::runtime_error naming the step and the OS error, removes the
/// temporary file and leaves any previous file at `path` untouched.
void write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace sacnav
