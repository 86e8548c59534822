#!/usr/bin/env bash
# share/doc/tui.md lists exactly the keys of the TUI's key table (the help
# screen is drawn from the same table). TAP.
# Usage: keys_doc_test.sh KEYS_DOC_EXE TUI_MD
set -u
exe=${1:?usage: keys_doc_test.sh KEYS_DOC_EXE TUI_MD} md=${2:?}
echo "1..1"
want=$(mktemp) have=$(mktemp)
trap 'rm -f "$want" "$have"' EXIT
"$exe" >"$want"
sed -n '/<!-- keys:begin -->/,/<!-- keys:end -->/p' "$md" | sed '1d;$d' >"$have"
if diff -u "$want" "$have" >/dev/null; then
    echo "ok 1 - share/doc/tui.md lists every key of the key table"
else
    echo "not ok 1 - share/doc/tui.md differs from the key table (regenerate with tests/tui/keys_doc)"
    diff -u "$want" "$have" | sed 's/^/# /'
    exit 1
fi
