# Analytic and invariant tests (suite 'analytic'): closed forms and
# conserved quantities checked through the library's CVODE driver, with no
# stored data. record.h builds scenarios in C and records the run.
foreach name : ['invariants', 'block', 'pendulum', 'held', 'resolve']
  exe = executable('analytic_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test(name, exe, suite : 'analytic', timeout : 300)
endforeach

# controllers and the spinning equilibrium; reads the shipped swing-up
# scenarios
exe = executable('analytic_control', 'test_control.c',
  dependencies : furuta_dep, include_directories : test_inc)
test('control', exe, args : [meson.project_source_root() / 'scenarios'],
  suite : 'analytic', timeout : 300)

# runs starting exactly at a saturation limit, moving inside or outwards,
# and an input reaching its limit exactly at a restart
# the swing-up as a supervisor: catch, release, a push, the outcome
test('swingup', find_program('sh'),
  args : [files('swingup.sh'), furuta_exe,
          meson.project_source_root() / 'scenarios'],
  suite : 'analytic',
  timeout : 120)

test('saturation-tie', find_program('sh'),
  args : [files('saturation_tie.sh'), furuta_exe, files('saturation-tie.ini'),
          files('saturation-tie-ramp.ini')],
  suite : 'analytic')
