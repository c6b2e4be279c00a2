#!/usr/bin/env bash
# The CSM flown by the target image over the bus (tools/sil --target cortex-m7: QEMU
# mps2-an500, acs-agent, acs-plant): trial CSVs and summary.csv byte-identical to the direct
# acs-trials --vehicle csm, both laws, trials 4 and 5 (the platform lost and SAFE on the Euler
# law) with the platform at N for the whole 300 s, and realigned (-40,10,26) for 60 s.
source "$(dirname "$0")/common.sh"
compare() {
  local name=$1
  shift
  "$bin/acs-trials" --vehicle csm --trials 4,5 "$@" --out "$tmp/$name-direct" >/dev/null
  rm "$tmp/$name-direct/rate_estimator.csv"
  tools/sil --target cortex-m7 --domain "$domain" --vehicle csm --trials 4,5 "$@" \
    --out "$tmp/$name-m7" >"$tmp/$name-m7.log" 2>&1 ||
    fail "tools/sil --target cortex-m7 --vehicle csm $* failed: $(tail -20 "$tmp/$name-m7.log")"
  diff -r "$tmp/$name-direct" "$tmp/$name-m7" >/dev/null || fail "$name: the target's CSVs differ from direct"
  [ "$(find "$tmp/$name-m7" -name '*.csv' | wc -l)" -eq 5 ] || fail "$name: not 4 trials and a summary"
  echo "$name: 5 files byte-identical; $(grep '^acs-agent: link' "$tmp/$name-m7.log")"
}
compare platform-N
compare realigned --platform-euler-deg -40,10,26 --duration 60
echo "csm on the target over the bus: all checks passed"
