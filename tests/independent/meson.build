# Suite 'independent': the stored references checked against computations
# that do not trust furuta-sim (tests/independent/check.py says how).
#
# independent-NAME, for every regression scenario (the lists of
# ../regression/meson.build, so a new scenario is covered as soon as it is
# listed there): the reference against tools/scipy_furuta.py, an independent
# SciPy implementation, at rtol 1e-12 (states and events to 1e-6, and the
# accuracy figure of ./accuracy). Scenarios SciPy does not reproduce are
# listed in ./accuracy with the reason; their test checks that the reason
# still holds. Skips (77) only when no Python with SciPy is found.
#
# tight-NAME: the accuracy regression: furuta-sim at rtol 1e-12 against the
# stored reference at 1e-9, for references accurate to better than 1e-9
# (./accuracy): a smooth run, continuous feedback, a breakaway on a ramp
# and at an input step, and stick-slip cycles (events-all-columns: 9
# switches). Not lumped-upright-fall: its reference is made at rtol 1e-13,
# tighter than the check's run.
# Debian's python3 first: python3-scipy installs for it (a python3 earlier
# on PATH, e.g. pyenv's, may lack it; check.py looks for SciPy itself too).
py3 = find_program('/usr/bin/python3', 'python3')
check_py = files('check.py')
out_dir = meson.current_build_dir()

foreach group : [['scenarios', shipped_scenarios],
                 ['tests/regression', test_scenarios]]
  foreach name : group[1]
    test('independent-' + name, py3,
      args : [check_py, 'independent', furuta_exe, csvcmp_exe, name,
              group[0] / name + '.ini', out_dir],
      workdir : source_root,
      suite : 'independent',
      timeout : 300)
  endforeach
endforeach

foreach scenario : ['scenarios/lund-spinning.ini',
                    'scenarios/lund-balance.ini',
                    'scenarios/ramp-breakaway.ini',
                    'tests/regression/step-coulomb.ini',
                    'tests/regression/events-all-columns.ini']
  name = scenario.split('/')[-1].replace('.ini', '')
  test('tight-' + name, py3,
    args : [check_py, 'tight', furuta_exe, csvcmp_exe, name, scenario, out_dir],
    workdir : source_root,
    suite : 'independent')
endforeach
