# Measurements in the loop (suite 'unit': the sensor and the sampled law's
# output path as C; suite 'analytic': the built binary's torque against an
# independent computation from its own rows, loop.py).
exe = executable('unit_loop_sensor', 'test_sensor.c',
  dependencies : furuta_dep, include_directories : test_inc)
test('loop-sensor', exe, suite : 'unit')
test('loop', find_program('/usr/bin/python3', 'python3'),
  args : [files('loop.py'), furuta_exe, files('loop.ini')],
  suite : 'analytic', timeout : 300)
