#!/usr/bin/env bash
# Time `atb-audit check` over the whole corpus in one process against `wc -l`
# over the same files (the floor of reading the bytes at all).
# Usage: bench/check-corpus.sh [runs]   (builds the release binary first)
set -euo pipefail
cd "$(dirname "$0")/.."
C=${ATB_CORPUS:-../shared/atb/corpus}
runs=${1:-20}
cargo build --release -q
files=$(find "$C" -name '*.aou' | sort)
t() { local s e; s=$(date +%s%N); for _ in $(seq "$runs"); do "$@" >/dev/null 2>&1 || true; done; e=$(date +%s%N); echo $(( (e - s) / runs / 1000 )); }
check_us=$(t ./target/release/atb-audit check $files)
wc_us=$(t wc -l $files)
echo "atb-audit check over $(echo $files | wc -w) corpus files: ${check_us} µs per run"
echo "wc -l over the same files:                ${wc_us} µs per run"
echo "ratio: $(echo "scale=2; $check_us / $wc_us" | bc)"
