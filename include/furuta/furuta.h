/* libfuruta: every public header at once, for C and C++ (the declarations
 * get C linkage inside extern "C"; from C++ include this header rather than
 * the single ones). README, "C library", shows a program; each header
 * gives its functions' contracts:
 *   scenario.h  load a scenario (file, stream, text; --set overrides)
 *   sim.h       run it whole, rows and events to callbacks
 *   session.h   step it from a control loop (the step API)
 *   output.h    write a run's rows as the command line does (CSV, .npy)
 *   error.h     the error record every fallible function fills
 *   version.h   the version compiled against, and the library's
 * and the modules under them (model, friction, input, control, measure,
 * csv), the analysis (analysis, linalg), identification (ident, ident_oe,
 * lsq) and replay. */
#ifndef FURUTA_FURUTA_H
#define FURUTA_FURUTA_H

/* the C headers the library's include, outside extern "C" */
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#include "furuta/analysis.h"
#include "furuta/control.h"
#include "furuta/controller.h"
#include "furuta/csv.h"
#include "furuta/error.h"
#include "furuta/extctl.h"
#include "furuta/friction.h"
#include "furuta/ident.h"
#include "furuta/ident_oe.h"
#include "furuta/ini.h"
#include "furuta/input.h"
#include "furuta/linalg.h"
#include "furuta/lsq.h"
#include "furuta/measure.h"
#include "furuta/model.h"
#include "furuta/output.h"
#include "furuta/replay.h"
#include "furuta/sample.h"
#include "furuta/scenario.h"
#include "furuta/session.h"
#include "furuta/sim.h"
#include "furuta/version.h"

#ifdef __cplusplus
}
#endif

#endif
