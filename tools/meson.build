# Developer tools. csvcmp compares trajectory CSVs within tolerances; the
# regression tests (tests/regression) and tools/regen-references use it.
# Not installed: it is part of the test harness, not of the simulator.
csvcmp_exe = executable('csvcmp', 'csvcmp.c',
  dependencies : m_dep,
  install : false)
