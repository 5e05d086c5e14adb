#!/bin/sh
# A process controller that misbehaves on request, for tests/ctl/run.sh:
# FURUTA_CONTROLLER_mode ([controller] mode) says how. It answers u = 0
# to the samples it does answer.
#   ok           answers every sample
#   exit         answers 2 samples, then exits with status 3
#   garbage      answers "hello"
#   two_values   answers "1 2"
#   two_lines    answers "0" twice per sample, in one write
#   nan          answers "nan"
#   banner       writes a line before the first sample
#   sleep        never answers (sleeps)
#   stubborn     ignores SIGTERM and end of file, never answers
#   close_input  reads the first sample, closes its input, answers it, then
#                exits with status 5 after a moment: the next write meets
#                a closed pipe (EPIPE, the SIGPIPE case)
#   linger       answers every sample but ignores end of file at the end
#                (sleeps): killed after the timeout
#   env          answers FURUTA_PERIOD, then FURUTA_CONTROLLER_x, ...
# With [controller] pidfile = FILE it first writes its process id there.
mode=${FURUTA_CONTROLLER_mode:-ok}
[ -n "${FURUTA_CONTROLLER_pidfile:-}" ] && echo $$ >"$FURUTA_CONTROLLER_pidfile"
case $mode in
    ok) while read -r line; do echo 0; done ;;
    exit) read -r line; echo 0; read -r line; echo 0; exit 3 ;;
    garbage) read -r line; echo hello ;;
    two_values) read -r line; echo "1 2" ;;
    two_lines) while read -r line; do printf '0\n0\n'; done ;;
    nan) read -r line; echo nan ;;
    banner) echo "controller ready"; while read -r line; do echo 0; done ;;
    sleep) exec sleep 1000 ;;
    stubborn) trap '' TERM; while :; do sleep 1; done ;;
    close_input) read -r line; exec 0<&-; echo 0; sleep 0.3; exit 5 ;;
    linger) trap '' TERM; while read -r line; do echo 0; done; sleep 1000 ;;
    env) read -r line; echo "$FURUTA_PERIOD"; read -r line
         echo "$FURUTA_CONTROLLER_x"; read -r line; echo "$FURUTA_PROTOCOL"
         while read -r line; do echo 0; done ;;
    *) echo "child.sh: unknown mode $mode" >&2; exit 2 ;;
esac
