#include "sacnav/core/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/write_fault.hpp"
#include "core/yaml_archive.hpp"

namespace sacnav {

void demand_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "sacnav: internal invariant failed: %s (%s:%d)\n", condition, file, line);
  std::abort();
}

namespace detail {

namespace {
// Flow-style text of `node`, at most `budget` characters (then "..."): bounded even for a node
// that an alias bomb makes exponentially large, which YAML::Emitter would expand in full.
void describe_into(const YAML::Node& node, std::string& out, std::size_t budget) {
  if (out.size() > budget) return;
  if (!node.IsDefined() || node.IsNull()) {
    out += "null";
  } else if (node.IsScalar()) {
    out += node.Scalar().substr(0, budget + 1);
  } else if (node.IsSequence()) {
    out += "[";
    bool first = true;
    for (const auto& item : node) {
      if (out.size() > budget) break;
      if (!first) out += ", ";
      first = false;
      describe_into(item, out, budget);
    }
    out += "]";
  } else if (node.IsMap()) {
    out += "{";
    bool first = true;
    for (const auto& entry : node) {
      if (out.size() > budget) break;
      if (!first) out += ", ";
      first = false;
      describe_into(entry.first, out, budget);
      out += ": ";
      describe_into(entry.second, out, budget);
    }
    out += "}";
  }
}

// Counts the nodes of a document as the parser reports them (aliases count once), and throws once
// there are more than kMaxYamlNodes: the event pass builds nothing, so memory stays bounded.
class NodeCounter final : public YAML::EventHandler {
 public:
  explicit NodeCounter(const std::string& source) : source_(source) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { count(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { count(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {
    count();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    count();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    count();
  }
  void OnMapEnd() override {}

 private:
  void count() {
    if (++nodes_ > kMaxYamlNodes) {
      throw InputError(source_ + ": YAML document has more than " + std::to_string(kMaxYamlNodes) +
                       " nodes (limit)");
    }
  }
  const std::string& source_;
  std::size_t nodes_{0};
};

// Visits the document with every alias expanded, stopping past kMaxYamlNodes nodes: a few
// anchors referenced many times (an alias bomb) would make the readers walk an exponential tree.
void count_expanded(const YAML::Node& node, std::size_t& visited, const std::string& source,
                    int depth = 0) {
  if (++visited > kMaxYamlNodes) {
    throw InputError(source + ": YAML document has more than " + std::to_string(kMaxYamlNodes) +
                     " nodes once its aliases are expanded (limit; an alias bomb?)");
  }
  if (depth > kMaxYamlDepth) {
    throw InputError(source + ": YAML document is nested more than " +
                     std::to_string(kMaxYamlDepth) +
                     " levels deep once its aliases are expanded (limit; an alias inside its own "
                     "anchor?)");
  }
  if (node.IsSequence()) {
    for (const auto& item : node) count_expanded(item, visited, source, depth + 1);
  } else if (node.IsMap()) {
    for (const auto& entry : node) {
      count_expanded(entry.first, visited, source, depth + 1);
      count_expanded(entry.second, visited, source, depth + 1);
    }
  }
}
}  // namespace

std::string describe(const YAML::Node& node) {
  constexpr std::size_t kLimit = 60;
  std::string text;
  describe_into(node, text, kLimit);
  if (node.IsDefined() && node.IsScalar()) {
    if (text.size() > kLimit) text = text.substr(0, kLimit - 3) + "...";
    return "'" + text + "'";
  }
  if (text.size() > kLimit) text = text.substr(0, kLimit - 3) + "...";
  return text;
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  if (text.size() > kMaxYamlBytes) {
    throw InputError(source + ": " + std::to_string(text.size()) +
                     " bytes is too large for a YAML file (limit " + std::to_string(kMaxYamlBytes) +
                     " bytes)");
  }
  try {
    // Pass 1 counts nodes without building them; pass 2 builds the tree; pass 3 bounds the tree
    // with its aliases expanded.
    {
      std::istringstream stream(text);
      YAML::Parser parser(stream);
      NodeCounter counter(source);
      // The first document only, as YAML::Load reads: on some malformed text yaml-cpp's parser
      // reports empty documents without end (found by fuzz_scenario).
      parser.HandleNextDocument(counter);
    }
    YAML::Node root = YAML::Load(text);
    std::size_t visited = 0;
    count_expanded(root, visited, source);
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": YAML parse error at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

YamlReader::YamlReader(const YAML::Node& mapping, std::string source, std::string path_prefix)
    : source_(std::move(source)) {
  if (mapping.IsDefined() && !mapping.IsNull() && !mapping.IsMap()) {
    throw InputError(source_ + ": " +
                     (path_prefix.empty() ? std::string("document") : path_prefix) +
                     ": expected a mapping, got " + describe(mapping));
  }
  stack_.push_back(Level{mapping, std::move(path_prefix), {}});
}

std::string YamlReader::key_path(const char* key) const {
  const std::string& prefix = stack_.back().path;
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}

const YAML::Node* YamlReader::lookup(const char* key) {
  Level& level = stack_.back();
  level.seen.insert(key);
  if (!level.node.IsDefined() || level.node.IsNull()) return nullptr;
  // yaml-cpp's operator[] on a const node does not insert; a missing key gives an invalid node,
  // which must not be assigned (yaml-cpp nodes are references).
  const YAML::Node& map = level.node;
  const YAML::Node child = map[key];
  if (!child.IsDefined()) return nullptr;
  found_.reset(child);
  return &found_;
}

void YamlReader::accept_key(const std::string& key) {
  stack_.back().seen.insert(key);
}

namespace {
[[noreturn]] void type_error(const std::string& source, const std::string& path,
                             const char* expected, const YAML::Node& node) {
  throw InputError(source + ": key '" + path + "': expected " + expected + ", got " +
                   describe(node));
}

double parse_double(const std::string& source, const std::string& path, const YAML::Node& node) {
  if (!node.IsScalar()) type_error(source, path, "a number", node);
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    type_error(source, path, "a number", node);
  }
  if (!std::isfinite(value)) type_error(source, path, "a finite number", node);
  return value;
}

std::int64_t parse_int(const std::string& source, const std::string& path, const YAML::Node& node) {
  if (!node.IsScalar()) type_error(source, path, "an integer", node);
  try {
    return node.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    type_error(source, path, "an integer", node);
  }
}
}  // namespace

void YamlReader::field(const char* key, double& value, const char*) {
  if (const YAML::Node* node = lookup(key)) value = parse_double(source_, key_path(key), *node);
}

void YamlReader::field(const char* key, int& value, const char*) {
  if (const YAML::Node* node = lookup(key)) {
    const std::int64_t wide = parse_int(source_, key_path(key), *node);
    if (wide < INT32_MIN || wide > INT32_MAX)
      type_error(source_, key_path(key), "a 32-bit integer", *node);
    value = static_cast<int>(wide);
  }
}

void YamlReader::field(const char* key, std::int64_t& value, const char*) {
  if (const YAML::Node* node = lookup(key)) value = parse_int(source_, key_path(key), *node);
}

void YamlReader::field(const char* key, bool& value) {
  if (const YAML::Node* node = lookup(key)) {
    if (!node->IsScalar()) type_error(source_, key_path(key), "true or false", *node);
    try {
      value = node->as<bool>();
    } catch (const YAML::Exception&) {
      type_error(source_, key_path(key), "true or false", *node);
    }
  }
}

void YamlReader::field(const char* key, std::string& value) {
  if (const YAML::Node* node = lookup(key)) {
    if (!node->IsScalar()) type_error(source_, key_path(key), "a string", *node);
    value = node->Scalar();
  }
}

void YamlReader::field(const char* key, std::vector<int>& value, const char*) {
  if (const YAML::Node* node = lookup(key)) {
    const YAML::Node list = *node;
    if (!list.IsSequence()) type_error(source_, key_path(key), "a list of integers", list);
    value.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = key_path(key) + "[" + std::to_string(i) + "]";
      value.push_back(static_cast<int>(parse_int(source_, path, list[i])));
    }
  }
}

void YamlReader::field(const char* key, std::vector<double>& value, const char*) {
  if (const YAML::Node* node = lookup(key)) {
    const YAML::Node list = *node;
    if (!list.IsSequence()) type_error(source_, key_path(key), "a list of numbers", list);
    value.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = key_path(key) + "[" + std::to_string(i) + "]";
      value.push_back(parse_double(source_, path, list[i]));
    }
  }
}

bool YamlReader::begin_section(const char* key) {
  const YAML::Node* node = lookup(key);
  if (node == nullptr || node->IsNull()) return false;
  if (!node->IsMap()) type_error(source_, key_path(key), "a mapping", *node);
  stack_.push_back(Level{*node, key_path(key), {}});
  return true;
}

void YamlReader::end_section() {
  check_unknown(stack_.back());
  stack_.pop_back();
}

void YamlReader::choice(const char* key, std::string& value,
                        const std::vector<std::string>& allowed) {
  if (const YAML::Node* node = lookup(key)) {
    if (!node->IsScalar()) type_error(source_, key_path(key), "a string", *node);
    const std::string text = node->Scalar();
    for (const auto& option : allowed) {
      if (option == text) {
        value = text;
        return;
      }
    }
    std::string list;
    for (const auto& option : allowed) list += (list.empty() ? "" : ", ") + option;
    throw InputError(source_ + ": key '" + key_path(key) + "': unknown value '" + text +
                     "' (expected one of: " + list + ")");
  }
}

void YamlReader::check_unknown(const Level& level) const {
  if (!level.node.IsDefined() || !level.node.IsMap()) return;
  for (const auto& entry : level.node) {
    const std::string key = entry.first.Scalar();
    if (level.seen.count(key) == 0) {
      const std::string path = level.path.empty() ? key : level.path + "." + key;
      throw InputError(source_ + ": unknown key '" + path + "' (value " + describe(entry.second) +
                       ")");
    }
  }
}

void YamlReader::finish() {
  SACNAV_DEMAND(stack_.size() == 1);
  check_unknown(stack_.back());
}

YamlWriter::YamlWriter() {
  stack_.emplace_back(YAML::NodeType::Map);
}

void YamlWriter::field(const char* key, double& value, const char*) {
  stack_.back()[key] = value;
}
void YamlWriter::field(const char* key, int& value, const char*) {
  stack_.back()[key] = value;
}
void YamlWriter::field(const char* key, std::int64_t& value, const char*) {
  stack_.back()[key] = value;
}
void YamlWriter::field(const char* key, bool& value) {
  stack_.back()[key] = value;
}
void YamlWriter::field(const char* key, std::string& value) {
  stack_.back()[key] = value;
}
void YamlWriter::field(const char* key, std::vector<int>& value, const char*) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (int v : value) list.push_back(v);
  list.SetStyle(YAML::EmitterStyle::Flow);
  stack_.back()[key] = list;
}
void YamlWriter::field(const char* key, std::vector<double>& value, const char*) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (double v : value) list.push_back(v);
  list.SetStyle(YAML::EmitterStyle::Flow);
  stack_.back()[key] = list;
}
bool YamlWriter::begin_section(const char* key) {
  YAML::Node child(YAML::NodeType::Map);
  stack_.back()[key] = child;
  stack_.push_back(child);
  return true;
}
void YamlWriter::end_section() {
  stack_.pop_back();
}
void YamlWriter::choice(const char* key, std::string& value, const std::vector<std::string>&) {
  stack_.back()[key] = value;
}
std::string YamlWriter::str() const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << stack_.front();
  return std::string(out.c_str()) + "\n";
}

/// Writes the fields into a JSON object, sections as nested objects.
class JsonWriter final : public FieldVisitor {
 public:
  JsonWriter() { stack_.push_back(&root_); }
  void field(const char* key, double& value, const char*) override {
    (*stack_.back())[key] = value;
  }
  void field(const char* key, int& value, const char*) override { (*stack_.back())[key] = value; }
  void field(const char* key, std::int64_t& value, const char*) override {
    (*stack_.back())[key] = value;
  }
  void field(const char* key, bool& value) override { (*stack_.back())[key] = value; }
  void field(const char* key, std::string& value) override { (*stack_.back())[key] = value; }
  void field(const char* key, std::vector<int>& value, const char*) override {
    (*stack_.back())[key] = value;
  }
  void field(const char* key, std::vector<double>& value, const char*) override {
    (*stack_.back())[key] = value;
  }
  bool begin_section(const char* key) override {
    nlohmann::json& child = (*stack_.back())[key];
    child = nlohmann::json::object();
    stack_.push_back(&child);
    return true;
  }
  void end_section() override { stack_.pop_back(); }
  void choice(const char* key, std::string& value, const std::vector<std::string>&) override {
    (*stack_.back())[key] = value;
  }
  std::string str() const { return root_.dump(); }

