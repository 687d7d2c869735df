#pragma once
// Failures of the filesystem itself (a missing file, a full disk, a directory without write
// permission), as opposed to files that exist but hold bad content, which are
// InvalidArgument. Messages name the path and the operating system's reason.
#include "pilco/core/error.hpp"

namespace pilco {

class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace pilco
