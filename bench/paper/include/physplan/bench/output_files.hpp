// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Writing physplan-bench's output folder so that what it reports as written is on disk, whole:
///
///   ```text
///   FolderLock    an flock on DIR/.lock, held for a whole benchmark or merge: a second process
///                 that would write the same folder is refused at once, told the holder's pid;
///   RecordLog     results.jsonl opened for appending: append() writes one whole line and fsyncs
///                 it, or throws and leaves the file as it was before (every earlier line whole);
///   write_file    a whole file, every write checked, the close included;
///   replace_file  the same, written aside, fsynced and renamed over the old one: a reader finds
///                 the old file or the new, never a part of one.
///   ```
///
/// Errors name the file and the system's reason ("No space left on device").
#pragma once

#include <string>

namespace physplan::bench {

/// A lock on an output folder, held while this object lives: one writer, or any number of
/// readers (an advisory lock on the folder's lock file).
class FolderLock {
 public:
  /// kWrite: exclusive, for the process that writes the folder (the lock file is created and
  /// given its pid). kRead: shared, for a folder only read (merge's inputs); a folder without a
  /// lock file has no writer. Throws std::invalid_argument naming `what` ("--out results") and
  /// the holder's pid when another process holds the folder.
  enum class Mode { kWrite, kRead };
  /// Locks `dir` in `mode` (see Mode); `what` names the folder in the message.
  FolderLock(const std::string& dir, Mode mode, const std::string& what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The lock file's name in a folder.
inline constexpr const char* kLockFile = ".lock";

/// results.jsonl being written: lines appended one at a time, each on disk when append()
/// returns.
class RecordLog {
 public:
  /// Opens (creates) `path` for appending; throws std::runtime_error naming it.
  explicit RecordLog(std::string path);
  ~RecordLog();
  RecordLog(const RecordLog&) = delete;
  RecordLog& operator=(const RecordLog&) = delete;

  /// Appends `line` and a newline, and fsyncs the file. On any failure the file is cut back to
  /// its length before the call and std::runtime_error is thrown, naming the file and the reason.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
};

/// Writes `text` as the whole of `path`; throws std::runtime_error naming it and the reason.
void write_file(const std::string& path, const std::string& text);
/// The same through `path`.tmp, fsync and rename, then an fsync of the folder.
void replace_file(const std::string& path, const std::string& text);

}  // namespace physplan::bench
