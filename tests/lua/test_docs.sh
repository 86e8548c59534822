#!/usr/bin/env bash
# The Lua examples of the documentation run: every ```lua block of each
# document, in order, as one mission script in a scratch folder.
# usage: test_docs.sh SKIPJET SRCROOT
set -u
exe=$1
root=$2
n=0
fail=0
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# a scenario file for the sj.load example
printf 'return { mode = "glide", vehicle = { K = 2.5, fuel = 0 } }\n' > "$dir/my-case.lua"
for doc in README.md share/doc/lua-api.md; do
    script="$dir/$(basename "$doc" .md).lua"
    {
        echo 'local sj = require "skipjet"'
        awk '/^```lua$/ { on = 1; next } /^```/ { on = 0; next } on' "$root/$doc"
    } > "$script"
    n=$((n + 1))
    if (cd "$dir" && "$exe" run "$script" >"$dir/out" 2>"$dir/err"); then
        echo "ok $n - the Lua examples of $doc run ($(grep -c '' "$script") lines)"
    else
        echo "not ok $n - the Lua examples of $doc run"
        sed 's/^/# /' "$dir/err"
        fail=1
    fi
done
echo "1..$n"
exit $fail