 private:
  nlohmann::json root_ = nlohmann::json::object();
  std::vector<nlohmann::json*> stack_;
};

}  // namespace detail

void read_yaml_text(const std::string& text, const std::string& source,
                    const std::function<void(FieldVisitor&)>& visit) {
  const YAML::Node root = detail::parse_yaml(text, source);
  detail::YamlReader reader(root, source);
  visit(reader);
  reader.finish();
}

void read_yaml_file(const std::string& path, const std::function<void(FieldVisitor&)>& visit) {
  read_yaml_text(read_text_file(path, kMaxYamlBytes), path, visit);
}

std::string write_yaml_text(const std::function<void(FieldVisitor&)>& visit) {
  detail::YamlWriter writer;
  visit(writer);
  return writer.str();
}

std::string write_json_text(const std::function<void(FieldVisitor&)>& visit) {
  detail::JsonWriter writer;
  visit(writer);
  return writer.str();
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  auto too_large = [&](const std::string& size) {
    ::close(fd);
    throw InputError(path + ": " + size + " bytes is larger than the limit of " +
                     std::to_string(max_bytes) + " bytes for this kind of file");
  };
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw InputError(path + ": is a folder, not a file");
  }
  std::string text;
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode)) {
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (size > max_bytes) too_large(std::to_string(size));
    text.reserve(static_cast<std::size_t>(size));
  }
  // Read to the end (a pipe or device has no size): never more than max_bytes.
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      throw InputError(path + ": cannot read file: " + std::strerror(error));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      too_large("more than " + std::to_string(max_bytes));
    }
    text.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

