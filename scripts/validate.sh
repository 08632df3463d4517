#!/usr/bin/env bash
# scripts/validate.sh [--quick]: builds, runs every validation case (CTest label `validation`;
# --quick leaves out the `heavy` ones), writes validation.jsonl (one JSON object per result)
# and regenerates the results table in VALIDATION.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exclude=()
[ "${1:-}" = "--quick" ] && exclude=(-LE heavy)
"$root/scripts/build.sh"
export BPLBM_JSONL="$root/validation.jsonl"
: > "$BPLBM_JSONL"
status=0
(cd "$root/build" && ctest -L validation "${exclude[@]}" --output-on-failure) || status=$?
"$root/scripts/update_results_doc.sh" validation "$BPLBM_JSONL" "$root/VALIDATION.md"
echo "validate: $(grep -c '"pass":true' "$BPLBM_JSONL") passed, $(grep -c '"pass":false' "$BPLBM_JSONL") failed -> $BPLBM_JSONL"
exit $status
