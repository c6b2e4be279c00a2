#!/usr/bin/env bash
# The ground's core builds without Fast DDS:
#   without_dds.sh UNIT_TEST_BINARY CORE_ARCHIVE CONTROL_BINARY CONTROL_ARCHIVE
# the unit-test binary needs no Fast DDS library (readelf -d) and the core archive references
# no Fast DDS symbol (nm); the controls, a binary and an archive that use the bus, must show
# them, or the check itself is broken.
set -euo pipefail
units=$1
core=$2
control=$3
control_archive=$4
dds='lib(fastrtps|fastcdr|fastdds)'
needed() { readelf -d "$1" | grep NEEDED || true; }
symbols() { nm -C --undefined-only "$1" 2>/dev/null | grep -c 'eprosima::' || true; }

if ! needed "$control" | grep -Eq "$dds"; then
  echo "FAIL: the control $control needs no Fast DDS library: the check sees nothing" >&2
  exit 1
fi
if [ "$(symbols "$control_archive")" = 0 ]; then
  echo "FAIL: the control $control_archive references no Fast DDS symbol: the check sees nothing" >&2
  exit 1
fi
if needed "$units" | grep -E "$dds"; then
  echo "FAIL: $units needs Fast DDS (above): the ground's core and its tests must not" >&2
  exit 1
fi
n=$(symbols "$core")
if [ "$n" != 0 ]; then
  nm -C --undefined-only "$core" | grep 'eprosima::' | head -5 >&2
  echo "FAIL: $core references $n Fast DDS symbols" >&2
  exit 1
fi
echo "ok: $(basename "$units") needs no Fast DDS library, $(basename "$core") references none"
