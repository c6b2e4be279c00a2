#!/usr/bin/env bash
# The fixture of the tests that fly the target: builds acs-fsw-m7 into ACS_AGENT_IMAGE_DIR
# (incremental after the first), once for all of them, which may then run side by side.
source "$(dirname "$0")/common.sh"
cmake -S "$root" -B "$ACS_AGENT_IMAGE_DIR" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$root/tools/cmake/arm-none-eabi-cortex-m7.cmake" >"$tmp/image.log" 2>&1 &&
  cmake --build "$ACS_AGENT_IMAGE_DIR" --target acs-fsw-m7 >>"$tmp/image.log" 2>&1 ||
  fail "building acs-fsw-m7 failed: $(tail -20 "$tmp/image.log")"
[ -f "$ACS_TARGET_IMAGE" ] || fail "the build wrote no $ACS_TARGET_IMAGE"
echo "acs-fsw-m7 built: $ACS_TARGET_IMAGE"
