#!/bin/sh
# The command line's shared toolkit and the defects of issue 12, on the
# built binary: .npy to a standard output whose header cannot be completed
# (non-empty file, >>), -o FILE.NPY and -o -, the reason of a failed write
# to stdout, strict number options (no hex), control characters in the
# user's arguments escaped, "does not go with" for another command's
# option, an option given twice, exit statuses by error code (eigenvalues
# that do not converge: 3), and a saturation corner at the same instant as
# a breakaway (both handled).
# Usage: toolkit.sh FURUTA_SIM DIR   (DIR holds small.ini, coincide.ini)
set -u
bin=$1
dir=$2
. "${0%/*}/../check.sh"

sc=$dir/small.ini
case $bin in /*) abs=$bin ;; *) abs=$(pwd)/$bin ;; esac
case $sc in /*) ;; *) sc=$(pwd)/$sc ;; esac

# --- .npy on standard output --------------------------------------------
# at the start of a regular file: fine, and the same bytes as -o FILE.npy
run npy_o 0 -o "$tmp/ref.npy" "$sc"
"$bin" --format npy "$sc" >"$tmp/stdout.npy" 2>"$tmp/npy_stdout.err" \
    || fail "--format npy > FILE: exit status $?"
cmp -s "$tmp/ref.npy" "$tmp/stdout.npy" || fail "--format npy > FILE differs from -o FILE.npy"
# after other output in the same file: refused, not shifted garbage
{ echo x; "$bin" --format npy "$sc" 2>"$tmp/npy_after.err"; echo "st=$?" >"$tmp/npy_after.st"; } >"$tmp/after.npy"
grep -qx 'st=4' "$tmp/npy_after.st" || fail "npy after other output: $(cat "$tmp/npy_after.st"), want st=4"
has npy_after.err "npy output to standard output, which already holds 2 bytes before it"
[ "$(cat "$tmp/after.npy")" = x ] || fail "npy after other output wrote to the file"
# appending: refused (the header rewrite would land at the end)
: >"$tmp/append.npy"
"$bin" --format npy "$sc" >>"$tmp/append.npy" 2>"$tmp/npy_append.err"
st=$?
[ "$st" -eq 4 ] || fail "npy >> FILE: exit status $st, want 4"
has npy_append.err "opened for appending (>>)"
[ -s "$tmp/append.npy" ] && fail "npy >> FILE wrote to the file"

# --- -o names ---------------------------------------------------------------
run upper 0 -o "$tmp/UP.NPY" "$sc"
cmp -s "$tmp/ref.npy" "$tmp/UP.NPY" || fail "-o UP.NPY is not the .npy of -o x.npy"
run plain 0 "$sc"
(cd "$tmp" && "$abs" -o - "$sc" >"$tmp/dash.out" 2>"$tmp/dash.err") || fail "-o -: exit status $?"
cmp -s "$tmp/plain.out" "$tmp/dash.out" || fail "-o - is not standard output"
[ -e "$tmp/-" ] && fail "-o - created a file named '-'"
(cd "$tmp" && "$abs" --events - "$sc" >"$tmp/evdash.out" 2>/dev/null) || fail "--events -: exit status $?"
grep -q ',breakaway$' "$tmp/evdash.out" || fail "--events - did not write the events to stdout"
[ -e "$tmp/-" ] && fail "--events - created a file named '-'"

# --- why a write to stdout failed ---------------------------------------
if [ -w /dev/full ]; then
    for cmd in "" describe; do
        "$bin" $cmd "$sc" >/dev/full 2>"$tmp/full.err"
        st=$?
        [ "$st" -eq 4 ] || fail "${cmd:-simulate} > /dev/full: exit status $st, want 4"
        grep -qx 'furuta-sim: writing standard output: No space left on device' "$tmp/full.err" \
            || fail "${cmd:-simulate} > /dev/full: $(cat "$tmp/full.err")"
    done
    "$bin" --format npy "$sc" >/dev/full 2>"$tmp/fullnpy.err"
    st=$?
    [ "$st" -eq 4 ] || fail "npy > /dev/full: exit status $st, want 4"
    has fullnpy.err "writing standard output: No space left on device"
fi

# --- strict numbers, as in scenarios ---------------------------------------
run rows_hex 2 --max-rows 0x10 "$sc"
has rows_hex.err "furuta-sim: --max-rows '0x10': "
empty rows_hex.out
run rows_inf 2 --max-rows inf "$sc"
run rows_neg 2 --max-rows -1 "$sc"
has rows_neg.err "--max-rows needs a number >= 0"
run rows_exp 0 --max-rows 1e3 "$sc"
run rows_few 2 --max-rows 100 "$sc"
has rows_few.err "more than --max-rows 100"

# --- control characters in the user's text are escaped ------------------
esc=$(printf '\033')
run esc_opt 2 "--x${esc}[2J" "$sc"
has esc_opt.err "unknown option '--x\\\\x1b\[2J'"
grep -q "$esc" "$tmp/esc_opt.err" && fail "an escape character reached stderr (option)"
run esc_scen 2 "$sc" "two${esc}]0;title"
has esc_scen.err "more than one scenario given ('two\\\\x1b]0;title')"
grep -q "$esc" "$tmp/esc_scen.err" && fail "an escape character reached stderr (operand)"
run esc_file 2 "no${esc}such.ini"
grep -q "$esc" "$tmp/esc_file.err" && fail "an escape character reached stderr (file name)"
run esc_gains 2 gains --about "up${esc}" "$sc"
grep -q "$esc" "$tmp/esc_gains.err" && fail "an escape character reached stderr (gains)"

# --- one vocabulary for misuse ---------------------------------------------
run d_stats 2 describe --stats "$sc"
has d_stats.err "furuta-sim describe: option '--stats' does not go with describe"
has d_stats.err "Try 'furuta-sim describe --help'."
run d_out 2 describe -o "$tmp/x" "$sc"
has d_out.err "option '-o' does not go with describe"
run s_phidot 2 --phidot 1 "$sc"
has s_phidot.err "option '--phidot' does not go with a simulation"
run g_out 2 gains -o x "$sc"
has g_out.err "furuta-sim gains: option '-o' does not go with gains"
run i_set 2 identify --set a.b=1 x.csv
has i_set.err "furuta-sim identify: option '--set' does not go with identify"
run e_cutoff 2 equilibria --cutoff 3 "$sc"
has e_cutoff.err "option '--cutoff' does not go with equilibria"
run o_twice 2 -o "$tmp/a.csv" -o "$tmp/b.csv" "$sc"
has o_twice.err "option '-o' given twice"
run f_bad 2 --format xml "$sc"
has f_bad.err "--format must be csv or npy, not 'xml'"
run o_noarg 2 "$sc" -o
has o_noarg.err "option '-o' needs an argument"
run d_noscen 2 describe
has d_noscen.err "furuta-sim describe: no scenario given"
run d_help 0 describe --help
has d_help.out "Usage: furuta-sim"
run sets 0 --set output.dt=0.5 --set output.dt=0.25 "$sc"
[ "$(wc -l <"$tmp/sets.out")" -eq 6 ] || fail "--set twice: the last one does not win"

# --- exit status by the error's code --------------------------------------
# A overflows (delta = 1.7e308): the eigenvalue iteration does not
# converge, a numerical failure (3), not a usage error (2)
cat >"$tmp/huge.ini" <<'INI'
[model]
alpha = 1
beta = 1
gamma = 0.5
delta = 1.7e308
[solver]
t_end = 1
[output]
dt = 0.1
INI
run eig 3 linearize "$tmp/huge.ini"
has eig.err "the eigenvalues of A did not converge"
empty eig.out

# --- a saturation corner at the instant of a breakaway ------------------
co=$dir/coincide.ini
run coincide 0 --events "$tmp/co_ev.csv" "$co"
# both roots are reported at the breakaway, t = 0.015 / 0.008
grep -qx '1.875,0,1,breakaway' "$tmp/co_ev.csv" || fail "coincide: no breakaway at 1.875: $(cat "$tmp/co_ev.csv")"
grep -qx '1.875,1,1,saturate' "$tmp/co_ev.csv" || fail "coincide: the saturation at 1.875 was lost: $(cat "$tmp/co_ev.csv")"
# and u never exceeds u_max; after the breakaway it sits at u_max
awk -F, 'NR > 1 { if ($6 > 0.015) bad = bad " t=" $1 " u=" $6
                  if ($1 > 1.875 && $6 != 0.015) bad = bad " t=" $1 " u=" $6 " (not u_max)" }
         END { if (bad != "") { print bad; exit 1 } }' "$tmp/coincide.out" >"$tmp/co_bad" \
    || fail "coincide: u is not held at u_max = 0.015:$(cat "$tmp/co_bad")"

finish toolkit
