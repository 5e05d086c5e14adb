#!/bin/sh
# furuta-sim identify end to end, and the scenario keys it relies on
# (chirp and multisine inputs, [output] encoder_counts, noise_std, seed).
#
# Round trips: the Lund rig (Table 1) with Coulomb + viscous friction
# (tau_c = 0.01 N m, tau_v = 0.001 N m s/rad), hanging, driven by the chirp
# of scenarios/identification.ini, is simulated and identified; every
# parameter must come back within 1 % from exact angles (also with
# irregular time stamps, and with a multisine instead of the chirp) and
# within 5 % from 2048-count encoders with 0.001 rad of noise (the shipped
# scenario as it is). The identified [model] and [friction] pasted into a
# scenario must run, and re-simulate the recording closely. Unexcited data
# (the arm held, no torque, too weak a torque for the noise) must be
# refused with status 3, bad DATA and bad options with status 2, always
# with a message on stderr and nothing on stdout.
#
# Usage: cli.sh FURUTA_SIM CSVCMP SOURCE_ROOT
set -u
bin=$1
csvcmp=$2
root=$3
scenario=$root/scenarios/identification.ini
. "${0%/*}/../check.sh"

# refused NAME STATUS PATTERN ARGS...: status, nothing on stdout, PATTERN
# on stderr
# within FILE TOLERANCE: every identified parameter of FILE within the
# relative TOLERANCE of the simulated truth (Table 1 lumped by eq. 17)
within() {
    awk -F ' = ' -v tol="$2" -v file="$1" '
        BEGIN {
            want["alpha"] = 0.0033472; want["beta"] = 0.003885234375
            want["gamma"] = 0.002487890625; want["delta"] = 0.097624828125
            want["tau_c"] = 0.01; want["tau_v"] = 0.001
        }
        ($1 in want) {
            got[$1] = $2
            err = ($2 - want[$1]) / want[$1]
            printf "%s: %s %+.3f %%\n", file, $1, 100 * err
            if (!(err <= tol && err >= -tol)) bad = 1
        }
        END {
            for (k in want) if (!(k in got)) { print file ": no " k; bad = 1 }
            exit bad
        }' "$tmp/$1" >"$tmp/$1.errors" \
        || fail "$1: a parameter is off by more than $2: $(cat "$tmp/$1.errors")"
    cat "$tmp/$1.errors"
}

# a scenario file from scenarios/identification.ini with SED applied
variant() {
    sed "$2" "$scenario" >"$tmp/$1.ini"
}

exact="--set output.encoder_counts=0 --set output.noise_std=0 --set output.precision=17"

# ---- help and misuse ------------------------------------------------------
run help 0 identify --help
has help.out "Usage: furuta-sim identify"
empty help.err
run help_main 0 --help
has help_main.out "furuta-sim identify"

# shellcheck disable=SC2086
"$bin" $exact "$scenario" >"$tmp/exact.csv" || fail "simulating the exact recording"
refused no_data 2 "no DATA file given" identify
refused unknown 2 "unknown option '--cut'" identify --cut 5 "$tmp/exact.csv"
refused cutoff_text 2 "--cutoff 'abc'" identify --cutoff abc "$tmp/exact.csv"
refused cutoff_zero 2 "--cutoff needs a number > 0" identify --cutoff 0 "$tmp/exact.csv"
refused cutoff_nan 2 "--cutoff 'nan'" identify --cutoff nan "$tmp/exact.csv"
refused cutoff_empty 2 "--cutoff ''" identify --cutoff "" "$tmp/exact.csv"
refused cutoff_hex 2 "--cutoff '0x10'" identify --cutoff 0x10 "$tmp/exact.csv"
refused cutoff_twice 2 "given twice" identify --cutoff 10 --cutoff 12 "$tmp/exact.csv"
refused cutoff_missing 2 "needs an argument" identify "$tmp/exact.csv" --cutoff
refused trim_negative 2 "--trim-start needs a number >= 0" identify --trim-start -1 "$tmp/exact.csv"
refused weight_zero 2 "--weight-theta needs a number > 0" identify --weight-theta 0 "$tmp/exact.csv"
refused min_speed_neg 2 "--min-speed needs a number > 0" identify --min-speed -0.1 "$tmp/exact.csv"
refused two_data 2 "DATA file .*given twice" identify "$tmp/exact.csv" "$tmp/exact.csv"
refused eq_above 2 "--eq-cutoff 20 Hz is above --cutoff 15 Hz" identify --eq-cutoff 20 "$tmp/exact.csv"
refused swing_eq_alone 2 "--swing-eq-cutoff needs --swing-cutoff" \
    identify --swing-eq-cutoff 1 "$tmp/exact.csv"
