#include "pilco/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "pilco/io/io_error.hpp"

namespace pilco {

namespace fs = std::filesystem;

FolderLock::FolderLock(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw IoError("cannot create the folder " + folder.string() + ": " + ec.message());
  const fs::path file = folder / kFileName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw IoError("cannot lock the folder " + folder.string() + ": " + std::generic_category().message(errno));
  }
  int result = 0;
  do {
    result = ::flock(fd_, LOCK_EX | LOCK_NB);
  } while (result != 0 && errno == EINTR);
  if (result != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw IoError(folder.string() + " is in use by another pilco process (a run still running?); wait for it "
                    "to end or choose another folder");
    }
    throw IoError("cannot lock the folder " + folder.string() + ": " + std::generic_category().message(error));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace pilco
