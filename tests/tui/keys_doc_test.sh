#!/usr/bin/env bash
# share/doc/tui.md lists exactly the keys of the TUI's key table (the help
# screen is drawn from the same table). TAP.
# Usage: keys_doc_test.sh KEYS_DOC_EXE TUI_MD
. "$(dirname "$0")/../lib/tap.sh"
exe=${1:?usage: keys_doc_test.sh KEYS_DOC_EXE TUI_MD} md=${2:?}
"$exe" >"$dir/want"
sed -n '/<!-- keys:begin -->/,/<!-- keys:end -->/p' "$md" | sed '1d;$d' >"$dir/have"
if diff -u "$dir/want" "$dir/have" >/dev/null; then
    ok 0 "share/doc/tui.md lists every key of the key table"
else
    ok 1 "share/doc/tui.md differs from the key table (regenerate with tests/tui/keys_doc)"
    diag "$(diff -u "$dir/want" "$dir/have")"
fi
tap_done
