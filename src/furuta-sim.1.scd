furuta-sim(1) "furuta-sim @VERSION@" "furuta-sim manual"

; scdoc source of the furuta-sim(1) man page; the build turns it into roff
; (src/meson.build) and `meson install` installs it. It follows README.md,
; the user's manual: a change there (an option, a key, a column, an event
; cause, an exit status) belongs here too. tests/install/install.sh checks
; that the installed page names every option of `furuta-sim --help` and of
; the subcommands' --help, every scenario key and every column.

# NAME

furuta-sim - simulate the Furuta (rotary inverted) pendulum with exact
stick-slip friction

# SYNOPSIS

*furuta-sim* [_OPTIONS_] _SCENARIO_

*furuta-sim describe* [*--set* _SECTION.KEY_=_VALUE_]... _SCENARIO_

*furuta-sim equilibria* [*--phidot* _W_] [*--format* csv|ini] [*--set* ...] _SCENARIO_

*furuta-sim linearize* [*--about* upright|hanging] [*--format* ini|csv] [*--set* ...] _SCENARIO_

*furuta-sim gains* *--about* upright|hanging *--omega1* _W1_ *--zeta1* _Z1_
*--omega2* _W2_ *--zeta2* _Z2_ [*--period* _H_] [*--set* ...] _SCENARIO_

*furuta-sim identify* [_OPTIONS_] _DATA_...

*furuta-sim replay* [*--horizon* _H_[,_H_...]] [*--cutoff* _HZ_] [*--delay* _S_] [*--trim-start* _S_] [*--trim-end* _S_] [*-o* _DIR_] [*--set* ...] _SCENARIO_ _DATA_...

# DESCRIPTION

*furuta-sim* integrates the equations of motion of the Furuta pendulum
(Gäfvert, _Modelling the Furuta Pendulum_, Lund, TFRT-7574, 1998, eq. 24)
with SUNDIALS CVODE and writes the trajectory as CSV on standard output.
Coulomb friction with stiction on the arm joint is handled exactly: the
arm's friction modes (slipping forward, slipping backward, stuck) switch at
events located by CVODE's root-finding, never by smoothing or tiny steps.
Inputs are open-loop torques (constant, step, ramp, sine, table) or
controllers (state feedback, energy swing-up), optionally through a DC motor.

_SCENARIO_ is an INI file (see *SCENARIO FILES*); *-* reads it from standard
input, and a *table* input's file is then relative to the working directory.

Output is deterministic: the same scenario gives byte-identical CSV. Across
SUNDIALS versions, compare with a tolerance. *furuta-sim x.ini | head* ends
quietly: the simulator is ended by SIGPIPE, as the shell expects.

# OPTIONS

*--set* _SECTION.KEY_=_VALUE_
	Override or add a scenario key, e.g. *--set friction.tau_s=0.02*.
	Repeatable; the last one wins. Validated exactly like the file; errors
	name the *--set*. Also accepted by every subcommand.

*-o* _FILE_
	Write the trajectory to _FILE_ instead of standard output (*-o -* is
	standard output). It is written
	under a temporary name in the same directory and renamed into place only
	when the run succeeds: a failed run leaves an existing _FILE_ untouched
	and never a truncated one. A run that stops early (solver failure or
	signal) leaves its complete rows in _FILE_*.partial*; an output failure
	leaves nothing.

*--events* _FILE_
	Write every mode switch to _FILE_ as CSV *t,from_mode,to_mode,cause*
	(see *EVENTS*), with the same all-or-nothing rule as *-o* (*-* is
	standard output).

*--format* csv|npy
	The trajectory's format. Default: *npy* when the _FILE_ of *-o* ends in
	*.npy* (in any case: *.NPY* too), else *csv*. *npy* writes a NumPy .npy file (format version 1.0):
	a structured array with one float64 field per column, named like the
	CSV columns (the mode as a float), which *numpy.load* reads with no
	parsing (*a = numpy.load("out.npy"); a["theta"]*). Its header holds the
	row count, rewritten at the end, so npy output needs a file of its own
	to seek in: give *-o* _FILE_*.npy*, or redirect standard output to a
	file with *>*. A pipe, a file opened for appending (*>>*) and a file that
	already holds other output before it are refused (exit status 4).

*--stats*
	Print solver statistics on standard error as *name = value* lines:
	*steps*, *rhs_evals*, *root_evals*, *err_test_fails*,
	*nonlin_conv_fails*, *events*, *restarts*, *rows*, *t_reached*, the
	CPU seconds of the run alone *cpu_run_s* (without starting the process
	and loading the scenario) and per right-hand-side evaluation
	*cpu_per_rhs_us* (microseconds), and the peak memory *peak_rss_kib*.

*--max-rows* _N_
	Refuse (exit status 2, before writing anything) a run that would write
	more than _N_ rows. Default 1e9; 0 for no limit. A typo in *dt* or
	*t_end* does not fill the disk.

