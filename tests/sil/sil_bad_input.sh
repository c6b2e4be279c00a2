#!/usr/bin/env bash
# Bad input over the bus: NaN, a non-unit quaternion, an old step number and a zero target
# are each rejected and counted; the FSW never sends a non-finite torque and keeps running. A
# state at step 2^64 - 1 is flown like any other (it ends no service).
source "$(dirname "$0")/common.sh"
start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
"$bin/sil_probe" "$domain" bad-input || fail "bad-input probe"
kill -0 "$fsw_pid" 2>/dev/null || fail "the FSW died"
! grep -q "ended its service" "$tmp/fsw.err" ||
  fail "a state at step 2^64 - 1 ended the service: $(cat "$tmp/fsw.err")"
