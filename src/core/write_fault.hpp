#pragma once
// Test-only hook of write_file_atomic (src/core/config.cpp): makes one step of the next atomic
// write fail as the operating system would, so tests can check that the error is clear and the
// previous file survives. Not a public header; production code never sets it.
namespace sacnav::testing {

/// The steps of write_file_atomic, in order.
enum class WriteStep {
  kNone,          ///< no injected failure
  kOpen,          ///< creating the temporary file fails (EACCES)
  kPartialWrite,  ///< half the bytes are written, then write() fails (ENOSPC)
  kFsync,         ///< fsync of the temporary file fails (EIO)
  kRename,        ///< rename onto the target fails (EXDEV)
};

/// Makes step `step` of the `nth` following write_file_atomic call fail (nth = 1: the next call),
/// once; kNone clears it. Not thread-safe (tests only).
void set_write_fault_injection(WriteStep step, int nth = 1);

}  // namespace sacnav::testing
