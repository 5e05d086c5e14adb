# The furuta-sim executable: the command line only (arguments, files,
# signals, exit statuses); everything it computes is in the library.
static_exe = get_option('static_executable')
if static_exe and get_option('b_sanitize') != 'none'
  error('-Dstatic_executable=true cannot be combined with -Db_sanitize: ' +
        'the sanitizers\' run-time libraries are shared')
endif
furuta_exe = executable('furuta-sim',
  'main.c', 'cli_analysis.c', 'cli_ident.c', 'cli_output.c',
  'cli_replay.c', 'cli_util.c',
  c_args : '-DFU_VERSION="@0@"'.format(meson.project_version()),
  link_args : static_exe ? ['-static'] : [],
  dependencies : furuta_dep,
  install : true)