refused swing_eq_above 2 "--swing-eq-cutoff 6 Hz is not in (0, --swing-cutoff 5 Hz\]" \
    identify --swing-cutoff 5 --swing-eq-cutoff 6 "$tmp/exact.csv"
refused swing_bad 2 "--swing-cutoff" identify --swing-cutoff -1 "$tmp/exact.csv"
refused trim_all 2 "leave 0 of the 60001 rows" identify --trim-start 40 --trim-end 30 "$tmp/exact.csv"
refused cutoff_high 2 "too high for samples 0.001 s apart" identify --cutoff 300 "$tmp/exact.csv"
refused missing_file 2 "$tmp/none.csv: cannot open" identify "$tmp/none.csv"

# ---- round trips ------------------------------------------------------------
run exact 0 identify "$tmp/exact.csv"
empty exact.err
within exact.out 0.01
has exact.out "^# condition_number = "
has exact.out "^# residual_rms = "
has exact.out "^# stderr.tau_v = "
has exact.out "^# rows_used.arm = "
has exact.out "^model = coulomb$"

# the shipped recording: encoders of 2048 counts, 0.001 rad of noise
"$bin" "$scenario" >"$tmp/noisy.csv" || fail "simulating the noisy recording"
head -n 1 "$tmp/noisy.csv" | grep -qx 't,phi,theta,tau_u' || fail "noisy.csv header"
run noisy 0 identify "$tmp/noisy.csv"
within noisy.out 0.05
empty noisy.err

# irregular time stamps: about a third of the rows dropped, gaps of 1-5 ms
awk -F, 'NR == 1 || (NR * 7919) % 31 < 20' "$tmp/exact.csv" >"$tmp/irregular.csv"
run irregular 0 identify "$tmp/irregular.csv"
within irregular.out 0.01

# columns in another order, extra columns, from standard input
awk -F, 'BEGIN { OFS = "," } { print $4, "x", $3, $1, $2 }' "$tmp/exact.csv" \
    | sed '1s/^tau_u,x,/tau_u,mode,/' >"$tmp/reordered.csv"
"$bin" identify - <"$tmp/reordered.csv" >"$tmp/stdin.out" 2>"$tmp/stdin.err" \
    || fail "identify - failed: $(cat "$tmp/stdin.err")"
within stdin.out 0.01
has stdin.out "^# furuta-sim identify: -$"

# a multisine instead of the chirp
variant multisine 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d; s/^amplitude = 0.06/amplitude = 0.015\nfrequencies = 0.1, 0.23, 0.37, 0.61, 0.83, 1.07/'
# shellcheck disable=SC2086
"$bin" $exact "$tmp/multisine.ini" >"$tmp/multisine.csv" || fail "simulating the multisine"
run multisine 0 identify "$tmp/multisine.csv"
within multisine.out 0.01

# ---- the fragment is a scenario ------------------------------------------
# identified [model] and [friction] + the recording's other sections
{ cat "$tmp/exact.out"; sed -n '/^\[initial\]/,$p' "$scenario"; } >"$tmp/resim.ini"
# shellcheck disable=SC2086
run resim 0 $exact --set solver.t_end=5 --set output.columns=t,phi,phidot,theta,thetadot "$tmp/resim.ini"
run describe_resim 0 describe "$tmp/resim.ini"
has describe_resim.out "^model = coulomb$"
# shellcheck disable=SC2086
"$bin" $exact --set solver.t_end=5 --set output.columns=t,phi,phidot,theta,thetadot \
    "$scenario" >"$tmp/truth5.csv"
