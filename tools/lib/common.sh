# Shared by the tools/ scripts: package installation and the host build.
# shellcheck shell=bash

# The Debian packages the host build and its tests need.
ACS_HOST_PACKAGES=(cmake g++ make pkg-config libeigen3-dev libcpputest-dev libcli11-dev
  libfastrtps-dev libfastcdr-dev fastddsgen
  binutils python3)

# The ground console (acs-ground, tools/console): Boost.Beast, nlohmann-json, and for the page
# and its tests Node with npm and Chromium. NodeSource's nodejs carries npm; Debian's does not.
ACS_GROUND_PACKAGES=(libboost-dev nlohmann-json3-dev nodejs chromium)
command -v npm >/dev/null 2>&1 || ACS_GROUND_PACKAGES+=(npm)
ACS_HOST_PACKAGES+=("${ACS_GROUND_PACKAGES[@]}")

# Plots (tools/plot, tools/report) and the cross build.
ACS_STUDY_PACKAGES=(python3-matplotlib)
ACS_TARGET_PACKAGES=(gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)
# Two hosts in network namespaces (tools/netns-sil).
ACS_NETNS_PACKAGES=(iproute2 nftables)
# Fuzzing (clang's libFuzzer, tools/fuzz), static analysis (tools/lint), coverage (tools/coverage).
ACS_FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev)
ACS_LINT_PACKAGES=(clang-tidy-14 clang-format-14 cppcheck python3 git)
ACS_COVERAGE_PACKAGES=(gcovr)

# Installs whichever of the named Debian packages are missing (non-interactive, idempotent).
# A leading --no-install-recommends is passed on to apt-get.
acs_ensure_packages() {
  local options=()
  if [ "${1:-}" = --no-install-recommends ]; then
    options=(--no-install-recommends)
    shift
  fi
  local missing=()
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${options[@]}" "${missing[@]}" >/dev/null
}

# Configures and builds the default preset into build/.
acs_build_host() {
  cmake --preset default >/dev/null
  cmake --build --preset default
}
