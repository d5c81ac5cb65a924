#pragma once
// Durable, atomic file writes: a kill or power cut at any moment leaves either the old
// or the new file on disk, never a half-written one.
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace spud {

// Writes `content` to `path` by writing a temporary file in the same folder, flushing
// and fsync-ing it, renaming it over `path` and fsync-ing the folder. Throws spud::Error
// naming the path on any failure (the temporary file is removed).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// The pieces, for writers that produce the file through another library (libsndfile):
// a unique temporary path for `path` in its folder (".<name>.tmp-<pid>-<n>"), after
// removing the temporaries of `path` that killed writers left (their process is gone;
// a live concurrent writer's stay), so crashes do not pile up hidden files.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);
// fsync of a written file (throws spud::Error naming it) and of a folder after a rename
// into it (best effort: some file systems refuse to fsync a folder).
void syncFile(const std::filesystem::path& file);
void syncFolder(const std::filesystem::path& folder);

// The largest text file readFile accepts: session manifests, static tables, case files,
// checkpoints and sidecars are kilobytes; a bigger file is not one of them, and reading a
// multi-gigabyte file whole would exhaust memory.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{64} << 20;

// Reads a whole file; throws spud::InputError naming the path when it cannot be read or
// is larger than `maxBytes`.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes = kMaxTextFileBytes);

}  // namespace spud
