#!/usr/bin/env bash
# Builds and installs libfranka 0.9.2 (the last release for the Panda: robot system >= 4.2.1,
# research interface version 5) from its source tarball, when no libfranka is installed yet.
# Only the library is built (no examples, no tests). Idempotent: an installed libfranka (a
# robot PC with Franka's own packages, or an earlier run) is left alone. Without the tarball it
# says so and exits 0: libfranka is optional and the build then leaves the franka backend out.
#
#   TTS_THIRD_PARTY_DIR   folder holding libfranka-0.9.2.tar.gz (default: the first of
#                         <repo>/third_party, <repo>/../shared/third_party, /work/shared/third_party)
#   TTS_LIBFRANKA_VERSION version to build (default 0.9.2)
#   TTS_LIBFRANKA_PREFIX  install prefix (default /usr/local)
#
# The unpacked sources stay in PREFIX/src/libfranka-VERSION: the FCI emulator includes the
# wire-protocol headers of its `common` submodule (common/include/research_interface) from
# there, as libfranka does not install them.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
version="${TTS_LIBFRANKA_VERSION:-0.9.2}"
prefix="${TTS_LIBFRANKA_PREFIX:-/usr/local}"

# An explicit prefix (a side installation, e.g. another version for a compile check) is looked at
# alone; otherwise any installed libfranka counts.
search=(/usr/local /usr /opt/openrobots "$prefix")
if [ -n "${TTS_LIBFRANKA_PREFIX:-}" ]; then search=("$prefix"); fi
for dir in "${search[@]}"; do
  for cfg in "$dir"/lib/cmake/Franka/FrankaConfig.cmake "$dir"/lib/*/cmake/Franka/FrankaConfig.cmake \
    "$dir"/share/franka/cmake/FrankaConfig.cmake; do
    if [ -f "$cfg" ]; then
      echo "install_libfranka: libfranka already installed ($cfg); left alone"
      exit 0
    fi
  done
done

tarball=""
for dir in "${TTS_THIRD_PARTY_DIR:-}" "$repo/third_party" "$repo/../shared/third_party" /work/shared/third_party; do
  if [ -n "$dir" ] && [ -f "$dir/libfranka-$version.tar.gz" ]; then
    tarball="$dir/libfranka-$version.tar.gz"
    break
  fi
done
if [ -z "$tarball" ]; then
  echo "install_libfranka: no libfranka-$version.tar.gz found (set TTS_THIRD_PARTY_DIR); the franka backend will be left out"
  exit 0
fi
if [ "$(id -u)" -ne 0 ] && [ ! -w "$prefix" ]; then
  echo "install_libfranka: $prefix is not writable; the franka backend will be left out (run as root, or set TTS_LIBFRANKA_PREFIX)" >&2
  exit 0
fi

src_root="$prefix/src"
mkdir -p "$src_root"
rm -rf "$src_root/libfranka-$version"
tar -xzf "$tarball" -C "$src_root"
src="$src_root/libfranka-$version"
if [ ! -f "$src/CMakeLists.txt" ] || [ ! -d "$src/common/include/research_interface" ]; then
  echo "install_libfranka: $tarball does not hold libfranka-$version/ with its common submodule" >&2
  exit 1
fi

build="$(mktemp -d)"
trap 'rm -rf "$build"' EXIT
echo "install_libfranka: building libfranka $version from $tarball into $prefix"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTS=OFF -DBUILD_EXAMPLES=OFF \
  -DCMAKE_INSTALL_PREFIX="$prefix" "${launcher[@]}" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" > "$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 1; }
cmake --install "$build" > /dev/null
if command -v ldconfig > /dev/null; then ldconfig; fi
echo "install_libfranka: installed libfranka $version ($prefix/lib/cmake/Franka)"
