#!/bin/sh
# identify on what real rigs log (issue 13, item 4), end to end:
#
# 1. Simulated QUBE-like recordings made by gen_recording.py (an
#    integrator independent of furuta-sim's: scipy, the general rigid body
#    with beta_s != beta, Coulomb + viscous friction on both joints, a DC
#    motor driven by a +-7 V PRBS held 1-4 samples, 2048-count encoders):
#    several files at once (250 Hz and 500 Hz driven runs, two free swings
#    with the arm locked), volts with the motor from options or from a
#    scenario's [motor], a one-sample input delay estimated, a log without
#    time stamps sampled with jitter, an encoder glitch found and cut out,
#    logged velocities ignored, theta from hanging and in degrees refused
#    with the fix and read with it.
# 2. The real QUBE-Servo 3 free oscillation (tests/data/qube3, MIT; its
#    README derives w0^2 = 120.7 s^-2 from the period and Tc ~ 6e-6 N m
#    from the linear envelope): the pendulum's equation alone.
# 3. Misuse: a u column without a motor, a scenario without [motor],
#    unknown or conflicting parameters, homogeneous equations.
#
# Usage: real.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1
root=$2
gen=$root/tests/ident/gen_recording.py
qube=$root/tests/data/qube3/alpha_free_oscillation.csv
. "${0%/*}/../check.sh"

py=/usr/bin/python3
if ! "$py" -c 'import numpy, scipy' 2>/dev/null; then
    echo "SKIP: python3-numpy/python3-scipy not installed (tools/test installs them)"
    exit 77
fi

