#include "common/atomic_file.h"

#include <atomic>
#include <cstdio>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#include "common/error.h"

namespace navbench {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

// Unique per writer: the process id and a process-wide count, so that two writers of one
// file (two threads, or two jobs of a run) never share a temporary.
std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> next{0};
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  return path.string() + fmt::format(".tmp{}.{}", ::getpid(), next++);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicFileWriter writer(path);
  writer.write(content);
  writer.commit();
}

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path)
    : path_(path), tmp_(temporary_beside(path)), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw InputError(path.string(), 0, "", "cannot open for writing");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFileWriter::flush_if_full() {
  if (buffer_.size() >= kFlushBytes) write_buffer();
}

void AtomicFileWriter::write(std::string_view text) {
  write_buffer();
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_) throw InputError(path_.string(), 0, "", "write failed (disk full?)");
}

void AtomicFileWriter::write_buffer() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  if (!out_) throw InputError(path_.string(), 0, "", "write failed (disk full?)");
}

void AtomicFileWriter::commit() {
  write_buffer();
  out_.flush();
  out_.close();
  if (!out_) throw InputError(path_.string(), 0, "", "write failed (disk full?)");
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

}  // namespace navbench
