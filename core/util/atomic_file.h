#pragma once
// Durable, atomic file writes: a kill or power cut at any moment leaves either the old
// or the new file on disk, never a half-written one.
#include <filesystem>
#include <string_view>

namespace spud {

// Writes `content` to `path` by writing a temporary file in the same folder, flushing
// and fsync-ing it, renaming it over `path` and fsync-ing the folder. Throws spud::Error
// naming the path on any failure (the temporary file is removed).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws spud::InputError naming the path when it cannot be read.
std::string readFile(const std::filesystem::path& path);

}  // namespace spud
