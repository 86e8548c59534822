# Shared by scripts/run, scripts/test and scripts/bench: install the Debian
# packages skipjet needs when any is missing, and configure + build a tree.
# shellcheck shell=bash

SJ_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# An entry "a|b|c" is satisfied by any one of them (gnuplot-x11 and
# gnuplot-qt conflict with gnuplot-nox but serve as well); the first is
# installed when none is. gnuplot-x11 comes first: it has the window
# terminals (and dumb, pbm, pngcairo, svg, pdfcairo, sixelgd like nox);
# xvfb, x11-apps (xwd) and x11-utils (xwininfo) run the window test.
SJ_PACKAGES=(meson ninja-build pkg-config gcc libc6-dev liblua5.4-dev lua5.4
             libncurses-dev "gnuplot-x11|gnuplot-nox|gnuplot-qt" libnlopt-dev libpagmo-dev g++
             tmux python3 xvfb x11-apps x11-utils xdotool dpkg-dev parallel
             libopenmpi-dev openmpi-bin)

# What scripts/bench needs besides (optional: a benchmark whose package is
# missing and cannot be installed is skipped): the Boost.Odeint peer's
# headers (libboost-dev, or the versioned package pagmo's headers bring)
# and SciPy for the side-by-side line of `scripts/bench core`.
SJ_BENCH_PACKAGES=("libboost-dev|libboost1.74-dev" python3-scipy python3-numpy)

sj_installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'
}

# sj_missing_packages [ENTRY...]: the entries (default: SJ_PACKAGES) none
# of whose alternatives is installed.
sj_missing_packages() {
    local entry p have missing=()
    local entries=("$@")
    [ $# -eq 0 ] && entries=("${SJ_PACKAGES[@]}")
    for entry in "${entries[@]}"; do
        have=0
        for p in ${entry//|/ }; do sj_installed "$p" && { have=1; break; }; done
        [ $have = 1 ] || missing+=("${entry%%|*}")
    done
    printf '%s\n' "${missing[@]}"
}

# sj_ensure_packages [ENTRY...]: installs the missing entries (default:
# SJ_PACKAGES); 1 when some are missing and cannot be installed.
sj_ensure_packages() {
    local missing
    mapfile -t missing < <(sj_missing_packages "$@" | sed '/^$/d')
    [ ${#missing[@]} -eq 0 ] && return 0
    local cmd="apt-get install -y --no-install-recommends ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
            echo "skipjet: installing ${missing[*]} (sudo)" >&2
            sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive $cmd >&2 || return 1
            return 0
        fi
        echo "skipjet: missing Debian packages: ${missing[*]}" >&2
        echo "skipjet: install them as root with:" >&2
        echo "    apt-get update && $cmd" >&2
        return 1
    fi
    echo "skipjet: installing ${missing[*]}" >&2
    apt-get update -qq >&2 && DEBIAN_FRONTEND=noninteractive $cmd >&2
}

# sj_build DIR [meson setup options...]: configure DIR once, then compile.
sj_build() {
    local dir=$1; shift
    if [ ! -f "$SJ_ROOT/$dir/build.ninja" ]; then
        meson setup "$SJ_ROOT/$dir" "$SJ_ROOT" "$@" >&2 || return 1
    fi
    ninja -C "$SJ_ROOT/$dir" >&2 || return 1
}
