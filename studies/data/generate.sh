#!/bin/sh
# Regenerates the synthetic reference traces of this directory with the
# workbench itself: each gen_*.toml states its parameter set, excitation and
# noise level. Usage (from anywhere): studies/data/generate.sh [path/to/afcis]
# (default: build/afcis of the repository).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
afcis=${1:-$root/build/afcis}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# gen  STUDY  OUTPUT.csv  [NOISE SEED]
gen() {
  if [ $# -ge 4 ]; then
    "$afcis" --quiet simulate "$here/$1" --out "$tmp/$2" --noise "$3" --noise-seed "$4"
  else
    "$afcis" --quiet simulate "$here/$1" --out "$tmp/$2"
  fi
  cp "$tmp/$2/traces.csv" "$here/$2"
  echo "studies/data/$2"
}

gen gen_iso_b.toml iso_b.csv                  # noise-free: for actuator-mode fits
gen gen_iso_b.toml iso_b_noise1.csv 0.01 7    # 1 % noise: fitted
gen gen_bump.toml  bump_noise1.csv  0.01 8    # 1 % noise: fitted jointly
gen gen_sine.toml  sine_noise1.csv  0.01 9    # 1 % noise: holdout
