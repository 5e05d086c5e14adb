#!/bin/sh
# Odd-but-valid input (suite 'reliability'): scenarios and tables spelt in
# every way the README allows must be accepted and give exactly (cmp) the
# CSV of their plain version, with nothing on stderr.
#
#     run.sh FURUTA_SIM DIR PART...
#
# DIR holds the plain scenarios plain-*.ini, the table torque.csv and
# variants.awk, which derives the variants at test time. PART:
#   scenario  each plain-*.ini with CRLF line ends, tabs, runs of blanks, no
#             blanks, '# ' and '; ' comments after values and headers,
#             comment lines that look like keys, blank lines of blanks, a
#             UTF-8 BOM, no final newline, every key under its own repeated
#             section header (interleaved, plus empty sections), sections
#             and keys in reverse order, numbers spelt otherwise, and all of
#             that at once; describe must also print the same text
#   table     torque.csv with CRLF, a BOM, no header, blanks around fields,
#             comment and blank lines, no final newline, other spellings of
#             the numbers, all at once; and the table's file name spelt
#             otherwise (./, sub/.., absolute, a blank and a glued '#' or
#             ';' in the name, UTF-8, a comment after it)
#   sources   the scenario from stdin, /dev/stdin, a FIFO, a symlink, a
#             directory with blanks and UTF-8 in its name, another working
#             directory; 1 MiB lines (a comment, a trailing comment, a
#             number with 1 MiB of digits); 100000 blank lines; --set giving
#             the same values as the file
#   describe  `describe X | furuta-sim -` gives the CSV of X, also when the
#             table's directory has a ' #' or ' ;' in its name (describe may
#             instead refuse such a path with a message, but must never
#             print a scenario that reads back differently)
set -u
LC_ALL=C
export LC_ALL

if [ $# -lt 3 ]; then
    echo "usage: $0 FURUTA_SIM DIR scenario|table|sources|describe..." >&2
    exit 2
fi
bin=$1
dir=$2
shift 2
case $bin in /*) ;; *) bin=$PWD/$bin ;; esac
case $dir in /*) ;; *) dir=$PWD/$dir ;; esac
if [ ! -x "$bin" ] || [ ! -r "$dir/variants.awk" ]; then
    echo "$0: cannot run $bin or read $dir/variants.awk" >&2
    exit 2
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fu-rel.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM

failures=0
cases=0
skips=0

fail() {
    echo "FAIL $1: $2" >&2
    failures=$((failures + 1))
}

# same LABEL REF COMMAND...: COMMAND exits 0, prints nothing on stderr and
# exactly the bytes of the file REF on stdout.
same() {
    label=$1 ref=$2
    shift 2
    cases=$((cases + 1))
    "$@" >"$tmp/got" 2>"$tmp/err"
    status=$?
    if [ "$status" -ne 0 ]; then
        fail "$label" "exit status $status: $(head -c 400 "$tmp/err")"
    elif [ -s "$tmp/err" ]; then
        fail "$label" "wrote to stderr: $(head -c 400 "$tmp/err")"
    elif ! cmp -s "$ref" "$tmp/got"; then
        fail "$label" "output differs from the plain version's: $(cmp "$ref" "$tmp/got" 2>&1 | head -n 1)"
    fi
}

variant() {   # variant MODE PLAIN OUT
    awk -f "$dir/variants.awk" -v mode="$1" "$2" >"$3" || fail "variants.awk" "mode $1 on $2 failed"
}

# ref NAME COMMAND...: the plain run's stdout into $tmp/NAME (it must
# succeed: the plain files are valid).
ref() {
    out=$tmp/$1
    shift
    if ! "$@" >"$out" 2>"$tmp/err" || [ -s "$tmp/err" ]; then
        fail "plain ${out##*/}" "the plain version fails: $(head -c 400 "$tmp/err")"
        return 1
    fi
}

scenario_modes="crlf tabs wide tight hash semicolon tabcomment blank bom nofinal
split reverse numbers bom,crlf,nofinal split,reverse,numbers all"
table_modes="csv-crlf csv-bom csv-nofinal csv-numbers csv-noheader csv-blanks
csv-comments csv-bom,csv-crlf,csv-nofinal csv-all"

