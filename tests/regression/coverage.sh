#!/bin/sh
# Checks that the regression suite covers every scenario: each
# scenarios/*.ini and tests/regression/*.ini must be listed in
# tests/regression/meson.build, and each tests/references/*.csv must belong
# to a listed scenario.
#
#     coverage.sh LISTED_NAME...     (run from the repository root)
set -u

listed=" $* "
status=0
for f in scenarios/*.ini tests/regression/*.ini; do
    [ -e "$f" ] || continue
    name=$(basename "$f" .ini)
    case $listed in
        *" $name "*) ;;
        *)
            echo "FAIL: $f is not listed in tests/regression/meson.build"
            status=1
            ;;
    esac
done
for f in tests/references/*.csv; do
    [ -e "$f" ] || continue
    name=$(basename "$f" .csv)
    case $listed in
        *" $name "*) ;;
        *)
            echo "FAIL: $f belongs to no listed scenario (stale reference?)"
            status=1
            ;;
    esac
done
exit "$status"
