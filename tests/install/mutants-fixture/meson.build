# A tiny project for tests/install/mutants.sh: tools/mutants --root runs
# on it end to end in seconds (see src/fix.c for what each part is for).
project('mutants-fixture', 'c',
  default_options : ['c_std=c11', 'warning_level=3', 'werror=true'])
fix = static_library('fix', 'src/fix.c')
test('fix-clamp', executable('test_clamp', 'test_clamp.c', link_with : fix))
test('fix-loop', executable('test_loop', 'test_loop.c', link_with : fix),
  timeout : 3)
