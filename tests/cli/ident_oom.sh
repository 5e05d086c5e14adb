#!/bin/sh
# identify out of memory: under a 100 MB address-space limit (ulimit -v),
# DATA streamed on stdin without end (rows of zeros, until furuta-sim stops
# reading) must end in the documented refusal, `<stdin>:LINE: out of
# memory` with exit status 1 and nothing on stdout, not a crash. Written
# for a mutant of tools/mutants that survived: the reader's failed
# realloc reported as success (ident.c), which then wrote past its columns.
# Skips (77) where the binary cannot run under the limit (ASan reserves
# terabytes of address space) or the shell has no ulimit -v.
# Usage: ident_oom.sh FURUTA_SIM
set -u
bin=$1
. "${0%/*}/../check.sh"

limit_kib=100000
if ! (ulimit -v "$limit_kib" && "$bin" --version) >/dev/null 2>&1; then
    echo "cannot run $bin under ulimit -v $limit_kib: skipped"
    exit 77
fi
# The status of the pipeline is furuta-sim's (the last command): awk ends
# by SIGPIPE once furuta-sim has stopped reading, and that is expected.
(
    ulimit -v "$limit_kib"
    awk 'BEGIN { print "t,phi,theta,tau_u"
                 for (i = 0; i < 100000000; i++) printf "%d,0,0,0\n", i }' |
        "$bin" identify - >"$tmp/oom.out" 2>"$tmp/oom.err"
)
got=$?
[ "$got" -eq 1 ] || fail "exit status $got, want 1 ($(head -c 300 "$tmp/oom.err"))"
grep -Eq '^<stdin>:[0-9]+: out of memory$' "$tmp/oom.err" ||
    fail "stderr is not '<stdin>:LINE: out of memory': $(head -c 300 "$tmp/oom.err")"
empty oom.out
finish ident-oom
