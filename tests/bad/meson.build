# The bad-input catalogue (suites 'cli' and 'reliability'): broken scenarios
# and tables run through the real binary, which must fail with the expected
# exit status and stderr fragment, print nothing on stdout and not crash
# (run.sh). Two tests, so that meson runs them side by side:
#   bad-input       expect.txt's committed cases and the special inputs
#                   made at test time (long lines, NUL bytes, FIFOs, ...)
#   bad-input-keys  the cases generate.awk expands from generated.txt:
#                   every key of every section, section headers, the table
bad_run = files('run.sh')
test('bad-input', find_program('sh'),
  args : [bad_run, furuta_exe, meson.current_source_dir(), 'listed', 'special'],
  suite : ['cli', 'reliability'],
  timeout : 300)
test('bad-input-keys', find_program('sh'),
  args : [bad_run, furuta_exe, meson.current_source_dir(), 'generated'],
  suite : ['cli', 'reliability'],
  timeout : 300)
