# Identification (furuta-sim identify, eqs. 44-46), its least squares, the
# simulated measurements and the chirp and multisine inputs.
# Suite 'unit': the modules lsq, measure, input (chirp, multisine) and ident
# (reading DATA, the local fits) as C programs. Suite 'cli': the binary end
# to end (cli.sh): round trips from simulated recordings, the unexcited
# cases, bad DATA files and options, the measurement keys, the identified
# fragment run as a scenario.
# The reference values in test_measure.c come from splitmix64 and
# xoshiro256** written with Python's integers (see the test).
foreach name : ['lsq', 'measure', 'excitation', 'ident', 'oe']
  exe = executable('unit_ident_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test('ident-' + name, exe, suite : 'unit')
endforeach
test('ident-cli', find_program('sh'),
  args : [files('cli.sh'), furuta_exe, csvcmp_exe,
          meson.project_source_root()],
  suite : 'cli',
  timeout : 600)
# identify on what real rigs log: simulated QUBE-like recordings made by an
# independent integrator (gen_recording.py, numpy + scipy; skips without
# them) and the real QUBE-Servo 3 free oscillation in tests/data/qube3.
test('ident-real', find_program('sh'),
  args : [files('real.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 900)
# identify --refine (output error): exact recovery from a furuta-sim
# recording, its bad uses (refine.sh; python3 writes the input table).
test('ident-refine', find_program('sh'),
  args : [files('refine.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 300)
# issue 13's target (every parameter within 2 % and 3 standard errors) on
# furuta-sim's own recordings of the rigid-body QUBE preset with friction
# on both joints: two 120 s driven runs and 29 free swings (target.sh),
# seeds 1 and 2; suite 'slow' (which tools/test runs too): seeds 3 to 16,
# about 2 minutes of CPU.
test('ident-target', find_program('sh'),
  args : [files('target.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 600)
test('ident-target-seeds', find_program('sh'),
  args : [files('target.sh'), furuta_exe, meson.project_source_root()],
  env : ['SEEDS=3 4 5 6 7 8 9 10 11 12 13 14 15 16'],
  suite : 'slow',
  timeout : 1800)
