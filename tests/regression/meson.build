# Regression tests (suite 'regression'): every shipped scenario and every
# scenario here runs through furuta-sim and its CSV is compared with the
# stored reference tests/references/NAME.csv by tools/csvcmp, with the
# tolerances in tests/regression/tolerances.
#
# Add a scenario: put NAME.ini in scenarios/ (shipped) or here (test only),
# list NAME below, create its reference with `tools/regen-references NAME`
# and review it. References are regenerated only by that tool. The test
# regression-coverage fails when a scenario file is not listed here.

shipped_scenarios = [
  'free-swing',
  'identification',
  'lumped-table2',
  'lund-balance',
  'lund-balance-sampled',
  'lund-balance-stiction',
  'lund-karnopp',
  'lund-release',
  'lund-spinning',
  'lund-swingup',
  'qube-servo2',
  'qube-servo2-quanser',
  'ramp-breakaway',
  'sine-stickslip',
  'table-input',
  'viscous-spin',
]

test_scenarios = [
  'bdf-release',
  'both-joints-stickslip',
  'both-stuck-ramp',
  'events-all-columns',
  'karnopp-pendulum-push',
  'karnopp-pendulum-stiction',
  'karnopp-sine-events',
  'karnopp-viscous-edges',
  'loop-measured',
  'lumped-upright-fall',
  'pendulum-coulomb-decay',
  'step-coulomb',
]

sh = find_program('sh')
source_root = meson.project_source_root()
run_scenario = files('run-scenario.sh')
tolerances = 'tests/regression/tolerances'
regression_names = []

foreach group : [['scenarios', shipped_scenarios],
                 ['tests/regression', test_scenarios]]
  foreach name : group[1]
    if name in regression_names
      error('regression scenario name ' + name + ' is used twice: ' +
            'references are named by it (tests/references/NAME.csv)')
    endif
    regression_names += name
    test('regression-' + name, sh,
      args : [run_scenario, furuta_exe, csvcmp_exe, tolerances,
              group[0] / name + '.ini',
              'tests/references' / name + '.csv',
              meson.current_build_dir() / name + '.csv'],
      workdir : source_root,
      suite : 'regression')
  endforeach
endforeach

test('regression-coverage', sh,
  args : [files('coverage.sh')] + regression_names,
  workdir : source_root,
  suite : 'regression')

# The physical and the lumped description of the Lund rig must give the same
# run, up to the round-off of deriving alpha..delta (eq. 17).
test('lumped-matches-physical', sh,
  args : [files('cross-check.sh'), furuta_exe, csvcmp_exe,
          'scenarios/lund-release.ini', 'scenarios/lumped-table2.ini',
          meson.current_build_dir(), '--rtol', '1e-6', '--atol', '1e-9'],
  workdir : source_root,
  suite : 'regression')

# csvcmp itself, on files it writes (suite 'tools' too: it needs no simulator).
test('csvcmp', sh,
  args : [files('csvcmp-test.sh'), csvcmp_exe],
  suite : ['regression', 'tools'])
