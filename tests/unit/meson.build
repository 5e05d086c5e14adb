# Unit tests, one program per module (suite 'unit'). test_model reads the
# 40-digit eq. (24) vectors, a copy of ../shared/vectors/eq24.csv.
unit_model = executable('unit_model', 'test_model.c',
  dependencies : furuta_dep, include_directories : test_inc)
test('model', unit_model, args : [files('data/eq24.csv')], suite : 'unit')

foreach name : ['friction', 'pend_friction', 'input', 'csv', 'npy', 'nvec']
  exe = executable('unit_' + name, 'test_' + name + '.c',
    dependencies : furuta_dep, include_directories : test_inc)
  test(name, exe, suite : 'unit')
endforeach
