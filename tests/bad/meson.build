# The bad-input catalogue (suite 'cli'): every broken scenario listed in
# expect.txt runs through the real binary, which must fail with the listed
# exit status and stderr fragment and print nothing on stdout (run.sh).
test('bad-input', find_program('sh'),
  args : [files('run.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')
