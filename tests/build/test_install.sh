#!/usr/bin/env bash
# `meson install` puts the files where `skipjet --help` and the man page say
# they are: installed into a scratch DESTDIR, every folder the help names
# holds what it says (every share/doc/*.md, every example script), and every
# PREFIX/... path of the man page's FILES and EXAMPLES exists.
# usage: test_install.sh MESON BUILDROOT SRCROOT SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
meson=$1 build=$2 root=$3 exe=$4
dest="$dir/dest"
if ! "$meson" install -C "$build" --no-rebuild --quiet --destdir "$dest" >"$dir/log" 2>&1; then
    ok 1 "meson install --destdir"
    diag "$(tail -20 "$dir/log")"
    tap_done
fi
ok 0 "meson install --destdir"
prefix=$(python3 -c 'import json, sys
print(next(o["value"] for o in json.load(sys.stdin) if o["name"] == "prefix"))' \
    < "$build/meson-info/intro-buildoptions.json")
help=$("$exe" --help)
docdir=$(printf '%s\n' "$help" | sed -n 's/^Documentation: man skipjet, and in \(.*\):$/\1/p')
exdir=$(printf '%s\n' "$help" | sed -n 's/^Example scripts: \(.*\)$/\1/p')
check "--help names the documents' folder under the prefix ($docdir)" '[ "${docdir#"$prefix"/}" != "$docdir" ]'
for f in "$root"/share/doc/*.md; do
    name=$(basename "$f")
    check "$name installed where --help says, and named there" \
        'cmp -s "$f" "$dest$docdir/$name" && printf "%s\n" "$help" | grep -qF "$name"'
done
for f in "$root"/scripts/examples/*.lua; do
    check "examples/$(basename "$f") installed where --help says" 'cmp -s "$f" "$dest$exdir/$(basename "$f")"'
done
# the man page's PREFIX/... paths (globs allowed), as installed
paths=$(grep -o 'PREFIX/[A-Za-z0-9_./*-]*' "$root/share/man/man1/skipjet.1" | sed 's/[.]$//' | sort -u)
for p in $paths; do
    real="$dest$prefix/${p#PREFIX/}"
    # shellcheck disable=SC2086 # the path may be a glob
    check "the man page's $p is installed" 'compgen -G "$real" >/dev/null'
done
check "the man page is installed" '[ -n "$(find "$dest" -name skipjet.1 -path "*/man1/*")" ]'
tap_done
