# furuta-sim replay (a scenario's model against recordings): the real
# binary on recordings with closed-form answers, its summary, -o DIR and
# its errors (suite 'cli').
test('replay-cli', find_program('sh'),
  args : [files('run.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 120)

# The real QUBE-Servo 3 free oscillation: identify's fit predicts the
# measured decay better than the published parameters (suite 'cli').
test('replay-real', find_program('sh'),
  args : [files('real.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 300)
