#!/bin/sh
# The bad-input catalogue: runs furuta-sim on every case of DIR/expect.txt
# (the format is described at its top) and checks that it fails the way the
# case says: the expected exit status (and no signal or core dump), nothing
# on stdout, and the expected fragment on stderr. Also checks that every
# *.ini in DIR is used by a case, so that no case is silently skipped, and
# that the valid*.ini bases of the --set cases are accepted.
#
# Usage: run.sh FURUTA_SIM DIR
set -u
set -f   # ARGS are split at blanks, never globbed

if [ $# -ne 2 ]; then
    echo "usage: $0 FURUTA_SIM DIR" >&2
    exit 2
fi
bin=$1
dir=$2
list=$dir/expect.txt
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fu-bad.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

failures=0
cases=0

fail() {
    echo "FAIL $1: $2" >&2
    failures=$((failures + 1))
}

# run_case NAME EXIT FRAGMENT ARGS
run_case() {
    name=$1 want=$2 fragment=$3 args=$4
    case $name in
    '<'*)
        file=${name#<}
        # shellcheck disable=SC2086
        "$bin" $args - <"$dir/$file" >"$tmp/out" 2>"$tmp/err"
        status=$? ;;
    *)
        file=$name
        # shellcheck disable=SC2086
        "$bin" $args "$dir/$file" <"$tmp/empty" >"$tmp/out" 2>"$tmp/err"
        status=$? ;;
    esac
    label="$name${args:+ ($args)}"
    if [ "$status" -ge 128 ]; then
        fail "$label" "killed by a signal (status $status)"
    elif [ "$status" -ne "$want" ]; then
        fail "$label" "exit status $status, want $want"
    fi
    if [ -s "$tmp/out" ]; then
        fail "$label" "wrote to stdout: $(head -c 200 "$tmp/out")"
    fi
    if ! grep -F -e "$fragment" "$tmp/err" >/dev/null; then
        fail "$label" "stderr lacks '$fragment'; it was: $(head -c 400 "$tmp/err")"
    fi
    if grep "$(printf '\r')" "$tmp/err" >/dev/null; then
        fail "$label" "stderr holds a carriage return"
    fi
}

if [ ! -x "$bin" ] || [ ! -r "$list" ]; then
    echo "$0: cannot run $bin or read $list" >&2
    exit 2
fi
: >"$tmp/empty"

while IFS='|' read -r name want fragment args; do
    case $name in
    ''|'#'*) continue ;;
    esac
    if [ -z "$want" ] || [ -z "$fragment" ]; then
        fail "$name" "malformed line in expect.txt"
        continue
    fi
    cases=$((cases + 1))
    run_case "$name" "$want" "$fragment" "$args"
    echo "${name#<}" >>"$tmp/used"
done <"$list"

set +f
for path in "$dir"/*.ini; do
    [ -f "$path" ] || continue
    file=${path##*/}
    if ! grep -Fx -e "$file" "$tmp/used" >/dev/null 2>&1; then
        fail "$file" "not used by any case in expect.txt"
    fi
    case $file in
    valid*.ini)
        if ! "$bin" describe "$path" >/dev/null 2>"$tmp/err"; then
            fail "$file" "the base of --set cases is rejected: $(cat "$tmp/err")"
        fi ;;
    esac
done

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s) in $cases bad-input cases" >&2
    exit 1
fi
echo "$cases bad-input cases passed"
