test('cli', find_program('sh'),
  args : [files('run.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

test('presets', find_program('sh'),
  args : [files('presets.sh'), furuta_exe,
          meson.project_source_root() / 'scenarios'],
  suite : 'cli')

test('failures', find_program('sh'),
  args : [files('failures.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'reliability',
  timeout : 120)

test('stats', find_program('sh'),
  args : [files('stats.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

test('ident-oom', find_program('sh'),
  args : [files('ident_oom.sh'), furuta_exe],
  suite : 'cli')

test('toolkit', find_program('sh'),
  args : [files('toolkit.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

# The command line's files, with one allocation made to fail (malloc
# wrapped at link time: deterministic, and it works in every build).
cli_output_test = executable('test_cli_output', 'test_cli_output.c',
  '../../src/cli/cli_output.c',
  include_directories : [test_inc, include_directories('../../src/cli')],
  dependencies : furuta_dep,
  link_args : ['-Wl,--wrap=malloc'])
test('cli-output', cli_output_test, args : [meson.current_build_dir()],
  suite : 'cli')

test('held', find_program('sh'),
  args : [files('held.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

test('multisine-limit', find_program('sh'),
  args : [files('multisine_limit.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')

test('work-columns', find_program('sh'),
  args : [files('work-columns.sh'), furuta_exe, meson.project_source_root()],
  workdir : meson.project_source_root(),
  suite : 'cli',
  timeout : 120)

test('lazy', find_program('sh'),
  args : [files('lazy.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')
