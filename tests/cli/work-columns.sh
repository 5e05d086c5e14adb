#!/bin/sh
# The work columns and [pendulum_friction] through the real binary:
# - selecting work_f, work_u (and the pendulum's columns) changes no byte of
#   the other columns, of the event rows or of --events: they are
#   integrated along the solver's interpolant, not as states;
# - the balance energy - energy(0) = work_u - work_f holds to 2e-9 J in
#   runs with friction on one joint, the other, or both;
# - describe of a scenario with [pendulum_friction] gives the same run, and
#   [pendulum_friction] model = viscous, tau_v = X is the run of b_theta = X;
# - --events names the pendulum joint's switches.
#
#     work-columns.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1 src=$2
. "$src/tests/check.sh"

base=t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy
for f in scenarios/lund-release.ini scenarios/sine-stickslip.ini \
         scenarios/lund-balance-stiction.ini scenarios/lund-karnopp.ini \
         tests/regression/both-joints-stickslip.ini; do
    n=$(basename "$f" .ini)
    run "$n-base" 0 --set output.columns=$base --set output.events=true \
        --events "$tmp/$n-base.ev" "$src/$f"
    run "$n-work" 0 --set output.columns=$base,work_f,work_u,tau_f_theta,mode_theta \
        --set output.events=true --events "$tmp/$n-work.ev" "$src/$f"
    cut -d, -f1-9 "$tmp/$n-work.out" | cmp -s - "$tmp/$n-base.out" ||
        fail "$n: selecting the work columns changed the other columns"
    cmp -s "$tmp/$n-work.ev" "$tmp/$n-base.ev" ||
        fail "$n: selecting the work columns changed the events"
    # columns 9 energy, 10 work_f, 11 work_u
    awk -F, -v n="$n" 'NR == 2 { e0 = $9 }
        NR > 1 { b = $9 - e0 - $11 + $10; if (b < 0) b = -b; if (b > m) m = b }
        END { if (!(m < 2e-9)) { print n ": energy balance off by " m; exit 1 } }' \
        "$tmp/$n-work.out" || fail "$n: energy - energy(0) != work_u - work_f"
done

for f in tests/regression/both-stuck-ramp.ini \
         tests/regression/pendulum-coulomb-decay.ini; do
    n=$(basename "$f" .ini)
    run "$n" 0 "$src/$f"
    run "$n-describe" 0 describe "$src/$f"
    has "$n-describe.out" '^\[pendulum_friction\]'
    "$bin" - <"$tmp/$n-describe.out" >"$tmp/$n-again.out" 2>"$tmp/$n-again.err" ||
        fail "$n: the described scenario does not run"
    cmp -s "$tmp/$n.out" "$tmp/$n-again.out" ||
        fail "$n: describe's scenario gives another run"
done

# --events names the joint: the arm's causes as before, the pendulum's
# with _theta and its mode codes; at one instant the arm's line first
run events 0 --events "$tmp/ramp.ev" "$src/tests/regression/both-stuck-ramp.ini"
sed -n 2,3p "$tmp/ramp.ev" >"$tmp/ramp-first.ev"
printf '1.5,0,1,breakaway\n1.5,0,1,breakaway_theta\n' |
    cmp -s - "$tmp/ramp-first.ev" ||
    fail "both-stuck-ramp: the first events are $(tr '\n' ' ' <"$tmp/ramp-first.ev")"
has ramp.ev ',1,0,stick_theta$'

f=$src/tests/regression/pendulum-coulomb-decay.ini
run viscous-section 2 --set pendulum_friction.model=viscous \
    --set pendulum_friction.tau_c=0 --set pendulum_friction.tau_s=0 "$f"
has viscous-section.err 'key not used by model = viscous'
sed '/^\[pendulum_friction\]/,/^$/d' "$f" >"$tmp/no-section.ini"
printf '[pendulum_friction]\nmodel = viscous\ntau_v = 0.0002\n' >"$tmp/viscous.ini"
cat "$tmp/no-section.ini" "$tmp/viscous.ini" >"$tmp/with-section.ini"
run with-section 0 "$tmp/with-section.ini"
run with-b-theta 0 --set model.b_theta=0.0002 "$tmp/no-section.ini"
cmp -s "$tmp/with-section.out" "$tmp/with-b-theta.out" ||
    fail "[pendulum_friction] viscous tau_v is not the run of b_theta"
run both-names 2 --set model.b_theta=0.0002 "$tmp/with-section.ini"
has both-names.err 'b_theta given together with \[pendulum_friction\]'
empty both-names.out

finish work-column
