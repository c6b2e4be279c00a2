#!/usr/bin/env bash
# tools/console --target cortex-m7: the console's SIL pair with the flight image on QEMU behind
# acs-agent in acs-fsw's place (the console's children are QEMU, the agent, the plant and the
# bridge; no acs-fsw), the bridge receives the target's states and a SLEW_TO sent through it
# is answered OK by the target; Ctrl-C stops all of them. A bad --target is refused (exit 2).
source "$(dirname "$0")/common.sh"
expect "$ACS_EXIT_USAGE" "--target: 'riscv' is not one of host|cortex-m7" tools/console --target riscv
expect "$ACS_EXIT_USAGE" "--target needs a value" tools/console --target
set -m  # the console in its own process group, its signals at their defaults
tools/console --target cortex-m7 --domain "$domain" --port 0 >"$tmp/console.log" 2>&1 &
console=$!
set +m
# On any failure the console's own cleanup stops QEMU, the agent, the plant and the bridge.
trap 'kill -INT -- -"$console" 2>/dev/null || true; wait_for "$console" 30; cleanup' EXIT
url=""
for _ in $(seq 600); do  # 60 s: QEMU's boot and the bridge's start on a loaded machine
  url=$(sed -n 's|.*serving \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$tmp/console.log" | head -1)
  [ -n "$url" ] && break
  kill -0 "$console" 2>/dev/null || fail "tools/console ended: $(cat "$tmp/console.log")"
  sleep 0.1
done
[ -n "$url" ] || fail "the bridge never served: $(cat "$tmp/console.log")"
children=$(ps -o comm= --ppid "$console" | grep -v '^sleep$' | sort | tr '\n' ' ')
[ "$children" = "acs-agent acs-ground acs-plant qemu-system-arm " ] ||
  fail "tools/console --target cortex-m7 runs '$children', not QEMU, the agent, the plant and the bridge: $(cat "$tmp/console.log")"
# states() : the count of acs/state messages the bridge has received.
states() {
  curl -s "$url/status" | python3 -c 'import json, sys; print(json.load(sys.stdin)["messages"].get("acs/state", 0))'
}
for _ in $(seq 600); do
  [ "$(states)" -ge 20 ] && break
  sleep 0.1
done
[ "$(states)" -ge 20 ] || fail "the bridge received $(states) states within 60 s: $(cat "$tmp/console.log")"
answer=$(curl -s -H "Origin: $url" -H 'Content-Type: application/json' --data \
  '{"opcode": "SLEW_TO", "args": {"roll": {"value": 10, "unit": "deg"}, "pitch": 0, "yaw": 0,
    "rate": {"value": 0.5, "unit": "deg/s"}, "accel": {"value": 0.05, "unit": "deg/s²"}}}' \
  "$url/command")
python3 -c 'import json, sys; a = json.loads(sys.argv[1]); sys.exit(a["status"] != "OK" or a["name"] != "SLEW_TO")' \
  "$answer" || fail "the target did not answer SLEW_TO with OK: $answer"
left=$(pgrep -g "$console" | tr '\n' ' ')
kill -INT -- -"$console"
wait_for "$console" 30
[ "$rc" = 130 ] || fail "tools/console on Ctrl-C: exit $rc, not 130"
for pid in $left; do
  kill -0 "$pid" 2>/dev/null && fail "process $pid ($(ps -o args= -p "$pid")) left running"
done
echo "tools/console --target cortex-m7: the target's states at the bridge, SLEW_TO answered OK ($answer), Ctrl-C stops all"
