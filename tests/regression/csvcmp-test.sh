#!/bin/sh
# Tests tools/csvcmp as a program, on files written here: exit status and the
# report's content for matches, differences and malformed input.
#
#     csvcmp-test.sh CSVCMP
set -u

csvcmp=$1
# meson may hand the path relative to the build directory; we cd away below.
case $csvcmp in
    /*) ;;
    *) csvcmp=$(pwd)/$csvcmp ;;
esac
dir=$(mktemp -d "${TMPDIR:-/tmp}/csvcmp-test.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
failures=0 checks=0

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# expect STATUS FRAGMENT ARGS...: csvcmp ARGS exits with STATUS and its
# stdout+stderr contains FRAGMENT (empty FRAGMENT: anything).
expect() {
    want=$1 fragment=$2
    shift 2
    checks=$((checks + 1))
    "$csvcmp" "$@" >"$dir/out" 2>&1
    got=$?
    if [ "$got" -ne "$want" ]; then
        fail "csvcmp $*: exit status $got, expected $want"
        sed 's/^/    /' "$dir/out"
    elif [ -n "$fragment" ] && ! grep -qF -- "$fragment" "$dir/out"; then
        fail "csvcmp $*: output lacks '$fragment'"
        sed 's/^/    /' "$dir/out"
    fi
}

cd "$dir" || exit 1

cat >ref.csv <<'CSV'
t,phi,phidot,mode
0,0,0,0
0.01,0.5,-1.25,1
0.02,1.0000000000000000,3.5e-12,-1
CSV
cp ref.csv same.csv
printf 't,phi,phidot,mode\r\n0,0,0,0\r\n0.01,0.5,-1.25,1\r\n0.02,1,3.5e-12,-1\r\n' >crlf.csv
# within the default tolerances (rtol 1e-8, atol 1e-10)
sed 's/^0.01,0.5,/0.01,0.500000001,/' ref.csv >close.csv
# beyond them: data row 2 (line 3), column phidot
sed 's/-1.25/-1.2500001/' ref.csv >perturbed.csv
sed '1s/phidot/thetadot/' ref.csv >header.csv
sed '$d' ref.csv >short.csv
sed '3s/,1$//' ref.csv >ragged.csv
{ cat ref.csv; echo; } >blankline.csv
{ cat ref.csv; echo '0.03,1'; } >raggedtail.csv
sed '3s/0.5/0.5.1/' ref.csv >malformed.csv
sed '3s/0.5/0x10/' ref.csv >hex.csv
sed '3s/0.5/1e400/' ref.csv >overflow.csv
sed '3s/,1$/,stuck/' ref.csv >text.csv
: >empty.csv
# non-finite cells (the simulator never writes them, but a comparison tool
# must not call NaN different from itself, nor -inf equal to anything)
printf 't,x\n0,-nan\n' >nan.csv
printf 't,x\n0,-inf\n' >inf.csv
printf 't,x\n0,5\n' >five.csv

expect 0 "" ref.csv same.csv
expect 0 "" ref.csv crlf.csv
expect 0 "" crlf.csv ref.csv
expect 0 "" ref.csv close.csv
expect 0 "" empty.csv empty.csv
expect 0 "" ref.csv - <same.csv
expect 0 "max|diff|" --verbose ref.csv close.csv
expect 0 "" nan.csv nan.csv
# event-aware mode: a switch 2e-10 s either side of the row t = 2 flips
# that row's mode; the events match within --event-tol, and the row near
# them lies within the reference's tube over that window
printf 't,x,mode\n0,0,0\n1,0,0\n2,0,0\n3,1,1\n4,2,1\n' >ev-ref.csv
printf 't,x,mode\n0,0,0\n1,0,0\n2,0,1\n3,1,1\n4,2,1\n' >ev-cand.csv
printf 't,x,mode\n0,0,0\n1,0,0\n2,1.5,1\n3,1,1\n4,2,1\n' >ev-far.csv
printf 't,from_mode,to_mode,cause\n2.0000000001,0,1,breakaway\n' >ev-a.csv
printf 't,from_mode,to_mode,cause\n1.9999999999,0,1,breakaway\n' >ev-b.csv
printf 't,from_mode,to_mode,cause\n1.9999999999,0,-1,breakaway\n' >ev-c.csv
printf 't,from_mode,to_mode,cause\n1.99,0,1,breakaway\n' >ev-d.csv
printf 't,from_mode,to_mode,cause\n' >ev-none.csv
expect 1 "column 'mode'" ev-ref.csv ev-cand.csv
expect 0 "" --events ev-a.csv ev-b.csv ev-ref.csv ev-cand.csv
expect 1 "column 'x'" --events ev-a.csv ev-b.csv ev-ref.csv ev-far.csv
expect 1 "events differ: event 1" --events ev-a.csv ev-c.csv ev-ref.csv ev-cand.csv
expect 1 "events differ: event 1" --events ev-a.csv ev-d.csv ev-ref.csv ev-cand.csv
expect 0 "" --events ev-a.csv ev-d.csv --event-tol 0.1 ev-ref.csv ev-cand.csv
expect 1 "reference has 1, candidate 0" --events ev-a.csv ev-none.csv ev-ref.csv ev-cand.csv
expect 2 "needs REF_EVENTS CAND_EVENTS" ev-ref.csv ev-cand.csv --events ev-a.csv
expect 2 "not an events file" --events ev-ref.csv ev-b.csv ev-ref.csv ev-cand.csv
expect 0 "" inf.csv inf.csv
expect 1 "column 'x'" inf.csv five.csv
expect 1 "column 'x'" five.csv inf.csv
expect 1 "column 'x'" nan.csv five.csv

expect 1 "data row 2 (line 3, t = 0.01), column 'phidot'" ref.csv perturbed.csv
expect 1 "reference -1.25" ref.csv perturbed.csv
expect 1 "candidate -1.2500001" ref.csv perturbed.csv
expect 1 "1 cells out of tolerance" ref.csv perturbed.csv
expect 0 "" --rtol 1e-6 ref.csv perturbed.csv
expect 0 "" --rtol=1e-6 ref.csv perturbed.csv
expect 0 "" --col phidot=1e-6,0 ref.csv perturbed.csv
expect 1 "column 'phidot'" --col phi=1e-6,0 ref.csv perturbed.csv
expect 1 "column 'phi'" --rtol 0 --atol 0 ref.csv close.csv
expect 1 "headers differ" ref.csv header.csv
expect 1 "reference 'phidot', candidate 'thetadot'" ref.csv header.csv
expect 1 "reference has 3 data rows, candidate 2" ref.csv short.csv
expect 1 "reference has 2 data rows, candidate 3" short.csv ref.csv
expect 1 "column 'mode'" ref.csv text.csv
expect 1 "is empty" ref.csv empty.csv
expect 1 "is empty" empty.csv ref.csv

expect 2 "ragged.csv:3: ragged row" ref.csv ragged.csv
expect 2 "ragged.csv:3: ragged row" ragged.csv ref.csv
expect 2 "blankline.csv:5: ragged row" ref.csv blankline.csv
expect 2 "raggedtail.csv:5: ragged row" ref.csv raggedtail.csv
expect 2 "malformed number '0.5.1'" ref.csv malformed.csv
expect 2 "malformed number '0x10'" ref.csv hex.csv
expect 2 "malformed number '1e400'" ref.csv overflow.csv
expect 2 "missing.csv" ref.csv missing.csv
expect 2 "missing.csv" missing.csv ref.csv
expect 2 "expected REFERENCE and CANDIDATE" ref.csv
expect 2 "too many arguments" ref.csv same.csv same.csv
expect 2 "unknown option" --tolerance 1 ref.csv same.csv
expect 2 "--rtol needs a value" --rtol
expect 2 "not a number" --rtol -1 ref.csv same.csv
expect 2 "not a number" --atol nan ref.csv same.csv
expect 2 "NAME=RTOL,ATOL" --col phi=1e-6 ref.csv same.csv
expect 2 "no such column" --col psi=1e-6,0 ref.csv same.csv
expect 0 "Usage:" --help

# A long line (100000 columns) and a long file (20000 rows).
awk 'BEGIN { for (i = 0; i < 100000; i++) printf "%sc%d", i ? "," : "", i;
             print ""; for (i = 0; i < 100000; i++) printf "%s%d.5", i ? "," : "", i;
             print "" }' >wide.csv
sed '2s/99999.5$/99999.6/' wide.csv >wide2.csv
expect 0 "" wide.csv wide.csv
expect 1 "column 'c99999'" wide.csv wide2.csv
awk 'BEGIN { print "t,x"; for (i = 0; i < 20000; i++) print i / 100 "," i * i }' >long.csv
sed '$s/,.*/,1/' long.csv >long2.csv
expect 0 "" long.csv long.csv
expect 1 "data row 20000 (line 20001" long.csv long2.csv

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
