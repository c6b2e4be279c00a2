#!/usr/bin/env bash
# The README's dispersed sample 9079 against its row kept in golden_sample9079.csv. A golden
# file on purpose: it pins the derivation of a sample's draws (streams, target, inertia),
# which must never change, since every published sweep row depends on it.
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"

"$bin" --samples 10000 --seed 1 --inertia-moment-scatter 0.2 --inertia-product-scatter 0.2 \
  --inertia-axis-deg 2 --sample 9079 --out "$out/s" >/dev/null
diff "$(dirname "$0")/golden_sample9079.csv" "$out/s/sweep.csv" >&2 ||
  fail "sample 9079 of the README's 20 % sweep is no longer its published row"
