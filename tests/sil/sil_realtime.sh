#!/usr/bin/env bash
# A 10 s real-time run completes and prints latency, jitter and late torques (a benchmark:
# the figures are reported, not judged).
source "$(dirname "$0")/common.sh"
tools/sil --domain "$domain" --mode realtime --duration 10 --trials 3 --error manifold \
  --out "$tmp/rt" | tee "$tmp/rt.log"
grep -q "realtime:" "$tmp/rt.log" || fail "no real-time figures printed"
final=$(awk -F, 'NR==2 {print $10}' "$tmp/rt/summary.csv")
echo "final error ${final} deg"
