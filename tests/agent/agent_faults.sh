#!/usr/bin/env bash
# The link's faults, CASE one of:
#   corrupt   the agent's test mode damages 1e-3 of the frames each way and drops 1e-3 of those
#             it sends: every one is counted and made good (Nak, resend, the target's kept
#             answer), and the CSVs are still byte-identical to the direct run
#   kill      QEMU killed -9 mid-run: the agent and the plant exit 4, no trial CSV, nothing
#             left running; a new tools/sil right after flies a clean, exact run
#   reset     the target reset mid-run (QEMU's system_reset): the agent sees its Hello, says so
#             and exits 4; the plant exits 4, no trial CSV
#   boot      the target's boot, and again after a system_reset, begins with a lone 0x00 and
#             then a Hello (type 1, sequence 0, no payload, its CRC right), read raw from the UART
#   second    the agent and an acs-fsw on one domain: the plant refuses to fly (exit 3 or 4),
#             names both FSWs, the agent as the target ("acs-agent (cortex-m7) (pid …"), no CSV
#   stop      Ctrl-C (SIGINT to the whole process group) and SIGTERM to tools/sil mid-run:
#             exit 130 / 143, QEMU, the agent and the plant all gone
source "$(dirname "$0")/common.sh"
case_name=${2:?a case: corrupt, kill, reset, boot, second or stop}
direct() {  # direct NAME FLAGS...: the direct csm run into $tmp/NAME
  local name=$1
  shift
  "$bin/acs-trials" --vehicle csm "$@" --out "$tmp/$name" >/dev/null
  rm "$tmp/$name/rate_estimator.csv"
}
# children PID LOG: the processes tools/sil started (QEMU, the agent, the plant).
children() {
  local found
  found=$(pgrep -P "$1" | tr '\n' ' ') || fail "tools/sil runs nothing: $(cat "$tmp/$2")"
  echo "$found"
}
none_left() {  # none_left PIDS...: each gone within 10 s
  local pid
  for pid in "$@"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && fail "process $pid ($(ps -o args= -p "$pid")) left running"
  done
  return 0
}
# started PID LOG: waits (at most 60 s) for tools/sil's QEMU, agent and plant, then 4 s for
# the run to be under way (discovery takes about 1.5 s).
started() {
  for _ in $(seq 600); do
    if [ "$(pgrep -P "$1" | wc -l)" -ge 3 ]; then
      sleep 4
      return 0
    fi
    sleep 0.1
  done
  fail "the run never started: $(cat "$tmp/$2")"
}

corrupt() {
  direct direct --trials 4 --error manifold --duration 100
  ACS_FSW_ARGS="--corrupt-rate 1e-3 --drop-rate 1e-3 --fault-seed 10 --reply-timeout-ms 300" \
    tools/sil --target cortex-m7 --domain "$domain" --vehicle csm --trials 4 --error manifold \
    --duration 100 --out "$tmp/m7" >"$tmp/m7.log" 2>&1 ||
    fail "tools/sil with a damaging link failed: $(tail -20 "$tmp/m7.log")"
  diff -r "$tmp/direct" "$tmp/m7" >/dev/null || fail "a damaging link changed the CSVs"
  local damaged dropped resent naks answers
  damaged=$(link_count "$tmp/m7.log" "frames damaged")
  dropped=$(link_count "$tmp/m7.log" "dropped by")
  resent=$(link_count "$tmp/m7.log" "sent again")
  naks=$(link_count "$tmp/m7.log" "Naks")
  answers=$(link_count "$tmp/m7.log" "damaged answers")
  # The seed gives each path: a damaged request (the target's Nak), a damaged answer (the
  # request sent again, answered from the target's kept copy), a dropped request (a timeout).
  [ "${naks:-0}" -ge 1 ] && [ "${answers:-0}" -ge 1 ] && [ "${dropped:-0}" -ge 1 ] ||
    fail "the seed took not every path: $naks Naks, $answers damaged answers, $dropped dropped"
  [ "$resent" -ge $((damaged + dropped)) ] ||
    fail "$resent requests sent again for $damaged damaged and $dropped dropped frames"
  echo "corrupt: byte-identical; $(grep '^acs-agent: link' "$tmp/m7.log")"
}

