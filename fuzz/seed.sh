#!/usr/bin/env bash
# Seed the fuzz corpora (not committed) from the shared corpus and our fixtures.
set -euo pipefail
cd "$(dirname "$0")"
C=${ATB_CORPUS:-../../shared/atb/corpus}
for t in read_aou pipeline; do
  mkdir -p corpus/$t
  cp ../fixtures/*.aou corpus/$t/ 2>/dev/null || true
  [ -d "$C" ] && find "$C" -name '*.aou' -exec cp {} corpus/$t/ \;
done
mkdir -p corpus/read_time_histories
cp ../fixtures/*.t31 corpus/read_time_histories/
[ -d "$C" ] && find "$C" -name '*.t[0-9][0-9]' -exec cp {} corpus/read_time_histories/ \;
mkdir -p corpus/read_deck
[ -d "$C" ] && find "$C" \( -iname '*.lin' -o -iname '*.ain' \) -exec cp {} corpus/read_deck/ \;
echo seeded
