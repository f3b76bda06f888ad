#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build (cmake -DAUVTUNE_FUZZ=ON with clang) for SECONDS each
# on a seed corpus made of configs/, tests/data/, results/baselines/ and fuzz/regressions/TARGET/.
# Fails on the first crash (a sanitizer report, an exception other than ConfigError, a timeout),
# leaving the input in $ARTIFACTS (default: fuzz-artifacts/): add it to fuzz/regressions/TARGET/
# with its fix, and `ctest` replays it from then on.
# Usage: scripts/fuzz.sh [BUILD_DIR] [SECONDS]      (default: build-fuzz 60)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-fuzz}
seconds=${2:-60}
artifacts=${ARTIFACTS:-fuzz-artifacts}
mkdir -p "$artifacts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
targets=(campaign campaign_rows checkpoint csv_log excite fit_config gains report scenario suite tolerance tune_job vehicle)
for t in "${targets[@]}"; do
  exe="$build/fuzz/${t}_fuzz"
  [ -x "$exe" ] || { echo "fuzz: $exe is missing (configure with CXX=clang++ -DAUVTUNE_FUZZ=ON)" >&2; exit 1; }
  seeds="$work/seeds_$t"
  mkdir -p "$seeds" "$work/corpus_$t"
  if [ "$t" = campaign_rows ]; then
    cp fuzz/regressions/campaign_rows/* "$seeds"/
  elif [ "$t" = csv_log ]; then
    find tests/data -name '*.csv' -exec cp {} "$seeds"/ \; 2>/dev/null || true
    printf 't,x,y,z,theta,psi,u,v,w,q,r,tau1,tau2,tau3\n0,0,0,0,0,0,1,0,0,0,0,1,2,3\n0.01,0.01,0,0,0,0,1,0,0,0,0,1,2,3\n' > "$seeds/minimal.csv"
  else
    i=0
    while IFS= read -r f; do cp "$f" "$seeds/$i.json"; i=$((i + 1)); done \
      < <(find configs tests/data results/baselines -name '*.json' -size -64k | sort)
  fi
  cp fuzz/regressions/"$t"/* "$seeds"/ 2>/dev/null || true
  echo "fuzz: $t for $seconds s"
  # -max_len keeps inputs small enough to mutate quickly (the deep-nesting regressions are replayed by ctest)
  if ! "$exe" -max_total_time="$seconds" -max_len=16384 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$artifacts/${t}-" "$work/corpus_$t" "$seeds" > "$work/$t.log" 2>&1; then
    tail -n 40 "$work/$t.log" >&2
    echo "fuzz: $t found a crash; its input is in $artifacts/" >&2
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$work/$t.log" | tr '\n' ' ' | sed "s/^/fuzz: $t: /"
  echo
done
echo "fuzz: every target ran $seconds s without a crash"