kill_qemu() {
  set -m  # tools/sil in its own process group, its signals at their defaults
  tools/sil --target cortex-m7 --domain "$domain" --vehicle csm --trials 4 --error manifold \
    --out "$tmp/run" >"$tmp/run.log" 2>&1 &
  local sil=$!
  set +m
  started "$sil" run.log
  local procs qemu
  procs=$(children "$sil" run.log)
  qemu=$(pgrep -P "$sil" qemu-system-arm)
  [ -n "$qemu" ] || fail "no QEMU under tools/sil: $(cat "$tmp/run.log")"
  kill -KILL "$qemu"
  wait_for "$sil" 60
  [ "$rc" = "$ACS_EXIT_STALLED" ] || fail "tools/sil exited $rc after QEMU was killed, not 4: $(tail "$tmp/run.log")"
  grep -q "acs-agent: the target closed the link" "$tmp/run.log" ||
    fail "the agent did not say the link closed: $(tail "$tmp/run.log")"
  [ -z "$(find "$tmp/run" -name '*.csv' 2>/dev/null)" ] || fail "a CSV was written for the killed run"
  # shellcheck disable=SC2086
  none_left $procs
  direct again --trials 4 --error manifold --duration 10
  tools/sil --target cortex-m7 --domain "$domain" --vehicle csm --trials 4 --error manifold \
    --duration 10 --out "$tmp/again-m7" >"$tmp/again.log" 2>&1 || fail "the next run failed: $(tail "$tmp/again.log")"
  diff -r "$tmp/again" "$tmp/again-m7" >/dev/null || fail "the next run differs from direct"
  echo "kill: exit 4, no CSV, nothing left; the next run byte-identical"
}

reset_target() {
  local sock=$tmp/uart.sock monitor=$tmp/monitor.sock
  start qemu qemu-system-arm -machine mps2-an500 -nographic \
    -monitor "unix:$monitor,server=on,wait=off" -serial "unix:$sock,server=on,wait=on" \
    -semihosting-config enable=on,target=native -kernel "$ACS_TARGET_IMAGE"
  start agent "$bin/acs-agent" --vehicle csm --domain "$domain" --uart "unix:$sock"
  start plant "$bin/acs-plant" --vehicle csm --domain "$domain" --trials 4 --error manifold \
    --out "$tmp/reset"
  for _ in $(seq 300); do
    grep -q "first state" "$tmp/agent.err" && break
    sleep 0.1
  done
  grep -q "first state" "$tmp/agent.err" || fail "the run never started: $(cat "$tmp/agent.err")"
  sleep 1
  python3 - "$monitor" <<'PY' || fail "QEMU's monitor took no system_reset"
import socket, sys
s = socket.socket(socket.AF_UNIX)
s.connect(sys.argv[1])
s.sendall(b"system_reset\n")
s.recv(4096)
PY
  # Bounds, not delays: on a loaded machine the agent's resends and the plant's own waits
  # (2 s per answer) stretch well past their idle figures.
  wait_for "$plant_pid" 60
  [ "$rc" = "$ACS_EXIT_STALLED" ] || fail "the plant exited $rc after the target reset, not 4: $(tail -3 "$tmp/plant.err"); agent: $(tail -3 "$tmp/agent.err")"
  wait_for "$agent_pid" 60
  [ "$rc" = "$ACS_EXIT_STALLED" ] || fail "the agent exited $rc after the target reset, not 4: $(tail -3 "$tmp/agent.err")"
  grep -q "acs-agent: the target reset (it said Hello)" "$tmp/agent.err" ||
    fail "the agent did not say the target reset: $(tail -3 "$tmp/agent.err")"
  [ -z "$(find "$tmp/reset" -name '*.csv' 2>/dev/null)" ] || fail "a CSV was written for the reset run"
  echo "reset: the agent saw the Hello and both exited 4, no CSV"
}

# on_bus PID: waits (at most 60 s) until PID has its DDS participant, seen as its UDP sockets
# (the agent makes its participant only after the target's Hello, which QEMU may take long for).
on_bus() {
  for _ in $(seq 600); do
    ss -Hunap 2>/dev/null | grep -q "pid=$1," && return 0
    kill -0 "$1" 2>/dev/null || fail "process $1 ended before it joined the bus"
    sleep 0.1
  done
  fail "process $1 never joined the bus"
}

second_fsw() {
  local sock=$tmp/uart.sock
  start qemu qemu-system-arm -machine mps2-an500 -nographic -monitor none \
    -serial "unix:$sock,server=on,wait=on" -semihosting-config enable=on,target=native \
    -kernel "$ACS_TARGET_IMAGE"
  start agent "$bin/acs-agent" --vehicle csm --domain "$domain" --uart "unix:$sock"
  start fsw "$bin/acs-fsw" --vehicle csm --domain "$domain"
  on_bus "$agent_pid"
  on_bus "$fsw_pid"
  sleep 2  # the two FSWs' discovery of each other, on loopback
  start plant "$bin/acs-plant" --vehicle csm --domain "$domain" --trials 4 --error manifold \
    --out "$tmp/second"
  wait_for "$plant_pid" 30
  # 3 when the plant found both at discovery, 4 when one was discovered later (the refusal
  # then comes from an FSW, or the plant sees both answer).
  [ "$rc" = "$ACS_EXIT_NO_PEER" ] || [ "$rc" = "$ACS_EXIT_STALLED" ] ||
    fail "the plant exited $rc with two FSWs, not 3 or 4: $(cat "$tmp/plant.err")"
  grep -Eq "(2|two) FSWs (on|answer on) DDS domain $domain" "$tmp/plant.err" ||
    fail "the plant did not say there were 2 FSWs: $(cat "$tmp/plant.err")"
  grep -q "acs-agent (cortex-m7) (pid $agent_pid on " "$tmp/plant.err" ||
    fail "the plant did not name the agent: $(cat "$tmp/plant.err")"
  [ -z "$(find "$tmp/second" -name '*.csv' 2>/dev/null)" ] || fail "a CSV was written with two FSWs"
  echo "second: exit $rc; $(grep -m1 "acs-agent (cortex-m7)" "$tmp/plant.err")"
}