*-h*, *--help*
	Print the usage on standard output and exit with status 0.

*--version*
	Print the version and the SUNDIALS version it was built with.

Every option but *--set* may be given once. An option of another command
is refused with "does not go with", an unknown one with "unknown option";
numbers are plain decimals as in scenario files (*0x10*, *nan*, *1e400*
and empty values are errors). Messages quote the user's text with its
control characters written as \\xNN.

# COMMANDS

Without a command, *furuta-sim* simulates. The first argument may instead
name one of these commands; each has its own *--help*.

*describe* [*--set* ...] _SCENARIO_
	Print the fully resolved scenario: every key with its value (defaults
	filled in, numbers with 17 significant digits, a table's path made
	absolute) and, for a physical or rigid-body parameter set, the derived
	*alpha*, *beta*, *beta_s*, *gamma* and *delta* as comments. The document is itself a
	scenario that gives the identical run: *furuta-sim describe x.ini |
	furuta-sim -* writes the same bytes as *furuta-sim x.ini*. The options
	*-o*, *--events*, *--format*, *--stats* and *--max-rows* do not go with
	*describe*.

*equilibria* [*--phidot* _W_] [*--format* csv|ini] [*--set* ...] _SCENARIO_
	The equilibria of eq. (26) for the scenario's parameters with the arm
	spinning steadily at _W_ rad/s (default 0): hanging (theta = pi),
	upright (theta = 0) and, when |_W_| >= sqrt(delta/|beta_s|), the
	spinning pair ±theta0, cos(theta0) = -delta / (beta_s _W_^2) (theta0 =
	pi - arccos(delta / (beta _W_^2)) in Gäfvert's model). CSV (the
	default) has the columns *phidot,theta,kind*; INI has one section per
	equilibrium.

*linearize* [*--about* upright|hanging] [*--format* ini|csv] [*--set* ...] _SCENARIO_
	The matrices A (4x4) and B (4x2, columns tau_phi, tau_theta) of the
	linearisation about upright (the default) or hanging, and their
	eigenvalues, from the closed forms (31)/(33) and from a numerical
	Jacobian of eq. (24), with their largest differences. Friction and
	*b_theta* are not part of the linear model. INI (the default) has the
	sections *[linearization]*, *[closed_form]*, *[jacobian]* and
	*[check]*; CSV has the columns *source,quantity,row,col,value*.

*gains* *--about* upright|hanging *--omega1* _W1_ *--zeta1* _Z1_ *--omega2* _W2_ *--zeta2* _Z2_ [*--period* _H_] [*--set* ...] _SCENARIO_
	State-feedback gains L of eq. (40) (upright) or (41) (hanging) that
	place the closed-loop poles at the roots of (s^2 + 2 _Z1_ _W1_ s +
	_W1_^2)(s^2 + 2 _Z2_ _W2_ s + _W2_^2), with _W_ > 0 and _Z_ >= 0,
	printed as an *[input]* section to paste into a scenario. With
	*--period* _H_ (> 0, seconds) the section holds the zero-order-hold
	discrete design (poles z = e^(s _H_)) and *period* = _H_. Checks follow
	as *# name = value* comment lines: the gains by numerical pole
	placement, the closed-loop eigenvalues next to the requested poles, and
	each discrete gain's relative difference.

