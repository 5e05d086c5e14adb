# shellcheck shell=bash
# Shared set-up for tools/run, tools/test and tools/regen-references:
# install what is missing (Debian, apt-get), configure and build furuta-sim.
#
# Source it from bash, then call fu_setup [TARGET...] (meson target paths
# such as src/cli/furuta-sim; none: build everything). Every message goes to
# stderr, so the calling script's stdout stays the simulator's (tools/run).
# When everything is installed and the build is up to date, it prints
# nothing.
#
# Environment:
#   FURUTA_BUILD   the build directory (default: build, relative to the
#                  repository root unless absolute)
#   FURUTA_MESON_OPTIONS
#                  extra `meson setup` options, used when the build
#                  directory is configured (e.g. -Db_sanitize=address)
#
# After fu_setup: FU_ROOT is the repository root, FU_BUILD the absolute
# build directory, FU_EXE the simulator and FU_CSVCMP the comparison tool.

FU_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
case ${FURUTA_BUILD:-build} in
    /*) FU_BUILD=${FURUTA_BUILD} ;;
    *)  FU_BUILD=$FU_ROOT/${FURUTA_BUILD:-build} ;;
esac
# shellcheck disable=SC2034  # used by the scripts that source this file
FU_EXE=$FU_BUILD/src/cli/furuta-sim
# shellcheck disable=SC2034
FU_CSVCMP=$FU_BUILD/tools/csvcmp

# What the build needs: "package|how to tell it is there" (a command name,
# or an absolute path of a file the package installs). The one list.
FU_REQUIREMENTS=(
    "gcc|gcc"
    "libc6-dev|/usr/include/stdio.h"
    "meson|meson"
    "ninja-build|ninja"
    "libsundials-dev|/usr/include/cvode/cvode.h"
    "scdoc|scdoc"
)

fu_say() {
    printf 'tools/%s: %s\n' "${0##*/}" "$*" >&2
}

fu_die() {
    fu_say "error: $*"
    exit 1
}

# Prints the packages of FU_REQUIREMENTS that are not installed, one a line.
fu_missing_packages() {
    local entry pkg probe
    for entry in "${FU_REQUIREMENTS[@]}"; do
        pkg=${entry%%|*}
        probe=${entry#*|}
        case $probe in
            /*) [ -e "$probe" ] && continue ;;
            *)  command -v "$probe" >/dev/null 2>&1 && continue ;;
        esac
        printf '%s\n' "$pkg"
    done
}

# Runs apt-get as root: directly when we are root, else through sudo.
fu_apt_get() {
    if [ "$(id -u)" -eq 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo DEBIAN_FRONTEND=noninteractive apt-get "$@"
    else
        return 127
    fi
}

# Installs the missing packages (apt-get update first, only then).
fu_install_missing() {
    local missing
    mapfile -t missing < <(fu_missing_packages)
    [ "${#missing[@]}" -eq 0 ] && return 0

    fu_say "installing missing packages: ${missing[*]}"
    if ! command -v apt-get >/dev/null 2>&1; then
        fu_die "apt-get not found; install these by hand: ${missing[*]}"
    fi
    if [ "$(id -u)" -ne 0 ] && ! command -v sudo >/dev/null 2>&1; then
        fu_die "not root and no sudo; as root run: apt-get install ${missing[*]}"
    fi
    fu_apt_get update >&2 ||
        fu_die "apt-get update failed"
    fu_apt_get install -y --no-install-recommends "${missing[@]}" >&2 ||
        fu_die "apt-get install ${missing[*]} failed"

    mapfile -t missing < <(fu_missing_packages)
    if [ "${#missing[@]}" -ne 0 ]; then
        fu_die "still missing after installing: ${missing[*]}"
    fi
}

# Runs "$@" with its output captured; shows it on stderr only when the
# command fails or did something (ninja's "no work to do" is kept quiet).
fu_quietly() {
    local log status=0
    log=$(mktemp "${TMPDIR:-/tmp}/furuta-setup.XXXXXX") ||
        fu_die "mktemp failed"
    "$@" >"$log" 2>&1 || status=$?
    if [ "$status" -ne 0 ] || ! grep -q 'no work to do' "$log"; then
        cat "$log" >&2
    fi
    rm -f "$log"
    return "$status"
}

# Configures the build directory unless it already is one, then builds the
# given targets (all when none are given).
fu_build() {
    if [ ! -f "$FU_BUILD/meson-private/coredata.dat" ]; then
        fu_say "configuring $FU_BUILD"
        # shellcheck disable=SC2086  # options are words on purpose
        meson setup ${FURUTA_MESON_OPTIONS:-} "$FU_BUILD" "$FU_ROOT" >&2 ||
            fu_die "meson setup $FU_BUILD failed"
    fi
    # ninja itself, not `meson compile`: the same build (meson's ninja
    # backend; ninja re-runs meson when a meson.build changed) without
    # starting Python, which matters to scripts that call tools/run often.
    fu_quietly ninja -C "$FU_BUILD" "$@" ||
        fu_die "build failed (ninja -C $FU_BUILD $*)"
}

# Serialises concurrent set-ups (batch scripts may start many tools/run at
# once on a fresh tree) with flock(1) from util-linux, on every Debian
# system; the lock file lives in the build directory (meson accepts that).
fu_with_lock() {
    local lock=$FU_BUILD/.furuta-setup.lock
    if command -v flock >/dev/null 2>&1 && mkdir -p "$FU_BUILD" 2>/dev/null &&
        { : >>"$lock"; } 2>/dev/null; then
        (
            flock 9 || fu_die "cannot lock $lock"
            "$@"
        ) 9>>"$lock"
    else
        "$@"
    fi
}

# fu_require "package|probe"...: adds what a particular tool needs beyond
# the build (valgrind, clang) to FU_REQUIREMENTS; fu_setup installs it.
fu_require() {
    FU_REQUIREMENTS+=("$@")
}

fu_setup_unlocked() {
    fu_install_missing
    fu_build "$@"
}

fu_setup() {
    fu_with_lock fu_setup_unlocked "$@" || exit 1
}