stop() {
  local sig expect
  for sig in INT TERM; do
    rm -rf "$tmp/run"
    set -m
    tools/sil --target cortex-m7 --domain "$domain" --vehicle csm --trials 4 --error manifold \
      --out "$tmp/run" >"$tmp/run.log" 2>&1 &
    local sil=$!
    set +m
    started "$sil" run.log
    local procs
    procs=$(children "$sil" run.log)
    if [ "$sig" = INT ]; then
      kill -INT -- "-$sil"  # Ctrl-C: the terminal signals the whole group
      expect=$((ACS_EXIT_SIGNAL_BASE + 2))
    else
      kill -TERM "$sil"
      expect=$((ACS_EXIT_SIGNAL_BASE + 15))
    fi
    wait_for "$sil" 20
    [ "$rc" = "$expect" ] || fail "tools/sil after SIG$sig exited $rc, not $expect"
    # shellcheck disable=SC2086
    none_left $procs
    echo "stop: SIG$sig: exit $rc, processes $procs gone"
  done
}

boot() {
  local sock=$tmp/uart.sock monitor=$tmp/monitor.sock
  start qemu qemu-system-arm -machine mps2-an500 -nographic \
    -monitor "unix:$monitor,server=on,wait=off" -serial "unix:$sock,server=on,wait=on" \
    -semihosting-config enable=on,target=native -kernel "$ACS_TARGET_IMAGE"
  # Independent of the codec: COBS and the CRC (zlib's) decoded here from their definitions.
  python3 - "$sock" "$monitor" <<'PY' || fail "the target's boot bytes are wrong (above)"
import os, socket, struct, sys, time, zlib
uart_path, monitor_path = sys.argv[1], sys.argv[2]
def connect(path):
    for _ in range(600):  # QEMU creates its sockets after start-up: wait, on a loaded machine too
        try:
            s = socket.socket(socket.AF_UNIX)
            s.connect(path)
            return s
        except OSError:
            time.sleep(0.1)
    sys.exit(f"no socket {path}")
def to_delimiter(uart):
    got = b""
    while not got.endswith(b"\0"):
        byte = uart.recv(1)
        if not byte:
            sys.exit(f"the link closed after {got.hex()}")
        got += byte
    return got
def boot_bytes(uart):
    # The lone delimiter, then one frame to its own.
    got = to_delimiter(uart)
    return got + to_delimiter(uart) if got == b"\0" else got
def unstuff(data):
    out, i = bytearray(), 0
    while i < len(data):
        code = data[i]
        out += data[i + 1 : i + code]
        i += code
        if code < 0xFF and i < len(data):
            out.append(0)
    return bytes(out)
def check(got, when):
    if got[0] != 0:
        sys.exit(f"{when}: the first byte is {got[0]:#04x}, not the delimiter 0x00: {got.hex()}")
    raw = unstuff(got[1:-1])
    kind, seq, length = struct.unpack_from("<BIH", raw)
    body, crc = raw[:-4], struct.unpack_from("<I", raw, len(raw) - 4)[0]
    if (kind, seq, length, len(raw)) != (1, 0, 0, 11) or zlib.crc32(body) != crc:
        sys.exit(f"{when}: not a Hello of sequence 0 with a right CRC: {raw.hex()}")
uart = connect(uart_path)
uart.settimeout(60)
check(boot_bytes(uart), "boot")
monitor = connect(monitor_path)
monitor.sendall(b"system_reset\n")
check(boot_bytes(uart), "after system_reset")
print("boot: a lone 0x00, then Hello; the same after system_reset")
PY
}

case $case_name in
  corrupt) corrupt ;;
  kill) kill_qemu ;;
  reset) reset_target ;;
  boot) boot ;;
  second) second_fsw ;;
  stop) stop ;;
  *) echo "unknown case '$case_name'" >&2; exit 2 ;;
esac
