# Shared by the test scripts: a scratch folder, fail(), and checks of one-line answers with
# their exit codes (the ACS_EXIT_* names come from tools/lib/common.sh, read from
# tools/cli/exit_codes.hpp).
#   expect RC PATTERN CMD...   CMD exits RC and prints exactly one stderr line matching PATTERN
#   expect_among RC PATTERN CMD...  CMD exits RC and one of its stderr lines matches PATTERN
#   check_bad PATTERN ARGS...  "$bin" ARGS is a usage error (exit 2) of one line matching PATTERN
#   no_partials DIR            no temporary file of an unfinished write is left in DIR
# The scratch folder is $out: made here (and removed on exit) unless the caller set it.
# shellcheck shell=bash
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/lib/common.sh"
if [ -z "${out:-}" ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
fail() { echo "FAIL: $*" >&2; exit 1; }
# run_expecting ONE_LINE RC PATTERN CMD...: the body of expect (ONE_LINE 1) and expect_among (0).
run_expecting() {
  local one_line=$1 want=$2 pattern=$3
  shift 3
  set +e
  "$@" >"$out/stdout" 2>"$out/stderr"
  local rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "'$*' exited $rc, not $want: $(cat "$out/stderr")"
  [ "$one_line" = 0 ] || [ "$(wc -l <"$out/stderr")" -eq 1 ] ||
    fail "'$*' printed not one line: $(cat "$out/stderr")"
  grep -q -- "$pattern" "$out/stderr" || fail "'$*' says '$(cat "$out/stderr")', not '$pattern'"
}
expect() { run_expecting 1 "$@"; }
expect_among() { run_expecting 0 "$@"; }
check_bad() {
  local pattern=$1
  shift
  expect "$ACS_EXIT_USAGE" "$pattern" "$bin" "$@"
}
no_partials() { [ -z "$(find "$1" -name '.*.partial-*')" ] || fail "partial files left in $1"; }
