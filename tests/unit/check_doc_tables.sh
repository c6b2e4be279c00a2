#!/usr/bin/env bash
# tools/doc-tables against the docs and against a copy with one table cell edited: the docs
# pass as written; the edited copy fails with the difference and the command that fixes it;
# --write restores the copy byte for byte; an unpaired marker fails, naming its line.
# Usage: check_doc_tables.sh DOC_TABLES ACS_DICTIONARY DOC...
set -euo pipefail
doc_tables=$1 tool=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$doc_tables" --dictionary-tool "$tool" "$@" || fail "the docs' tables differ from the declaration"

for doc in "$@"; do
  copy=$work/$(basename "$doc")
  cp "$doc" "$copy"
  # The first generated table's first data row (after the header and the |---| line).
  row=$(awk '/^<!-- begin: acs-dictionary/ {n = 1; next} n && ++n == 4 {print NR; exit}' "$copy")
  [ -n "$row" ] || fail "$doc has no generated table"
  sed -i "${row}s/|[^|]*|\$/| edited by hand |/" "$copy"
  cmp -s "$doc" "$copy" && fail "the edit did not change $doc's copy"
  if "$doc_tables" --dictionary-tool "$tool" "$copy" >"$work/out" 2>&1; then
    fail "an edited table in $doc passed"
  fi
  grep -q '^+.*|$' "$work/out" || fail "no difference printed for $doc: $(cat "$work/out")"
  grep -q '^-.*| edited by hand |$' "$work/out" || fail "the edited row not shown for $doc"
  grep -q "tools/doc-tables --write" "$work/out" || fail "no fixing command printed for $doc"
  "$doc_tables" --write --dictionary-tool "$tool" "$copy" >/dev/null || fail "--write failed"
  cmp -s "$doc" "$copy" || fail "--write did not restore $doc's table"

  # The last end marker removed: refused with the line of its begin marker.
  begin=$(grep -n '^<!-- begin: acs-dictionary' "$doc" | tail -1 | cut -d: -f1)
  end=$(grep -n '^<!-- end: acs-dictionary' "$doc" | tail -1 | cut -d: -f1)
  sed "${end}d" "$doc" >"$copy"
  if "$doc_tables" --dictionary-tool "$tool" "$copy" >"$work/out" 2>&1; then
    fail "a table without its end marker passed in $doc"
  fi
  grep -q "line $begin: the table '.*' has no end marker" "$work/out" \
    || fail "the unpaired marker not named: $(cat "$work/out")"
done

# A table the tool does not know: its refusal, not a silent empty table.
printf '<!-- begin: acs-dictionary --markdown nosuch -->\n<!-- end: acs-dictionary --markdown nosuch -->\n' >"$work/bad.md"
if "$doc_tables" --dictionary-tool "$tool" "$work/bad.md" >"$work/out" 2>&1; then
  fail "an unknown table passed"
fi
grep -q "nosuch not in" "$work/out" || fail "the unknown table not named: $(cat "$work/out")"
echo "doc tables: checked"
