# The installed headers, under INCLUDEDIR/furuta/: the library's public API,
# one a line (so that additions merge). Each compiles on its own (C11,
# -pedantic; tests/install/library.sh checks) and furuta.h includes them
# all. Left out, being internal to the library (only its own modules use
# them): fmt.h (the CSV writer's formatter), npy.h (output's .npy writer)
# and nvec.h (the driver's vector operations; it needs SUNDIALS' headers).
furuta_headers = files(
  'analysis.h',
  'control.h',
  'controller.h',
  'csv.h',
  'error.h',
  'extctl.h',
  'friction.h',
  'furuta.h',
  'ident.h',
  'ident_oe.h',
  'ini.h',
  'input.h',
  'linalg.h',
  'lsq.h',
  'measure.h',
  'model.h',
  'output.h',
  'replay.h',
  'sample.h',
  'scenario.h',
  'session.h',
  'sim.h',
)
install_headers(furuta_headers, subdir : 'furuta')

# furuta/version.h, from the project's version and the soname's.
furuta_version_h = configure_file(input : 'version.h.in',
  output : 'version.h',
  configuration : {
    'VERSION' : meson.project_version(),
    'MAJOR' : furuta_version[0],
    'MINOR' : furuta_version[1],
    'PATCH' : furuta_version[2],
    'ABI' : furuta_abi_version,
  },
  install : true,
  install_dir : get_option('includedir') / 'furuta')
