#include "output_paths.hpp"

#include <unistd.h>

#include <system_error>

#include "pilco/core/error.hpp"
#include "pilco/io/io_error.hpp"

namespace pilco::app {

namespace {

namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

std::string folderOf(const fs::path& path) { return path.has_parent_path() ? path.parent_path().string() : "."; }

bool writableFolder(const fs::path& folder) {
  std::error_code ec;
  return fs::is_directory(folder, ec) && ::access(folder.c_str(), W_OK | X_OK) == 0;
}

}  // namespace

void refuseOutputThatIsAnInput(const NamedPath& output, const std::vector<NamedPath>& inputs) {
  for (const NamedPath& input : inputs) {
    if (!input.path.empty() && sameFile(output.path, input.path)) {
      throw InvalidArgument(output.what + " " + output.path.string() + " is the " + input.what + " input " +
                            input.path.string() + "; choose another output, the input would be overwritten");
    }
  }
}

void refuseInputsInOutputFolder(const NamedPath& folder, const std::vector<NamedPath>& inputs,
                                const std::function<bool(const std::string&)>& writes) {
  std::error_code ec;
  const fs::path canonicalFolder = fs::weakly_canonical(folder.path, ec);
  for (const NamedPath& input : inputs) {
    if (input.path.empty()) continue;
    const fs::path canonicalInput = fs::weakly_canonical(input.path, ec);
    if (canonicalInput.parent_path() == canonicalFolder && writes(canonicalInput.filename().string())) {
      throw InvalidArgument("the " + input.what + " input " + input.path.string() + " is in the output folder " +
                            folder.path.string() + " (" + folder.what + "), which this command writes to; " +
                            "choose another folder, the input would be overwritten");
    }
  }
}

void requireWritableFile(const NamedPath& output) {
  std::error_code ec;
  if (fs::is_directory(output.path, ec)) {
    throw IoError("cannot write " + output.what + " " + output.path.string() + ": it is a folder, not a file");
  }
  // Written atomically, by renaming a new file over it: a symbolic link there (/dev/stdout)
  // would be replaced, not the file it points to, and a device or pipe replaced, not written.
  if (fs::is_symlink(output.path, ec)) {
    throw IoError("cannot write " + output.what + " " + output.path.string() +
                  ": a symbolic link, which the atomic write would replace; give the file it points to (for "
                  "standard output, give -)");
  }
  if (fs::exists(output.path, ec) && !fs::is_regular_file(output.path, ec)) {
    throw IoError("cannot write " + output.what + " " + output.path.string() +
                  ": not a regular file (for standard output, give -)");
  }
  const fs::path folder = output.path.has_parent_path() ? output.path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec)) {
    throw IoError("cannot write " + output.what + " " + output.path.string() + ": no folder " + folderOf(output.path));
  }
  if (!writableFolder(folder)) {
    throw IoError("cannot write " + output.what + " " + output.path.string() + ": the folder " +
                  folderOf(output.path) + " is not writable");
  }
}

void requireWritableFolder(const NamedPath& folder) {
  std::error_code ec;
  fs::path existing = folder.path;
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec)) {
    throw IoError("cannot write to " + folder.what + " " + folder.path.string() + ": " + existing.string() +
                  " is not a folder");
  }
  if (!writableFolder(existing)) {
    throw IoError("cannot write to " + folder.what + " " + folder.path.string() + ": the folder " +
                  existing.string() + " is not writable");
  }
}

}  // namespace pilco::app
