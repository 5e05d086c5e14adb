# furuta-sim replay (a scenario's model against recordings): the real
# binary on recordings with closed-form answers, its summary, -o DIR and
# its errors (suite 'cli').
test('replay-cli', find_program('sh'),
  args : [files('run.sh'), furuta_exe, meson.project_source_root()],
  suite : 'cli',
  timeout : 120)
