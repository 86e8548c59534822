# A Lua 5.4 for the sanitizer build: Debian's own sources of the lua5.4
# package, compiled once with LUA_USE_APICHECK (every misuse of the Lua C
# API - stack overflow, a bad index, a wrong type - aborts at the call) and
# AddressSanitizer, into the ignored folder .cache/lua-apicheck. Only the
# build that passes its pkg-config folder to meson links it.
# shellcheck shell=bash

SJ_LUA_CHECKED=$SJ_ROOT/.cache/lua-apicheck

# Adds a deb-src twin of each Debian archive entry (deb822 .sources files
# and one-line sources.list) when apt knows no source package of lua5.4.
sj_enable_deb_src() {
    apt-cache showsrc lua5.4 2>/dev/null | grep -q '^Package: lua5.4' && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "skipjet: apt has no deb-src entry; as root, add one for the Debian archive" >&2
        return 1
    fi
    local out=/etc/apt/sources.list.d/skipjet-deb-src.sources f
    : > "$out.new"
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && [ "$f" != "$out" ] || continue
        # each stanza naming a Debian archive, with its Types set to deb-src
        awk 'BEGIN { RS = ""; ORS = "\n\n" }
             /(^|\n)Types:[^\n]*deb/ && /(^|\n)URIs:[^\n]*debian/ {
                 sub(/(^|\n)Types:[^\n]*/, "\nTypes: deb-src"); sub(/^\n/, ""); print }' \
            "$f" >> "$out.new"
    done
    if [ -f /etc/apt/sources.list ] && grep -q '^deb .*debian' /etc/apt/sources.list; then
        sed -n 's/^deb \(.*debian.*\)$/deb-src \1/p' /etc/apt/sources.list \
            > /etc/apt/sources.list.d/skipjet-deb-src.list
    fi
    if [ ! -s "$out.new" ] && [ ! -s /etc/apt/sources.list.d/skipjet-deb-src.list ]; then
        rm -f "$out.new"
        echo "skipjet: no Debian archive entry found in /etc/apt to add deb-src to" >&2
        return 1
    fi
    if [ -s "$out.new" ]; then mv "$out.new" "$out"; else rm -f "$out.new"; fi
    echo "skipjet: enabled Debian source packages ($out)" >&2
    apt-get update -qq >&2
}

# sj_lua_apicheck: builds the checked Lua once; prints its pkg-config folder.
sj_lua_apicheck() {
    local c=$SJ_LUA_CHECKED
    local flags="-std=gnu99 -O2 -g -fno-omit-frame-pointer -fsanitize=address -fPIC"
    flags+=" -DLUA_USE_APICHECK -DLUA_USE_LINUX -DLUA_COMPAT_5_3"
    if [ -f "$c/pkgconfig/lua5.4.pc" ] && [ -f "$c/lib/liblua5.4.a" ] &&
        [ "$(cat "$c/flags" 2>/dev/null)" = "$flags; from its folder" ]; then
        echo "$c/pkgconfig"
        return 0
    fi
    local dir
    dir=$(find "$c/src" -mindepth 1 -maxdepth 1 -type d -name 'lua5.4-*' 2>/dev/null | head -1)
    if [ -z "$dir" ]; then
        sj_enable_deb_src || return 1
        rm -rf "$c"
        mkdir -p "$c/src" || return 1
        (cd "$c/src" && apt-get source -qq lua5.4 >&2) || {
            echo "skipjet: apt-get source lua5.4 failed" >&2
            return 1
        }
        dir=$(find "$c/src" -mindepth 1 -maxdepth 1 -type d -name 'lua5.4-*' | head -1)
    fi
    rm -rf "$c/lib" "$c/include" "$c/pkgconfig"
    mkdir -p "$c/lib" "$c/include" "$c/pkgconfig" || return 1
    [ -n "$dir" ] && [ -f "$dir/src/lapi.c" ] || {
        echo "skipjet: no Lua sources under $c/src" >&2
        return 1
    }
    local version obj=() s
    version=$(sed -n 's/^#define LUA_VERSION_\(MAJOR\|MINOR\|RELEASE\)[^"]*"\([0-9]*\)".*/\2/p' \
        "$dir/src/lua.h" | paste -sd.)
    echo "skipjet: building Lua $version with LUA_USE_APICHECK and AddressSanitizer" >&2
    for s in "$dir"/src/*.c; do
        case $(basename "$s") in lua.c | luac.c) continue ;; esac
        # compiled from its folder, so that assert messages and the
        # sanitizer's records name Lua's files, not this machine's folders
        # shellcheck disable=SC2086
        (cd "$dir/src" && gcc $flags -c "$(basename "$s")" -o "$c/lib/$(basename "$s" .c).o") || return 1
        obj+=("$c/lib/$(basename "$s" .c).o")
    done
    ar rcs "$c/lib/liblua5.4.a" "${obj[@]}" && rm -f "${obj[@]}" || return 1
    cp "$dir"/src/{lua.h,luaconf.h,lualib.h,lauxlib.h} "$c/include/" || return 1
    cat > "$c/pkgconfig/lua5.4.pc" <<EOF
prefix=$c
Name: Lua
Description: Lua $version with LUA_USE_APICHECK and AddressSanitizer (skipjet's checked build)
Version: $version
Cflags: -I\${prefix}/include
Libs: -L\${prefix}/lib -llua5.4 -lm -ldl
EOF
    echo "$flags; from its folder" > "$c/flags"
    echo "$c/pkgconfig"
}
