#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so a
// crash or a full disk never leaves a half-written file where a good one was.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace navbench {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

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
