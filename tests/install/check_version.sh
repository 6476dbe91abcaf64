#!/usr/bin/env bash
# check_version.sh ARMTUNE_CLI ARMTUNE VERSION: both programs print their name and VERSION (from
# CMake's project()) for --version, and exit 0, with no display to connect to.
set -uo pipefail
cli=$1 gui=$2 version=$3
fail=0
[[ -z ${DISPLAY:-}${WAYLAND_DISPLAY:-}${QT_QPA_PLATFORM:-} ]] ||
    { echo "FAIL: the test must run without a display (ctest unsets them)"; exit 1; }
for case in "armtune-cli:$cli" "armtune:$gui"; do
    name=${case%%:*} program=${case#*:}
    output=$("$program" --version 2>&1)
    rc=$?
    if [[ $rc -ne 0 || $output != "$name $version" ]]; then
        echo "FAIL: $name --version printed '$output' (exit $rc), expected '$name $version'"
        fail=1
    else
        echo "ok: $output"
    fi
done
output=$("$gui" --help 2>&1)
if [[ $? -ne 0 || $output != *"--version"* ]]; then
    echo "FAIL: armtune --help without a display: $output"
    fail=1
fi
exit $fail
