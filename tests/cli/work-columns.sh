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
         tests/regression/both-joints-stickslip.ini \
         tests/regression/karnopp-pendulum-stiction.ini \
         tests/regression/karnopp-pendulum-push.ini; do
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

# karnopp's arm on a band edge when the pendulum sticks (its tau_s raised
# to 0.01): the edge's holding friction becomes tau_u, the band's friction
# too, so the field inside neither pushes out nor in and the band takes the
# arm at phidot = eps exactly (band_enter at the pendulum's stick_theta);
# it stays there exactly until |tau_u| reaches tau_s (band_push), and the
# band's exit at -eps is then located (band_exit). Energy balance as above.
f=$src/tests/regression/karnopp-pendulum-stiction.ini
run edge-stick 0 --set pendulum_friction.tau_s=0.01 \
    --set output.columns=$base,work_f,work_u --events "$tmp/edge.ev" "$f"
awk -F, 'NR > 1 { t[NR] = $1; c[NR] = $4 }
    END { for (i = 2; i < NR; i++)
              if (c[i] == "band_enter" && c[i + 1] == "stick_theta" &&
                  t[i] == t[i + 1] && c[i + 2] == "band_push" &&
                  c[i + 3] == "band_exit") {
                  print t[i], t[i + 2]; exit 0 }
          exit 1 }' "$tmp/edge.ev" >"$tmp/edge.when" ||
    fail "edge-stick: no band_enter at a stick_theta then band_push, band_exit: $(head -c 600 "$tmp/edge.ev")"
read -r t_in t_push <"$tmp/edge.when"
awk -F, -v a="$t_in" -v b="$t_push" 'NR > 1 && $1 > a && $1 < b && $3 != 0.02 { print $1, $3; exit 1 }' \
    "$tmp/edge-stick.out" || fail "edge-stick: phidot leaves eps = 0.02 inside the band before band_push"
awk -F, 'NR == 2 { e0 = $9 }
    NR > 1 { b = $9 - e0 - $11 + $10; if (b < 0) b = -b; if (b > m) m = b }
    END { if (!(m < 2e-9)) { print "energy balance off by " m; exit 1 } }' \
    "$tmp/edge-stick.out" || fail "edge-stick: energy - energy(0) != work_u - work_f"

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
