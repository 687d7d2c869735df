#include "pilco/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <system_error>

namespace pilco {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(std::string_view action, const fs::path& path, int error) {
  throw IoError(std::string(action) + " '" + path.string() + "': " + std::generic_category().message(error));
}

/// Owns a file descriptor; close() reports the error that a plain destructor would swallow.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }
  /// 0 on success, otherwise the errno of close(2). The descriptor is released either way.
  int close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

/// Removes the temporary file unless it has been renamed into place.
class TemporaryFile {
 public:
  explicit TemporaryFile(fs::path path) : path_(std::move(path)) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (!committed_) ::unlink(path_.c_str());
  }
  [[nodiscard]] const fs::path& path() const { return path_; }
  void commit() { committed_ = true; }

 private:
  fs::path path_;
  bool committed_ = false;
};

/// Distinguishes temporaries of concurrent writers within one process (the pid separates
/// processes).
std::atomic<unsigned long long> temporaryCounter{0};

void writeAll(int fd, std::string_view contents, const fs::path& target) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", target, errno);
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

void syncDirectory(const fs::path& directory, const fs::path& target) {
  FileDescriptor dir(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() < 0) fail("cannot sync the directory of", target, errno);
  // EINVAL: the filesystem does not support syncing directories; nothing more can be done.
  if (::fsync(dir.get()) != 0 && errno != EINVAL) fail("cannot sync the directory of", target, errno);
}

std::string fileKind(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string byteText(std::size_t bytes) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

void writeFileAtomically(const fs::path& path, std::string_view contents) {
  if (!path.has_filename()) throw IoError("cannot write '" + path.string() + "': not a file name");
  const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string prefix = ".";
  prefix += path.filename().string();
  prefix += ".tmp-" + std::to_string(::getpid()) + "-";

  // O_EXCL: never reuse a file someone else created, e.g. a leftover of a killed process
  // whose pid has been recycled; try the next counter value instead.
  int fd = -1;
  fs::path temporaryPath;
  for (int attempt = 0;; ++attempt) {
    temporaryPath = directory / (prefix + std::to_string(temporaryCounter.fetch_add(1)));
    fd = ::open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) break;
    if (errno != EEXIST || attempt == 100) fail("cannot write", path, errno);
  }
  FileDescriptor file(fd);
  TemporaryFile temporary(temporaryPath);

  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode) &&
      ::fchmod(file.get(), existing.st_mode & 07777) != 0) {
    fail("cannot write", path, errno);
  }
  writeAll(file.get(), contents, path);
  if (::fsync(file.get()) != 0) fail("cannot write", path, errno);
  // close() can report a deferred write error (e.g. on network filesystems).
  if (const int error = file.close(); error != 0) fail("cannot write", path, error);
  if (::rename(temporary.path().c_str(), path.c_str()) != 0) fail("cannot replace", path, errno);
  temporary.commit();
  syncDirectory(directory, path);
}

std::string readFile(const fs::path& path, std::size_t maxBytes) {
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.get() < 0) fail("cannot open", path, errno);
  struct stat info {};
  if (::fstat(file.get(), &info) != 0) fail("cannot read", path, errno);
  // Regular files and pipes only: a device such as /dev/zero would be read for ever.
  if (S_ISDIR(info.st_mode)) throw IoError("cannot read '" + path.string() + "': a directory, not a file");
  if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode)) {
    throw IoError("cannot read '" + path.string() + "': not a regular file (" + fileKind(info.st_mode) + ")");
  }
  const auto tooLarge = [&] {
    throw IoError("cannot read '" + path.string() + "': larger than " + byteText(maxBytes) +
                  ", the limit for this kind of file");
  };
  std::string contents;
  if (S_ISREG(info.st_mode)) {
    if (static_cast<std::uintmax_t>(info.st_size) > maxBytes) tooLarge();
    contents.reserve(static_cast<std::size_t>(info.st_size));
  }
  char buffer[65536];
  for (;;) {
    const ssize_t count = ::read(file.get(), buffer, sizeof buffer);
    if (count < 0) {
      if (errno == EINTR) continue;
      fail("cannot read", path, errno);
    }
    if (count == 0) break;
    if (contents.size() + static_cast<std::size_t>(count) > maxBytes) tooLarge();
    contents.append(buffer, static_cast<std::size_t>(count));
  }
  return contents;
}

}  // namespace pilco
