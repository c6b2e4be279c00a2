# Shared by the target-over-the-bus tests: tests/sil's helpers, the prerequisites (the Arm
# cross compiler and QEMU: missing, the test is skipped, or fails under CI or
# ACS_REQUIRE_ALL=1) and the image acs-fsw-m7 in its own tree (ACS_AGENT_IMAGE_DIR), handed to
# tools/sil as ACS_TARGET_IMAGE.
# shellcheck shell=bash
source "$(dirname "${BASH_SOURCE[0]}")/../sil/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/lib/common.sh"
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
command -v qemu-system-arm >/dev/null || acs_require_or_skip "qemu-system-arm"
command -v arm-none-eabi-g++ >/dev/null || acs_require_or_skip "arm-none-eabi-g++"
# The image agent_image.sh built (the fixture every test here that flies it requires).
: "${ACS_AGENT_IMAGE_DIR:?ACS_AGENT_IMAGE_DIR must name a build tree for the image}"
export ACS_TARGET_IMAGE=$ACS_AGENT_IMAGE_DIR/bin/acs-fsw-m7.elf
# The agent's link line of a tools/sil log: "acs-agent: link …: N requests, R sent again …".
link_count() {  # link_count LOG WORDS: the number before WORDS on that line
  sed -n "s/^acs-agent: link .*[ (]\([0-9][0-9]*\) $2.*/\1/p" "$1" | head -1
}
