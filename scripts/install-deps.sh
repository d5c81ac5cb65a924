#!/usr/bin/env bash
# Installs the Debian packages SpudLab builds against, if any is missing.
# Safe to run repeatedly; does nothing when everything is present.
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config libeigen3-dev libfftw3-dev libsndfile1-dev libceres-dev libpagmo-dev
      qt6-base-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
      clang libclang-rt-14-dev llvm)  # scripts/reliability.sh: libFuzzer, ASan/UBSan runtimes, llvm-symbolizer
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
