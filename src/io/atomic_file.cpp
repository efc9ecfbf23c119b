#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <stdexcept>

namespace seatsim {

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
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  bool ok = true;
  try {
    produce([&](std::string_view piece) {
      if (ok && !piece.empty()) ok = std::fwrite(piece.data(), 1, piece.size(), f) == piece.size();
    });
  } catch (...) {
    std::fclose(f);
    std::remove(tmp.c_str());
    throw;
  }
  const bool flushed = std::fflush(f) == 0 && (sync == FileSync::page_cache || ::fsync(fileno(f)) == 0);
  const bool closed = std::fclose(f) == 0;
  if (!closed && ok && flushed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: write failed (disk full?)", path.string()));
  }
  if (!ok || !flushed) {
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
