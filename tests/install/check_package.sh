#!/usr/bin/env bash
# check_package.sh BUILD SCRATCH VERSION: cpack -G DEB on this build tree makes
# armtune_VERSION_amd64.deb whose Depends dpkg-shlibdeps computed from the programs (Qt,
# QCustomPlot, Clp, libc), with the programs, the desktop files, the man pages, the completion
# and the examples under /usr.
set -uo pipefail
build=$1 scratch=$2 version=$3
command -v dpkg-shlibdeps >/dev/null ||
    { echo "FAIL: dpkg-shlibdeps is not installed (scripts/bootstrap: dpkg-dev)"; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
if ! out=$(cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch" 2>&1); then
    echo "FAIL: cpack: $out"
    exit 1
fi
deb=$scratch/armtune_${version}_amd64.deb
[[ -s $deb ]] || { echo "FAIL: no $deb; cpack said: $out"; exit 1; }
fail=0
field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == armtune ]] || { echo "FAIL: Package $(field Package)"; fail=1; }
[[ $(field Version) == "$version" ]] || { echo "FAIL: Version $(field Version)"; fail=1; }
[[ $(field Architecture) == amd64 ]] || { echo "FAIL: Architecture $(field Architecture)"; fail=1; }
[[ $(field Section) == science ]] || { echo "FAIL: Section $(field Section)"; fail=1; }
[[ -n $(field Maintainer) && -n $(field Homepage) ]] || { echo "FAIL: no Maintainer/Homepage"; fail=1; }
depends=$(field Depends)
# The package names of Depends, one a line, without their versions.
names=$(tr ',' '\n' <<<"$depends" | awk '{print $1}')
for lib in libc6 libstdc++6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6 \
           libqcustomplot2.1-qt6 coinor-libclp1 libnlopt0; do
    grep -qxF "$lib" <<<"$names" || { echo "FAIL: Depends lacks $lib: $depends"; fail=1; }
done
# Computed, so versioned (dpkg-shlibdeps writes the least version each library needs).
grep -qE 'libqt6widgets6 \(>= 6' <<<"$depends" ||
    { echo "FAIL: Depends has no computed version of libqt6widgets6: $depends"; fail=1; }
files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/armtune ./usr/bin/armtune-cli ./usr/bin/armtune-plot \
         ./usr/share/man/man1/armtune-cli.1 ./usr/share/man/man1/armtune.1 \
         ./usr/share/icons/hicolor/scalable/apps/armtune.svg \
         ./usr/share/bash-completion/completions/armtune-cli \
         ./usr/share/armtune/examples/paper.json; do
    grep -qxF "$f" <<<"$files" || { echo "FAIL: the package lacks $f"; fail=1; }
done
grep -qE '^\./usr/share/applications/[^/]+\.desktop$' <<<"$files" ||
    { echo "FAIL: the package has no desktop entry"; fail=1; }
grep -qE '^\./usr/share/metainfo/[^/]+\.metainfo\.xml$' <<<"$files" ||
    { echo "FAIL: the package has no AppStream metadata"; fail=1; }
grep -qvE '^\./usr(/|$)' <<<"$files" &&
    { echo "FAIL: files outside /usr: $(grep -vE '^\./usr(/|$)' <<<"$files" | head -3)"; fail=1; }
# scripts/deliver, which puts the package in place: a copy byte for byte; a folder that cannot
# be made and a full disk (a file size limit, which fails the write as ENOSPC would) exit 2
# with a message, leave the package already there as it was, and leave no temporary file.
deliver=$(dirname "${BASH_SOURCE[0]}")/../../scripts/deliver
out=$scratch/out
name=$(basename "$deb")
"$deliver" "$deb" "$out" >/dev/null || { echo "FAIL: deliver to $out"; fail=1; }
cmp -s "$deb" "$out/$name" || { echo "FAIL: the delivered package differs"; fail=1; }
printf 'the package before\n' >"$out/$name"
: >"$scratch/a-file"
msg=$("$deliver" "$deb" "$scratch/a-file/out" 2>&1 >/dev/null)
status=$?
[[ $status -eq 2 && $msg == *"was not written to $scratch/a-file/out"* ]] ||
    { echo "FAIL: deliver into a file's path: exit $status, '$msg'"; fail=1; }
msg=$(bash -c 'trap "" XFSZ; ulimit -f 64; exec "$0" "$1" "$2"' "$deliver" "$deb" "$out" 2>&1 >/dev/null)
status=$?
[[ $status -eq 2 && $msg == *"unchanged"* ]] ||
    { echo "FAIL: deliver on a full disk: exit $status, '$msg'"; fail=1; }
[[ $(cat "$out/$name") == "the package before" ]] ||
    { echo "FAIL: the package already there was changed by a failed delivery"; fail=1; }
leftover=$(find "$out" -name '.*' -type f)
[[ -z $leftover ]] || { echo "FAIL: a failed delivery left $leftover"; fail=1; }
[[ $fail -eq 0 ]] && echo "ok: $(basename "$deb"), Depends: $depends"
exit $fail
