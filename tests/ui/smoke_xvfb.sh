#!/usr/bin/env bash
# Smoke test: armtune in a real X11 window under Xvfb. Waits for the app to report its first
# frame, grabs the screen with ImageMagick's import and fails if the picture is blank.
# Usage: smoke_xvfb.sh ARMTUNE_BINARY OUTPUT.png
set -euo pipefail
app=$1
out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export app out work
unset QT_QPA_PLATFORM # a real window, not offscreen
export XDG_CONFIG_HOME="$work/config" # leave the user's settings alone
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
    mkfifo "$work/ready"
    "$app" --first-frame >"$work/ready" 2>"$work/stderr" &
    pid=$!
    if ! read -r -t 60 line <"$work/ready"; then
        echo "armtune did not draw a first frame"; cat "$work/stderr"; kill $pid; exit 1
    fi
    echo "armtune: $line"
    import -window root "$out"
    kill $pid
    wait $pid 2>/dev/null || true
'
colours=$(convert "$out" -format %k info:)
size=$(identify -format "%wx%h" "$out")
echo "screenshot $out: $size, $colours colours"
if [[ $colours -lt 200 ]]; then
    echo "the screenshot is blank or nearly so"
    exit 1
fi
