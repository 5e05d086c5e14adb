lib_sources = files(
  'analysis.c',
  'control.c',
  'csv.c',
  'error.c',
  'friction.c',
  'ini.c',
  'input.c',
  'linalg.c',
  'model.c',
  'npy.c',
  'scenario.c',
  'sim.c',
  'table.c',
)

furuta_lib = static_library('furuta', lib_sources,
  include_directories : inc,
  dependencies : [sundials_dep, m_dep])

furuta_dep = declare_dependency(link_with : furuta_lib,
  include_directories : inc,
  dependencies : [sundials_dep, m_dep])

furuta_exe = executable('furuta-sim', 'main.c', 'cli_analysis.c',
  c_args : '-DFU_VERSION="@0@"'.format(meson.project_version()),
  dependencies : furuta_dep,
  install : true)
