#!/usr/bin/env bash
# A missing prerequisite skips a test on a developer's machine and fails it where every test
# must run: sil_netns.sh run with ip and nft out of reach (a PATH of only the few tools the
# script needs before its check) must exit 77 by default and 1 with CI set or
# ACS_REQUIRE_ALL=1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
domain=$1
sandbox=$(mktemp -d)
trap 'rm -rf "$sandbox"' EXIT
mkdir "$sandbox/bin"
for tool in bash dirname mktemp id rm sed awk; do
  ln -s "$(command -v "$tool")" "$sandbox/bin/$tool"
done

# expect RC [VAR=VALUE...]: sil_netns.sh in the sandbox, with only these variables, exits RC.
expect() {
  local want=$1 rc=0
  shift
  env -i PATH="$sandbox/bin" ACS_BIN="${ACS_BIN:?}" "$@" \
    "$sandbox/bin/bash" "$here/sil_netns.sh" "$domain" >"$sandbox/out" 2>&1 || rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL: with ${*:-no variable} sil_netns.sh exited $rc, not $want:" >&2
    cat "$sandbox/out" >&2
    exit 1
  fi
  echo "ok: ${*:-no variable}: exit $rc ($(head -1 "$sandbox/out"))"
}
expect 77
expect 77 CI=
expect 77 ACS_REQUIRE_ALL=0
expect 1 CI=true
expect 1 ACS_REQUIRE_ALL=1
