# Test suites: unit (per module), scenario (the loader), analytic (closed
# forms and invariants), bad (the bad-input catalogue, via the binary),
# regression (stored references, via the binary), cli (the binary's options),
# fuzz (-Dfuzz=true: the fuzz harnesses' regression corpus, tests/fuzz).
test_inc = include_directories('.')
# A sanitized libfuruta.so loaded by an uninstrumented python: the
# sanitizers' runtimes must be loaded first (LD_PRELOAD), and python's own
# allocations are not ours to judge. Tests and tools that start python on
# the library take it from FURUTA_PY_PRELOAD.
sanitizer_preload = ''
if get_option('b_sanitize') != 'none'
  preload = []
  foreach rt : [['address', 'libasan.so'], ['undefined', 'libubsan.so']]
    if get_option('b_sanitize').contains(rt[0])
      preload += run_command(cc.cmd_array() + ['-print-file-name=' + rt[1]],
                             check : true).stdout().strip()
    endif
  endforeach
  sanitizer_preload = ' '.join(preload)
endif

subdir('unit')
subdir('session')  # the step API (furuta/session.h)
subdir('python')   # its Python binding (tools/python)
subdir('fmt')      # the number formatter
subdir('scenario')
subdir('analytic')
subdir('bad')
subdir('regression')
subdir('independent')  # references against SciPy; accuracy regression
subdir('cli')
subdir('analysis')   # equilibria, linearisation, gains; linalg
subdir('install')  # install, man page, completion; tools/plot, tools/sweep
subdir('reliability')
subdir('ident')      # identify (eqs. 44-46), measurements, chirp/multisine
subdir('replay')     # replay: a scenario's model against recordings
subdir('loop')       # measurements in the loop: [sensor], delay, amplifier
subdir('ctl')        # external controllers: plugins and processes
if get_option('fuzz')
  subdir('fuzz')   # libFuzzer harnesses (clang only)
endif
