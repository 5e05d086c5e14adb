# libFuzzer harnesses for every parser (-Dfuzz=true, clang only): the
# scenario loader with --set overrides, the table input's CSV reader,
# csvcmp's options and CSV reading and comparing, and the identification
# data reader with the identification on what it read. tools/fuzz builds and runs them; here
# each harness also replays its regression corpus, regressions/NAME/ (every
# crasher found, kept after its fix), as an ordinary test (suite 'fuzz').
if cc.get_id() != 'clang'
  error('-Dfuzz=true needs clang (libFuzzer); this compiler is ' +
        cc.get_id() + '. Configure a separate build directory with ' +
        'CC=clang meson setup build-fuzz -Dfuzz=true (or run tools/fuzz).')
endif
if not cc.links('''
    #include <stddef.h>
    #include <stdint.h>
    int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);
    int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
    { (void)d; (void)n; return 0; }''',
    args : '-fsanitize=fuzzer', name : 'libFuzzer')
  error('clang cannot link -fsanitize=fuzzer: libFuzzer\'s runtime is ' +
        'missing. Install it with: apt-get install libclang-rt-dev')
endif

# The library again, with the coverage instrumentation libFuzzer steers by
# and the sanitizers (also when b_sanitize is not set); a UBSan report
# aborts, so that the fuzzer counts it as a crash.
fuzz_c_args = ['-fsanitize=fuzzer-no-link,address,undefined',
               '-fno-sanitize-recover=all']
fuzz_link_args = ['-fsanitize=fuzzer,address,undefined']

fuzz_lib = static_library('furuta-fuzz', lib_sources,
  c_args : fuzz_c_args,
  include_directories : [inc, lib_inc],
  dependencies : [sundials_dep, m_dep])

fs = import('fs')

# name : [source, extra c_args]
fuzz_harnesses = {
  'scenario' : ['fuzz_scenario.c',
    ['-DFU_FUZZ_SCENARIO_NAME="@0@"'.format(
      meson.project_source_root() / 'scenarios' / 'fuzz.ini')]],
  'table' : ['fuzz_table.c', []],
  'csvcmp' : ['fuzz_csvcmp.c', []],
  'ident' : ['fuzz_ident.c', []],
}

foreach name, spec : fuzz_harnesses
  exe = executable('fuzz-' + name, spec[0],
    c_args : fuzz_c_args + spec[1],
    link_args : fuzz_link_args,
    link_with : fuzz_lib,
    include_directories : inc,
    dependencies : [sundials_dep, m_dep],
    install : false)
  # -runs=0: run every file of the directory once, no fuzzing; -max_len
  # large so that no file is cut to libFuzzer's default of 4096 bytes;
  # -error_exitcode=1, as libFuzzer's own 77 means "skipped" to meson. (A
  # harness that has found nothing yet has no directory: git keeps none.)
  regressions = meson.current_source_dir() / 'regressions' / name
  if fs.is_dir(regressions)
    test('fuzz-regressions-' + name, exe,
      args : ['-runs=0', '-max_len=1048576', '-error_exitcode=1',
              regressions],
      env : ['ASAN_OPTIONS=detect_leaks=1:abort_on_error=1',
             'UBSAN_OPTIONS=print_stacktrace=1'],
      suite : 'fuzz')
  endif
endforeach
