#!/usr/bin/env bash
# Builds oneTBB from Debian's own source package with -fsanitize=thread into
# PREFIX. Debian's libtbb is not instrumented, so ThreadSanitizer cannot see
# the atomics by which TBB hands tasks between threads and reports every task
# as a race; against an instrumented TBB it sees them. Skips work when done.
# Usage: scripts/tbb-tsan.sh PREFIX
set -euo pipefail
prefix=$1
[ -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ] && exit 0
version=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
if ! apt-cache showsrc onetbb >/dev/null 2>&1 || [ -z "$(apt-cache showsrc onetbb 2>/dev/null)" ]; then
  # Debian's source packages come from the same mirror as its binary ones.
  sed -e 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources \
    > /etc/apt/sources.list.d/debian-src.sources
  apt-get update -qq
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq --download-only "onetbb=$version" >/dev/null 2>&1 && tar xf onetbb_*.orig.tar.xz)
src=$(find "$work" -maxdepth 1 -type d -name 'oneTBB-*' | head -1)
# -Wno-tsan: GCC 12 warns at each of TBB's seq_cst fences that TSan does not
# model them (47 warnings, all in TBB's own sources, none in ours).
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF \
  -DTBB_STRICT=OFF -DTBBMALLOC_BUILD=OFF -DTBB_SANITIZE=thread -DCMAKE_CXX_FLAGS=-Wno-tsan \
  -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
cmake --build "$work/build" -j"$(nproc)" >/dev/null
cmake --install "$work/build" >/dev/null
