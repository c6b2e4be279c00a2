#!/usr/bin/env bash
# Failure paths: no FSW; FSW killed mid-run; plant killed mid-run (FSW to SAFE, then serves
# the next run correctly). Nothing may hang.
source "$(dirname "$0")/common.sh"

# No FSW: the plant gives up within its discovery timeout, naming the domain.
t0=$(now)
start lonely "$bin/acs-plant" --domain "$domain" --timeout-s 2 --trials 1
expect_exit lonely 10 failure "no FSW found on DDS domain $domain within 2 s "
echo "no FSW: exit $rc after $(elapsed "$t0") s: $(cat "$tmp/lonely.err")"

# FSW killed -9 mid-run: the plant reports the step it stalled at and exits within 5 s.
start fsw1 "$bin/acs-fsw" --domain "$domain"
start plant1 "$bin/acs-plant" --domain "$domain" --trials 6 --duration 600
run_started fsw1
sleep 1
kill -KILL "$fsw1_pid"
t0=$(now)
expect_exit plant1 5 failure "stalled at step"
echo "FSW killed: plant exit $rc after $(elapsed "$t0") s: $(cat "$tmp/plant1.err")"

# Plant killed -9 mid-run: the FSW goes to SAFE, stays up, and serves the next run.
start fsw2 "$bin/acs-fsw" --domain "$domain" --error manifold
start watch "$bin/sil_probe" "$domain" watch SAFE 20
start plant2 "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 600
run_started fsw2
sleep 1
kill -KILL "$plant2_pid"
wait_for "$watch_pid" 20
[ "$rc" = 0 ] || fail "FSW did not report SAFE after the plant died ($rc): $(cat "$tmp/watch.err")"
kill -0 "$fsw2_pid" 2>/dev/null || fail "FSW exited after the plant died"
echo "plant killed: $(cat "$tmp/watch.out")"
"$bin/acs-plant" --domain "$domain" --error manifold --trials 3 --out "$tmp/next" >/dev/null ||
  fail "the next run failed"
"$bin/acs-trials" --error manifold --trials 3 --out "$tmp/direct" >/dev/null
cmp -s "$tmp/next/trial3.csv" "$tmp/direct/manifold/trial3.csv" || fail "the next run differs from direct"
echo "next run after the plant kill: byte-identical to the direct run"