run_scenario() {
    mkdir "$tmp/s"
    cp "$dir/torque.csv" "$tmp/s/"
    for plain in "$dir"/plain-*.ini; do
        name=${plain##*/}
        name=${name%.ini}
        ref "$name.csv" "$bin" "$plain" || continue
        ref "$name.txt" "$bin" describe "$plain" || continue
        # describe prints the table's absolute path: the variants are in
        # $tmp/s, beside a copy of the table
        sed "s|^file = .*|file = $tmp/s/torque.csv|" "$tmp/$name.txt" >"$tmp/$name.describe"
        for mode in $scenario_modes; do
            v=$tmp/s/$name.$mode.ini
            variant "$mode" "$plain" "$v"
            same "$name ($mode)" "$tmp/$name.csv" "$bin" "$v"
            same "$name ($mode), describe" "$tmp/$name.describe" "$bin" describe "$v"
        done
    done
}

run_table() {
    plain=$dir/plain-table.ini
    ref table.csv "$bin" "$plain" || return
    for mode in $table_modes; do
        d=$tmp/t.$mode
        mkdir "$d"
        cp "$plain" "$d/"
        variant "$mode" "$dir/torque.csv" "$d/torque.csv"
        same "torque.csv ($mode)" "$tmp/table.csv" "$bin" "$d/plain-table.ini"
    done

    # The table's name, spelt otherwise. '#' and ';' start a comment only
    # after a blank, so they may appear glued inside a name; inner blanks
    # stay.
    d=$tmp/names
    mkdir "$d" "$d/sub"
    for file in 'torque.csv' './torque.csv' 'sub/../torque.csv' "$d/torque.csv" \
                'my torque.csv' 'torque#1.csv' 'torque;1.csv' 'a b#c;d.csv' \
                'drehmoment-ü.csv' 'torque.csv # the data' 'torque.csv ; the data' \
                'torque.csv	#tab then comment'; do
        real=${file%% #*}
        real=${real%% ;*}
        real=${real%%	#*}
        case $real in
        /*) cp "$dir/torque.csv" "$real" ;;
        *) cp "$dir/torque.csv" "$d/$real" ;;
        esac
        sed "s|^file = .*|file = $file|" "$plain" >"$d/s.ini"
        same "file = $file" "$tmp/table.csv" "$bin" "$d/s.ini"
    done
}

run_sources() {
    d=$tmp/src
    mkdir "$d"
    plain=$dir/plain-physical.ini
    ref physical.csv "$bin" "$plain" || return
    same "stdin (-)" "$tmp/physical.csv" sh -c 'exec "$0" - <"$1"' "$bin" "$plain"
    same "/dev/stdin" "$tmp/physical.csv" sh -c 'exec "$0" /dev/stdin <"$1"' "$bin" "$plain"
    same "stdin from a pipe" "$tmp/physical.csv" sh -c 'cat "$1" | "$0" -' "$bin" "$plain"
    tplain=$dir/plain-table.ini
    ref table.csv "$bin" "$tplain" || return
    # from stdin a table is relative to the working directory
    same "stdin (-), table" "$tmp/table.csv" sh -c 'cd "$2" && exec "$0" - <"$1"' "$bin" "$tplain" "$dir"
    same "another working directory" "$tmp/table.csv" sh -c 'cd / && exec "$0" "$1"' "$bin" "$tplain"
    same "a relative path" "$tmp/table.csv" sh -c 'cd "$1" && exec "$0" ./plain-table.ini' "$bin" "$dir"

    if command -v mkfifo >/dev/null 2>&1 && command -v timeout >/dev/null 2>&1; then
        mkfifo "$d/fifo.ini"
        timeout 20 sh -c 'cat "$1" >"$2"' sh "$plain" "$d/fifo.ini" </dev/null >/dev/null 2>&1 &
        writer=$!
        same "a FIFO" "$tmp/physical.csv" timeout 20 "$bin" "$d/fifo.ini"
        wait "$writer"
    else
        echo "SKIP a FIFO: mkfifo or timeout is missing" >&2
        skips=$((skips + 1))
    fi

    ln -s "$tplain" "$d/link.ini"
    cp "$dir/torque.csv" "$d/"
    same "a symlink (its table beside the link)" "$tmp/table.csv" "$bin" "$d/link.ini"
    odd="$d/dir with  blanks/ünïcödé"
    mkdir -p "$odd"
    cp "$tplain" "$dir/torque.csv" "$odd/"
    same "a directory with blanks and UTF-8" "$tmp/table.csv" "$bin" "$odd/plain-table.ini"

    # 1 MiB lines are read whole and accepted.
    { printf '# '; head -c 1048576 /dev/zero | tr '\0' x; echo; cat "$plain"; } >"$d/long_comment.ini"
    same "a 1 MiB comment line" "$tmp/physical.csv" "$bin" "$d/long_comment.ini"
    awk '/^t_end/ { printf "t_end = 1 # "; for (i = 0; i < 16384; i++) printf "%s", "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef"; print ""; next } { print }' \
        "$plain" >"$d/long_trailing.ini"
    same "a 1 MiB comment after a value" "$tmp/physical.csv" "$bin" "$d/long_trailing.ini"
    awk '/^t_end/ { printf "t_end = 1."; for (i = 0; i < 16384; i++) printf "%s", "0000000000000000000000000000000000000000000000000000000000000000"; print ""; next } { print }' \
        "$plain" >"$d/long_number.ini"
    same "a number with 1 MiB of zeros after the point" "$tmp/physical.csv" "$bin" "$d/long_number.ini"
    awk '/^dt/ { printf "dt = "; for (i = 0; i < 16384; i++) printf "%s", "0000000000000000000000000000000000000000000000000000000000000000"; print "0.01"; next } { print }' \
        "$plain" >"$d/long_zeros.ini"
    same "a number with 1 MiB of leading zeros" "$tmp/physical.csv" "$bin" "$d/long_zeros.ini"
    awk 'NR == 1 { for (i = 0; i < 100000; i++) print "" } { print }' "$plain" >"$d/many_blank.ini"
    same "100000 blank lines first" "$tmp/physical.csv" "$bin" "$d/many_blank.ini"

    # --set with the values of the file: the same run.
    grep -v '^rtol' "$plain" >"$d/no_rtol.ini"
    same "--set adds a key" "$tmp/physical.csv" "$bin" --set solver.rtol=1e-9 "$d/no_rtol.ini"
    same "--set with blanks" "$tmp/physical.csv" "$bin" --set ' solver . rtol = 1e-9 ' "$d/no_rtol.ini"
    same "--set spelt otherwise" "$tmp/physical.csv" "$bin" --set solver.rtol=+01E-9 "$d/no_rtol.ini"
    same "--set, the last wins" "$tmp/physical.csv" "$bin" --set solver.rtol=1e-3 --set solver.rtol=1e-9 "$d/no_rtol.ini"
    same "--set, the file's own value" "$tmp/physical.csv" "$bin" --set output.precision=15 --set friction.model=stiction "$plain"
}

run_describe() {
    for plain in "$dir"/plain-*.ini; do
        name=${plain##*/}
        ref "$name.csv" "$bin" "$plain" || continue
        same "describe $name | furuta-sim -" "$tmp/$name.csv" \
            sh -c '"$0" describe "$1" >"$2" && exec "$0" - <"$2"' "$bin" "$plain" "$tmp/$name.described"
    done

    # A table whose absolute path holds ' #', ' ;' or a tab before '#',
    # which a scenario file cannot spell (they start comments there).
    # describe must print a scenario that reads back to the same run, or
    # refuse with a message; printing one that means another table is the
    # bug.
    ref table.csv "$bin" "$dir/plain-table.ini" || return
    for odd in 'odd #dir' 'odd ;dir' "$(printf 'odd\t#dir')"; do
        d=$tmp/$odd
        mkdir "$d"
        cp "$dir/plain-table.ini" "$dir/torque.csv" "$d/"
        same "a table in '$odd/'" "$tmp/table.csv" "$bin" "$d/plain-table.ini"
        cases=$((cases + 1))
        if "$bin" describe "$d/plain-table.ini" >"$tmp/described" 2>"$tmp/err"; then
            if ! "$bin" - <"$tmp/described" >"$tmp/got" 2>"$tmp/err2" \
                || ! cmp -s "$tmp/table.csv" "$tmp/got"; then
                fail "describe, table in '$odd/'" "describe succeeded, but its output does not give the same run: $(grep '^file' "$tmp/described") reads back as: $(head -c 300 "$tmp/err2")"
            fi
        elif [ ! -s "$tmp/err" ] || [ -s "$tmp/described" ]; then
            fail "describe, table in '$odd/'" "describe failed without a message, or printed a part"
        fi
    done
}

for part in "$@"; do
    case $part in
    scenario) run_scenario ;;
    table) run_table ;;
    sources) run_sources ;;
    describe) run_describe ;;
    *) echo "$0: unknown part '$part'" >&2; exit 2 ;;
    esac
done

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s) in $cases odd-but-valid cases ($*)" >&2
    exit 1
fi
if [ "$skips" -ne 0 ]; then
    echo "$cases odd-but-valid cases passed ($*), $skips skipped (see SKIP above)"
    exit 77   # meson: skipped (the rest passed)
else
    echo "$cases odd-but-valid cases passed ($*)"
fi
