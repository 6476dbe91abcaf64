#!/usr/bin/env bash
# check_completion.sh ARMTUNE_CLI COMPLETION SCRATCH: the bash completion of armtune-cli, run
# as bash runs it (COMP_WORDS, COMP_CWORD, then the completion function; COMPREPLY is the
# answer), completes the commands, each command's flags (the design options too) and the
# values of the enumerated flags.
set -uo pipefail
cli=$(realpath "$1") completion=$2 scratch=$3
# shellcheck source=/dev/null
source "$completion"
function=$(complete -p armtune-cli 2>/dev/null | sed -n 's/.*-F \([^ ]*\) armtune-cli$/\1/p')
[[ -n $function ]] || { echo "FAIL: $completion registers no function for armtune-cli"; exit 1; }
fail=0

# reply LINE: the completions of LINE (words after the program; a trailing space starts a new,
# empty word), one a line, sorted.
reply() {
    local line=$1
    read -ra COMP_WORDS <<<"$line"
    COMP_WORDS=("$cli" "${COMP_WORDS[@]}")
    [[ $line == *" " || -z $line ]] && COMP_WORDS+=("")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    "$function" armtune-cli "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
    printf '%s\n' "${COMPREPLY[@]}" | sort
}

# expect_has LINE WORD...: the completions of LINE include every WORD.
expect_has() {
    local line=$1 got word
    shift
    got=$(reply "$line")
    for word in "$@"; do
        grep -qxF -- "$word" <<<"$got" ||
            { echo "FAIL: 'armtune-cli $line<Tab>' lacks $word; got: $(echo $got)"; fail=1; }
    done
}

# expect_exactly LINE WORD...: the completions of LINE are exactly the WORDs.
expect_exactly() {
    local line=$1 got want
    shift
    got=$(reply "$line")
    want=$(printf '%s\n' "$@" | sed '/^$/d' | sort)
    [[ $got == "$want" ]] ||
        { echo "FAIL: 'armtune-cli $line<Tab>' gave '$(echo $got)', expected '$(echo $want)'"; fail=1; }
}

# The commands, as --help lists them.
expect_has "" design simulate margins robustness sweep mintime check tune explore plot help
expect_exactly "si" simulate
expect_exactly "--v" --version
expect_has "help " design plot
# Flags per command: the command's own and the design options of the field table.
expect_exactly "design --fo" --format
expect_has "design --ma" --mass --mass-spread
expect_has "design --" --preset --design --q1 --lqi --delay --output --save --prefix --help
expect_has "plot --" --figure --width --height --scale --output
expect_exactly "sweep --str" --strict
expect_has "design --lqi --" --mass --format
# The values of enumerated flags.
expect_exactly "design --format " markdown json csv latex header octave python
expect_exactly "simulate --format " csv json markdown latex
expect_exactly "simulate --plant " linear nonlinear
expect_exactly "simulate --controller " none deadbeat lqr lqr-finite deadbeat-delay lqr-delay \
    lqi min-time scheduled
expect_exactly "simulate --controller lqr-" lqr-finite lqr-delay
# check --controller NAME is "any of simulate's": the values other commands list.
expect_has "check --controller " lqr deadbeat min-time scheduled none
expect_exactly "tune --controller " lqr lqi deadbeat
expect_exactly "tune --objective " cost settling peak-torque
expect_exactly "plot --figure " responses paper
expect_exactly "codegen --controller " deadbeat lqr lqr-finite lqi deadbeat-delay lqr-delay
expect_exactly "codegen --precision " float double
expect_exactly "codegen --format " markdown json
expect_exactly "plot --plant " linear nonlinear both
expect_exactly "design --preset " paper paper-theta0-zero
# A number or a word: the word (--umax NM|off, --theta0 RAD|setpoint).
expect_exactly "design --umax " off
expect_exactly "design --theta0 " setpoint
# A numeric value has nothing to complete; a file value completes file names.
expect_exactly "design --mass "
mkdir -p "$scratch" && touch "$scratch/arm-design.json"
(cd "$scratch" && expect_has "design --design arm-" arm-design.json) || fail=1
(cd "$scratch" && expect_has "plot --output arm-" arm-design.json) || fail=1

# Every enumerated flag of every command's help completes to its values.
for command in $(reply "" | grep -v '^help$'); do
    help=$("$cli" "$command" --help)
    while read -r flag values; do
        [[ -n $flag ]] || continue
        expect_has "$command $flag " ${values//|/ }
    done < <(grep -oE -- '^  --[a-z0-9-]+ [a-z0-9-]+(\|[a-z0-9-]+)+' <<<"$help")
done

[[ $fail -eq 0 ]] && echo "ok: commands, flags and values complete"
exit $fail
