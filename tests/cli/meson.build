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

test('held', find_program('sh'),
  args : [files('held.sh'), furuta_exe, meson.current_source_dir()],
  suite : 'cli')
