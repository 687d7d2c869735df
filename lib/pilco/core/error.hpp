#pragma once
// Failure kinds, kept apart:
//  * InvalidArgument: the caller (ultimately the user) passed something wrong: dimensions, NaN,
//    a non-symmetric covariance. The application maps it to a non-zero exit code.
//  * NumericalError: the numbers went bad during a computation (a Cholesky factorisation that
//    fails even with jitter, a non-finite result). Optimisers catch it, log it and recover.
// Broken internal invariants are programming errors and use assert().
#include <stdexcept>
#include <string>

namespace pilco {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InvalidArgument : public Error {
 public:
  using Error::Error;
};

class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace pilco
