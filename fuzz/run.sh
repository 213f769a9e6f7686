#!/usr/bin/env bash
# Run each fuzz target for SECONDS (default 600) and keep the logs.
set -uo pipefail
cd "$(dirname "$0")"
secs=${1:-600}
mkdir -p logs
for t in ${TARGETS:-read_aou read_time_histories pipeline}; do
  cargo +nightly fuzz run "$t" corpus/"$t" -- -max_total_time="$secs" -max_len=262144 -rss_limit_mb=2048 -print_final_stats=1 >logs/"$t".log 2>&1
  echo "$t exit $?" >> logs/summary.txt
done