*identify* [_OPTIONS_] _DATA_...
	Fit alpha, beta, gamma, delta (eq. 17), tau_c and tau_v (Coulomb +
	viscous friction on the arm, eq. 42), and when asked beta_s (the
	general rigid body), the pendulum joint's Coulomb and viscous
	friction tau_c_theta, b_theta and the logs' theta offset, to one or
	more recordings by least squares, and print them as the *[model]*
	and *[friction]* sections of a scenario, with standard errors, the
	expected bias from the noise, the condition number and the residual
	RMS against what the noise explains as *# name = value* comments,
	overall and per recording (*recording.N.*). Each _DATA_ is a CSV (-
	reads standard input) whose header names *t*, *phi*, *theta* and
	*tau_u* (or *u* with a motor; other columns, logged velocities too,
	are ignored); time stamps need not be uniform. Several files are
	each differentiated on their own, at their own rate, and their
	equations stacked, each recording's rows weighted by their residual;
	with several files one may lack *phi* and the input (a free swing
	with the arm locked: the pendulum's equation only). A step of an
	angle far off its neighbours' (a lost sample, a glitch) is reported
	as *FILE:LINE* and the recording split there.

	Every column is the second derivative (a local degree-6 polynomial
	fit over ±1.3735/_HZ_ s, *--cutoff*, default 15) of the angles or of
	exact integrals of them and of the input, so inputs that switch
	every few samples are fitted without bias; the equations are then
	low-passed alike at *--eq-cutoff* (default _HZ_/5). The arm's
	equation is not used within one window of a sample where |phidot| <
	*--min-speed* (default 0.05 rad/s; about 1 for a switching input) or
	phidot changes sign; the pendulum's, with its friction in the model,
	not within a window of the pendulum at rest.

	*--fix* _KEY_=_VALUE_ (repeatable) fixes a known parameter; *--fit*
	_LIST_ adds beta_s, tau_c_theta, b_theta, theta_offset (by default
	beta_s = beta, no pendulum friction). *--pendulum-only* uses the
	pendulum's equation alone (phi may be missing: the arm locked); it
	is homogeneous, so fix beta. *--motor* R_m=_OHM_,k_t=_NM_A_,k_m=_VS_RAD_
	or *--scenario* _FILE_ (its *[motor]*) reads the voltage *u*:
	tau_u = k_t (u - k_m phidot) / R_m. *--input* hold|linear: the
	logged input between rows (default: held for u, linear for tau_u).
	*--delay* _S_|auto: the input acts _S_ seconds late, or the delay
	(0 to 4 samples) that minimises the arm's residual. *--rate* _HZ_:
	the files have no *t*, row k is at k/_HZ_ (jitter of the real
	instants shows as noise). *--degrees*: angles in degrees;
	*--theta-zero* hanging: theta is 0 hanging (pi is added).
	*--weight-theta* weights the pendulum's equation (default 1);
	*--trim-start*, *--trim-end* drop seconds at either end of each file.
	Exit status 2 for a bad command line or _DATA_ (a *u* column without
	a motor, mixed *t* and *--rate*), 3 when the data do not determine the
	parameters (the arm never moves, homogeneous equations, the noise
	dominates, a negative delta: the hint names *--theta-zero*); warnings
	(poorly determined parameters, a residual far above the noise, motion
	the cutoff does not resolve, angles that look like degrees, jumps) go
	to standard error and into the output.

*replay* [*--horizon* _H_[,_H_...]] [*--cutoff* _HZ_] [*--delay* _S_] [*--trim-start* _S_] [*--trim-end* _S_] [*-o* _DIR_] [*--set* ...] _SCENARIO_ _DATA_...
	How well the scenario's model predicts recordings of the rig. Each
	_DATA_ (a CSV read as *identify* reads it: *t*, *phi*, *theta* and the
	input, *tau_u*; with a *[motor]* in the scenario the input is the
	voltage) is simulated from its measured state with its measured input
	applied as a zero-order hold, each value from its time stamp until the
	next (as the rig's DAC applied it), _S_ seconds late (*--delay*;
	default the scenario's *[input]* *delay*, else 0). The measured state
	is that of the local polynomial fit *identify* differentiates with
	(*--cutoff*, default 15 Hz), at the first sample whose fit window lies
	inside the data. The scenario gives the model, friction, motor and
	solver; its *[initial]*, *[input]* and *[output]* are not used.
	*--trim-start* and *--trim-end* (seconds) replay each recording as if
	it began that much later and ended that much earlier (e.g. to leave
	out a hand-held start). Printed as CSV on standard output, header
	*recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta*: for each
	recording a line *open* (one run over the whole recording, compared
	with the recorded angles at every sample) and one per horizon _H_
	(*--horizon*, seconds, comma-separated, repeatable, at most 16): runs
	restarted from the measured state every _H_ seconds, each compared at
	its last sample within _H_ of its start, the k-step-ahead prediction
	error; *n* counts the comparisons, errors are in rad. Then the same
	pooled over all recordings, recording *all*. *-o* _DIR_ writes each
	open-loop simulation to _DIR_/_NAME_.replay.csv (_NAME_ the
	recording's file name without *.csv*) with the columns
	*t,phi,phidot,theta,thetadot,u,tau_u* at the recording's samples
	from the start on (angles by cubic Hermite interpolation of the
	solver's rows); *tools/plot* _NAME_.replay.csv *--overlay* _DATA_
	draws measured over simulated. Everything is computed before anything
	is written: on a failure standard output is empty and _DIR_ unchanged.
	Exit status 2 for a bad command line, scenario or _DATA_ (too short for
	one rate estimate), 3 when a simulation fails.

The analysis commands use only the scenario's *[model]* (and *--set*);
their output is complete or absent: a failure leaves standard output empty.
Their options:

*--phidot* _W_
	(equilibria) the arm's steady speed [rad/s], any finite number;
	default 0.

*--format* csv|ini
	(equilibria, linearize) the output format.

*--about* upright|hanging
	(linearize, gains) the equilibrium linearised about; required by
	*gains*.

*--omega1* _W1_, *--zeta1* _Z1_, *--omega2* _W2_, *--zeta2* _Z2_
	(gains, all required) the natural frequencies [rad/s] (> 0) and damping
	ratios (>= 0) of the two closed-loop pole pairs.

*--period* _H_
	(gains) the sampling period [s] (> 0) of a discrete design.

# SCENARIO FILES

INI: *[section]* headers and *key = value* lines. *#* and *;* start
comments, on a line of their own or after a value (there only after a
blank, so *file = a#1.csv* names a file). Keys are case-sensitive. CRLF line
ends, tabs and a missing final newline are accepted.

Every unknown section or key, a key not used by the chosen model or input
type, a duplicate key, a malformed or non-finite number, a value out of
range and a missing required key is an error *FILE:LINE: message*, and
nothing is written to standard output.

Numbers are plain decimal floating point (*1e-3*, *-0.5*); *0x10*, *1.5.2*,
*nan*, *inf*, *1e400*, values that underflow (*1e-400*, and subnormals such
as *1e-310*) and empty values are errors. Integer keys take plain decimal
integers. Units are SI (kg, m, s, rad, N m); angles are in radians.

The sections and their keys follow. The unit is in square brackets, then
the default (or "required") and the range.

## [model]

Exactly one of three parameter sets: Gäfvert's physical one (*m_p*, *l_p*,
*m_a*, *l_a*, *M*, *J*, optionally *g*; slender rods), the rigid body
(*J_arm*, *l_a*, *m_p*, *l_cm*, *J_px*, optionally *J_py*, *J_pz*, *g*) or
the lumped one (*alpha*, *beta*, *gamma*, *delta*, optionally *beta_s*).
*m_p*, *l_a* and *g* belong to the physical and the rigid-body set; every
other key names its set. Two sets, none, or a partial set is an error.

The model is the general rigid-body one (Cazzolato & Prime 2011): mass
matrix D = [alpha + beta_s sin^2 theta, gamma cos theta; gamma cos theta,
beta]. Gäfvert's eq. (24) is the case beta_s = beta, which the physical set
and a lumped set without *beta_s* give.

*m_p*
	Pendulum rod mass (Table 1) [kg]; for a rigid body the pendulum's whole
	mass, tip mass included. Required (physical and rigid-body set); >= 0
	(> 0 for a rigid body).

*l_p*
	Pendulum rod length [m]. Required (physical set); > 0.

*m_a*
	Arm mass [kg]. Required (physical set); >= 0.

*l_a*
	Arm length: from the vertical axis to the pendulum joint [m]. Required
	(physical and rigid-body set); > 0.

*M*
	Point mass at the pendulum's end [kg]. Required (physical set); >= 0.

*J*
	Pillar inertia [kg m^2]. Required (physical set); >= 0.

*g*
	Gravity [m/s^2]. Default 9.81 (physical and rigid-body set); > 0.

*J_arm*
	Rigid body: inertia about the vertical axis of everything that turns
	with the arm, the pendulum excluded [kg m^2]. Required (rigid-body
	set); >= 0.

*l_cm*
	Rigid body: the distance from the pendulum joint to the pendulum's
	centre of mass [m]. Required (rigid-body set); > 0.

*J_px*, *J_py*, *J_pz*
	Rigid body: the pendulum's principal moments of inertia about its
	centre of mass [kg m^2]: about the axis parallel to the joint, the
	third axis, and the pendulum's long axis. *J_px* required, *J_py*
	default *J_px*, *J_pz* default 0; each >= 0, and they must obey the
	triangle inequalities J_px <= J_py + J_pz (and cyclic), else no
	physical body has them (use the lumped set for such a model). They give
	alpha = J_arm + m_p l_a^2 + J_pz, beta = J_px + m_p l_cm^2,
	beta_s = J_py + m_p l_cm^2 - J_pz, gamma = m_p l_a l_cm,
	delta = m_p g l_cm.

*alpha*, *beta*, *gamma*, *delta*
	The lumped parameters of eq. (17) [kg m^2; delta in kg m^2/s^2].
	Required (lumped set); alpha, beta, delta > 0, gamma any, and
	alpha\*beta - gamma^2 > 0: otherwise the mass matrix D(theta) is
	singular at theta = 0 (the report's remark that alpha = beta = gamma =
	delta = 1 "leads to instability" is this case).

*beta_s*
	Lumped set: the coefficient of sin^2 theta in the inertia about the
	vertical axis, D11 = alpha + beta_s sin^2 theta [kg m^2]. Default
	*beta* (Gäfvert's model); any sign, but alpha + beta_s > 0 (D11 > 0 at
	every theta; with the conditions above D(theta) is then positive
	definite for every theta).

*b_theta*
	Viscous damping of the pendulum joint [N m s/rad]:
	tau_theta = -b_theta\*thetadot. Default 0; >= 0. The name of
	*[pendulum_friction]* *tau_v* in scenarios without that section;
	giving both is an error.

## [friction]

Friction on the arm joint. A key that the chosen model does not use is an
error (so is *tau_s* with *coulomb*, which breaks away at *tau_c*).

*model*
	*none*, *viscous*, *coulomb*, *stiction* or *karnopp*. Default *none*.

*tau_c*
	Coulomb level [N m]. >= 0; required by *coulomb*, *stiction* and
	*karnopp*.

*tau_s*
	Breakaway (static) level [N m]. >= *tau_c*; required by *stiction* and
	*karnopp*.

*tau_v*
	Viscous coefficient [N m s/rad]. >= 0; required by *viscous*, optional
	(default 0) for *coulomb*, *stiction* and *karnopp*.

*phidot_eps*
	Half-width of karnopp's zero-velocity band [rad/s]. > 0; required by
	*karnopp*.

The models:

- *viscous*: tau_F = tau_v\*phidot.
- *stiction*: the exact hybrid model with three modes: slipping forward
  (tau_F = tau_c + tau_v\*phidot), slipping backward (-tau_c +
  tau_v\*phidot) and stuck. While stuck, phidot = phiddot = 0 exactly (the
  arm stays at the same phi, bit for bit) and the friction is the
  constraint torque tau_stick = tau_u - gamma cos(theta) thetaddot + gamma
  sin(theta) thetadot^2, not tau_u: the swinging pendulum pushes on the arm.
  A slipping arm whose phidot reaches 0 sticks if |tau_stick| <= tau_s, and
  otherwise slips on the way tau_stick pushes (*reversal*); a stuck arm
  breaks away when |tau_stick| reaches tau_s. All these instants are roots
  located by CVODE.
- *coulomb*: eq. (42) with the same exact switching, breaking away at tau_c
  (a stuck arm stays stuck while |tau_stick| <= tau_c).
- *karnopp*: eq. (43): outside the band |phidot| < phidot_eps, tau_F =
  ±tau_c + tau_v\*phidot; inside it, friction cancels the applied torque,
  tau_F = tau_u, while |tau_u| < tau_s, and is tau_s\*sgn(tau_u)
  otherwise. The band edges and the |tau_u| = tau_s crossings are located
  by root-finding. The arm creeps inside the band. Where eq. (43) has no
  classical solution (the arm inside the band is pushed out and outside is
  pushed back in), furuta-sim follows its Filippov solution, which slides
  along the edge phidot = ±phidot_eps (a *slide* event, ended by
  *band_enter* or *slide_end*).

## [pendulum_friction]

Friction on the pendulum joint, with the arm's models and keys (a key the
model does not use is an error). The friction torque F_p acts as
tau_theta = -F_p.

*model*
	*none*, *viscous*, *coulomb* or *stiction* (*karnopp* is refused: its
	band model is the arm's only). Default *none*.

*tau_c*
	Coulomb level [N m]. >= 0; required by *coulomb* and *stiction*.

*tau_s*
	Breakaway level [N m]. >= *tau_c*; required by *stiction*.

*tau_v*
	Viscous coefficient [N m s/rad], *[model]* *b_theta* in scenarios
	without this section. >= 0; required by *viscous*, optional (default 0)
	for *coulomb* and *stiction*.

With *coulomb* or *stiction* the pendulum joint has the exact modes too,
switched at located events (*stick_theta*, *breakaway_theta*,
*reversal_theta*). While it is stuck, thetadot = thetaddot = 0 exactly,
the arm moves alone, phiddot = (tau_u - tau_F)/(alpha + beta_s sin^2
theta), and F_p is the constraint torque F_p = delta sin(theta) + beta_s
cos(theta) sin(theta) phidot^2 - gamma cos(theta) phiddot (eq. 18, second
row); it breaks away when the size of F_p reaches tau_s. Both joints stuck
(the rig at rest): tau_F = tau_u and F_p = delta sin(theta). When one joint
sticks or breaks away, the other's constraint torque jumps, and a stuck
other joint is decided again at that instant (when both break away at
once, each the way its own constraint torque pushes). The derivation is in
*src/friction.c*.

## [initial]

*phi*, *phidot*, *theta*, *thetadot*
	The initial state [rad, rad/s]. Default 0; any finite value. theta = 0
	is upright, theta = pi hanging.

## [input]

The driving torque tau_u on the arm joint (with a *[motor]*, the voltage u).

*type*
	*none* (the default: 0), *constant*, *step*, *ramp*, *sine*, *chirp*,
	*multisine*, *table*, *feedback* or *swingup*. Each type takes only
	its own keys:

	- *constant*: *value*.
	- *step*: *time*, *value*: 0 before *time*, *value* from *time* on.
	- *ramp*: *start*, *slope*: 0 before *start*, slope\*(t - start) after.
	- *sine*: *amplitude*, *frequency*, *phase*, *offset*: offset +
	  amplitude\*sin(2 pi frequency t + phase).
	- *chirp*: *f0*, *f1*, *amplitude*, *duration*, *offset*: offset +
	  amplitude\*sin(2 pi (f0 t + (f1 - f0) t^2 / (2 duration))), then
	  frequency f1 with a continuous phase.
	- *multisine*: *frequencies*, *amplitude*, *offset*: offset +
	  amplitude\*sum sin(2 pi f_k t + phi_k), Schroeder's phases
	  phi_k = -pi k (k - 1) / N.
	- *table*: *file*, *interpolation*.
	- *feedback*: *gains* or the poles *omega1*, *zeta1*, *omega2*,
	  *zeta2*; *about*, *period*, *limit*.
	- *swingup*: *gain*, *limit*, *catch_angle*, and the balancing law's
	  *gains* or poles and *period*.

*value*
	The constant or step level [N m, or V with a motor]. Required by
	*constant* and *step*; any finite value.

*time*
	The step time [s]. Required by *step*; any finite value.

*start*
	The ramp's start [s]. Required by *ramp*; any finite value.

*slope*
	The ramp's slope [N m/s, or V/s]. Required by *ramp*; any finite value.

*amplitude*
	The sine's, chirp's or multisine's (each component's) amplitude [N m,
	or V]. Required by *sine*, *chirp* and *multisine*; any finite value.

*frequency*
	The sine's frequency [Hz]. Required by *sine*; > 0.

*phase*
	The sine's phase [rad]. Default 0; any finite value.

*offset*
	The sine's, chirp's or multisine's offset [N m, or V]. Default 0; any
	finite value.

*f0*, *f1*
	The chirp's start and end frequencies [Hz]. Required by *chirp*; > 0.

*duration*
	The chirp's sweep time [s]: f0 at t = 0, f1 at t = duration, f1 after.
	Default *[solver] t_end*; > 0.

*frequencies*
	The multisine's frequencies [Hz], a comma list of 1 to 32 increasing
	numbers > 0. Required by *multisine*.

*file*
	A CSV of *t,tau_u* rows (header *t,tau_u* or *t,u* optional, t
	strictly increasing), held constant outside it (u[0] before the first
	stamp, the last value after the last); the path is relative to the
	scenario file. Required by *table*.

*interpolation*
	How *table* is read between its stamps: *linear* (default) or *hold*,
	each value from its stamp until the next (a DAC's zero-order hold):
	every change of value is a discontinuity where the integrator stops and
	restarts, and the row at a stamp shows the value after the jump.

*delay*
	The input's latency [s]: the input applied is u(t - delay), and before
	t = delay u(0-), its value just before the run began (its value at 0
	for an input continuous there; 0 for a *step* at *time* = 0). Default 0;
	>= 0. For the open-loop types *constant*, *step*, *ramp*, *sine*,
	*table*, *chirp*, *multisine*; *feedback* and *swingup* refuse it (a
	delayed measurement or actuation has memory, which is not modelled).

*about*
	*upright* or *hanging*: the equilibrium x0 = (0, 0, 0 or pi, 0) that
	*feedback* acts about. Default *upright*. The state error is x - x0
	with the theta error wrapped to (-pi, pi].

*gains*
	*l_phi, l_phidot, l_theta, l_thetadot*: u = -L (x - x0) (voltage gains
	with a motor). Either *gains* or all four poles are required by
	*feedback* and *swingup*.

*omega1*, *zeta1*, *omega2*, *zeta2*
	The closed-loop poles for eq. (40) (upright) or (41) (hanging):
	frequencies [rad/s] > 0, damping ratios >= 0. Gains designed from poles
	are turned into volts with the back-EMF compensated when there is a
	motor, so the closed loop has the designed poles.

*period*
	The sampling period [s]. Default 0: continuous; > 0: the controller reads
	the state at every k\*period and holds u until the next sample
	(zero-order hold); >= 0.

*limit*
	The saturation of u at ±limit [N m, or V]. *feedback*: default 0 (none),
	>= 0; *swingup*: required, > 0.

*gain*
	The swing-up gain [rad/s^2 per J]. Required by *swingup*; > 0.

*catch_angle*
	Where the swing-up hands over to the balancing law: when |theta|
	(wrapped) falls to it (a *catch* event) [rad]. Default 0.3; in (0, pi).

Continuous feedback's saturation corners and the wrap of the angle error at
±pi are roots located by CVODE (*saturate*, *desaturate* events). The
swing-up (after Åström & Furuta, _Automatica_ 36, 2000) accelerates the arm
at a = gain \* E_p \* w / w_ref, with the pendulum's energy seen from the
arm E_p = beta thetadot^2/2 + delta (cos theta - 1) - beta_s sin^2(theta)
phidot^2/2 (0 upright at rest) and w = gamma thetadot cos theta + beta_s
sin^2(theta) phidot; the torque giving a comes from eq. (24) and is
saturated at *limit*. Hanging exactly at rest there is no direction to push
in: start with a small *thetadot*. Every controller works with every
friction model.

The integrator never steps across a discontinuity of the input: at a step
time, a ramp's start and every table breakpoint it stops exactly there and
restarts; with a *delay* these instants move by *delay* exactly, and
t = delay is one more where the input was already changing at t = 0. A sine is also cut at its extrema, so that within one solver step
tau_u is monotonic.

## [motor]

Optional: a DC motor drives the arm. Every input and controller then
produces a voltage u, and tau_u = k_t (u - k_m phidot) / R_m; the default
columns gain *u*.

*R_m*
	Armature resistance [ohm]. Required; > 0.

*k_t*
	Torque constant [N m/A]. Required; > 0.

*k_m*
	Back-EMF constant [V s/rad]. Required; >= 0.

*u_max*
	Voltage limit [V], 0 for none. Default 0; >= 0. With a controller's
	*limit* the tighter one applies; its corners are located like the
	controller's.

## [solver]

*t_end*
	End time [s]. Required; > 0.

*method*
	*adams* (fixed-point iteration) or *bdf* (Newton with a dense linear
	solver; for stiff cases such as large viscous friction). Default
	*adams*.

*rtol*
	CVODE's relative tolerance. Default 1e-10; in (0, 1).

*atol*
	CVODE's absolute tolerance. Default 1e-12; > 0.

*max_step*
	Bound on the solver's step [s], 0 for none. Default 0; >= 0.

*max_steps*
	Solver steps allowed between two output rows before the run fails.
	Default 10000; integer >= 1.

*max_events*
	Mode switches allowed in the whole run; exceeding it is a solver failure
	that says the modes chatter, not a hang. Default 10000; integer >= 1.

## [output]

*dt*
	Output interval [s]: rows at k\*dt (computed as k\*dt, not by
	accumulation) up to t_end, and a last row at t_end when it is not on
	that grid. Default 0.001; > 0.

*columns*
	Comma list of the columns (see *COLUMNS*). Default
	*t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy* (with a motor,
	*u* too).

*precision*
	Significant digits. Default 17 (which round-trips every double);
	integer 1 to 17.

*events*
	*true* adds a row at each switching instant (the state and mode after
	the switch). Default *false*.

*encoder_counts*
	Counts per revolution: phi and theta are rounded to the nearest
	multiple of 2 pi / encoder_counts in the output rows. Default 0 (not
	quantised); integer >= 0.

*noise_std*
	Standard deviation [rad] of Gaussian noise added to phi and theta in
	the output rows, before quantising. Default 0; >= 0.

*seed*
	The noise's seed: the same seed, the same noise (xoshiro256**,
	Marsaglia's polar method). Default 1; integer >= 0.

The integration is exact; only the rows are measured.

# COLUMNS

The CSV has a header line naming its columns, then one row per output time.

*t*
	Time [s].

*phi*, *phidot*
	The arm's angle [rad] and rate [rad/s].

*theta*, *thetadot*
	The pendulum's angle (not wrapped; 0 upright) [rad] and rate [rad/s].

*u*
	The actuator signal: the motor's voltage [V], or tau_u without a motor.

*tau_u*
	The driving torque on the arm [N m].

*tau_f*
	The friction torque acting on the arm [N m]; while stuck, the
	constraint torque.

*mode*
	The friction mode: *1* slipping forward, *-1* slipping backward, *0*
	stuck or inside karnopp's band; on karnopp's band edges ±1; for *none*
	and *viscous*, the sign of phidot.

*energy*
	The energy E: kinetic energy plus delta\*cos(theta) [J].

*p_phi*
	The arm's angular momentum (alpha + beta_s sin^2 theta) phidot + gamma
	cos(theta) thetadot [kg m^2/s].

*tau_f_theta*
	The friction torque on the pendulum joint, F_p [N m]: b_theta\*thetadot,
	plus ±tau_c while slipping with *[pendulum_friction]*; while stuck, the
	constraint torque.

*mode_theta*
	The pendulum joint's mode, coded as *mode*.

*work_f*
	The work done against friction since t = 0, on both joints: the
	integral of phidot\*tau_F + thetadot\*F_p [J] (>= 0, the energy
	dissipated).

*work_u*
	The work done by the drive since t = 0, the integral of
	phidot\*tau_u [J]. energy(t) - energy(0) = work_u - work_f holds in every
	run, to the solver's accuracy (about 1e-9 J at the default tolerances
	for the Lund rig). Both are integrated only when selected, by 5-point
	Gauss-Legendre quadrature along the solver's interpolant over each of its
	steps: selecting them changes no other column.

# EVENTS

*--events* _FILE_ writes the header *t,from_mode,to_mode,cause* and one line
per switch, with the mode codes of *COLUMNS*. The causes:

*stick*
	A slipping arm's phidot reached 0 and it sticks.

*breakaway*
	A stuck arm breaks away.

*reversal*
	phidot reached 0 and the arm slips on backwards.

*stick_theta*, *breakaway_theta*, *reversal_theta*
	The same for the pendulum joint (*[pendulum_friction]* *coulomb* or
	*stiction*); the mode codes are then the pendulum joint's. When both
	joints switch at one instant, the arm's line comes first.

*band_enter*, *band_exit*
	The arm enters or leaves karnopp's band.

*band_push*, *band_hold*
	Inside karnopp's band, |tau_u| rose to tau_s, or fell back.

*slide*, *slide_end*
	Karnopp's edge sliding (the Filippov solution) starts or ends.

*saturate*, *desaturate*
	A controller's output (or the motor's voltage) reaches or leaves its
	limit; the mode codes are the friction modes at that instant.

*catch*
	The swing-up hands over to the balancing law.

Several switches can happen at one instant (a controller's saturation
corner where the arm breaks away or sticks): all are handled and reported,
the friction mode's first, then the controller's (saturation corners, then
the angle wrap or the catch), each with its own line at the same *t*.

A run stops (exit status 3, "chattering") once 100 mode switches in a row
each follow the previous one within 1e-9 \* max(1, |t|) seconds (Zeno
behaviour, which no finite run resolves), and once more than
*[solver] max_events* switches happen in all.

# EXIT STATUS

*0*
	Success.

*1*
	Internal error (out of memory).

*2*
	Bad command line or scenario: a message on standard error (*FILE:LINE:
	message* for scenario errors), nothing on standard output.

*3*
	Solver failure: standard error says at which time, in which friction
	mode and why (CVODE's flag and message, a NaN met in the right-hand side
	or a root function, the *max_steps* or *max_events* bound, or
	chattering); the rows already written stay on standard output (with
	*-o*, in _FILE_*.partial*). *linearize* and *gains*: an eigenvalue
	iteration did not converge. *identify*: the data do not determine the
	parameters.

*4*
	Output failure: an output file cannot be created, or writing standard
	output or a file failed (disk full, standard output closed); a message
	says which and why (*furuta-sim: writing standard output: No space left
	on device*).

*5*
	Interrupted by SIGINT or SIGTERM: the run stops at the next solver step,
	writes out what it has and says the time reached.

# FILES

@DATADIR@/furuta-sim/scenarios/
	The shipped scenarios, e.g. *lund-release.ini* (the Lund rig released
	from horizontal with stiction), *free-swing.ini*, *lund-karnopp.ini*,
	*ramp-breakaway.ini*, *sine-stickslip.ini*, *lumped-table2.ini*,
	*table-input.ini* (with *data/torque.csv*), *lund-balance.ini*,
	*lund-balance-sampled.ini*, *lund-balance-stiction.ini*,
	*lund-swingup.ini*, *lund-spinning.ini*, *qube-servo2.ini* (the Quanser
	QUBE-Servo 2 driven by its motor, a rigid body from the published
	masses and lengths), *qube-servo2-quanser.ini* (the same rig as
	Quanser's workbook models it), *identification.ini* (recording
	data for *identify*: a chirp, encoders and noise) and
	*viscous-spin.ini*. Each file's
	comments say what it shows. Copy one to start a scenario of your own
	(a *table* input's *file* is relative to the scenario file).

@DATADIR@/bash-completion/completions/furuta-sim
	Bash completion of the commands, options, *--set* keys and files.

# EXAMPLES

Simulate the Lund rig released from horizontal, with its events:

```
furuta-sim --events events.csv -o release.csv \\
    @DATADIR@/furuta-sim/scenarios/lund-release.ini
```

The same with a larger breakaway level and a finer output grid:

```
furuta-sim --set friction.tau_s=0.02 --set output.dt=1e-4 \\
    lund-release.ini > release.csv
```

Print the resolved scenario, then run it from standard input:

```
furuta-sim describe lund-release.ini | furuta-sim - > same.csv
```

Design balancing gains and paste them into a scenario:

```
furuta-sim gains --about upright --omega1 10 --zeta1 0.7 \\
    --omega2 5 --zeta2 0.9 lund-release.ini
```

Solver statistics, with the trajectory discarded:

```
furuta-sim --stats lund-release.ini > /dev/null
```

# SEE ALSO

The project's README.md (the user's manual, with the model's equations,
the report's errata, the tests and the tools *tools/plot* and
*tools/sweep*).

K. Gäfvert, _Modelling the Furuta Pendulum_, Department of Automatic
Control, Lund Institute of Technology, TFRT-7574, 1998.

K. J. Åström and K. Furuta, _Swinging up a pendulum by energy control_,
Automatica 36 (2000), 287-295.

# LICENSE

MIT.
