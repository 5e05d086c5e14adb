# Developer tools. csvcmp compares trajectory CSVs within tolerances; the
# regression tests (tests/regression) and tools/regen-references use it.
# Not installed: it is part of the test harness, not of the simulator.
csvcmp_exe = executable('csvcmp', 'csvcmp.c',
  dependencies : m_dep,
  install : false)

# tools/bench's section "step": one control step through the step API
# (tools/bench.d/step.c). Not installed, not a test.
bench_step_exe = executable('bench-step', 'bench.d/step.c',
  dependencies : furuta_dep,
  install : false)
