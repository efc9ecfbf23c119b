#pragma once
// Output files are written under a temporary name and renamed when complete, so a reader (or a
// user) never sees a half-written file under its final name.
#include <filesystem>
#include <string_view>

namespace seatsim {

// Writes `content` to `path` atomically (same-directory temporary + rename). Throws
// std::runtime_error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace seatsim
