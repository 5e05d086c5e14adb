#!/bin/sh
# The bad-input catalogue. Runs furuta-sim on every case and checks that it
# fails the way the case says: the expected exit status (and no signal or
# core dump), nothing on stdout, the expected fragment on stderr, and no
# control character on stderr other than newline and tab (a message must
# not carry a CR or an escape sequence from the input to the terminal).
#
#     run.sh FURUTA_SIM DIR [PART...]
#
# PART (default: all three):
#   listed     the cases of DIR/expect.txt (format at its top), on the
#              committed files of DIR; also checks that every *.ini in DIR
#              is used by a case and that the valid*.ini bases are accepted
#   generated  the cases that DIR/generate.awk expands from the compact
#              table DIR/generated.txt (every key of every section:
#              malformed, non-finite, out of range, duplicated, misspelt,
#              misplaced, unused, missing; section headers; the input
#              table), written to a temporary directory
#   special    inputs that cannot be committed as plain files: 1 MiB lines,
#              NUL bytes, /dev/null and /dev/zero, FIFOs, unreadable files
#              (as an unprivileged user when run as root), a closed stdin,
#              symlinks, old Mac CR-only line ends, escape sequences
#
# Cases run in one shell loop (no meson test per case), the generated ones
# in parallel shards, so that the whole catalogue takes a few seconds.
set -u
set -f   # ARGS of expect.txt are split at blanks, never globbed
LC_ALL=C
export LC_ALL

if [ $# -lt 2 ]; then
    echo "usage: $0 FURUTA_SIM DIR [listed|generated|special]..." >&2
    exit 2
fi
bin=$1
dir=$2
shift 2
parts=${*:-listed generated special}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fu-bad.XXXXXX") || exit 2
trap 'chmod -R u+rwx "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM

if [ ! -x "$bin" ] || [ ! -r "$dir/expect.txt" ]; then
    echo "$0: cannot run $bin or read $dir/expect.txt" >&2
    exit 2
fi
case $bin in /*) ;; *) bin=$PWD/$bin ;; esac
case $dir in /*) ;; *) dir=$PWD/$dir ;; esac
: >"$tmp/empty"

# Every control character but tab and newline, for a bracket expression.
ctl=$(printf '\001\002\003\004\005\006\007\010\013\014\015\016\017\020\021\022\023\024\025\026\027\030\031\032\033\034\035\036\037\177')

failures=0
cases=0
skips=0
stdin_from=$tmp/empty   # the stdin of the next check; '-' closes it
out=$tmp/out            # its stdout

fail() {
    echo "FAIL $1: $2" >&2
    failures=$((failures + 1))
}

skip() {
    echo "SKIP $1: $2" >&2
    skips=$((skips + 1))
}

# check LABEL EXIT FRAGMENT COMMAND...: runs COMMAND and checks its exit
# status, its empty stdout and FRAGMENT on its stderr (kept in $err).
check() {
    label=$1 want=$2 fragment=$3
    shift 3
    cases=$((cases + 1))
    if [ "$stdin_from" = - ]; then
        err=$("$@" 2>&1 >"$out" <&-)
    else
        err=$("$@" 2>&1 >"$out" <"$stdin_from")
    fi
    status=$?
    if [ "$status" -ge 124 ]; then
        fail "$label" "killed by a signal or timed out (status $status): $(printf '%.300s' "$err")"
    elif [ "$status" -ne "$want" ]; then
        fail "$label" "exit status $status, want $want: $(printf '%.300s' "$err")"
    fi
    if [ -s "$out" ]; then
        fail "$label" "wrote to stdout: $(head -c 200 "$out")"
    fi
    case $err in
    *"$fragment"*) ;;
    *) fail "$label" "stderr lacks '$fragment'; it was: $(printf '%.400s' "$err")" ;;
    esac
    case $err in
    *[$ctl]*) fail "$label" "stderr holds a control character (CR, ESC, ...): $(printf '%.200s' "$err" | od -c | head -n 4)" ;;
    esac
}

# also FRAGMENT: the stderr of the last check holds FRAGMENT too.
also() {
    case $err in
    *"$1"*) ;;
    *) fail "$label" "stderr lacks '$1'; it was: $(printf '%.300s' "$err")" ;;
    esac
}

# accepted LABEL COMMAND...: COMMAND exits 0 with nothing on stderr (a
# context of the generated cases, a valid*.ini base).
accepted() {
    label=$1
    shift
    if ! err=$("$@" 2>&1 >/dev/null </dev/null) || [ -n "$err" ]; then
        fail "$label" "a valid base is rejected: $(printf '%.400s' "$err")"
    fi
}

# ---- listed: expect.txt -------------------------------------------------

run_listed() {
    while IFS='|' read -r name want fragment args; do
        case $name in
        ''|'#'*) continue ;;
        esac
        if [ -z "$want" ] || [ -z "$fragment" ]; then
            fail "$name" "malformed line in expect.txt"
            continue
        fi
        label="$name${args:+ ($args)}"
        case $name in
        '<'*)
            stdin_from=$dir/${name#<}
            # shellcheck disable=SC2086
            check "$label" "$want" "$fragment" "$bin" $args -
            stdin_from=$tmp/empty ;;
        *)
            # shellcheck disable=SC2086
            check "$label" "$want" "$fragment" "$bin" $args "$dir/$name" ;;
        esac
        echo "${name#<}" >>"$tmp/used"
    done <"$dir/expect.txt"

    set +f
    for path in "$dir"/*.ini; do
        [ -f "$path" ] || continue
        file=${path##*/}
        if ! grep -Fx -e "$file" "$tmp/used" >/dev/null 2>&1; then
            fail "$file" "not used by any case in expect.txt"
        fi
        case $file in
        valid*.ini) accepted "$file" "$bin" describe "$path" ;;
        esac
    done
    set -f
}

