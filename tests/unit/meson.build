# Unit tests, one program per module (suite 'unit'). test_model reads the
# 40-digit eq. (24) vectors, a copy of ../shared/vectors/eq24.csv, and those
# of the general model (beta_s != beta), data/eq24_general.csv, which
# gen_eq24_general.py makes; the test model-general-symbolic checks the
# general equations symbolically and that the file is what the generator
# makes (it skips without python3-sympy and python3-mpmath).
unit_model = executable('unit_model', 'test_model.c',
  dependencies : furuta_dep, include_directories : test_inc)
test('model', unit_model,
  args : [files('data/eq24.csv'), files('data/eq24_general.csv')],
  suite : 'unit')
unit_python = find_program('/usr/bin/python3', 'python3', required : false)
if unit_python.found()
  test('model-general-symbolic', unit_python,
    args : [files('gen_eq24_general.py'), '--check',
            files('data/eq24_general.csv')],
    suite : 'unit', timeout : 600)
endif

foreach name : ['friction', 'pend_friction', 'control', 'input', 'csv', 'npy',
                'nvec']
  exe = executable('unit_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test(name, exe, suite : 'unit')
endforeach

# The private name tables (src/names.h), so the library's include path.
unit_names = executable('unit_names', 'test_names.c',
  dependencies : furuta_dep, include_directories : [test_inc, lib_inc])
test('names', unit_names, suite : 'unit')

# A library caller gets furuta-sim's bytes for the same scenario (the
# [output] measurement model, .npy, the events file): the test runs the
# built furuta-sim on the scenario it runs through furuta/output.h.
unit_output = executable('unit_output', 'test_output.c',
  dependencies : furuta_dep, include_directories : test_inc)
test('output', unit_output,
  args : [furuta_exe, files('data/measured.ini')],
  suite : 'unit')
