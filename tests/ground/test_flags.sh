#!/usr/bin/env bash
# acs-ground's and tools/console's refusals at start, each exit 2 with one line saying what is
# wrong: a recording that would replace a file, a recording it cannot replay, bad flags, and
# a console whose plant refuses its flags. None of them joins a bus or serves a page.
#   test_flags.sh BIN_DIR DOMAIN
set -euo pipefail
dir=$1
domain=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tests/cli/bad_input.sh"
# Bounded: a case that started serving instead would be killed, and fail on its exit code.
ground() { timeout 20 "$dir/acs-ground" --port 0 "$@"; }
bin=ground

# A recording never replaces a file, nor a crashed bridge's FILE.partial.
printf 'yesterday' >"$out/old.mcap"
check_bad "old.mcap exists: a recording never replaces a file" --record "$out/old.mcap"
[ "$(cat "$out/old.mcap")" = yesterday ] || fail "old.mcap was changed"
[ ! -e "$out/old.mcap.partial" ] || fail "old.mcap.partial was made"
printf 'crashed' >"$out/new.mcap.partial"
check_bad "new.mcap.partial exists: another bridge records to it, or one that crashed" \
  --record "$out/new.mcap"
[ "$(cat "$out/new.mcap.partial")" = crashed ] || fail "new.mcap.partial was changed"
[ ! -e "$out/new.mcap" ] || fail "new.mcap was made"
check_bad "record: an empty name: give the MCAP file to write" --record ''
check_bad "--record: 1 required TEXT:FILE missing" --record=

# Recordings it cannot serve: each names the record. MCAP written here from the spec.
python3 - "$out" <<'PY'
import struct, sys, zlib
out = sys.argv[1]
def rec(op, content): return bytes([op]) + struct.pack('<Q', len(content)) + content
def s(text): return struct.pack('<I', len(text)) + text
magic = b'\x89MCAP0\r\n'
def mcap(payload, data_crc=None):
    data = magic + rec(0x01, s(b'') + s(b'test'))
    data += rec(0x04, struct.pack('<HH', 0, 0) + s(b'acs/state') + s(b'json') + struct.pack('<I', 0))
    data += rec(0x05, struct.pack('<HIQQ', 0, 0, 1, 0) + payload)
    crc = zlib.crc32(data) if data_crc is None else data_crc
    return data + rec(0x0F, struct.pack('<I', crc)) + rec(0x02, struct.pack('<QQI', 0, 0, 0)) + magic
open(f'{out}/deep.mcap', 'wb').write(mcap(b'{"step":' + b'[' * 100000 + b']' * 100000 + b'}'))
good = b'{"step":1}'
open(f'{out}/changed.mcap', 'wb').write(mcap(b'{"step":7}', zlib.crc32(mcap(good)[:-(13 + 29 + 8)])))
PY
# The message record follows the magic (8), the header (9 + 4 + 4 + 4) and the channel
# (9 + 2 + 2 + 4 + 9 + 4 + 4 + 4): byte 67.
check_bad "deep.mcap: message 0 on acs/state (the record at byte 67): not accepted JSON: nested deeper than 64 levels" \
  --replay "$out/deep.mcap"
# The same file with one payload byte changed, the length kept: its data end (after the
# message record's 9 + 22 + 10 bytes) gives the original's CRC.
check_bad "changed.mcap: the data end record at byte 108 gives a CRC the data section does not have" \
  --replay "$out/changed.mcap"

# Addresses only in plain dotted decimal: the bridge compares its own with Host and Origin.
for address in 127.000.000.001 0x7f.0.0.1 127.0.0.01 127.0.0 127.0.0.256 ' 127.0.0.1' localhost; do
  check_bad "--listen: '$address' is not an IPv4 address A.B.C.D (each 0-255, decimal, no leading zeros)" \
    --listen "$address"
done

# tools/console: what it takes, and a SIL that fails at start ends it (no page left serving
# nothing), with the failing process's own line.
console() { ACS_BIN=$dir timeout 20 "$root/tools/console" --domain "$domain" --port 0 "$@"; }
expect "$ACS_EXIT_USAGE" "unexpected argument 'stray': only flags are taken, --flag value or --flag=value" \
  console stray
expect_among "$ACS_EXIT_USAGE" "acs-plant: --rate: 'abc' is not a decimal number" console --rate abc
grep -q "tools/console: acs-plant stopped (exit 2)" "$out/stderr" || fail "no 'acs-plant stopped'"
expect_among "$ACS_EXIT_USAGE" "acs-plant: --rate: 'abc'" console --rate abc --vehicle csm
expect_among "$ACS_EXIT_USAGE" "acs-[a-z]* stopped (exit 2)" console --vehicle bogus

echo "acs-ground and tools/console refuse at start what they cannot do: ok"
