#!/usr/bin/env bash
# Two hosts in network namespaces (tools/netns-sil): lockstep SIL of the six trials x both
# error kinds is byte-identical to the direct run with 0 %, 10 % and 30 % UDP loss each way.
# Without root, ip or nft: skipped, or failed under CI / ACS_REQUIRE_ALL=1 (common.sh).
source "$(dirname "$0")/common.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v nft >/dev/null; then
  acs_require_or_skip "root with ip (iproute2) and nft (nftables) to create network namespaces"
fi
"$bin/acs-trials" --out "$tmp/direct" >/dev/null
for loss in ${ACS_NETNS_LOSSES:-0 0.1 0.3}; do
  t0=$(now)
  tools/netns-sil --loss "$loss" --domain "$domain" --out "$tmp/$loss" >"$tmp/$loss.log" 2>&1 ||
    fail "netns-sil --loss $loss failed: $(tail -5 "$tmp/$loss.log")"
  diff -r "$tmp/direct" "$tmp/$loss" >/dev/null || fail "loss $loss: SIL differs from direct"
  rt=$(grep -o 'round trip median [0-9]* us p99 [0-9]* us' "$tmp/$loss.log" | awk '{m += $4; p = ($7 > p ? $7 : p)} END {printf "mean of medians %.0f us, worst p99 %d us", m / NR, p}')
  echo "loss $loss: 12 trials byte-identical in $(elapsed "$t0") s; $rt"
done
