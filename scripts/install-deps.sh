#!/usr/bin/env bash
# Installs the Debian 12 packages auvtune builds with (run as root on a fresh machine); clang and
# libFuzzer are for the sanitizer and fuzzing build of CI (scripts/fuzz.sh), clang-format for its
# formatting check, python3 for the test of scripts/held-out-gains.py.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  ca-certificates cmake ninja-build g++ make \
  libeigen3-dev nlohmann-json3-dev libcli11-dev \
  libgtest-dev libbenchmark-dev \
  libnlopt-cxx-dev libceres-dev gnuplot-nox \
  libopenmpi-dev openmpi-bin \
  clang clang-format libclang-rt-14-dev libfuzzer-14-dev python3 >/dev/null
echo "install-deps: done"