# check OUT TOLERANCE NSE KEY...: each KEY of the identify output OUT
# within the relative TOLERANCE of the generator's truth, and (NSE > 0)
# within NSE of its reported standard errors
check() {
    out=$1 tol=$2 nse=$3
    shift 3
    awk -v tol="$tol" -v nse="$nse" -v keys="$*" -v file="$out" '
        BEGIN {
            want["alpha"] = 4.0679e-4; want["beta"] = 1.3313e-4
            want["beta_s"] = 1.05e-4; want["gamma"] = 1.3158e-4
            want["delta"] = 0.015186; want["tau_c"] = 1.5e-3
            want["tau_v"] = 4e-4; want["tau_c_theta"] = 5e-5
            want["b_theta"] = 2e-5
            n = split(keys, k, " ")
        }
        /^\[/ { sec = $0 }
        { line = $0; sub(/^# /, "", line); split(line, kv, " = ") }
        # [pendulum_friction] tau_c and tau_v are tau_c_theta and b_theta
        sec == "[pendulum_friction]" && kv[1] == "tau_c" { kv[1] = "tau_c_theta" }
        sec == "[pendulum_friction]" && kv[1] == "tau_v" { kv[1] = "b_theta" }
        (kv[1] in want) { got[kv[1]] = kv[2] }
        (kv[1] ~ /^stderr\./) { se[substr(kv[1], 8)] = kv[2] }
        END {
            for (i = 1; i <= n; i++) {
                p = k[i]
                if (!(p in got)) { print file ": no " p; bad = 1; continue }
                err = (got[p] - want[p]) / want[p]
                z = se[p] > 0 ? (got[p] - want[p]) / se[p] : 0
                printf "%s: %s %+.3f %% (%+.2f standard errors)\n", file, p, 100 * err, z
                if (!(err <= tol && err >= -tol)) bad = 1
                if (nse > 0 && !(z <= nse && z >= -nse)) bad = 1
            }
            exit bad
        }' "$tmp/$out" >"$tmp/$out.errors" \
        || fail "$out: off by more than $tol or $nse standard errors: $(cat "$tmp/$out.errors")"
    cat "$tmp/$out.errors"
}

# ---- the recordings (four at a time on two cores) ---------------------------
"$py" "$gen" "$tmp/s1.csv" --seconds 30 --seed 1 &
"$py" "$gen" "$tmp/s2.csv" --seconds 30 --seed 2 --rate 500 --hold 8 &
"$py" "$gen" "$tmp/f1.csv" --arm-locked --seconds 15 --theta0 2.2 &
"$py" "$gen" "$tmp/f2.csv" --arm-locked --seconds 12 --theta0 4.0 --thetadot0 -1 &
wait
"$py" "$gen" "$tmp/s3.csv" --seconds 30 --seed 3 --delay 1 &
"$py" "$gen" "$tmp/s4.csv" --seconds 30 --seed 4 --no-time --jitter 2e-4 --velocities &
"$py" "$gen" "$tmp/f3.csv" --arm-locked --seconds 15 --theta0 2.2 --hanging --degrees &
wait
for f in s1 s2 s3 s4 f1 f2 f3; do
    test -s "$tmp/$f.csv" || fail "gen_recording.py did not make $f.csv"
done

motor="--motor R_m=8.4,k_t=0.042,k_m=0.042"

# ---- several files, volts, beta_s and the pendulum's friction ----------------
# driven runs at 250 and 500 Hz (each differentiated at its own rate) and
# two free swings (no phi, no input: the pendulum's equation only)
all="$tmp/s1.csv $tmp/s2.csv $tmp/f1.csv $tmp/f2.csv"
# The free swings are differentiated at --swing-cutoff 5 Hz (their content
# lies far below a driven run's): tau_c_theta's standard error 4.7 %,
# against 20 % at the driven runs' 15 Hz.
# shellcheck disable=SC2086
run stack 0 identify --min-speed 1 --swing-cutoff 5 --swing-eq-cutoff 1.5 \
    $motor --fit beta_s,tau_c_theta,b_theta $all
# issue 13's target, every parameter within 2 % and 3 standard errors,
# holds for the inertias. Over 13 seeds of s1/s2 (by hand, before the
# noise bias was subtracted and the swing cutoff existed): errors at
# most 0.61 %, |z| at most 2.7 (alpha 3.05 once). The friction's standard
# errors are 1.2 to 2.8 % (arm) and 8 to 21 % (pendulum, from 27 s of free
# swing at 2048 counts): 2 % is below what these recordings determine;
# measured at most 4.1 % (tau_c), 2.7 % (tau_v), 9.3 % (tau_c_theta),
# 7.4 % (b_theta), all within 2 standard errors.
check stack.out 0.02 3 alpha beta beta_s gamma delta
check stack.out 0.05 3 tau_c tau_v
check stack.out 0.1 3 tau_c_theta b_theta
has stack.out "^# recordings = 4$"
awk -F ' = ' '$1 == "# recording.1.sample_spacing" { a = $2 }
    $1 == "# recording.2.sample_spacing" { b = $2 }
    END { exit !(a > 0.004 - 1e-12 && a < 0.004 + 1e-12 && b > 0.002 - 1e-12 && b < 0.002 + 1e-12) }' \
    "$tmp/stack.out" || fail "the recordings' sample spacings are not 4 ms and 2 ms"
has stack.out "^# recording.3.equations.arm = 0$"
has stack.out "^beta_s = "
has stack.out "^\[pendulum_friction\]$"
has stack.out "^# stderr.tau_c_theta = "
# the motor from a scenario's [motor] (the QUBE-Servo 2 preset's constants)
# shellcheck disable=SC2086
run stack_sc 0 identify --min-speed 1 --swing-cutoff 5 --swing-eq-cutoff 1.5 \
    --scenario "$root/scenarios/qube-servo2.ini" \
    --fit beta_s,tau_c_theta,b_theta $all
grep -v '^# furuta-sim identify' "$tmp/stack.out" >"$tmp/a"
grep -v '^# furuta-sim identify' "$tmp/stack_sc.out" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || fail "--scenario and --motor with the same constants differ"
# the fitted fragment is a scenario (its [model] with beta_s, [friction])
{ sed -n '/^\[model\]/,$p' "$tmp/stack.out" | grep -v '^# '; \
  printf '[solver]\nt_end = 1\n'; } >"$tmp/frag.ini"
run frag 0 describe "$tmp/frag.ini"

# ---- furuta-sim's own recording: the rigid-body QUBE-Servo 2 preset -------
# J_pz = 1e-5 (so beta_s = beta - 1e-5), b_theta = 2e-5, Coulomb + viscous
# on the arm, its motor driven by a held (interpolation = hold) +-7 V PRBS,
# 2048-count encoders, 250 Hz; the motor's constants from the scenario.
"$py" - "$tmp/prbs.csv" <<'PY'
import sys
import numpy as np
rng = np.random.default_rng(7)
h = 0.004
n = int(40 / h) + 1
u = np.empty(n)
k = 0
while k < n:
    s = int(rng.integers(1, 5))
    u[k:k + s] = 7.0 if rng.random() < 0.5 else -7.0
    k += s
with open(sys.argv[1], "w") as f:
    f.write("t,u\n")
    for i in range(n):
        f.write("%.17g,%.17g\n" % (i * h, u[i]))
PY
{ sed -n '/^\[model\]/,/^\[initial\]/p' "$root/scenarios/qube-servo2.ini" \
      | sed '/^\[initial\]/d; s/^J_pz = 0$/J_pz = 1e-5\nb_theta = 2e-5/'
  printf '[friction]\nmodel = coulomb\ntau_c = 1.5e-3\ntau_v = 4e-4\n'
  printf '[initial]\ntheta = 3.141592653589793\n'
  printf '[input]\ntype = table\nfile = prbs.csv\ninterpolation = hold\n'
  sed -n '/^\[motor\]/,/^u_max/p' "$root/scenarios/qube-servo2.ini"
  printf '[solver]\nt_end = 40\n[output]\ndt = 0.004\ncolumns = t,phi,theta,u\nencoder_counts = 2048\n'
} >"$tmp/qube_e2e.ini"
run e2e_sim 0 "$tmp/qube_e2e.ini"
cp "$tmp/e2e_sim.out" "$tmp/e2e.csv"
run e2e 0 identify --min-speed 1 --scenario "$tmp/qube_e2e.ini" --fit beta_s,b_theta "$tmp/e2e.csv"
# the truth: the preset's lumped values (describe) with J_pz = 1e-5
"$bin" describe "$tmp/qube_e2e.ini" >"$tmp/e2e_describe" || fail "describe qube_e2e.ini"
# Every parameter within 3 standard errors; the inertias within 2 %, the
# arm's friction within 7 % (standard errors 2.5 % and 1.2 %); b_theta's
# standard error is 10 % (one driven run excites it weakly): no % bound.
awk -F ' = ' -v file=e2e.out '
    BEGIN { w["b_theta"] = 2e-5; w["tau_c"] = 1.5e-3; w["tau_v"] = 4e-4 }
    FNR == NR { if ($1 ~ /^# (alpha|beta|beta_s|gamma|delta)$/) w[substr($1, 3)] = $2; next }
    /^\[/ { sec = $0 }
    { line = $0; sub(/^# /, "", line); split(line, kv, " = ") }
    sec == "[pendulum_friction]" && kv[1] == "tau_v" { kv[1] = "b_theta" }
    (kv[1] in w) { got[kv[1]] = kv[2] }
    (kv[1] ~ /^stderr\./) { se[substr(kv[1], 8)] = kv[2] }
    END { for (k in w) { e = (got[k] - w[k]) / w[k]
              z = se[k] > 0 ? (got[k] - w[k]) / se[k] : 1e9
              printf "%s: %s %+.3f %% (%+.2f standard errors)\n", file, k, 100 * e, z
              tol = (k == "tau_c" || k == "tau_v") ? 0.07 : k == "b_theta" ? 1e9 : 0.02
              if (!(e < tol && e > -tol && z < 3 && z > -3)) bad = 1 }
          exit bad }' "$tmp/e2e_describe" "$tmp/e2e.out" >"$tmp/e2e.errors" \
    || fail "the QUBE preset's recording: $(cat "$tmp/e2e.errors")"
cat "$tmp/e2e.errors"

# ---- an input that acts a sample late ---------------------------------------
run late0 0 identify --min-speed 1 $motor --fit beta_s "$tmp/s3.csv"
has late0.err "residual RMS .* times what the noise explains"
has late0.err "an input delay"
run late 0 identify --min-speed 1 $motor --fit beta_s --delay auto "$tmp/s3.csv"
awk -F ' = ' '$1 == "# delay" { exit !($2 > 0.0035 && $2 < 0.0045) }' "$tmp/late.out" \
    || fail "the delay estimate is not one sample (4 ms): $(grep '^# delay' "$tmp/late.out")"
# (beta_s from this one 30 s run: +2.1 %, 2.3 standard errors)
check late.out 0.02 3 alpha beta gamma delta tau_c tau_v
run late_given 0 identify --min-speed 1 $motor --fit beta_s --delay 0.004 "$tmp/s3.csv"
check late_given.out 0.02 3 alpha beta gamma delta

# ---- no time stamps, samples taken with jitter; velocities logged ----------
refused no_t 2 "s4.csv:1: the header has no column 't'.*--rate HZ" \
    identify --min-speed 1 $motor "$tmp/s4.csv"
run jitter 0 identify --min-speed 1 $motor --fit beta_s --rate 250 "$tmp/s4.csv"
check jitter.out 0.02 3 alpha beta beta_s gamma delta
check jitter.out 0.05 3 tau_c tau_v
# the logged (backward-difference) velocities are not used: dropping them
# changes nothing
cut -d, -f1-3 "$tmp/s4.csv" >"$tmp/s4_novel.csv"
run novel 0 identify --min-speed 1 $motor --fit beta_s --rate 250 "$tmp/s4_novel.csv"
grep -v '^# \(furuta-sim identify\|recording.1 =\)' "$tmp/jitter.out" >"$tmp/a"
grep -v '^# \(furuta-sim identify\|recording.1 =\)' "$tmp/novel.out" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || fail "logged velocities changed the result"

# ---- an encoder glitch: 20 counts in one row --------------------------------
awk -F, 'BEGIN { OFS = "," } NR == 3001 { $3 = $3 + 20 * 6.283185307179586 / 2048 } { print }' \
    "$tmp/s1.csv" >"$tmp/glitch.csv"
run glitch 0 identify --min-speed 1 $motor --fit beta_s "$tmp/glitch.csv"
has glitch.err "glitch.csv:3001: theta jumps by [0-9]* counts in one step, 3[0-9] counts off"
has glitch.err "glitch.csv:3002: theta jumps by -[0-9]* counts in one step, 3[0-9] counts off"
has glitch.out "^# recording.1.jumps = 2$"
has glitch.out "^# recording.1.segments = 2$"
check glitch.out 0.02 0 alpha beta beta_s gamma delta

# ---- conventions: theta from hanging, degrees --------------------------------
pend="--pendulum-only --fix beta=1.3313e-4 --fit tau_c_theta,b_theta"
# shellcheck disable=SC2086
refused deg 3 "" identify $pend "$tmp/f3.csv"
has deg.err "look like degrees (--degrees)\|theta is near 0 most of the time"
# shellcheck disable=SC2086
refused hanging 3 "--theta-zero hanging" identify $pend --degrees "$tmp/f3.csv"
# shellcheck disable=SC2086
run conv 0 identify $pend --degrees --theta-zero hanging "$tmp/f3.csv"
# shellcheck disable=SC2086
run conv_ref 0 identify $pend "$tmp/f1.csv"
awk -F ' = ' 'FNR == 1 { f++ } $1 == "delta" { d[f] = $2 }
    END { r = d[1] / d[2] - 1; exit !(r < 1e-9 && r > -1e-9) }' \
    "$tmp/conv.out" "$tmp/conv_ref.out" || fail "degrees from hanging read otherwise than radians from upright"
check conv_ref.out 0.005 3 delta

# ---- the real QUBE-Servo 3 free oscillation ----------------------------------
# beta fixed at the published m_p L_p^2 / 3; from the release (11.0 s) to
# the end of the free decay (41 s; then it sits within +-1 count);
# the encoder's zero a count off the rest (README: "the true rest is about
# -1 count") is fitted as theta_offset.
real="--pendulum-only --fix beta=1.324e-4 --trim-start 11.1 --trim-end 6.7"
# shellcheck disable=SC2086
run qube 0 identify $real --fit tau_c_theta,theta_offset "$qube"
# delta / beta against w0^2 = (2 pi / T)^2 = 120.7 s^-2 from the period
# (T = 0.5720 +- 0.0032 s over 87 cycles: the mean's error is 0.06 %, so
# 0.12 % in w0^2; Coulomb friction does not change a linear oscillator's
# period, the amplitude correction is below 0.1 %): within 3 reported
# standard errors plus that 0.12 %, and those below 0.5 %
awk -F ' = ' '$1 == "delta" { d = $2 } $1 == "# stderr.delta" { s = $2 }
    END { r = d / 1.324e-4; e = s / 1.324e-4
          printf "delta/beta = %.2f s^-2, standard error %.2f\n", r, e
          b = 3 * e + 0.0012 * 120.7
          exit !(e < 0.005 * r && r > 120.7 - b && r < 120.7 + b) }' "$tmp/qube.out" \
    || fail "delta/beta is not the period's 120.7 s^-2: $(grep 'delta' "$tmp/qube.out")"
# Tc against the README's envelope figure: 6.2e-6 N m for delta = 0.01510,
# i.e. 6.56e-6 N m for this delta (the envelope gives Tc / delta): within 3
# reported standard errors, and those below 3e-6 N m
awk -F ' = ' '/^\[/ { sec = $0 }
    sec == "[pendulum_friction]" && $1 == "tau_c" { t = $2 }
    $1 == "# stderr.tau_c_theta" { s = $2 }
    END { printf "tau_c_theta = %.3g N m, standard error %.2g\n", t, s
          d = t - 6.56e-6; exit !(s > 0 && s < 3e-6 && d < 3 * s && d > -3 * s) }' \
    "$tmp/qube.out" || fail "the pendulum's Coulomb friction is off: $(grep 'tau_c_theta' "$tmp/qube.out")"
# the offset: one count (2 pi / 2048 = 0.00307 rad) within a half
awk -F ' = ' '$1 == "# theta_offset" { exit !($2 > 0.0015 && $2 < 0.0046) }' "$tmp/qube.out" \
    || fail "theta_offset is not one count: $(grep 'theta_offset' "$tmp/qube.out")"
# without the offset the residual is far above the noise: a term missing
# shellcheck disable=SC2086
run qube_nooff 0 identify $real --fit tau_c_theta "$qube"
has qube_nooff.err "pendulum's equation's residual RMS .* times what the noise explains"
# row 2 alone is homogeneous: it fixes ratios only
refused homogeneous 3 "homogeneous.*--fix beta=VALUE" identify --pendulum-only --trim-start 11.1 "$qube"

# ---- misuse -------------------------------------------------------------------
refused u_no_motor 2 "s1.csv:1: the header has a column 'u' (the motor's voltage) but no 'tau_u'" \
    identify "$tmp/s1.csv"
printf '[model]\nalpha = 1\nbeta = 1\ngamma = 0.1\ndelta = 1\n[solver]\nt_end = 1\n' >"$tmp/nomotor.ini"
refused sc_no_motor 2 "nomotor.ini has no \[motor\] section" \
    identify --scenario "$tmp/nomotor.ini" "$tmp/s1.csv"
refused fix_unknown 2 "unknown parameter 'zeta'" identify --fix zeta=1 "$tmp/s1.csv"
refused fix_syntax 2 "expected KEY=VALUE" identify --fix beta "$tmp/s1.csv"
refused fix_negative 2 "--fix tau_c needs a number >= 0" identify --fix tau_c=-1 "$tmp/s1.csv"
refused fix_fit 2 "beta_s both fixed (--fix) and fitted (--fit)" \
    identify --fix beta_s=1e-4 --fit beta_s "$tmp/s1.csv"
refused fit_unknown 2 "--fit 'b_phi': unknown parameter" identify --fit b_phi "$tmp/s1.csv"
refused motor_bad 2 "--motor 'R_m=8.4': k_t missing" identify --motor R_m=8.4 "$tmp/s1.csv"
refused motor_twice 2 "the motor given twice" identify $motor --scenario x.ini "$tmp/s1.csv"
refused delay_bad 2 "--delay needs a number >= 0" identify --delay -1 "$tmp/s1.csv"
refused theta_zero_bad 2 "--theta-zero 'down': expected up or hanging" \
    identify --theta-zero down "$tmp/s1.csv"
refused rate_and_t 2 "s1.csv:1: the header has a column 't', and --rate was given" \
    identify $motor --rate 250 "$tmp/s1.csv"

finish "identify on real-rig recordings"
