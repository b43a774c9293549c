#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the benchmarks need. Idempotent:
# packages already present are left alone and nothing is downloaded then. Run as root.
# Then libfranka (optional, for the franka backend and the FCI emulator): built from its
# tarball by scripts/install_libfranka.sh when none is installed (libpoco-dev is its dependency).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libbullet-dev liburdfdom-dev liburdfdom-tools libtinyxml-dev libconsole-bridge-dev
  libosmesa6-dev libpng-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libopencv-dev libompl-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpoco-dev
  libtorch-dev libopenblas0-pthread gnuplot-nox graphviz
  libcurl4-openssl-dev libcpp-httplib-dev  # the chat endpoint client; the stub server of its tests
  slurm-wlm munge  # the one-node Slurm cluster of the sweep tests (tests/support/slurm_cluster.sh)
  clang-14 libclang-rt-14-dev llvm-14  # libFuzzer, ASan and UBSan (scripts/fuzz.sh, scripts/sanitize.sh)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
else
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing ${missing[*]}; run as root (or sudo $0)" >&2
    exit 1
  fi
  echo "install_deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

bash "$(dirname "$0")/install_libfranka.sh"
