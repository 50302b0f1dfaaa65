// Atomic file replacement: bytes go to "<path>.tmp", which commit() flushes,
// optionally fsyncs, and renames over <path>. A reader (ParaView, a restart)
// sees the old file or the new one, never a partial one; a crash leaves at
// most a stale .tmp. Destroyed without commit(), the .tmp is removed.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace drumdem {

class AtomicFile {
 public:
  // kill_point: the name of a test's kill point (core/kill_point.hpp) that
  // stops the process in commit() with half the bytes on disk.
  explicit AtomicFile(std::filesystem::path path, const char* kill_point = "");  // throws Error naming the file
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, size_t bytes);  // buffered
  void write(std::string_view text) { write(text.data(), text.size()); }
  // Flush, fsync the file (if sync), rename over the target, fsync the directory (if sync).
  void commit(bool sync = true);
  const std::filesystem::path& path() const { return path_; }

 private:
  void drain();
  std::filesystem::path path_, tmp_;
  int fd_ = -1;
  const char* kill_point_;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

// The reason for a failed file operation (strerror) and what to do about it:
// a full disk or quota, a read-only file system, no permission.
std::string io_failure_reason(int error_number);

// Put the finished file `from` (written by another library: HDF5) in place
// of `path`: fsync it, rename it over, fsync the directory. Throws Error
// naming the file; on a failed rename `from` is removed.
void replace_file_atomic(const std::filesystem::path& from, const std::filesystem::path& path);

// Replace the file at `path` with `content` atomically.
void write_file_atomic(const std::filesystem::path& path, std::string_view content, bool sync = true,
                       const char* kill_point = "");

}  // namespace drumdem
