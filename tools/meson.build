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

# The Python binding (furuta.py, furuta_env.py), installed as plain files
# under DATADIR/furuta-sim/python (no python module or site-packages: a
# user puts that directory on PYTHONPATH). furuta_installed.py beside them
# gives the way from there to LIBDIR, where furuta.py looks for
# libfuruta.so.0 first (it holds under a DESTDIR or a moved prefix too).
py_dir = get_option('datadir') / 'furuta-sim' / 'python'
py_libdir_rel = run_command(find_program('python3'), '-c',
  'import os, sys; print(os.path.relpath(*sys.argv[1:]))',
  get_option('prefix') / get_option('libdir'),
  get_option('prefix') / py_dir, check : true).stdout().strip()
configure_file(output : 'furuta_installed.py',
  configuration : {'LIBDIR_REL' : py_libdir_rel},
  input : 'python/furuta_installed.py.in',
  install_dir : py_dir)
install_data('python/furuta.py', 'python/furuta_env.py', install_dir : py_dir)
