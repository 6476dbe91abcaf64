#!/usr/bin/env bash
# check_install.sh BUILD ROOT SOURCE: `cmake --install BUILD --prefix ROOT` puts every file where
# the desktop, man, bash-completion and the programs look for it, and the installed programs
# work from there: armtune-cli runs a design from the installed examples and finds
# armtune-plot beside it for plot.
set -uo pipefail
build=$1 root=$2 source=$3
rm -rf "$root"
if ! out=$(cmake --install "$build" --prefix "$root" 2>&1); then
    echo "FAIL: cmake --install: $out"
    exit 1
fi
fail=0
app_id=$(sed -n 's/^ARMTUNE_APP_ID:STRING=//p' "$build/CMakeCache.txt")
for f in bin/armtune bin/armtune-cli bin/armtune-plot \
         "share/applications/$app_id.desktop" \
         share/icons/hicolor/scalable/apps/armtune.svg \
         "share/metainfo/$app_id.metainfo.xml" \
         share/man/man1/armtune.1 share/man/man1/armtune-cli.1 \
         share/bash-completion/completions/armtune-cli; do
    [[ -s $root/$f ]] || { echo "FAIL: $f is not installed"; fail=1; }
done
for f in bin/armtune bin/armtune-cli bin/armtune-plot; do
    [[ -x $root/$f ]] || { echo "FAIL: $f is not executable"; fail=1; }
done
cmp -s "$source/resources/icons/armtune.svg" "$root/share/icons/hicolor/scalable/apps/armtune.svg" ||
    { echo "FAIL: the installed icon is not resources/icons/armtune.svg"; fail=1; }
grep -q '^Icon=armtune$' "$root/share/applications/$app_id.desktop" ||
    { echo "FAIL: the desktop entry does not name the icon armtune"; fail=1; }

# Every example design, and nothing else, in share/armtune/examples.
expected=$(cd "$source/resources/examples" && ls *.json | sort)
installed=$(cd "$root/share/armtune/examples" 2>/dev/null && ls | sort)
if [[ -z $expected || $expected != "$installed" ]]; then
    echo "FAIL: share/armtune/examples holds '$installed', expected '$expected'"
    fail=1
fi

# The installed programs, from the installed tree only.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=$("$root/bin/armtune-cli" design --design "$root/share/armtune/examples/paper.json" \
      --format json 2>&1)
[[ $? -eq 0 && $out == *'"lqr"'* ]] ||
    { echo "FAIL: installed armtune-cli design --design examples/paper.json: ${out:0:300}"; fail=1; }
out=$(cd "$work" && "$root/bin/armtune-cli" plot --output p.png --width 300 --height 200 2>&1)
if [[ $? -ne 0 || $(head -c 8 "$work/p.png" 2>/dev/null | od -An -tx1 | tr -d ' \n') != \
      89504e470d0a1a0a ]]; then
    echo "FAIL: installed armtune-cli plot (through bin/armtune-plot): $out"
    fail=1
fi
[[ $fail -eq 0 ]] && echo "ok: installed under $root; design and plot run from its bin/"
exit $fail
