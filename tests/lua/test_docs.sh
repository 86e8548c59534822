#!/usr/bin/env bash
# The Lua examples of the documentation run: every ```lua block of each
# document, in order, as one mission script in a scratch folder. A line
# `print(...)  --> TEXT` must print TEXT, as Lua 5.4 prints it (12176.0 for
# a float), the spaces between values standing for print's tabs.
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
        cat <<'__SJ_LUA__'
local function sj_doc_expect(line, want, ...)
  local got = {}
  for i = 1, select("#", ...) do got[i] = tostring((select(i, ...))) end
  local text = table.concat(got, "\t")
  print(text)
  local function norm(s) return (s:gsub("%s+", " "):gsub("^ ", ""):gsub(" $", "")) end
  if norm(text) ~= norm(want) then
    error(("line %d prints %q; the document says %q"):format(line, text, want), 0)
  end
end
__SJ_LUA__
        awk '/^```lua$/ { on = 1; next } /^```/ { on = 0; next }
             on && /^print\(.*\) *--> / {
                 i = index($0, "-->"); code = substr($0, 1, i - 1); want = substr($0, i + 4)
                 sub(/ +$/, "", code)
                 printf "sj_doc_expect(%d, [==[%s]==], %s)\n", NR, want, substr(code, 7, length(code) - 7)
                 next }
             on' "$root/$doc"
    } > "$script"
    checked=$(grep -c '^sj_doc_expect(' "$script")
    if (cd "$dir" && "$exe" run "$script" >"$dir/out" 2>"$dir/err"); then
        ok 0 "the Lua examples of $doc run ($(grep -c '' "$script") lines, $checked printed values as documented)"
    else
        ok 1 "the Lua examples of $doc run"
        diag "$(cat "$dir/err")"
    fi
done
# share/doc/batch.md: its blocks in order as one shell script in a scratch
# folder, with skipjet on PATH: ```lua file=NAME blocks written to NAME,
# ```sh blocks run, plain ```lua blocks run as mission scripts
bdir="$dir/batch"
mkdir -p "$bdir/bin"
ln -s "$exe" "$bdir/bin/skipjet"
awk '
/^```lua file=/ { sub(/^```lua file=/, ""); print "cat > " $0 " <<'"'"'__SJ_DOC__'"'"'"; mode = "file"; next }
/^```lua$/ { k++; print "cat > doc" k ".lua <<'"'"'__SJ_DOC__'"'"'"; mode = "lua"; next }
/^```sh$/ { mode = "sh"; next }
/^```/ { if (mode == "file") print "__SJ_DOC__"; if (mode == "lua") print "__SJ_DOC__\nskipjet run doc" k ".lua"; mode = ""; next }
mode != "" { print }
' "$root/share/doc/batch.md" > "$bdir/doc.sh"
if (cd "$bdir" && PATH="$bdir/bin:$PATH" SKIPJET_PROGRESS=0 bash -e doc.sh >"$dir/out" 2>"$dir/err"); then
    ok 0 "the examples of share/doc/batch.md run ($(grep -c '' "$bdir/doc.sh") lines)"
else
    ok 1 "the examples of share/doc/batch.md run"
    diag "$(tail -20 "$dir/err")"
fi
tap_done
