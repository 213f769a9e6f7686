#!/usr/bin/env bash
# A breadth round on small inputs (-max_len=8192), SECONDS per target.
set -uo pipefail
cd "$(dirname "$0")"
secs=${1:-600}
mkdir -p logs
for t in ${TARGETS:-read_aou pipeline}; do
  cargo +nightly fuzz run "$t" corpus/"$t" -- -max_total_time="$secs" -max_len=8192 -rss_limit_mb=2048 -print_final_stats=1 >logs/"$t"-small.log 2>&1
  echo "$t-small exit $?" >> logs/summary.txt
done
