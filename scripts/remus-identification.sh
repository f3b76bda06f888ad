#!/usr/bin/env bash
# Identification of the REMUS 100 preset from a log of its own plant (the extended model, the
# thruster's lag, the fins' servo lag, rate limits and side forces, noisy delayed sensors in the
# loop), fitted three ways: the paper's model, the extended model, and the extended model with the
# actuators. Regenerates results/remus/identification/ (fit reports, tables, fitted vehicles).
# About four minutes on one core.
# Usage: scripts/remus-identification.sh [path/to/auvtune]   (default: build/app/auvtune)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/auvtune}
out=results/remus/identification
work=${WORK:-build/remus-identification}
mkdir -p "$out" "$work"

# 1. excite the REMUS helix plant; a second manoeuvre (other noise seed, shorter) is held out
"$exe" excite configs/scenarios/remus_helix.json --config configs/excite/remus.json --out "$work/remus.csv"
"$exe" excite configs/scenarios/remus_helix.json --config configs/excite/remus.json --seed 2 --duration 120 \
  --out "$work/validation_noisy.csv" --truth "$work/validation.csv"

# 2. fit from the preset at 1.2x (every hydrodynamic coefficient; W, B, z_G, z_B as weighed)
fit() {  # name config; exit 1 (not converged) is a result, anything else an error
  set +e
  "$exe" fit "$work/remus.csv" --config "$2" --initial configs/vehicles/remus100.json --initial-factor 1.2 \
    --validate "$work/validation.csv" --out "$out/fitted_$1.json" --report "$out/fit_$1.json" \
    | tee "$out/fit_$1.txt"
  local rc=${PIPESTATUS[0]}
  set -e
  [ "$rc" -le 1 ] || exit "$rc"
}
fit paper configs/fit/remus_paper.json
fit extended configs/fit/remus_extended.json
fit extended_actuators configs/fit/remus.json
echo "remus identification: results in $out"
