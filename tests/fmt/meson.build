# The number formatter (suite 'unit'): fu_fmt_g byte-identical to glibc's
# snprintf("%.*g") and round-tripping through strtod; three sections that
# run in parallel. `unit_fmt random long` (or FU_FMT_LONG=1) is the long
# run over 10^8 random bit patterns, not part of the suite.
unit_fmt = executable('unit_fmt', 'test_fmt.c',
  dependencies : furuta_dep, include_directories : test_inc)
foreach section : ['random', 'sim', 'cases']
  test('fmt-' + section, unit_fmt, args : [section], suite : 'unit',
    timeout : 120)
endforeach

# Not a test: ns per number for fu_fmt_g and snprintf
# (bench_fmt [PRECISION [COUNT]]).
executable('bench_fmt', 'bench_fmt.c', dependencies : furuta_dep,
  include_directories : test_inc)
