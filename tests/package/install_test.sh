#!/usr/bin/env bash
# The library as a package: `cmake --install` into a fresh prefix, then the example consumer
# (examples/consumer) configured with find_package(pilco) and built against it, and the same
# program built with the flags of the installed pkg-config file. Both must run.
# Usage: install_test.sh BUILD_DIR   (run in the project's root)
set -euo pipefail

build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install"; }
for f in lib/cmake/pilco/pilcoConfig.cmake lib/cmake/pilco/pilcoTargets.cmake lib/pkgconfig/pilco.pc \
  lib/libpilco_core.a lib/libpilco_learn.a include/pilco/core/types.hpp include/pilco/scenario/scenario.hpp \
  bin/pilco share/doc/pilco/LICENSE; do
  [[ -e $prefix/$f ]] || fail "the install has no $f"
done

cmake -S examples/consumer -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; fail "find_package(pilco) in the consumer"; }
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "building the consumer"; }
out=$("$work/consumer/pilco_consumer" configs/pendulum.yaml) || fail "the consumer failed"
echo "$out"
[[ $out == "pendulum: 2 state variables; the initial policy's trial: real cost "* ]] || fail "unexpected output: $out"

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
flags=$(pkg-config --cflags --libs pilco) || fail "pkg-config does not know pilco"
# shellcheck disable=SC2086
c++ -O1 examples/consumer/main.cpp $flags -o "$work/consumer_pc" || fail "building with pkg-config's flags"
[[ $("$work/consumer_pc" configs/pendulum.yaml) == "$out" ]] || fail "the pkg-config build gives another result"
echo "installed, found and linked through CMake and pkg-config"
