#!/bin/bash
# Runs the benchmark suite, the SciPy peer on the same study and the summary
# (bench/README.md): writes OUT_DIR/bench.json (Google Benchmark, median of
# AFCIS_BENCH_REPETITIONS repetitions), peer.json, accuracy.json, summary.json and
# summary.md.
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
repetitions=${AFCIS_BENCH_REPETITIONS:-5}
filter=${AFCIS_BENCH_FILTER:-.}
mkdir -p "$out"

echo "== afcis_bench ($build), $repetitions repetitions; load: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/afcis_bench" --afcis_peer_out="$out" \
  --benchmark_filter="$filter" \
  --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench.json" --benchmark_out_format=json

echo "== SciPy/NumPy peer"
"$python" "$here/peers/quarter_car_peer.py" "$out" --out "$out/peer.json"

echo "== summary ($out/summary.md)"
"$python" "$here/summarize.py" "$out/bench.json" "$out/peer.json" "$out/accuracy.json" \
  --out "$out/summary.json" | tee "$out/summary.md"
