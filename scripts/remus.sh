#!/usr/bin/env bash
# Regenerates the REMUS 100 results: the rescaled gains (configs/gains/remus/*.rescaled.json, from
# each controller's paper or default gains), the tuning of every controller on the preset
# (results/remus/tuned/), and the comparison of rescaled and tuned gains on both REMUS scenarios
# with figures (results/remus/). About two minutes on 2 cores.
# Usage: scripts/remus.sh [path/to/auvtune]   (default: build/app/auvtune)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/auvtune}
for c in gappc ppc dcarc; do
  "$exe" rescale "configs/gains/$c.paper.json" --to configs/scenarios/remus_helix.json \
    --out "configs/gains/remus/$c.rescaled.json"
done
"$exe" rescale configs/gains/los_pid.default.json --to configs/scenarios/remus_helix.json \
  --out configs/gains/remus/los_pid.rescaled.json
mkdir -p results/remus/tuned
for c in gappc ppc dcarc los_pid; do
  "$exe" tune "configs/tune/remus/$c.json" --out results/remus/tuned -q
done
"$exe" compare configs/suites/remus.json --out results/remus --figures -q
"$exe" plot results/remus/tuned/*.report.json --out results/remus/tuned/figures
