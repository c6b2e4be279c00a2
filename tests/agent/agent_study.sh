#!/usr/bin/env bash
# tools/study --target: passed to every tools/sil it runs, for both vehicles (host, the default,
# and cortex-m7), and a bad or missing value refused in one line (exit 2). The script runs in a
# scratch root where tools/sil and tools/report record their arguments and cmake and
# dpkg-query are stand-ins: no build, no bus, no QEMU.
source "$(dirname "$0")/../sil/common.sh"
fake=$tmp/root
mkdir -p "$fake/tools/lib" "$fake/tools/cli" "$tmp/path"
cp tools/study "$fake/tools/"
cp tools/lib/common.sh "$fake/tools/lib/"
cp tools/cli/exit_codes.hpp "$fake/tools/cli/"
for name in sil report; do
  printf '#!/bin/sh\necho "%s $*" >>"%s"\n' "$name" "$tmp/calls" >"$fake/tools/$name"
done
printf '#!/bin/sh\n' >"$tmp/path/cmake"
printf '#!/bin/sh\nprintf "install ok installed"\n' >"$tmp/path/dpkg-query"
chmod +x "$fake/tools/sil" "$fake/tools/report" "$tmp/path/cmake" "$tmp/path/dpkg-query"
# study_calls FLAGS...: the tools/sil lines of one tools/study run with FLAGS.
study_calls() {
  rm -f "$tmp/calls"
  PATH=$tmp/path:$PATH "$fake/tools/study" "$@" "$tmp/out-$RANDOM" >/dev/null 2>"$tmp/err" ||
    fail "tools/study $* failed: $(cat "$tmp/err")"
  grep '^sil ' "$tmp/calls"
}
for vehicle in ideal csm; do
  runs=1
  [ "$vehicle" = csm ] && runs=4  # the two platform alignments, each with both jet laws
  for target in host cortex-m7; do
    calls=$(study_calls --vehicle "$vehicle" --target "$target")
    [ "$(grep -c -- "--target $target " <<<"$calls")" -eq "$runs" ] &&
      [ "$(wc -l <<<"$calls")" -eq "$runs" ] ||
      fail "tools/study --vehicle $vehicle --target $target ran: $calls"
  done
  calls=$(study_calls --vehicle "$vehicle")
  [ "$(grep -c -- "--target host " <<<"$calls")" -eq "$runs" ] ||
    fail "tools/study --vehicle $vehicle without --target ran: $calls"
done
expect "$ACS_EXIT_USAGE" "--target: 'riscv' is not one of host|cortex-m7" tools/study --target riscv
expect "$ACS_EXIT_USAGE" "--target needs a value (allowed: host, cortex-m7)" tools/study --target
echo "tools/study --target: passed to tools/sil for both vehicles; bad values refused"
