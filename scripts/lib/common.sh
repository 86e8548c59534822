# Shared by scripts/run, scripts/test and scripts/bench: install the Debian
# packages skipjet needs when any is missing, and configure + build a tree.
# shellcheck shell=bash

SJ_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SJ_PACKAGES=(meson ninja-build pkg-config gcc libc6-dev liblua5.4-dev lua5.4
             libncurses-dev gnuplot-nox libnlopt-dev libpagmo-dev g++ tmux python3)

sj_missing_packages() {
    local p missing=()
    for p in "${SJ_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
            || missing+=("$p")
    done
    printf '%s\n' "${missing[@]}"
}

sj_ensure_packages() {
    local missing
    mapfile -t missing < <(sj_missing_packages | sed '/^$/d')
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
