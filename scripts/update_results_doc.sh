#!/usr/bin/env bash
# update_results_doc.sh MODE RESULTS.jsonl DOC.md
# Replaces the generated table between the markers in DOC.md by the table of RESULTS.jsonl.
set -euo pipefail
mode=$1 results=$2 doc=$3
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
begin="<!-- generated table: begin (scripts/$( [ "$mode" = validation ] && echo validate || echo bench ).sh) -->"
end="<!-- generated table: end -->"
grep -qF "$begin" "$doc" || { echo "update_results_doc: no marker '$begin' in $doc" >&2; exit 1; }
table=$(mktemp)
{
  echo "$begin"
  echo
  echo "Generated $(date -u +%Y-%m-%d) on $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))."
  echo
  awk -v mode="$mode" -f "$root/scripts/jsonl_table.awk" "$results"
  echo
  echo "$end"
} > "$table"
tmp=$(mktemp)
awk -v begin="$begin" -v end="$end" -v table="$table" '
  $0 == begin { while ((getline line < table) > 0) print line; skip = 1; next }
  $0 == end { skip = 0; next }
  !skip { print }' "$doc" > "$tmp"
mv "$tmp" "$doc"
rm -f "$table"
echo "update_results_doc: $(grep -c '^{' "$results") results from $results into $doc"
