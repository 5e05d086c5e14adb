# Analytic and invariant tests (suite 'analytic'): closed forms and
# conserved quantities checked through the library's CVODE driver, with no
# stored data. record.h builds scenarios in C and records the run.
foreach name : ['invariants', 'block']
  exe = executable('analytic_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test(name, exe, suite : 'analytic', timeout : 300)
endforeach