# ---- generated: generated.txt through generate.awk ----------------------

# run_generated_list: the cases of generate.awk's output on stdin.
run_generated_list() {
    while IFS='|' read -r mode file want fragment label setarg; do
        case $mode in
        valid) accepted "$label" "$bin" describe "$tmp/gen/$file" ;;
        file) check "$label" "$want" "$fragment" "$bin" "$tmp/gen/$file" ;;
        set) check "$label" "$want" "$fragment" "$bin" --set "$setarg" "$dir/valid.ini" ;;
        *) fail "generate.awk" "unknown mode '$mode'" ;;
        esac
    done
}

run_generated() {
    mkdir "$tmp/gen" || exit 2
    if ! awk -f "$dir/generate.awk" -v dir="$dir" -v out="$tmp/gen" \
            "$dir/generated.txt" >"$tmp/gen.list"; then
        fail "generate.awk" "failed on $dir/generated.txt"
        return
    fi
    jobs=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)
    [ "$jobs" -ge 1 ] 2>/dev/null || jobs=2
    [ "$jobs" -le 8 ] || jobs=8
    j=0
    while [ "$j" -lt "$jobs" ]; do
        awk -v j="$j" -v n="$jobs" 'NR % n == j' "$tmp/gen.list" >"$tmp/shard.$j"
        (
            failures=0 cases=0 out=$tmp/out.$j
            run_generated_list <"$tmp/shard.$j"
            echo "$cases $failures" >"$tmp/count.$j"
        ) 2>"$tmp/fail.$j" &
        j=$((j + 1))
    done
    wait
    j=0
    while [ "$j" -lt "$jobs" ]; do
        cat "$tmp/fail.$j" >&2
        if read -r c f <"$tmp/count.$j"; then
            cases=$((cases + c))
            failures=$((failures + f))
        else
            fail "shard $j" "did not finish"
        fi
        j=$((j + 1))
    done
}

# ---- special: files that are made at test time ---------------------------

# A valid base scenario (valid.ini's keys) into FILE, without its comments.
base() {
    grep -v '^#' "$dir/valid.ini" >"$1"
}

# MiB N: N MiB of the character '1' (no newline).
mib_of_ones() {
    head -c 1048576 /dev/zero | tr '\0' 1
}

