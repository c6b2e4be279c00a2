#!/usr/bin/env bash
# The phase-plane jet law over the bus: lockstep SIL (acs-plant --vehicle csm --jet-law
# phase-plane declares the law in acs/run_config, acs-fsw --vehicle csm flies it) writes trial
# CSVs and summary.csv byte-identical to the direct acs-trials run with the same flags, for
# both error kinds, trials 4 and 5 over 60 s. An ideal FSW refuses a run with the law.
source "$(dirname "$0")/common.sh"
csm_matches_direct host phase-plane --jet-law phase-plane --duration 60
echo "phase plane: 5 files byte-identical"

# An ideal plant cannot ask for it: refused in one line before anything starts (exit 2).
set +e
"$bin/acs-plant" --jet-law phase-plane --domain "$domain" >/dev/null 2>"$tmp/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "acs-plant --jet-law phase-plane (ideal) exited $rc, not 2"
grep -q -- "--jet-law phase-plane needs --vehicle csm" "$tmp/err" || fail "$(cat "$tmp/err")"
echo "phase plane over the bus: all checks passed"
