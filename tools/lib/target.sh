# The flight image acs-fsw-m7 on QEMU mps2-an500, for the scripts that put it on the bus behind
# acs-agent in acs-fsw's place (tools/sil, tools/console).
# shellcheck shell=bash

# acs_target_image NAME ROOT: sets acs_image to ACS_TARGET_IMAGE, or to the image built with the
# cortex-m7 preset in ROOT; NAME dies (exit 2) when QEMU, the cross compiler or the build fails.
acs_target_image() {
  local name=$1 root=$2
  command -v qemu-system-arm >/dev/null || acs_die "$name" "qemu-system-arm is missing (apt-get install qemu-system-arm)"
  acs_image=${ACS_TARGET_IMAGE:-}
  if [ -z "$acs_image" ]; then
    command -v arm-none-eabi-g++ >/dev/null ||
      acs_die "$name" "arm-none-eabi-g++ is missing (apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)"
    (cd "$root" && cmake --preset cortex-m7 >/dev/null &&
      cmake --build --preset cortex-m7 --target acs-fsw-m7 >/dev/null) ||
      acs_die "$name" "building the target image failed (cmake --build --preset cortex-m7 --target acs-fsw-m7)"
    acs_image=$root/build/cortex-m7/bin/acs-fsw-m7.elf
  fi
  [ -f "$acs_image" ] || acs_die "$name" "the target image $acs_image is missing"
}

# acs_start_target DIR: QEMU on acs_image in the background, UART0 on the socket DIR/uart.sock
# and QEMU's stderr in DIR/qemu.err; sets acs_qemu_pid and acs_agent_link (acs-agent's --uart).
# ACS_QEMU_ICOUNT=S runs the guest with -icount shift=S (2^S ns of its clock an instruction),
# so that SysTick counts instructions: 40 of them a tick at S=0.
acs_start_target() {
  local icount=()
  [ -n "${ACS_QEMU_ICOUNT:-}" ] && icount=(-icount "shift=$ACS_QEMU_ICOUNT")
  # QEMU holds the guest until the agent connects to its UART0 socket: the Hello is not lost.
  qemu-system-arm -machine mps2-an500 -nographic -monitor none "${icount[@]}" \
    -serial "unix:$1/uart.sock,server=on,wait=on" \
    -semihosting-config enable=on,target=native -kernel "$acs_image" 2>"$1/qemu.err" &
  acs_qemu_pid=$!
  acs_agent_link=(--uart "unix:$1/uart.sock")
}
