#!/usr/bin/env bash
# SIL in lockstep gives trial CSVs (and summary.csv) byte-identical to the direct run.
source "$(dirname "$0")/common.sh"
compare() {
  local name=$1
  shift
  "$bin/acs-trials" "$@" --out "$tmp/$name-direct" >/dev/null
  tools/sil --domain "$domain" "$@" --out "$tmp/$name-sil" >"$tmp/$name-sil.log" ||
    fail "tools/sil $* failed: $(cat "$tmp/$name-sil.log")"
  diff -r "$tmp/$name-direct" "$tmp/$name-sil" >/dev/null || fail "$name: SIL differs from direct"
  echo "$name: $(find "$tmp/$name-sil" -name '*.csv' | wc -l) files byte-identical"
}
compare default
compare fl-off-full --fl off --design-inertia full
compare slew --reference slew --trials 3,6
