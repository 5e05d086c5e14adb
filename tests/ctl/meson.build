# External controllers (suite 'ctl'): the example plugin of
# scenarios/controllers/ and tests/ctl/bad_plugin.c built as loadable
# modules, then tests/ctl/run.sh runs the binary with them and with the
# process controllers (scenarios/controllers/lund_balance.py,
# tests/ctl/child.sh).
ctl_modules = [
  shared_module('lund_balance',
    '../../scenarios/controllers/lund_balance.c',
    name_prefix : '',
    include_directories : inc,
    dependencies : m_dep),
  shared_module('bad_plugin', 'bad_plugin.c',
    name_prefix : '', include_directories : inc),
  shared_module('bad_plugin_version', 'bad_plugin.c',
    name_prefix : '', include_directories : inc,
    c_args : ['-DBAD_VERSION']),
  shared_module('bad_plugin_noentry', 'bad_plugin.c',
    name_prefix : '', include_directories : inc,
    c_args : ['-DNO_ENTRY']),
  shared_module('bad_plugin_nullentry', 'bad_plugin.c',
    name_prefix : '', include_directories : inc,
    c_args : ['-DNULL_ENTRY']),
]

test('ctl', find_program('sh'),
  args : [files('run.sh'), furuta_exe, csvcmp_exe,
          meson.project_source_root(), meson.current_build_dir()],
  depends : ctl_modules,
  suite : 'ctl',
  timeout : 120)
