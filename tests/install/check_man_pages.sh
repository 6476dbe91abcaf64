#!/usr/bin/env bash
# check_man_pages.sh ARMTUNE_CLI ARMTUNE CLI_PAGE GUI_PAGE VERSION: both pages name VERSION, have
# no placeholder left, render with
# `man --warnings -l` and nothing on standard error, and every flag (--something) that
# `armtune-cli --help`, every `armtune-cli COMMAND --help` (the commands of --help) and
# `armtune --help` print is in its page; a missing one is named with the help it came from.
set -uo pipefail
cli=$1 gui=$2 cli_page=$3 gui_page=$4 version=$5
command -v man >/dev/null || { echo "FAIL: man is not installed (scripts/bootstrap: man-db)"; exit 1; }
fail=0

# The page as a reader sees it, in ASCII (a \- renders as -), one long line per paragraph.
render() { LC_ALL=C MANWIDTH=250 man -l "$1" 2>/dev/null | col -b; }

for page in "$cli_page" "$gui_page"; do
    grep -qE "^\.TH .*\"ArmTune $version\"" "$page" ||
        { echo "FAIL: $page's .TH does not name ArmTune $version"; fail=1; }
    grep -nE '@[A-Z_]+@' "$page" && { echo "FAIL: $page has a placeholder left"; fail=1; }
done

# On a terminal of 80 columns and on a narrow one of 60.
for page in "$cli_page" "$gui_page"; do
    for width in 80 60; do
        warnings=$(MANWIDTH=$width LC_ALL=C.UTF-8 man --warnings -l "$page" 2>&1 >/dev/null)
        if [[ $? -ne 0 || -n $warnings ]]; then
            echo "FAIL: MANWIDTH=$width man --warnings -l $page:"
            echo "$warnings"
            fail=1
        fi
    done
done

# check_flags PAGE_TEXT PAGE_NAME SOURCE HELP: every --flag of HELP is a word of the page.
check_flags() {
    local text=$1 name=$2 source=$3 help=$4 flag count=0
    for flag in $(grep -oE -- '--[a-z0-9][a-z0-9-]*' <<<"$help" | sort -u); do
        count=$((count + 1))
        if ! grep -qE -- "(^|[^a-z0-9-])$flag([^a-z0-9-]|$)" <<<"$text"; then
            echo "FAIL: $name lacks $flag (from $source)"
            fail=1
        fi
    done
    [[ $count -gt 0 ]] || { echo "FAIL: no flag in $source"; fail=1; }
}

cli_text=$(render "$cli_page")
[[ $cli_text == *"DESIGN OPTIONS"* ]] || { echo "FAIL: $cli_page does not render"; fail=1; }
help=$("$cli" --help)
check_flags "$cli_text" armtune-cli.1 "armtune-cli --help" "$help"
commands=$(sed -n '/^Commands:/,/^$/s/^  \([a-z][a-z0-9-]*\) .*/\1/p' <<<"$help")
[[ $(wc -w <<<"$commands") -ge 5 ]] || { echo "FAIL: commands of --help: '$commands'"; fail=1; }
for command in $commands; do
    check_flags "$cli_text" armtune-cli.1 "armtune-cli $command --help" "$("$cli" "$command" --help)"
    grep -qE "^ +$command\$" <<<"$cli_text" ||
        { echo "FAIL: armtune-cli.1 has no section for the command $command"; fail=1; }
done

gui_text=$(render "$gui_page")
check_flags "$gui_text" armtune.1 "armtune --help" "$("$gui" --help)"

[[ $fail -eq 0 ]] && echo "ok: both pages render cleanly and hold every flag of" \
    "armtune-cli --help, of $(wc -w <<<"$commands") commands' --help and of armtune --help"
exit $fail
