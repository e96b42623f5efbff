#pragma once
// Little helpers for the learner's binary files (agent state, checkpoints, policy files):
// native little-endian PODs appended to a byte vector, and a bounds-checked reader that throws
// InputError naming the file when the data ends early.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/hash.hpp"

namespace sacnav::rl {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<char>& out) : out_(out) {}
  template <class T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&value, sizeof(T));
  }
  void bytes(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    out_.insert(out_.end(), p, p + size);
  }
  template <class T>
  void array(const std::vector<T>& values) {
    pod<std::uint64_t>(values.size());
    bytes(values.data(), values.size() * sizeof(T));
  }
  void string(const std::string& text) {
    pod<std::uint64_t>(text.size());
    bytes(text.data(), text.size());
  }

 private:
  std::vector<char>& out_;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size, std::string source)
      : data_(data), size_(size), source_(std::move(source)) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    bytes(&value, sizeof(T));
    return value;
  }
  void bytes(void* out, std::size_t count) {
    need(count);
    // memcpy with a null pointer (an empty vector's data()) is undefined even for 0 bytes.
    if (count > 0) std::memcpy(out, data_ + pos_, count);
    pos_ += count;
  }
  /// Reads a length-prefixed array; `expected` (if >= 0) must match the stored length.
  template <class T>
  void array(std::vector<T>& values, std::int64_t expected = -1, const char* what = "array") {
    const auto count = pod<std::uint64_t>();
    if (expected >= 0 && count != static_cast<std::uint64_t>(expected)) {
      throw InputError(source_ + ": " + what + " has " + std::to_string(count) +
                       " entries, expected " + std::to_string(expected) +
                       " (file from a different configuration?)");
    }
    if (count > (size_ - pos_) / sizeof(T)) fail(count * sizeof(T));
    values.resize(count);
    bytes(values.data(), count * sizeof(T));
  }
  std::string string() {
    const auto count = pod<std::uint64_t>();
    if (count > size_ - pos_) fail(count);
    std::string text(data_ + pos_, count);
    pos_ += count;
    return text;
  }
  const char* cursor() const { return data_ + pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  void skip(std::size_t count) {
    need(count);
    pos_ += count;
  }
  const std::string& source() const { return source_; }

 private:
  void need(std::size_t count) {
    if (count > size_ - pos_) fail(count);
  }
  [[noreturn]] void fail(std::size_t count) const {
    throw InputError(source_ + ": truncated data (needed " + std::to_string(count) +
                     " bytes at offset " + std::to_string(pos_) + ", " +
                     std::to_string(size_ - pos_) + " left)");
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_{0};
  std::string source_;
};

// FNV-1a 64 (sacnav/core/hash.hpp) under the names the learner's files use.
using ::sacnav::fnv1a64;
using ::sacnav::kFnvOffset;
using ::sacnav::kFnvOffsetLegacy;

}  // namespace sacnav::rl
