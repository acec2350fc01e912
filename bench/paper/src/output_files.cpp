// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/output_files.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace physplan::bench {

namespace fs = std::filesystem;

namespace {

std::string reason() { return std::strerror(errno); }

// Writes all of `text` to `fd` (a write may take only part); false with errno on failure.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// The folder holding `path` fsynced, so that a new or renamed file's name is on disk too.
void sync_folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  const int fd = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the file itself is synced; some file systems refuse opening folders
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

// --- FolderLock --------------------------------------------------------------------------------

FolderLock::FolderLock(const std::string& dir, Mode mode, const std::string& what) {
  const std::string file = (fs::path(dir) / kLockFile).string();
  fd_ = mode == Mode::kWrite ? ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)
                             : ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    if (mode == Mode::kRead && errno == ENOENT) return;  // never written by a benchmark
    throw std::invalid_argument(what + ": cannot open the lock file " + file + " (" + reason() +
                                ")");
  }
  const int operation = (mode == Mode::kWrite ? LOCK_EX : LOCK_SH) | LOCK_NB;
  if (::flock(fd_, operation) != 0) {
    const int error = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw std::invalid_argument(what + ": cannot lock " + file + " (" + std::strerror(error) +
                                  ")");
    std::string holder(pid, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw std::invalid_argument(what + ": another physplan-bench (pid " +
                                (holder.empty() ? "unknown" : holder) + ") is writing to " + dir +
                                "; wait until it has ended, or choose another folder");
  }
  if (mode == Mode::kWrite) {
    // The pid, for the message of a refused process; the lock is held whether this works or not.
    const std::string pid = std::to_string(::getpid()) + "\n";
    [[maybe_unused]] const bool written =
        ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) > 0;
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

// --- RecordLog ---------------------------------------------------------------------------------

RecordLog::RecordLog(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path_ + " for appending: " + reason());
  sync_folder_of(path_);
}

RecordLog::~RecordLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordLog::append(const std::string& line) {
  struct stat before {};
  if (::fstat(fd_, &before) != 0)
    throw std::runtime_error("cannot append to " + path_ + ": " + reason());
  if (write_all(fd_, line + "\n") && ::fdatasync(fd_) == 0) return;
  const std::string why = reason();
  // Cut back what was written of this line, so that the file still ends with a whole record
  // (shortening a file needs no space, also on a full disk).
  const bool restored = ::ftruncate(fd_, before.st_size) == 0;
  throw std::runtime_error("cannot append a run record to " + path_ + ": " + why +
                           (restored ? "; the records written before it are whole"
                                     : "; its last line may be cut short"));
}

// --- Whole files -------------------------------------------------------------------------------

namespace {

void write_whole(const std::string& path, const std::string& text, bool sync) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + reason());
  const bool ok = write_all(fd, text) && (!sync || ::fsync(fd) == 0);
  const std::string why = reason();
  if (::close(fd) != 0 && ok) throw std::runtime_error("cannot write " + path + ": " + reason());
  if (!ok) throw std::runtime_error("cannot write " + path + ": " + why);
}

}  // namespace

void write_file(const std::string& path, const std::string& text) {
  write_whole(path, text, /*sync=*/false);
}

void replace_file(const std::string& path, const std::string& text) {
  const std::string aside = path + ".tmp";
  write_whole(aside, text, /*sync=*/true);
  if (std::rename(aside.c_str(), path.c_str()) != 0) {
    const std::string why = reason();
    std::remove(aside.c_str());
    throw std::runtime_error("cannot replace " + path + ": " + why);
  }
  sync_folder_of(path);
}

}  // namespace physplan::bench
