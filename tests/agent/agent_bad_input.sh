#!/usr/bin/env bash
# acs-agent's and tools/sil --target's bad input: each refused in one line saying what is
# allowed (exit 2), a UART nobody listens on reported in one line within the connect timeout
# (exit 3); no QEMU needed.
source "$(dirname "$0")/../sil/common.sh"
agent=$bin/acs-agent
expect "$ACS_EXIT_USAGE" "--uart is required" "$agent"
expect "$ACS_EXIT_USAGE" "--baud.*9600|57600|115200|230400|460800|921600" "$agent" --uart unix:/x --baud 1234
expect "$ACS_EXIT_USAGE" "--corrupt-rate" "$agent" --uart unix:/x --corrupt-rate 2
expect "$ACS_EXIT_USAGE" "--drop-rate" "$agent" --uart unix:/x --drop-rate -0.1
expect "$ACS_EXIT_USAGE" "--retries" "$agent" --uart unix:/x --retries 1000
expect "$ACS_EXIT_USAGE" "--reply-timeout-ms" "$agent" --uart unix:/x --reply-timeout-ms 0
expect "$ACS_EXIT_USAGE" "'bogus' is not one of ideal|csm" "$agent" --uart unix:/x --vehicle bogus
expect "$ACS_EXIT_USAGE" "tcp:HOST:PORT" "$agent" --uart tcp:nohost --domain "$domain"
start=$(date +%s%N)
expect "$ACS_EXIT_NO_PEER" "--uart unix:$tmp/none.sock: connect: No such file or directory" \
  "$agent" --uart "unix:$tmp/none.sock" --connect-timeout-ms 300 --domain "$domain"
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 5000 ] || fail "the agent took $elapsed_ms ms to give up a 300 ms connect"
expect "$ACS_EXIT_NO_PEER" "not a serial device" "$agent" --uart /dev/null --domain "$domain"
expect "$ACS_EXIT_USAGE" "--target: 'riscv' is not one of host|cortex-m7" tools/sil --target riscv
echo "acs-agent and tools/sil --target: bad input refused"