namespace {
testing::WriteStep g_fault_step = testing::WriteStep::kNone;
int g_fault_countdown = 0;

// The step that must fail in this write_file_atomic call (kNone almost always).
testing::WriteStep take_fault() {
  if (g_fault_step == testing::WriteStep::kNone || --g_fault_countdown > 0) {
    return testing::WriteStep::kNone;
  }
  const testing::WriteStep step = g_fault_step;
  g_fault_step = testing::WriteStep::kNone;
  return step;
}
}  // namespace

namespace testing {
void set_write_fault_injection(WriteStep step, int nth) {
  g_fault_step = step;
  g_fault_countdown = nth;
}
}  // namespace testing

void write_file_atomic(const std::string& path, const std::string& contents) {
  using testing::WriteStep;
  const WriteStep fault = take_fault();
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  const int fd = fault == WriteStep::kOpen
                     ? (errno = EACCES, -1)
                     : ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(temporary + ": cannot create: " + std::strerror(errno));
  auto fail = [&](const std::string& what, int error) {
    ::unlink(temporary.c_str());
    throw std::runtime_error(what + ": " + std::strerror(error) + " (" + path +
                             " was not changed)");
  };
  std::size_t written = 0;
  // An injected partial write stops at half the bytes, as a full disk would.
  const std::size_t limit =
      fault == WriteStep::kPartialWrite ? contents.size() / 2 : contents.size();
  while (written < contents.size()) {
    ssize_t n = -1;
    if (written >= limit) {
      errno = ENOSPC;
    } else {
      n = ::write(fd, contents.data() + written, limit - written);
    }
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      fail(temporary + ": write failed after " + std::to_string(written) + " of " +
               std::to_string(contents.size()) + " bytes",
           error);
    }
    written += static_cast<std::size_t>(n);
  }
  const int synced = fault == WriteStep::kFsync ? (errno = EIO, -1) : ::fsync(fd);
  const int sync_error = errno;
  // close() always, even after a failed fsync (the descriptor must not leak).
  const int closed = ::close(fd);
  if (synced != 0) fail(temporary + ": fsync failed", sync_error);
  if (closed != 0) fail(temporary + ": close failed", errno);
  const int renamed =
      fault == WriteStep::kRename ? (errno = EXDEV, -1) : ::rename(temporary.c_str(), path.c_str());
  if (renamed != 0) fail(path + ": rename of the temporary file failed", errno);
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  const int dir = ::open(folder.empty() ? "/" : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace sacnav
