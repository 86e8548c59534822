#!/usr/bin/env bash
# The Lua examples of the documentation run: every ```lua block of each
# document, in order, as one mission script in a scratch folder.
# usage: test_docs.sh SKIPJET SRCROOT
. "$(dirname "$0")/../lib/tap.sh"
exe=$1
root=$2
# a scenario file for the sj.load example
printf 'return { mode = "glide", vehicle = { K = 2.5, fuel = 0 } }\n' > "$dir/my-case.lua"
for doc in README.md share/doc/lua-api.md; do
    script="$dir/$(basename "$doc" .md).lua"
    {
        echo 'local sj = require "skipjet"'
        awk '/^```lua$/ { on = 1; next } /^```/ { on = 0; next } on' "$root/$doc"
    } > "$script"
    if (cd "$dir" && "$exe" run "$script" >"$dir/out" 2>"$dir/err"); then
        ok 0 "the Lua examples of $doc run ($(grep -c '' "$script") lines)"
    else
        ok 1 "the Lua examples of $doc run"
        diag "$(cat "$dir/err")"
    fi
done
tap_done
