#!/bin/bash
# Runs the benchmark suite, the SciPy peer on the same study and the summary
# (bench/README.md): writes OUT_DIR/bench.json (Google Benchmark, median of
# AFCIS_BENCH_REPETITIONS repetitions), accuracy.json, cli_sweep.json (when
# BUILD_DIR/afcis exists), peer.json, summary.json and summary.md.
#
# Usage: bench/run_bench.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  a configured and built tree (default: build/)
#   OUT_DIR    default: BUILD_DIR/bench-results
# Environment: AFCIS_BENCH_REPETITIONS (5), AFCIS_BENCH_FILTER (all cases),
#   PYTHON (/usr/bin/python3: Debian's python3-numpy and python3-scipy).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
out=${2:-$build/bench-results}
python=${PYTHON:-/usr/bin/python3}
repetitions=${AFCIS_BENCH_REPETITIONS:-9}
filter=${AFCIS_BENCH_FILTER:-.}
mkdir -p "$out"

echo "== afcis_bench ($build), $repetitions repetitions; load: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/afcis_bench" --afcis_peer_out="$out" \
  --benchmark_filter="$filter" \
  --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench.json" --benchmark_out_format=json

# The user-facing sweep: afcis run on studies/sweep_mass_mismatch.toml (572 points:
# 4 shapers x 11 M' x 13 shaper frequencies), catalogue, CSV and plot included.
cli_sweep="$out/cli_sweep.json"
if [ -x "$build/afcis" ]; then
  echo "== afcis run studies/sweep_mass_mismatch.toml --jobs 1 and 2"
  echo "{" > "$cli_sweep"
  for jobs in 1 2; do
    rm -rf "$out/cli_sweep_$jobs"
    start=$(date +%s.%N)
    "$build/afcis" run "$here/../studies/sweep_mass_mismatch.toml" --quiet --jobs "$jobs" \
      --results "$out/cli_sweep_$jobs" --out "$out/cli_sweep_$jobs/run"
    end=$(date +%s.%N)
    seconds=$("$python" -c "print(round($end - $start, 3))")
    echo "  jobs $jobs: $seconds s"
    [ "$jobs" = 1 ] && sep="" || sep=","
    echo "$sep  \"jobs_$jobs\": $seconds" >> "$cli_sweep"
  done
  echo "}" >> "$cli_sweep"
else
  rm -f "$cli_sweep"
fi

echo "== SciPy/NumPy peer"
"$python" "$here/peers/quarter_car_peer.py" "$out" --out "$out/peer.json"

echo "== summary ($out/summary.md)"
"$python" "$here/summarize.py" "$out/bench.json" "$out/peer.json" "$out/accuracy.json" \
  --cli-sweep-json "$cli_sweep" --out "$out/summary.json" | tee "$out/summary.md"
