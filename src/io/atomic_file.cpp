#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/kill_point.hpp"

namespace drumdem {
namespace {

[[noreturn]] void fail(const std::filesystem::path& p, const char* what) {
  throw Error(fmt::format("{}: {}: {}", p.string(), what, io_failure_reason(errno)));
}

// Make a rename into path's directory durable.
void sync_directory(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

// Rename from over path; on failure from is removed and Error names path.
void rename_over(const std::filesystem::path& from, const std::filesystem::path& path) {
  if (::rename(from.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(from.c_str());
    errno = e;
    fail(path, "cannot rename the temporary file over");
  }
}

}  // namespace

std::string io_failure_reason(int e) {
  const std::string why = std::strerror(e);
  switch (e) {
    case ENOSPC:
    case EDQUOT:
      return why + "; free space (or raise the quota), then 'drumdem resume' the run directory";
    case EROFS:
      return why + "; write the run to a writable directory (--out)";
    case EACCES:
    case EPERM:
      return why + "; give write permission or choose another directory (--out)";
    default:
      return why;
  }
}

AtomicFile::AtomicFile(std::filesystem::path path, const char* kill_point)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp"), kill_point_(kill_point), buffer_(size_t(1) << 20) {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(tmp_, "cannot create");
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFile::drain() {
  const char* p = buffer_.data();
  size_t left = used_;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(tmp_, "write failed");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  used_ = 0;
}

void AtomicFile::write(const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    if (used_ == buffer_.size()) drain();
    const size_t n = std::min(bytes, buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, p, n);
    used_ += n;
    p += n;
    bytes -= n;
  }
}

void AtomicFile::commit(bool sync) {
  if (kill_due(kill_point_)) {  // a test's kill with the file half written
    used_ /= 2;
    drain();
    kill_now();
  }
  drain();
  if (sync && ::fsync(fd_) != 0) fail(tmp_, "fsync failed");
  if (::close(fd_) != 0) {
    const int e = errno;
    fd_ = -1;
    ::unlink(tmp_.c_str());
    errno = e;
    fail(tmp_, "close failed");
  }
  fd_ = -1;
  kill_point("rename");
  rename_over(tmp_, path_);
  if (sync) sync_directory(path_);  // make the rename itself durable
}

void replace_file_atomic(const std::filesystem::path& from, const std::filesystem::path& path) {
  const int fd = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(from, "cannot open");
  const bool synced = ::fsync(fd) == 0;
  const int e = errno;
  ::close(fd);
  if (!synced) {
    errno = e;
    fail(from, "fsync failed");
  }
  rename_over(from, path);
  sync_directory(path);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content, bool sync, const char* kill_point) {
  AtomicFile f(path, kill_point);
  f.write(content);
  f.commit(sync);
}

}  // namespace drumdem
