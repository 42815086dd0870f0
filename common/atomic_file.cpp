#include "common/atomic_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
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

// The writer's process id when the name is one of temporary_beside's, else 0.
long temporary_owner(const std::string& name) {
  const auto at = name.rfind(".tmp");
  if (at == std::string::npos) return 0;
  const std::string tail = name.substr(at + 4);
  const auto dot = tail.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == tail.size()) return 0;
  const auto digits = [](std::string_view t) { return std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }); };
  if (!digits(std::string_view(tail).substr(0, dot)) || !digits(std::string_view(tail).substr(dot + 1))) return 0;
  return std::stol(tail.substr(0, dot));
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec)) {
    const long owner = temporary_owner(it->path().filename().string());
    if (owner <= 0 || owner == ::getpid() || process_alive(owner)) continue;
    if (it->is_directory(ec)) {
      it.disable_recursion_pending();
      if (std::filesystem::remove_all(it->path(), ec) > 0) ++removed;
    } else if (std::filesystem::remove(it->path(), ec)) {
      ++removed;
    }
  }
  return removed;
}

StagedFolders::StagedFolders(const std::filesystem::path& parent)
    : parent_(parent), staging_(temporary_beside(parent / ".staging")) {
  std::filesystem::create_directories(staging_);
}

StagedFolders::~StagedFolders() {
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

void StagedFolders::commit(std::initializer_list<std::string> names) {
  for (const auto& name : names) {
    const auto target = parent_ / name;
    std::filesystem::remove_all(target);
    std::filesystem::rename(staged(name), target);
  }
}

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