# the re-simulated run follows the recording: within 0.02 rad and 0.05 rad/s
# for 5 s (stick-slip and the chaotic pendulum make it drift later)
"$csvcmp" --rtol 0 --atol 0.02 --col phidot=0,0.05 --col thetadot=0,0.05 \
    "$tmp/truth5.csv" "$tmp/resim.out" >"$tmp/csvcmp.out" \
    || fail "the re-simulation departs from the recording: $(cat "$tmp/csvcmp.out")"
# the noisy identification's fragment runs as well
{ cat "$tmp/noisy.out"; sed -n '/^\[initial\]/,$p' "$scenario"; } >"$tmp/resim_noisy.ini"
run resim_noisy 0 --set solver.t_end=1 "$tmp/resim_noisy.ini"

# ---- unexcited data are refused, not fitted -------------------------------
# the arm held still (tau_c = 1 N m), the pendulum swinging on it
"$bin" --set friction.tau_c=1 --set initial.theta=2.6 --set solver.t_end=20 \
    "$scenario" >"$tmp/held.csv"
refused held 3 "alpha, tau_c and tau_v cannot be identified" identify "$tmp/held.csv"
has held.err "held.csv: no sample of the arm's equation"
# no torque: the pendulum swings the free arm, but the equations are
# homogeneous
variant none 's/^type = chirp/type = none/; /^f0 \|^f1 \|^amplitude /d'
"$bin" --set initial.theta=2.0 --set solver.t_end=20 "$tmp/none.ini" >"$tmp/free.csv"
refused free 3 "tau_u is 0 in every sample used" identify "$tmp/free.csv"
# a torque just above tau_c: the arm hardly moves, the noise swamps it
"$bin" --set input.amplitude=0.013 --set solver.t_end=30 "$scenario" >"$tmp/weak.csv"
refused weak 3 "the noise in the measured angles biases the estimates" identify "$tmp/weak.csv"
# a little more: estimates, but flagged on stderr and in the output
"$bin" --set input.amplitude=0.02 --set solver.t_end=30 "$scenario" >"$tmp/weaker.csv"
run weaker 0 identify "$tmp/weaker.csv"
has weaker.err "warning: alpha is biased by the noise"
has weaker.out "^# warning: alpha is biased by the noise"
# the same recording without noise is fine
# shellcheck disable=SC2086
"$bin" $exact --set input.amplitude=0.02 --set solver.t_end=30 "$scenario" >"$tmp/weak_exact.csv"
run weak_exact 0 identify "$tmp/weak_exact.csv"
within weak_exact.out 0.01

# ---- bad DATA files: status 2, FILE:LINE: message, nothing on stdout -------
head -n 1000 "$tmp/exact.csv" >"$tmp/short.csv"
cut -d, -f1-3 "$tmp/short.csv" >"$tmp/no_tau.csv"
refused no_tau 2 "no_tau.csv:1: the header has no column 'tau_u'" identify "$tmp/no_tau.csv"
awk 'NR == 501 { held = $0; next } { print } NR == 502 { print held }' \
    "$tmp/short.csv" >"$tmp/swapped.csv"
refused swapped 2 "swapped.csv:502: t = 0.499 is not after the previous row's t = 0.5" \
    identify "$tmp/swapped.csv"
