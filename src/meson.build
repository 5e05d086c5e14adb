lib_sources = files(
  'analysis.c',
  'control.c',
  'csvread.c',
  'csv.c',
  'error.c',
  'extctl.c',
  'fmt.c',
  'friction.c',
  'ident.c',
  'ident_oe.c',
  'ident_read.c',
  'ini.c',
  'input.c',
  'linalg.c',
  'lsq.c',
  'measure.c',
  'model.c',
  'names.c',
  'npy.c',
  'output.c',
  'nvec.c',
  'plugin.c',
  'process.c',
  'replay.c',
  'scenario_describe.c',
  'scenario_keys.c',
  'scenario_load.c',
  'scenario_text.c',
  'session.c',
  'sim.c',
  'table.c',
  'version.c',
)

# The formatter's table of powers of ten, computed exactly at build time
# (src/fmt_pow10_gen.c) rather than at the first call of every process.
fmt_pow10_gen = executable('fmt_pow10_gen', 'fmt_pow10_gen.c', native : true)
fmt_pow10_h = custom_target('fmt_pow10.h',
  output : 'fmt_pow10.h',
  command : [fmt_pow10_gen],
  capture : true)
lib_sources += fmt_pow10_h
# build/src/, where fmt_pow10.h is, for libraries defined elsewhere
# (tests/fuzz) that compile lib_sources
lib_inc = include_directories('.')

# dlopen for controller plugins (src/plugin.c): in libc itself since glibc
# 2.34; older C libraries keep it in libdl.
dl_dep = dependency('', required : false)
if not cc.has_function('dlopen', prefix : '#include <dlfcn.h>')
  dl_dep = cc.find_library('dl', required : true)
endif

# Installed, libfuruta.a is a real archive (meson makes the uninstalled
# ones thin: lists of the build tree's object files).
furuta_lib = static_library('furuta', lib_sources,
  include_directories : inc,
  dependencies : [sundials_dep, m_dep, dl_dep],
  install : true)

# libfuruta.so for callers outside the build (the Python binding, a C
# program linked with pkg-config): the same objects, a versioned soname,
# and only the public API exported (libfuruta.map). The programs built
# here link the static archive above.
furuta_map = files('libfuruta.map')
furuta_shlib = shared_library('furuta',
  objects : furuta_lib.extract_all_objects(recursive : true),
  version : meson.project_version(),
  soversion : furuta_abi_version,
  link_args : ['-Wl,--version-script=' +
               meson.current_source_dir() / 'libfuruta.map'],
  link_depends : furuta_map,
  dependencies : [sundials_dep, m_dep, dl_dep],
  install : true)

# furuta.pc: `pkg-config --cflags --libs furuta` (the shared library), and
# with --static the libraries libfuruta.a needs. Debian's SUNDIALS has no
# .pc files to require, so its libraries are plain -l flags.
furuta_libs_private = []
foreach name : sundials_names + ['m']
  furuta_libs_private += '-l' + name
endforeach
if dl_dep.found()
  furuta_libs_private += '-ldl'
endif
pkg = import('pkgconfig')
pkg.generate(furuta_shlib,
  name : 'furuta',
  filebase : 'furuta',
  description : 'Furuta pendulum simulator library (exact stick-slip, CVODE)',
  libraries_private : furuta_libs_private)

furuta_dep = declare_dependency(link_with : furuta_lib,
  include_directories : inc,
  dependencies : [sundials_dep, m_dep, dl_dep])

subdir('cli')

# The man pages furuta-sim(1) (the command line) and furuta-sim-scenario(5)
# (the scenario format): scdoc sources, the version and the data directory
# filled in, turned into roff at build time and installed. scdoc is a build
# requirement (tools/lib/setup.sh installs it like the compiler).
scdoc = find_program('scdoc', required : false)
if not scdoc.found()
  error('scdoc not found: it turns the man pages src/furuta-sim.1.scd and ' +
        'src/furuta-sim-scenario.5.scd into roff. Install it with: ' +
        'apt-get install scdoc')
endif
furuta_man = []
foreach page : [['furuta-sim', '1'], ['furuta-sim-scenario', '5']]
  name = page[0] + '.' + page[1]
  man_scd = configure_file(input : name + '.scd',
    output : name + '.scd',
    configuration : {
      'VERSION' : meson.project_version(),
      'DATADIR' : get_option('prefix') / get_option('datadir'),
    })
  furuta_man += custom_target(name,
    input : man_scd,
    output : name,
    command : [scdoc],
    feed : true,
    capture : true,
    install : true,
    install_dir : get_option('mandir') / ('man' + page[1]))
endforeach
