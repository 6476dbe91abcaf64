#!/usr/bin/env bash
# check_quiet.sh VALIDATOR FILE: passes when VALIDATOR FILE exits 0 and prints nothing (no
# error, no warning, no hint), as desktop-file-validate does for a clean desktop entry.
set -uo pipefail
validator=$1 file=$2
[[ -x $validator ]] || { echo "FAIL: $validator is not installed (scripts/bootstrap installs it)"; exit 1; }
[[ -s $file ]] || { echo "FAIL: $file is missing or empty"; exit 1; }
output=$("$validator" "$file" 2>&1)
rc=$?
if [[ $rc -ne 0 || -n $output ]]; then
    echo "FAIL: $(basename "$validator") $file (exit $rc):"
    echo "$output"
    exit 1
fi
echo "ok: $(basename "$validator") $file: nothing to report"
