#pragma once
// Shared by the libFuzzer harnesses of the file readers (tests/fuzz/fuzz_*.cpp).
//
// The readers' documented failure modes are exceptions: pilco::InvalidArgument (and its
// spec::InputError), pilco::IoError, pilco::NumericalError, all pilco::Error. They are the
// expected outcome for most inputs and are caught here. Other std::exception types are caught
// as well (the harness is about memory errors, undefined behaviour, hangs and std::terminate),
// but each type is reported once on stderr, since a reader's contract names only pilco::Error;
// with PILCO_FUZZ_STRICT=1 they abort instead (a finding). Exceptions not derived from
// std::exception escape and end in std::terminate: a finding.
//
// PILCO_FUZZ_ROUNDTRIP=1 adds the writers' round trip to the model, policy and trajectory
// harnesses (what the reader accepts, the writer writes and the reader reads back bit for bit)
// and the `pilco check` one to the scenario harness (the effective scenario reads back to
// the same effective scenario); a difference aborts. Off by default.
//
// PILCO_FUZZ_SCENARIO overrides the scenario (default: configs/cartpole.yaml, at build time)
// that the model, policy and trajectory files are checked against.
#include <cxxabi.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <typeinfo>

#include "pilco/core/error.hpp"
#include "pilco/core/types.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::fuzz {

inline bool envFlag(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && value[0] != '\0' && std::strcmp(value, "0") != 0;
}

inline bool strict() {
  static const bool on = envFlag("PILCO_FUZZ_STRICT");
  return on;
}

inline bool roundTrip() {
  static const bool on = envFlag("PILCO_FUZZ_ROUNDTRIP");
  return on;
}

inline std::string typeName(const std::type_info& type) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

/// An exception outside the readers' documented ones: reported once per type (aborts when strict).
inline void foreignException(const std::exception& e) {
  static std::set<std::string> seen;
  const std::string type = typeName(typeid(e));
  if (seen.insert(type).second || strict()) {
    std::fprintf(stderr, "[pilco-fuzz] a reader threw %s (not a pilco::Error): %.300s\n", type.c_str(), e.what());
  }
  if (strict()) std::abort();
}

/// A broken invariant of the harness's own checks (round trips): a finding.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "[pilco-fuzz] FAILED: %s\n", what.c_str());
  std::abort();
}

/// Runs `body`, catching the failure modes a reader may throw for bad input.
template <class Body>
void expectAnyOutcome(Body&& body) {
  try {
    body();
  } catch (const pilco::Error&) {
    // InvalidArgument, spec::InputError, IoError, NumericalError: the documented rejections.
  } catch (const std::exception& e) {
    foreignException(e);
  }
}

/// The scenario the files are checked against, loaded once (a harness cannot run without it).
inline const Scenario& contextScenario() {
  static const Scenario scenario = [] {
    const char* path = std::getenv("PILCO_FUZZ_SCENARIO");
    const std::string file = path != nullptr && path[0] != '\0' ? path : PILCO_FUZZ_SCENARIO_FILE;
    try {
      return loadScenario(file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[pilco-fuzz] cannot load the context scenario %s: %s\n", file.c_str(), e.what());
      std::exit(1);
    }
  }();
  return scenario;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Same shape and the same bits (so -0.0 differs from 0.0).
template <class A, class B>
bool sameBits(const A& a, const B& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j) {
      if (std::bit_cast<std::uint64_t>(static_cast<double>(a(i, j))) !=
          std::bit_cast<std::uint64_t>(static_cast<double>(b(i, j)))) {
        return false;
      }
    }
  }
  return true;
}

inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace pilco::fuzz
