#!/usr/bin/env bash
# Bad input over the bus: NaN, a non-unit quaternion, an old step number and a zero target
# are each rejected and counted; the FSW never sends a non-finite torque and keeps running.
source "$(dirname "$0")/common.sh"
start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
"$bin/sil_probe" "$domain" bad-input || fail "bad-input probe"
kill -0 "$fsw_pid" 2>/dev/null || fail "the FSW died"
