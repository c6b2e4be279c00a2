# Shared by the CLI test scripts: check_bad EXPECT ARGS... runs "$bin" ARGS and requires exit 2
# with exactly one line on stderr containing EXPECT. Needs $bin, $out and fail().
# shellcheck shell=bash
check_bad() {
  local expect=$1
  shift
  set +e
  "$bin" "$@" >/dev/null 2>"$out/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "'$*' exited $rc, not 2"
  [ "$(wc -l <"$out/err")" -eq 1 ] || fail "'$*' printed more than one line: $(cat "$out/err")"
  grep -q -- "$expect" "$out/err" || fail "'$*' message lacks '$expect': $(cat "$out/err")"
}
