#!/bin/sh
# What loading computes: nothing only a run needs. On a multisine as long
# as the loader allows (long-multisine.ini), describe, equilibria,
# linearize and gains succeed and print what they print for a 1 s run
# (the extrema over the run, which only a run needs, are not computed;
# tests/analytic/test_resolve.c checks that in the library); a run of it
# shortened by --set works. One key more is refused at load time, by the
# limit check alone. A designed feedback describes its poles, not gains.
# Usage: lazy.sh FURUTA_SIM DIR   (DIR holds long-multisine.ini)
set -u
bin=$1
dir=$2
. "${0%/*}/../check.sh"

sc=$dir/long-multisine.ini
poles="--about upright --omega1 10 --zeta1 0.7 --omega2 5 --zeta2 0.9"

run describe 0 describe "$sc"
has describe.out "^t_end = 312500$"
has describe.out "^type = multisine$"
empty describe.err
run describe1 0 describe --set solver.t_end=1 "$sc"
grep -v '^t_end = ' "$tmp/describe.out" >"$tmp/describe.rest"
grep -v '^t_end = ' "$tmp/describe1.out" >"$tmp/describe1.rest"
cmp -s "$tmp/describe.rest" "$tmp/describe1.rest" \
    || fail "describe: differs from the 1 s one beyond t_end"
run again 0 describe - <"$tmp/describe.out"
cmp -s "$tmp/describe.out" "$tmp/again.out" \
    || fail "describe: its output does not describe back to itself"

for cmd in equilibria linearize gains; do
    args=
    [ "$cmd" = gains ] && args=$poles
    [ "$cmd" = linearize ] && args="--about upright"
    # shellcheck disable=SC2086
    run "$cmd" 0 "$cmd" $args "$sc"
    # shellcheck disable=SC2086
    run "${cmd}1" 0 "$cmd" $args --set solver.t_end=1 "$sc"
    cmp -s "$tmp/$cmd.out" "$tmp/${cmd}1.out" \
        || fail "$cmd: differs from the 1 s run's"
    empty "$cmd.err"
done
has gains.out "^gains = "

# a run of it, shortened: its rows
run short 0 --set solver.t_end=0.5 --set output.dt=0.125 "$sc"
[ "$(grep -vc '^[#t]' "$tmp/short.out")" -eq 5 ] \
    || fail "short run: $(grep -vc '^[#t]' "$tmp/short.out") rows, want 5"

# the limit is a load-time check, for every command
run over 2 describe --set solver.t_end=312500.5 "$sc"
has over.err "frequencies up to 16 Hz with t_end = 312500.5: more than 1e+07 extrema"
empty over.out

# a designed feedback: describe writes the poles, not gains (L is
# computed when a run starts)
cat >"$tmp/fb.ini" <<'EOT'
[model]
alpha = 0.0033472
beta = 0.003885234375
gamma = 0.002487890625
delta = 0.097624828125
[initial]
theta = 0.05
[input]
type = feedback
omega1 = 10
zeta1 = 0.7
omega2 = 5
zeta2 = 0.9
[motor]
R_m = 8.4
k_t = 0.042
k_m = 0.042
[solver]
t_end = 0.5
EOT
run fb 0 describe "$tmp/fb.ini"
has fb.out "^omega1 = 10$"
grep -q '^gains' "$tmp/fb.out" && fail "describe: gains for a designed feedback"

finish lazy
