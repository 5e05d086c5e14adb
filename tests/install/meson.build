# Suite 'install': `meson install` into a DESTDIR, then the installed
# binary on an installed scenario, `man -l` on the installed page and the
# bash completion (install.sh), and a program built against the installed
# libfuruta (library.sh). Suite 'tools': tools/plot, tools/sweep,
# tools/animate, tools/bench
# (that it runs, not how fast) on the built binary, and tools/mutants
# (mutants.sh: generation and a run on a fixture). The scripts install
# what they lack (man-db, gnuplot-nox, parallel, GNU time) through
# tools/lib/setup.sh; FURUTA_BUILD points its lock at this build
# directory, so that concurrent tests do not run apt-get at once.
bash = find_program('bash')
meson_prog = find_program('meson')
tools_env = {'FURUTA_BUILD' : meson.project_build_root(),
             'FURUTA_SIM' : furuta_exe.full_path(),
             'FURUTA_PY_PRELOAD' : sanitizer_preload}

test('install', bash,
  args : [files('install.sh'), meson_prog.full_path(),
          meson.project_build_root(), meson.project_source_root(),
          furuta_exe],
  depends : [furuta_man],
  env : tools_env,
  suite : 'install',
  timeout : 300)

# libfuruta installed: a C program built against the staged tree with
# pkg-config (shared and static), the headers, the exports, the version.
test('library', bash,
  args : [files('library.sh'), meson_prog.full_path(),
          meson.project_build_root(), meson.project_source_root(),
          furuta_exe],
  depends : [furuta_shlib, furuta_lib, furuta_man],
  env : tools_env,
  suite : 'install',
  timeout : 300)

test('plot', bash,
  args : [files('plot.sh'), meson.project_source_root(), furuta_exe],
  env : tools_env,
  suite : 'tools',
  timeout : 300)

# about 15 sweeps, each starting GNU parallel: minutes on a loaded machine
test('sweep', bash,
  args : [files('sweep.sh'), meson.project_source_root(), furuta_exe],
  env : tools_env,
  suite : 'tools',
  timeout : 600)

test('bench', bash,
  args : [files('bench.sh'), meson.project_source_root(), furuta_exe],
  depends : [bench_step_exe, furuta_shlib],
  env : tools_env,
  suite : 'tools',
  timeout : 300)

# tools/mutants: --list on src/ and a six-mutant run on a tiny fixture
# project (tests/install/mutants-fixture), not the mutation run itself.
test('mutants', bash,
  args : [files('mutants.sh'), meson.project_source_root()],
  env : tools_env,
  suite : 'tools',
  timeout : 300)

# tools/animate: the GIF parsed (frames, delay, size), the geometry against
# phi and theta, the scenario's lengths, bad input.
test('animate', bash,
  args : [files('animate.sh'), meson.project_source_root(), furuta_exe],
  env : tools_env,
  suite : 'tools',
  timeout : 300)
