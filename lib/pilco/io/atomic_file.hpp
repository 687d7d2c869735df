#pragma once
// Whole-file reading and crash-safe writing.
//
// writeFileAtomically leaves the target either with its old contents or with the complete new
// contents, never half-written, even if the process dies or the machine loses power midway:
//   1. write to a new temporary file ".<name>.tmp-<pid>-<counter>" in the target's directory
//      (same filesystem, so the rename below is possible and atomic),
//   2. fsync it, so its data is on disk before it becomes visible under the target's name,
//   3. rename it over the target (atomic replacement of the directory entry, POSIX rename),
//   4. fsync the directory, so the rename itself is durable.
// An existing target's permission bits are kept; a new file gets 0666 minus the umask. A
// symbolic link at the target is replaced by the file, not followed.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "pilco/io/io_error.hpp"

namespace pilco {

/// Replaces (or creates) `path` with `contents` as described above. On failure removes the
/// temporary file, leaves the target as it was, and throws IoError naming the path and the
/// reason ("cannot write 'runs/t.csv': No such file or directory"). If only the final
/// directory fsync fails, the new contents are in place but their durability is not
/// guaranteed; this is reported as an IoError too.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Upper bounds on the size of what pilco reads, by kind of file: far above any real file, low
/// enough that an absurd one is refused at once instead of exhausting memory or time.
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{1} << 20;  // 1 MiB
// A model or policy file of a 40-iteration cart-double-pendulum run is under 3 MiB; the
// YAML parser takes about a second per MiB, so the limit also bounds the time to refuse one.
inline constexpr std::size_t kMaxModelFileBytes = std::size_t{1} << 23;     // 8 MiB (YAML)
inline constexpr std::size_t kMaxDataFileBytes = std::size_t{1} << 28;      // 256 MiB (CSV)

/// The whole contents of `path`, a regular file or a pipe of at most `maxBytes`. Throws
/// IoError naming the path and the reason ("cannot open 'x.csv': No such file or directory",
/// "cannot read 'runs': a directory, not a file", "cannot read '/dev/zero': not a regular file
/// (a character device)", "... larger than 1 MiB, the limit for this kind of file").
[[nodiscard]] std::string readFile(const std::filesystem::path& path, std::size_t maxBytes = kMaxDataFileBytes);

}  // namespace pilco
