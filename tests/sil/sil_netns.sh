#!/usr/bin/env bash
# Two hosts in network namespaces (tools/netns-sil): lockstep SIL is byte-identical to the
# direct run with 0 % and 10 % UDP loss each way (six trials x both error kinds) and with 30 %
# (trial 6, a large three-axis slew, both error kinds: at that loss a run takes about ten
# times longer, and the retransmission it proves is the same in every run).
# Without root, ip or nft: skipped, or failed under CI / ACS_REQUIRE_ALL=1 (common.sh).
source "$(dirname "$0")/common.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v nft >/dev/null; then
  acs_require_or_skip "root with ip (iproute2) and nft (nftables) to create network namespaces"
fi
for case in ${ACS_NETNS_CASES:-0:1,2,3,4,5,6 0.1:1,2,3,4,5,6 0.3:6}; do
  loss=${case%%:*}
  trials=${case#*:}
  "$bin/acs-trials" --trials "$trials" --out "$tmp/direct-$loss" >/dev/null
  t0=$(now)
  tools/netns-sil --loss "$loss" --domain "$domain" --trials "$trials" --out "$tmp/$loss" \
    >"$tmp/$loss.log" 2>&1 || fail "netns-sil --loss $loss failed: $(tail -5 "$tmp/$loss.log")"
  diff -r "$tmp/direct-$loss" "$tmp/$loss" >/dev/null || fail "loss $loss: SIL differs from direct"
  runs=$(find "$tmp/$loss" -name 'trial*.csv' | wc -l)
  rt=$(grep -o 'round trip median [0-9]* us p99 [0-9]* us' "$tmp/$loss.log" | awk '{m += $4; p = ($7 > p ? $7 : p)} END {printf "mean of medians %.0f us, worst p99 %d us", m / NR, p}')
  echo "loss $loss: $runs runs byte-identical in $(elapsed "$t0") s; $rt"
done
