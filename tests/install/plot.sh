#!/usr/bin/env bash
# Test 'plot' (suite tools): tools/plot on the built binary's output.
#  - a shipped scenario (lund-release, with its events) gives a non-empty,
#    valid PNG of the requested size (signature and IHDR checked), and an
#    SVG that parses as XML; --small gives a PNG too;
#  - a CSV with only some columns, in another order, is plotted, and the
#    missing columns are named;
#  - bad input (a missing file, a file without a header, no `t` column, a
#    bad events file, an unknown output type) fails with status 2, a clear
#    message and no plot.
# tools/plot installs gnuplot-nox itself when it is missing.
#
# Usage: plot.sh SOURCE_DIR FURUTA_SIM
set -euo pipefail

src=$1 exe=$2
plot=$src/tools/plot

fail=0
say() { printf '%s\n' "$*" >&2; }
bad() { say "FAIL: $*"; fail=1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/furuta-plot-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# png_ok FILE WIDTH HEIGHT: the PNG signature, then an IHDR of that size.
png_ok() {
    local head
    head=$(od -An -tx1 -N24 "$1" | tr -d ' \n')
    [ "${head:0:16}" = 89504e470d0a1a0a ] || { say "$1: no PNG signature ($head)"; return 1; }
    [ "${head:24:8}" = 49484452 ] || { say "$1: no IHDR chunk"; return 1; }
    if [ $((16#${head:32:8})) -ne "$2" ] || [ $((16#${head:40:8})) -ne "$3" ]; then
        say "$1: not ${2}x$3"
        return 1
    fi
    [ "$(wc -c <"$1")" -gt 10000 ] || { say "$1: suspiciously small"; return 1; }
}

# --- a shipped scenario -------------------------------------------------
"$exe" --events "$tmp/events.csv" -o "$tmp/release.csv" \
    "$src/scenarios/lund-release.ini"
if "$plot" "$tmp/release.csv" --events "$tmp/events.csv" -o "$tmp/release.png" \
        2>"$tmp/err"; then
    png_ok "$tmp/release.png" 1500 1000 || bad "lund-release: not a valid PNG"
    grep -q 'wrote' "$tmp/err" || bad "lund-release: tools/plot did not say what it wrote"
else
    bad "tools/plot on lund-release failed: $(cat "$tmp/err")"
fi
# the default name: beside the CSV
"$plot" "$tmp/release.csv" 2>"$tmp/err" || bad "tools/plot without -o failed: $(cat "$tmp/err")"
png_ok "$tmp/release.png" 1500 1000 || bad "tools/plot without -o: no release.png"

"$plot" "$tmp/release.csv" --small --size 900,600 -o "$tmp/small.png" 2>"$tmp/err" ||
    bad "tools/plot --small failed: $(cat "$tmp/err")"
png_ok "$tmp/small.png" 900 600 || bad "tools/plot --small: not a valid 900x600 PNG"

"$plot" "$tmp/release.csv" -o "$tmp/release.svg" 2>"$tmp/err" ||
    bad "tools/plot to SVG failed: $(cat "$tmp/err")"
python3 -c '
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag.endswith("svg"), root.tag
assert len(list(root.iter())) > 100
' "$tmp/release.svg" || bad "tools/plot: the SVG does not parse"

# --- some columns, in another order ---------------------------------------
"$exe" --set output.columns=theta,mode,t,tau_f "$src/scenarios/sine-stickslip.ini" \
    >"$tmp/some.csv"
if "$plot" "$tmp/some.csv" -o "$tmp/some.png" 2>"$tmp/err"; then
    png_ok "$tmp/some.png" 1500 1000 || bad "some columns: not a valid PNG"
    grep -q 'no column .*phi' "$tmp/err" || bad "some columns: the missing ones are not named: $(cat "$tmp/err")"
    grep -q 'phase portrait needs theta and thetadot' "$tmp/err" ||
        bad "some columns: no word about the phase portrait"
else
    bad "tools/plot on some columns failed: $(cat "$tmp/err")"
fi

# --- bad input ----------------------------------------------------------
printf '0,1.5,0\n0.01,1.6,0\n' >"$tmp/nohead.csv"
printf 'phi,theta\n0,1\n' >"$tmp/no-t.csv"
: >"$tmp/empty.csv"
# expect_bad MESSAGE ARGS...: status 2, MESSAGE on stderr, no plot.
expect_bad() {
    local msg=$1 status=0
    shift
    rm -f "$tmp/bad.png"
    "$plot" "$@" -o "$tmp/bad.png" >"$tmp/out" 2>"$tmp/err" || status=$?
    [ "$status" -eq 2 ] || bad "tools/plot $*: status $status, not 2"
    grep -q -- "$msg" "$tmp/err" || bad "tools/plot $*: no '$msg' in: $(cat "$tmp/err")"
    [ ! -e "$tmp/bad.png" ] || bad "tools/plot $*: wrote a plot"
    [ ! -s "$tmp/out" ] || bad "tools/plot $*: wrote on stdout"
}
expect_bad 'missing.csv: no such file' "$tmp/missing.csv"
expect_bad 'no header line' "$tmp/nohead.csv"
expect_bad 'empty' "$tmp/empty.csv"
expect_bad "no column 't'" "$tmp/no-t.csv"
expect_bad 'not t,from_mode,to_mode,cause' "$tmp/release.csv" --events "$tmp/release.csv"
expect_bad 'no such readable file' "$tmp/release.csv" --events "$tmp/none.csv"
status=0
"$plot" "$tmp/release.csv" -o "$tmp/plot.pdf" 2>"$tmp/err" || status=$?
if [ "$status" -ne 2 ] || ! grep -q 'must end in .png or .svg' "$tmp/err"; then
    bad "tools/plot -o plot.pdf: status $status: $(cat "$tmp/err")"
fi

[ "$fail" -eq 0 ] || exit 1
echo "plot: PNG and SVG plots drawn; bad input refused"
