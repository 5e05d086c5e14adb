# The scenario loader's unit test (suite 'unit'). It runs in this directory
# for its data files: lund.ini (the Lund rig, MODEL.md Tables 1 and 3),
# table.ini with torque.csv (a table input relative to the scenario), and
# crlf.ini (CRLF line ends, no final newline).
test_scenario_exe = executable('test_scenario', 'test_scenario.c',
  include_directories : test_inc,
  dependencies : furuta_dep)
test('scenario', test_scenario_exe,
  suite : 'unit',
  workdir : meson.current_source_dir())

# Out of memory in the loader (test_scenario_oom.c): every allocation of
# its own made to fail in turn, malloc wrapped at link time.
test_scenario_oom_exe = executable('test_scenario_oom',
  'test_scenario_oom.c',
  include_directories : test_inc,
  dependencies : furuta_dep,
  link_args : ['-Wl,--wrap=malloc'])
test('scenario-oom', test_scenario_oom_exe,
  suite : 'unit',
  workdir : meson.current_source_dir())

# The key table as the single source (suite 'unit'): keys.py checks
# furuta-sim-scenario(5), the bash completion and the bad-input catalogue
# against the table that keys_dump prints (src/scenario_keys.c, through its
# private header), and the binary's describe against its defaults.
keys_dump_exe = executable('keys_dump', 'keys_dump.c',
  include_directories : [test_inc, lib_inc],
  dependencies : furuta_dep)
keys_python = find_program('/usr/bin/python3', 'python3')
test('scenario-keys', keys_python,
  args : [files('keys.py'), keys_dump_exe, furuta_exe,
          files('../../src/furuta-sim-scenario.5.scd'),
          files('../../tools/completion/furuta-sim.bash'),
          files('../bad/generated.txt'), files('../bad/valid.ini')],
  suite : 'unit')
