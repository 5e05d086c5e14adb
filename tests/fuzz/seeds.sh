#!/bin/sh
# Writes the seed corpora of the fuzz harnesses (tests/fuzz/fuzz_*.c) from
# the project's own files, at run time (nothing large is committed):
#
#     seeds.sh SOURCE_ROOT OUTDIR    # makes OUTDIR/scenario, table, csvcmp,
#                                    # ident and OUTDIR/scenario.dict
#
# scenario: every scenario file of scenarios/, tests/bad/, tests/scenario/
#   and tests/regression/ (a relative `file = X` made absolute when X exists
#   beside it, since the harness names its input scenarios/fuzz.ini), and
#   the --set cases of tests/bad/expect.txt as "--set ..." lines.
# scenario.dict: a libFuzzer dictionary of the scenario language, the
#   names in the loader's sources (sections, keys, values), as "[name]",
#   "name = " and "name", and "--set name.": so it follows the key table.
# table: the table CSVs of scenarios/data/, tests/bad/, tests/scenario/.
# csvcmp: the first rows of each tests/references/*.csv compared with
#   themselves, with a copy that differs in one cell, with CRLF line ends,
#   with fewer rows, and with another reference; and a few with options.
# ident: the first rows of the references with phi, theta and tau_u, as
#   they are and cut to the columns t,phi,theta,tau_u.
set -eu

if [ $# -ne 2 ]; then
    echo "usage: $0 SOURCE_ROOT OUTDIR" >&2
    exit 2
fi
root=$(cd "$1" && pwd)
out=$2
mkdir -p "$out/scenario" "$out/table" "$out/csvcmp" "$out/ident"

# seed_name DIR FILE: a file name for the seed from FILE under DIR.
seed_name() {
    printf '%s-%s' "$(basename "$1")" "$(basename "$2")"
}

# Scenario files: relative table paths made absolute where they exist.
for dir in scenarios tests/bad tests/scenario tests/regression; do
    for f in "$root/$dir"/*.ini; do
        [ -f "$f" ] || continue
        seed=$out/scenario/$(seed_name "$dir" "$f")
        if ! grep -aq '^file = [^/]' "$f"; then
            cp "$f" "$seed"   # byte for byte: NULs, CRLF, no final newline
            continue
        fi
        d=$(dirname "$f")
        while IFS= read -r line || [ -n "$line" ]; do
            case $line in
            'file = '[!/]*)
                rel=${line#file = }
                if [ -e "$d/$rel" ]; then
                    line="file = $d/$rel"
                fi ;;
            esac
            printf '%s\n' "$line"
        done <"$f" >"$seed"
    done
done

# The --set cases of the bad-input catalogue: SCENARIO|EXIT|FRAGMENT|ARGS.
n=0
grep -v '^#' "$root/tests/bad/expect.txt" | while IFS='|' read -r name _ _ args; do
    case $args in *--set*) ;; *) continue ;; esac
    file=$root/tests/bad/${name#<}
    [ -f "$file" ] || continue
    n=$((n + 1))
    {
        cat "$file"
        set -f
        # shellcheck disable=SC2086  # ARGS are split at blanks, as run.sh does
        set -- $args
        set +f
        while [ $# -gt 0 ]; do
            if [ "$1" = --set ] && [ $# -gt 1 ]; then
                printf -- '--set %s\n' "$2"
                shift
            fi
            shift
        done
    } >"$out/scenario/set-$n.ini"
done

# Valid overrides on a shipped scenario, one of each kind of value.
{
    cat "$root/scenarios/lund-release.ini"
    printf -- '--set %s\n' 'friction.model=stiction' 'friction.tau_s=0.02' \
        'input.type=sine' 'input.amplitude=0.1' 'input.frequency=2' \
        'solver.method=bdf' 'output.columns=t,phi,mode,energy' \
        'output.events=true'
} >"$out/scenario/set-valid.ini"

# The dictionary: libFuzzer's format, one "token" a line.
{
    echo '# written by tests/fuzz/seeds.sh from the loader'"'"'s sources'
    for t in '\x0d\x0a' '\xef\xbb\xbf' ' # ' ' ; ' '\x09' '=' '.' '1e-310' \
        '1e400' '-0' '0.5' '17' '0x10' 'nan' 'inf' '9223372036854775808' \
        'data/torque.csv'; do
        printf '"%s"\n' "$t"
    done
    for f in scenario_keys.c scenario_load.c input.c friction.c csv.c control.c; do
        [ -f "$root/src/$f" ] && cat "$root/src/$f"
    done | grep -oE '"[A-Za-z_][A-Za-z0-9_]*"' | tr -d '"' | sort -u |
        while IFS= read -r w; do
            printf '"%s"\n"[%s]"\n"%s = "\n"--set %s."\n' "$w" "$w" "$w" "$w"
        done
} >"$out/scenario.dict"

for dir in scenarios/data tests/bad tests/scenario; do
    for f in "$root/$dir"/*.csv; do
        [ -f "$f" ] && cp "$f" "$out/table/$(seed_name "$dir" "$f")"
    done
done

# csvcmp: REFERENCE, a NUL byte, CANDIDATE (or one file, compared with
# itself). Kept small: the first rows only.
rows=12
prev=
pair=/dev/null
for f in "$root"/tests/references/*.csv; do
    [ -f "$f" ] || continue
    b=$(basename "$f" .csv)
    head -n "$rows" "$f" >"$out/csvcmp/$b-self"
    head -n "$rows" "$f" | sed '5s/,[^,]*$/,999/' >"$out/csvcmp/.cand"
    {
        head -n "$rows" "$f"; printf '\0'; cat "$out/csvcmp/.cand"
    } >"$out/csvcmp/$b-differ"
    pair=$out/csvcmp/$b-differ
    {
        head -n "$rows" "$f"; printf '\0'; head -n "$rows" "$f" | sed 's/$/\r/'
    } >"$out/csvcmp/$b-crlf"
    {
        head -n "$rows" "$f"; printf '\0'; head -n $((rows / 2)) "$f"
    } >"$out/csvcmp/$b-short"
    if [ -n "$prev" ]; then
        {
            head -n "$rows" "$f"; printf '\0'; head -n "$rows" "$prev"
        } >"$out/csvcmp/$b-other"
    fi
    prev=$f
done
rm -f "$out/csvcmp/.cand"
# Leading "--" lines are csvcmp options.
{ printf -- '--rtol=0\n--atol=0\n'; cat "$pair"; } >"$out/csvcmp/options-zero"
{ printf -- '--col t=0,0\n--col phi=1e-6,1e-9\n'; cat "$pair"; } \
    >"$out/csvcmp/options-col"
{ printf -- '--col nosuch=1,1\n'; cat "$pair"; } >"$out/csvcmp/options-nosuch"
printf -- '--help\n' >"$out/csvcmp/options-help"
for f in "$root"/scenarios/data/*.csv; do
    [ -f "$f" ] && cp "$f" "$out/csvcmp/data-$(basename "$f")"
done
# ident: a recording needs FU_IDENT_MIN_ROWS (20) rows and windows of a
# few samples a side.
for f in "$root"/tests/references/*.csv; do
    [ -f "$f" ] || continue
    case $(head -n 1 "$f") in *tau_u*) ;; *) continue ;; esac
    b=$(basename "$f" .csv)
    head -n 30 "$f" >"$out/ident/$b-all"
    head -n 80 "$f" | awk -F, '
        NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
        { print $col["t"] "," $col["phi"] "," $col["theta"] "," $col["tau_u"] }
    ' >"$out/ident/$b-four"
done
exit 0