awk -F, 'BEGIN { OFS = "," } NR == 300 { $2 = "nan" } { print }' "$tmp/short.csv" >"$tmp/nan.csv"
refused nan 2 "nan.csv:300: phi = nan: " identify "$tmp/nan.csv"
awk -F, 'BEGIN { OFS = "," } NR == 42 { $3 = "3.1x" } { print }' "$tmp/short.csv" >"$tmp/text.csv"
refused text 2 "text.csv:42: theta = 3.1x: " identify "$tmp/text.csv"
head -n 11 "$tmp/exact.csv" >"$tmp/few.csv"
refused few 2 "few.csv:11: 10 data rows; identify needs at least 20" identify "$tmp/few.csv"
awk 'NR == 7 { print $0 ",1"; next } { print }' "$tmp/short.csv" >"$tmp/ragged.csv"
refused ragged 2 "ragged.csv:7: 5 fields, but the header (line 1) names 4" identify "$tmp/ragged.csv"
: >"$tmp/empty.csv"
refused empty_file 2 "empty.csv: no header line" identify "$tmp/empty.csv"
# every parameter the pendulum's equation uses fixed: nothing left to fit
# (this read out of bounds before it was refused); a swing without phi
"$bin" $exact --set solver.t_end=2 --set output.columns=t,theta "$scenario" \
    >"$tmp/swing.csv" || fail "simulating the swing"
refused all_fixed 2 "every parameter this identification uses is fixed" \
    identify --pendulum-only --fix beta=1e-4 --fix delta=0.01 "$tmp/swing.csv"
refused all_fixed_refine 2 "every parameter this identification uses is fixed" \
    identify --refine --pendulum-only --fix beta=1e-4 --fix delta=0.01 "$tmp/swing.csv"

# ---- the measurement keys ----------------------------------------------------
# the same seed, the same rows; another seed, other rows
"$bin" --set solver.t_end=2 "$scenario" >"$tmp/seed1a.csv"
"$bin" --set solver.t_end=2 "$scenario" >"$tmp/seed1b.csv"
"$bin" --set solver.t_end=2 --set output.seed=2 "$scenario" >"$tmp/seed2.csv"
cmp -s "$tmp/seed1a.csv" "$tmp/seed1b.csv" || fail "the same seed gave different rows"
cmp -s "$tmp/seed1a.csv" "$tmp/seed2.csv" && fail "seeds 1 and 2 gave the same rows"
# quantised: phi and theta are whole multiples of 2 pi / 2048
"$bin" --set solver.t_end=10 --set output.precision=17 "$scenario" >"$tmp/quant.csv"
awk -F, 'NR > 1 {
        q = 6.283185307179586 / 2048
        for (c = 2; c <= 3; c++) {
            k = $c / q; r = k - int(k + (k < 0 ? -0.5 : 0.5))
            if (r > 1e-9 || r < -1e-9) { print "row " NR ": " $c; bad = 1; exit }
        }
    } END { exit bad }' "$tmp/quant.csv" || fail "quantised values off the 2048-count grid"
# noise statistics: at rest (no torque, hanging) phi and theta - pi are the
# noise alone: mean 0, standard deviation noise_std
"$bin" --set initial.theta=3.141592653589793 --set output.noise_std=0.01 \
    --set output.encoder_counts=0 --set output.precision=17 --set solver.t_end=20 \
    "$tmp/none.ini" >"$tmp/rest.csv"
awk -F, 'NR > 1 {
        n++; a = $2; b = $3 - 3.141592653589793
        sa += a; saa += a * a; sb += b; sbb += b * b
    } END {
        ma = sa / n; mb = sb / n
        sda = sqrt(saa / n - ma * ma); sdb = sqrt(sbb / n - mb * mb)
        printf "noise: %d rows, phi mean %.2e sd %.5f, theta mean %.2e sd %.5f\n", n, ma, sda, mb, sdb
        lim = 4 * 0.01 / sqrt(n)
        exit !(ma < lim && ma > -lim && mb < lim && mb > -lim \
               && sda > 0.0097 && sda < 0.0103 && sdb > 0.0097 && sdb < 0.0103)
    }' "$tmp/rest.csv" || fail "the noise statistics are off"
