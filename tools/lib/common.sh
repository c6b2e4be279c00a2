# Shared by the tools/ scripts: package installation and the host build.
# shellcheck shell=bash

# The Debian packages the host build needs: the flight library, the plant, the bus, the tools
# and their tests (Boost.Beast and nlohmann-json for the ground bridge's code).
ACS_HOST_PACKAGES=(cmake g++ make pkg-config libeigen3-dev libcpputest-dev libcli11-dev
  libfastrtps-dev libfastcdr-dev fastddsgen libboost-dev nlohmann-json3-dev
  binutils python3)

# Optional parts of the host build (CMakeLists.txt, ACS_REQUIRE_ALL), each installed by the
# tool that uses it: the console page's npm packages (tools/console; NodeSource's nodejs
# carries npm, Debian's does not), the sweep's MPI ranks (tools/robustness), and the browser
# the console's tests drive (tools/test).
ACS_CONSOLE_PACKAGES=(nodejs)
command -v npm >/dev/null 2>&1 || ACS_CONSOLE_PACKAGES+=(npm)
ACS_MPI_PACKAGES=(openmpi-bin libopenmpi-dev)
ACS_BROWSER_PACKAGES=(chromium)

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

# acs_build_host [CMAKE_ARGS...]: configures (with the arguments) and builds the default
# preset into build/; the optional parts whose prerequisites are installed are built too.
acs_build_host() {
  cmake --preset default "$@" >/dev/null
  cmake --build --preset default
}

# The exit codes of tools/cli/exit_codes.hpp as ACS_EXIT_OK, ACS_EXIT_USAGE, … (named once).
eval "$(sed -n 's/^constexpr int k\([A-Za-z]*\) = \([0-9]*\);.*/\1 \2/p' \
  "$(dirname "${BASH_SOURCE[0]}")/../cli/exit_codes.hpp" |
  awk '{ n = $1; gsub(/[A-Z]/, "_&", n); printf "ACS_EXIT%s=%s\n", toupper(n), $2 }')"

# acs_usage SCRIPT: prints the script's header comment (after the #! line) as its usage.
acs_usage() { sed -n '2,/^[^#]/{/^#/!d; s/^# \{0,1\}//; p}' "$1"; }

# acs_die NAME MESSAGE: one line on stderr, exit 2 (a usage error, before any work).
acs_die() {
  echo "$1: $2" >&2
  exit "$ACS_EXIT_USAGE"
}

# acs_claim_output NAME DIR OVERWRITE: makes DIR ready for NAME's output without deleting
# anything NAME did not write. DIR may be new, empty, or one NAME wrote before (it lists its
# files in DIR/.acs-output: those are removed); a folder holding other files is refused unless
# OVERWRITE is 1 (then NAME writes beside them and deletes nothing).
acs_claim_output() {
  local name=$1 dir=$2 overwrite=$3
  [ ! -e "$dir" ] || [ -d "$dir" ] || acs_die "$name" "'$dir' exists and is not a folder"
  mkdir -p "$dir" || acs_die "$name" "cannot create '$dir'"
  if [ -f "$dir/.acs-output" ]; then
    (cd "$dir" && while IFS= read -r f; do rm -f -- "$f"; done <.acs-output && rm -f .acs-output)
  elif [ -n "$(ls -A "$dir")" ] && [ "$overwrite" != 1 ]; then
    acs_die "$name" "'$dir' holds files $name did not write (e.g. '$(ls -A "$dir" | head -1)'); give a new or empty folder, or --overwrite to write beside them"
  fi
  # What is there now is not ours: the record lists only what appears after this.
  (cd "$dir" && find . -type f | sort >.acs-output-before)
}

# acs_record_output DIR: lists in DIR/.acs-output every file that appeared since
# acs_claim_output (files there before, the user's, are never listed).
acs_record_output() {
  local dir=$1
  [ -f "$dir/.acs-output-before" ] || return 0
  (cd "$dir" && find . -type f ! -name .acs-output ! -name .acs-output-before | sort |
    comm -13 .acs-output-before - | sed 's|^\./||' >.acs-output && rm -f .acs-output-before)
}

# acs_require_or_skip WHAT: for tests whose prerequisite WHAT is missing. Skips (exit 77, which
# CTest reports as skipped), or fails when CI is set or ACS_REQUIRE_ALL=1: there nothing may
# vanish from a run silently.
acs_require_or_skip() {
  if [ -n "${CI:-}" ] || [ "${ACS_REQUIRE_ALL:-}" = 1 ]; then
    echo "FAIL: needs $1, and CI or ACS_REQUIRE_ALL=1 forbids skipping" >&2
    exit "$ACS_EXIT_FAILURE"
  fi
  echo "SKIP: needs $1"
  exit "$ACS_EXIT_SKIPPED"
}
