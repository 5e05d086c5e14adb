# Analysis and linear algebra (suite 'unit'): closed forms, long double
# references and self-consistency of linalg and analysis; the equilibria,
# linearize and gains subcommands through the binary (suite 'cli').
foreach name : ['linalg', 'analysis']
  exe = executable('unit_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test(name, exe, suite : 'unit')
endforeach
test('analysis-cli', find_program('sh'),
  args : [files('run.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

# fu_linalg_place refuses non-finite gains (a survivor of tools/mutants)
test('place-nonfinite', executable('unit_place_nonfinite',
    'test_place_nonfinite.c',
    dependencies : furuta_dep, include_directories : test_inc),
  suite : 'unit')
