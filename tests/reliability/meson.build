# Odd-but-valid input (suite 'reliability'): variants of the plain
# scenarios and table here, spelt in every way the README allows (CRLF,
# tabs, comments after values, no final newline, a BOM, repeated sections,
# keys in any order, ...), must be accepted and give exactly the plain
# version's CSV. run.sh derives the variants at test time (variants.awk).
rel_run = files('run.sh')
foreach part : ['scenario', 'table', 'sources', 'describe']
  test('odd-valid-' + part, find_program('sh'),
    args : [rel_run, furuta_exe, meson.current_source_dir(), part],
    suite : 'reliability',
    timeout : 300)
endforeach
