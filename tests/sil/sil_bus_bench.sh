#!/usr/bin/env bash
# acs-bus-bench's DDS floor: its echo is an FSW to the plant's link (endpoints, run declared and
# accepted, torques with the configuration's digest), so ping against it times every round
# trip and prints figures; the echo serves one ping after another and ends on SIGTERM with 0.
source "$(dirname "$0")/common.sh"
samples=200

start echo "$bin/acs-bus-bench" --domain "$domain" --role echo
for n in 1 2; do
  start ping "$bin/acs-bus-bench" --domain "$domain" --role ping --samples "$samples"
  wait_for "$ping_pid" 120
  [ "$rc" = 0 ] || fail "ping $n: exit $rc: $(cat "$tmp/ping.err")"
  line=$(grep "^raw Fast DDS ping-pong: " "$tmp/ping.out") ||
    fail "ping $n printed no round trips: $(cat "$tmp/ping.out")"
  # Its figures: the count asked for, and 0 < median <= p99 <= max (in microseconds).
  read -r count median p99 max < <(sed -n \
    's/^raw Fast DDS ping-pong: \([0-9]*\) round trips; median \([0-9]*\) us p99 \([0-9]*\) us max \([0-9]*\) us$/\1 \2 \3 \4/p' \
    <<<"$line") || true
  if ! { [ "${count:-}" = "$samples" ] && [ "$median" -gt 0 ] && [ "$median" -le "$p99" ] &&
    [ "$p99" -le "$max" ]; }; then
    fail "ping $n: not $samples round trips with 0 < median <= p99 <= max: $line"
  fi
  echo "ping $n: $line"
done

kill -TERM "$echo_pid"
wait_for "$echo_pid" 10
[ "$rc" = 0 ] || fail "echo: exit $rc on SIGTERM, not 0: $(cat "$tmp/echo.err")"
[ ! -s "$tmp/echo.err" ] || fail "echo wrote errors: $(cat "$tmp/echo.err")"
echo "echo: exit 0 on SIGTERM"
