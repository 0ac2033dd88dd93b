#!/usr/bin/env bash
# Installs what is missing (Debian bookworm, as root), configures and builds teamtree in build/.
# Quick on a machine that has everything: apt-get runs only for missing packages.
set -euo pipefail
cd "$(dirname "$0")/.."

# libssl-dev: the team's certificates and TLS between processes (OpenSSL 3)
# clang, libclang-rt-14-dev: the libFuzzer targets of tests/fuzz; clang-format: ctest format_check
# python3: example 04's controller and the person-page test; chromium: that test's browser
packages=(g++ cmake ninja-build libcaf-dev libssl-dev libboost-dev libspdlog-dev libfmt-dev catch2
          libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev graphviz
          clang libclang-rt-14-dev clang-format python3 chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_type="${TEAMTREE_BUILD_TYPE:-Release}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j "$(nproc)"
