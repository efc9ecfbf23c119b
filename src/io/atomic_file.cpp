#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace seatsim {
namespace atomic_file {

// Writes all n bytes at p to fd, through short writes and signals; false on an error (errno set).
bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The pieces go to the file descriptor as they come, the small ones gathered first: a large
// piece (a channels.csv block, the report's script) is one write(2) from where it lies, where
// stdio split each into two system calls around its 4 kB buffer.
class PieceWriter {
 public:
  explicit PieceWriter(int fd) : fd_(fd) {}
  void add(std::string_view piece) {
    if (!ok_ || piece.empty()) return;
    if (used_ + piece.size() <= sizeof(buf_)) {
      std::memcpy(buf_ + used_, piece.data(), piece.size());
      used_ += piece.size();
      return;
    }
    if (!flush()) return;
    if (piece.size() < sizeof(buf_)) {
      std::memcpy(buf_, piece.data(), piece.size());
      used_ = piece.size();
      return;
    }
    ok_ = write_all(fd_, piece.data(), piece.size());
  }
  bool flush() {
    if (ok_ && used_ > 0) ok_ = write_all(fd_, buf_, used_);
    used_ = 0;
    return ok_;
  }

 private:
  int fd_;
  bool ok_ = true;
  std::size_t used_ = 0;
  char buf_[8192];
};

}  // namespace atomic_file

void write_file_atomic(const std::filesystem::path& path, std::string_view content, FileSync sync) {
  write_file_atomic_pieces(path, [&](const PieceSink& sink) { sink(content); }, sync);
}

void write_file_atomic_pieces(const std::filesystem::path& path, const std::function<void(const PieceSink&)>& produce,
                              FileSync sync) {
  // Unique per process and call (threads of a sweep write at once), in the target's folder so the
  // rename stays on one file system.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      path.parent_path() / fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  atomic_file::PieceWriter out(fd);
  try {
    produce([&](std::string_view piece) { out.add(piece); });
  } catch (...) {
    ::close(fd);
    std::remove(tmp.c_str());
    throw;
  }
  const bool written = out.flush() && (sync == FileSync::page_cache || ::fsync(fd) == 0);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: write failed (disk full?)", path.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", path.string(), ec.message()));
  }
}

}  // namespace seatsim
