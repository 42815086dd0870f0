#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so a
// crash or a full disk never leaves a half-written file where a good one was.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <initializer_list>

namespace navbench {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// A folder of several files written as one: the files go into a staging folder beside the
// targets, and commit() moves each named subfolder into place, so a full disk or a crash
// never leaves a half-made folder (a recording with 6 of its 9 files) where a later command
// would take it for a whole one. Destroyed without commit(), the staging folder is removed.
class StagedFolders {
 public:
  explicit StagedFolders(const std::filesystem::path& parent);
  ~StagedFolders();
  StagedFolders(const StagedFolders&) = delete;
  StagedFolders& operator=(const StagedFolders&) = delete;
  // Where the subfolder `name` is written before commit().
  std::filesystem::path staged(const std::string& name) const { return staging_ / name; }
  // Replaces parent/name by the staged one, for each name.
  void commit(std::initializer_list<std::string> names);

 private:
  std::filesystem::path parent_, staging_;
};

// Removes, under dir, the temporaries of writers whose process is gone (a run killed with
// SIGKILL, or the machine lost): files and staging folders named NAME.tmpPID.N whose PID no
// longer runs. Those
// of live processes (another run writing into the same folder) are left alone. Returns how
// many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

// The same for files too large to build in memory first (a 10-minute truth.csv is 20 MB):
// append text in pieces, then commit() renames the finished file into place. Destroyed
// without commit() (an exception on the way), it removes the temporary and leaves the
// target as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // The buffer to append to; it goes to the file whenever it passes 1 MB.
  std::string& buffer() { return buffer_; }
  void flush_if_full();
  // Appends text straight to the file (after what the buffer holds), without copying it.
  void write(std::string_view text);
  void commit();

 private:
  void write_buffer();
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  std::string buffer_;
  bool committed_ = false;
};

}  // namespace navbench