# only the rows are measured: the velocities are those of the exact run
"$bin" --set solver.t_end=5 --set output.columns=t,phidot,thetadot "$scenario" >"$tmp/v_noisy.csv"
"$bin" $exact --set solver.t_end=5 --set output.columns=t,phidot,thetadot \
    --set output.precision=10 "$scenario" >"$tmp/v_exact.csv"
cmp -s "$tmp/v_noisy.csv" "$tmp/v_exact.csv" || fail "the noise changed the integration"

# describe keeps every new key, and its document gives the same run
for sc in "$scenario" "$tmp/multisine.ini"; do
    name=$(basename "$sc" .ini)
    "$bin" --set solver.t_end=3 "$sc" >"$tmp/$name.run.csv"
    "$bin" describe --set solver.t_end=3 "$sc" >"$tmp/$name.described.ini" \
        || fail "describe $sc"
    "$bin" "$tmp/$name.described.ini" >"$tmp/$name.rerun.csv" 2>"$tmp/$name.rerun.err" \
        || fail "the described $sc does not run: $(cat "$tmp/$name.rerun.err")"
    cmp -s "$tmp/$name.run.csv" "$tmp/$name.rerun.csv" || fail "describe of $sc gives another run"
done
has identification.described.ini "^encoder_counts = 2048$"
has identification.described.ini "^noise_std = 0.001$"
has identification.described.ini "^seed = 1$"
has identification.described.ini "^duration = 3$"   # t_end, the default
has multisine.described.ini "^frequencies = 0.10000000000000001, 0.23000000000000001, "

# the keys' errors
bad_key() {
    name=$1 pattern=$2
    variant "$name" "$3"
    refused "key_$name" 2 "$pattern" "$tmp/$name.ini"
}
bad_key counts_negative "counts_negative.ini:[0-9]*: \[output\] encoder_counts = -1: must be >= 0" 's/^encoder_counts = 2048/encoder_counts = -1/'
bad_key counts_real "counts_real.ini:[0-9]*: \[output\] encoder_counts = 2048.5" 's/^encoder_counts = 2048/encoder_counts = 2048.5/'
bad_key noise_nan "noise_nan.ini:[0-9]*: \[output\] noise_std = nan" 's/^noise_std = 0.001/noise_std = nan/'
bad_key noise_negative "\[output\] noise_std = -0.001: must be >= 0" 's/^noise_std = 0.001/noise_std = -0.001/'
bad_key seed_real "\[output\] seed = 1.5" 's/^seed = 1/seed = 1.5/'
bad_key f0_zero "\[input\] f0 = 0: must be > 0" 's/^f0 = 0.1/f0 = 0/'
bad_key f1_missing "\[input\] type = chirp needs f1" '/^f1 /d'
bad_key duration_zero "\[input\] duration = 0: must be > 0" 's/^f1 = 1.2/f1 = 1.2\nduration = 0/'
bad_key freqs_with_chirp "\[input\] frequencies: key not used by type = chirp" 's/^f1 = 1.2/f1 = 1.2\nfrequencies = 1/'
bad_key chirp_frequency "\[input\] frequency: key not used by type = chirp" 's/^f1 = 1.2/f1 = 1.2\nfrequency = 1/'
bad_key ms_decreasing "frequencies must increase strictly" 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d; s/^amplitude = 0.06/amplitude = 0.01\nfrequencies = 1, 0.5/'
bad_key ms_zero "every frequency must be > 0" 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d; s/^amplitude = 0.06/amplitude = 0.01\nfrequencies = 0, 0.5/'
bad_key ms_empty_item "expected frequencies f1, f2" 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d; s/^amplitude = 0.06/amplitude = 0.01\nfrequencies = 0.5,,1/'
bad_key ms_many "more than 32 frequencies" 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d; s/^amplitude = 0.06/amplitude = 0.01\nfrequencies = 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33/'
bad_key ms_missing "\[input\] type = multisine needs frequencies" 's/^type = chirp/type = multisine/; /^f0 \|^f1 /d'
bad_key chirp_stops "more than 1e+09 half periods" 's/^f1 = 1.2/f1 = 1e9/'

finish "identify"
