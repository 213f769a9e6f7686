#!/usr/bin/env bash
# Batch `check` and `report` over every corpus .aou (and our case fixtures)
# on one core and on two (`--jobs`), and each file alone next to `wc -l`.
# Usage: bench/batch.sh [runs]   (builds the release binary first)
# Figures go to docs/benchmarks.md.
set -euo pipefail
cd "$(dirname "$0")/.."
C=${ATB_CORPUS:-../shared/atb/corpus}
runs=${1:-5}
cargo build --release -q
bin=./target/release/atb-audit
files=$( (find "$C" -name '*.aou'; ls fixtures/*.aou | grep -v truncated) | sort)
out=$(mktemp -d)
t() { local s e; s=$(date +%s%N); for _ in $(seq "$runs"); do "$@" >/dev/null 2>&1 || true; done; e=$(date +%s%N); echo $(( (e - s) / runs / 1000000 )); }
n=$(echo $files | wc -w)
echo "files: $n"
for j in 1 2; do
  echo "check  --jobs $j: $(t $bin check --jobs $j $files) ms"
  echo "report --jobs $j: $(t $bin report --jobs $j $files -o "$out/r$j" --force) ms"
done
echo
echo "| file | lines | wc -l (ms) | check (ms) | report (ms) |"
for f in $files; do
  l=$(wc -l < "$f")
  echo "| $(basename "$f") | $l | $(t wc -l "$f") | $(t $bin check "$f") | $(t $bin report "$f" -o "$out/one" --force) |"
done
rm -rf "$out"
