# The Python binding (tools/python/furuta.py, furuta_env.py) against the
# CLI's numbers (suite 'python'): Debian's python3 with python3-numpy
# (tools/test installs it), the built libfuruta.so through FURUTA_LIB.
py3_numpy = find_program('/usr/bin/python3', required : false)
if py3_numpy.found()
  py_env = environment()
  py_env.set('FURUTA_LIB', furuta_shlib.full_path())
  py_env.set('FURUTA_SIM', furuta_exe.full_path())
  # A sanitized library in an uninstrumented python: its runtime must be
  # loaded first, and python's own allocations are not ours to judge.
  if sanitizer_preload != ''
    py_env.set('LD_PRELOAD', sanitizer_preload)
    py_env.set('ASAN_OPTIONS', 'detect_leaks=0:abort_on_error=1')
  endif
  test('python-binding', py3_numpy,
    args : [files('test_binding.py'), meson.project_source_root()],
    env : py_env, depends : [furuta_shlib, furuta_exe],
    suite : 'python', timeout : 300)
endif
