#!/usr/bin/env bash
# check_appstream.sh APPSTREAMCLI METAINFO VERSION: the AppStream metadata passes
# `appstreamcli validate --no-net --pedantic` with nothing but its success line (pedantic hints
# included), has a screenshot with an https image, and its release is VERSION.
set -uo pipefail
appstreamcli=$1 file=$2 version=$3
[[ -x $appstreamcli ]] || { echo "FAIL: $appstreamcli is not installed (scripts/bootstrap installs it)"; exit 1; }
fail=0
output=$("$appstreamcli" validate --no-net --pedantic "$file" 2>&1)
rc=$?
rest=$(grep -v 'Validation was successful' <<<"$output")
if [[ $rc -ne 0 || -n $rest ]]; then
    echo "FAIL: appstreamcli validate --no-net --pedantic $file (exit $rc):"
    echo "$output"
    fail=1
fi
grep -qE '<image[^>]*>https://[^<]+\.png</image>' "$file" ||
    { echo "FAIL: no screenshot with an https PNG in $file"; fail=1; }
grep -q "<release version=\"$version\"" "$file" ||
    { echo "FAIL: no release $version in $file"; fail=1; }
[[ $fail -eq 0 ]] && echo "ok: $file validates, with its screenshot and release $version"
exit $fail