run_special() {
    s=$tmp/special
    mkdir "$s" || exit 2

    # Very long lines are read whole (getline): a 1 MiB line is accepted
    # when it is valid (tests/reliability) and otherwise rejected with the
    # usual message. A message quotes the text it rejects, so it must cut
    # that text short and still say why (bug: it is cut at 1024 bytes, the
    # reason lost).
    base "$s/long_value.ini"
    { printf 'rtol = '; mib_of_ones; echo; } >>"$s/long_value.ini"
    check "1 MiB value" 2 "long_value.ini:9: [solver] rtol = 1111" "$bin" "$s/long_value.ini"
    also ": out of the range of a double"
    base "$s/long_key.ini"
    { mib_of_ones; echo ' = 1'; } >>"$s/long_key.ini"
    check "1 MiB key" 2 "long_key.ini:9: [solver] unknown key '1111" "$bin" "$s/long_key.ini"
    base "$s/long_noeq.ini"
    { mib_of_ones; echo; } >>"$s/long_noeq.ini"
    check "1 MiB line without '='" 2 "long_noeq.ini:9: expected 'key = value', '[section]' or a comment" "$bin" "$s/long_noeq.ini"
    { printf '['; mib_of_ones; echo ']'; } >"$s/long_section.ini"
    check "1 MiB section name" 2 "long_section.ini:1: unknown section [1111" "$bin" "$s/long_section.ini"
    base "$s/long_after.ini"
    { printf '# '; mib_of_ones; echo; echo 'rtol = abc'; } >>"$s/long_after.ini"
    check "error after a 1 MiB comment line" 2 "long_after.ini:10: [solver] rtol = abc: expected a plain decimal number" "$bin" "$s/long_after.ini"
    { echo 't,tau_u'; printf '0,'; mib_of_ones; echo x; } >"$s/long_table.csv"
    base "$s/long_table.ini"
    printf '[input]\ntype = table\nfile = long_table.csv\n' >>"$s/long_table.ini"
    check "1 MiB table field" 2 "long_table.csv:2: tau_u = 1111" "$bin" "$s/long_table.ini"
    also ": expected a plain decimal number"
    # gains is the one value with a length bound (511 bytes): four valid
    # numbers spelt longer are refused, with a clear message.
    base "$s/long_gains.ini"
    { printf '[input]\ntype = feedback\ngains = 0.'; head -c 600 /dev/zero | tr '\0' 0; echo '1, 2, 3, 4'; } >>"$s/long_gains.ini"
    check "gains of 600 bytes" 2 "long_gains.ini:11: [input] gains = 0.000" "$bin" "$s/long_gains.ini"
    also ": too long for four numbers"

    # A long path (legal up to PATH_MAX, 4096): the message still says
    # FILE:LINE (bug: the "FILE:LINE: " prefix is cut at 512 bytes, losing
    # the file's name and the line).
    seg=$(printf '%100s' '' | tr ' ' d)
    deep=$s/$seg/$seg/$seg/$seg/$seg
    mkdir -p "$deep"
    base "$deep/scenario.ini"
    echo 'rtol = abc' >>"$deep/scenario.ini"
    check "a 530-byte path" 2 "$seg/scenario.ini:9: [solver] rtol = abc" "$bin" "$deep/scenario.ini"
    base "$deep/table.ini"
    printf '[input]\ntype = table\nfile = table.csv\n' >>"$deep/table.ini"
    printf '0,0\n0,1\n' >"$deep/table.csv"
    check "a table at a 530-byte path" 2 "$seg/table.csv:2: t = 0 is not after" "$bin" "$deep/table.ini"

    # NUL bytes: "not a text file", at the line where the first one is.
    printf '\000[model]\n' >"$s/nul_first.ini"
    check "NUL as the first byte" 2 "nul_first.ini:1: NUL byte in line" "$bin" "$s/nul_first.ini"
    printf '# a comment\n# with a NUL \000 in it\n' >"$s/nul_comment.ini"
    check "NUL in a comment" 2 "nul_comment.ini:2: NUL byte in line" "$bin" "$s/nul_comment.ini"
    base "$s/nul_last.ini"
    printf '\000' >>"$s/nul_last.ini"
    check "NUL after the last newline" 2 "nul_last.ini:9: NUL byte in line" "$bin" "$s/nul_last.ini"
    printf '[mod\000el]\n' >"$s/nul_header.ini"
    check "NUL in a header" 2 "nul_header.ini:1: NUL byte in line" "$bin" "$s/nul_header.ini"
    base "$s/nul_key.ini"
    printf 'rt\000ol = 1e-8\n' >>"$s/nul_key.ini"
    check "NUL in a key" 2 "nul_key.ini:9: NUL byte in line" "$bin" "$s/nul_key.ini"
    printf 't,tau_u\n0,0\n1,\0001\n' >"$s/nul_table.csv"
    base "$s/nul_table.ini"
    printf '[input]\ntype = table\nfile = nul_table.csv\n' >>"$s/nul_table.ini"
    check "NUL in the table" 2 "nul_table.csv:3: NUL byte in line" "$bin" "$s/nul_table.ini"
    printf '\357\273\277\000\n' >"$s/nul_after_bom.ini"
    check "NUL after a BOM" 2 "nul_after_bom.ini:1: NUL byte in line" "$bin" "$s/nul_after_bom.ini"

    # /dev/zero: an endless line of NUL bytes. The loader must stop at the
    # first NUL, or at a bound on the line length, with a message at line 1
    # (bug: it buffers the line until memory runs out). Run under
    # a 256 MiB address-space limit, so that the bug costs a second, not the
    # machine's memory; skipped where the binary cannot start under that
    # limit (sanitizer builds reserve terabytes of address space).
    # (ulimit -v is not POSIX, but dash and bash have it; else: skipped)
    # shellcheck disable=SC3045
    if (ulimit -v 262144 && "$bin" --version) >/dev/null 2>&1; then
        check "/dev/zero as the scenario" 2 "/dev/zero:1: " \
            sh -c 'ulimit -v 262144 && exec "$0" "$@"' "$bin" /dev/zero
        base "$s/zero_table.ini"
        printf '[input]\ntype = table\nfile = /dev/zero\n' >>"$s/zero_table.ini"
        check "/dev/zero as the table" 2 "/dev/zero:1: " \
            sh -c 'ulimit -v 262144 && exec "$0" "$@"' "$bin" "$s/zero_table.ini"
    else
        skip "/dev/zero" "the binary does not start under ulimit -v 262144 (a sanitizer build?)"
    fi

    # Nothing in it: no model, reported without a line number.
    check "/dev/null as the scenario" 2 "/dev/null: [model] no model parameters" "$bin" /dev/null
    : >"$s/empty.ini"
    check "an empty file" 2 "empty.ini: [model] no model parameters" "$bin" "$s/empty.ini"
    printf '# only\n; comments\n   # indented\n\t; and tabbed\n' >"$s/comments.ini"
    check "only comments" 2 "comments.ini: [model] no model parameters" "$bin" "$s/comments.ini"
    printf '\n   \n\t\n\r\n \t \r\n' >"$s/blank.ini"
    check "only blank lines" 2 "blank.ini: [model] no model parameters" "$bin" "$s/blank.ini"
    printf '\357\273\277' >"$s/bom_only.ini"
    check "only a BOM" 2 "bom_only.ini: [model] no model parameters" "$bin" "$s/bom_only.ini"
    printf '[model]\n[friction]\n[initial]\n[input]\n[solver]\n[output]\n' >"$s/headers_only.ini"
    check "only section headers" 2 "headers_only.ini:1: [model] no model parameters" "$bin" "$s/headers_only.ini"
    base "$s/devnull_table.ini"
    printf '[input]\ntype = table\nfile = /dev/null\n' >>"$s/devnull_table.ini"
    check "/dev/null as the table" 2 "/dev/null: no data rows" "$bin" "$s/devnull_table.ini"
    stdin_from=/dev/null
    check "- with stdin /dev/null" 2 "<stdin>: [model] no model parameters" "$bin" -
    stdin_from=$tmp/empty

    # Directories and paths that are not files.
    mkdir "$s/dir.ini"
    stdin_from=$s/dir.ini
    check "- with a directory as stdin" 2 "<stdin>: cannot read: Is a directory" "$bin" -
    stdin_from=-
    check "- with stdin closed" 2 "<stdin>: cannot read: Bad file descriptor" "$bin" -
    stdin_from=$tmp/empty
    base "$s/plain.ini"
    check "a file with a trailing slash" 2 "plain.ini/: cannot open: Not a directory" "$bin" "$s/plain.ini/"
    ln -s no-such-target.ini "$s/dangling.ini"
    check "a dangling symlink" 2 "dangling.ini: cannot open: No such file or directory" "$bin" "$s/dangling.ini"
    ln -s loop.ini "$s/loop.ini"
    check "a symlink loop" 2 "loop.ini: cannot open: Too many levels of symbolic links" "$bin" "$s/loop.ini"
    base "$s/table_dir.ini"
    printf '[input]\ntype = table\nfile = dir.ini\n' >>"$s/table_dir.ini"
    check "a directory as the table" 2 "dir.ini: cannot read: Is a directory" "$bin" "$s/table_dir.ini"
    base "$s/table_loop.ini"
    printf '[input]\ntype = table\nfile = loop.ini\n' >>"$s/table_loop.ini"
    check "a symlink loop as the table" 2 "table_loop.ini:11: [input] file = loop.ini: cannot open" "$bin" "$s/table_loop.ini"
    also "Too many levels of symbolic links"

    # FIFOs are read like files (a writer feeds them here); with no writer
    # furuta-sim waits for one, as cat does. The writers and the binary are
    # bounded by timeout, so that a regression cannot hang the test.
    if command -v mkfifo >/dev/null 2>&1 && command -v timeout >/dev/null 2>&1; then
        mkfifo "$s/fifo.ini" "$s/fifo.csv"
        base "$s/fifo_src.ini"
        echo 'rtol = abc' >>"$s/fifo_src.ini"
        timeout 20 sh -c 'cat "$1" >"$2"' sh "$s/fifo_src.ini" "$s/fifo.ini" </dev/null >/dev/null 2>&1 &
        writer=$!
        check "a FIFO as the scenario" 2 "fifo.ini:9: [solver] rtol = abc: expected a plain decimal number" \
            timeout 20 "$bin" "$s/fifo.ini"
        wait "$writer"
        base "$s/fifo_table.ini"
        printf '[input]\ntype = table\nfile = fifo.csv\n' >>"$s/fifo_table.ini"
        timeout 20 sh -c 'printf "t,tau_u\n0,0\n0,1\n" >"$1"' sh "$s/fifo.csv" </dev/null >/dev/null 2>&1 &
        writer=$!
        check "a FIFO as the table" 2 "fifo.csv:3: t = 0 is not after the previous row's t = 0" \
            timeout 20 "$bin" "$s/fifo_table.ini"
        wait "$writer"
    else
        skip "FIFO" "mkfifo or timeout is missing"
    fi

    # Old Mac line ends (CR only) make the whole file one line; that line is
    # rejected, and the message must not carry the CRs to the terminal (bug:
    # it does). Escape sequences from the input likewise (bug: copied raw).
    printf '[model]\ralpha = 0.0033472\rbeta = 0.003885234375\r' >"$s/cr_only.ini"
    check "CR-only line ends" 2 "cr_only.ini:1: " "$bin" "$s/cr_only.ini"
    base "$s/escape.ini"
    printf 'rtol = 1e-8\033[2J\n' >>"$s/escape.ini"
    check "an escape sequence in a value" 2 "escape.ini:9: [solver] rtol = " "$bin" "$s/escape.ini"
    also "expected a plain decimal number"
    stdin_from=$s/escape.ini
    check "an escape sequence via stdin" 2 "<stdin>:9: [solver] rtol = " "$bin" -
    stdin_from=$tmp/empty
    check "an escape sequence in --set" 2 "--set solver.rtol=" "$bin" --set "$(printf 'solver.rtol=1\033[2J')" "$dir/valid.ini"

    # Unreadable files. chmod 000 does not stop root, so as root the binary
    # runs as nobody (uid 65534) through setpriv; skipped only when neither
    # works.
    priv=$tmp/priv
    mkdir "$priv" && chmod 755 "$priv" && chmod 711 "$tmp"
    base "$priv/unreadable.ini"
    chmod 000 "$priv/unreadable.ini"
    base "$priv/table_unreadable.ini"
    printf '[input]\ntype = table\nfile = unreadable.csv\n' >>"$priv/table_unreadable.ini"
    printf 't,tau_u\n0,0\n' >"$priv/unreadable.csv"
    chmod 000 "$priv/unreadable.csv"
    mkdir "$priv/closed"
    base "$priv/closed/s.ini"
    chmod 644 "$priv/table_unreadable.ini" "$priv/closed/s.ini"
    chmod 600 "$priv/closed"
    as=
    if [ "$(id -u)" -eq 0 ]; then
        if setpriv --reuid=65534 --regid=65534 --clear-groups "$bin" --version >/dev/null 2>&1; then
            as="setpriv --reuid=65534 --regid=65534 --clear-groups"
        else
            as=none
        fi
    fi
    if [ "$as" = none ]; then
        skip "unreadable files" "running as root, and 'setpriv --reuid=65534 --regid=65534 --clear-groups $bin' does not run (no setpriv, or $bin not reachable by uid 65534)"
    else
        set +f
        # shellcheck disable=SC2086
        check "an unreadable scenario" 2 "unreadable.ini: cannot open: Permission denied" $as "$bin" "$priv/unreadable.ini"
        # shellcheck disable=SC2086
        check "an unreadable table" 2 "unreadable.csv: cannot open: Permission denied" $as "$bin" "$priv/table_unreadable.ini"
        # shellcheck disable=SC2086
        check "a scenario in an unsearchable directory" 2 "closed/s.ini: cannot open: Permission denied" $as "$bin" "$priv/closed/s.ini"
        set -f
    fi
}

for part in $parts; do
    case $part in
    listed) run_listed ;;
    generated) run_generated ;;
    special) run_special ;;
    *) echo "$0: unknown part '$part'" >&2; exit 2 ;;
    esac
done

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s) in $cases bad-input cases ($parts)" >&2
    exit 1
fi
if [ "$skips" -ne 0 ]; then
    echo "$cases bad-input cases passed ($parts), $skips skipped (see SKIP above)"
    exit 77   # meson: skipped (the rest passed)
else
    echo "$cases bad-input cases passed ($parts)"
fi
