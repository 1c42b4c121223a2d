/*
 * progress.h — the optimisers' progress bar on stderr. Internal.
 *
 * Drawn only when enabled (OPT_PROGRESS_ON, or AUTO and stderr is a
 * terminal), at most ten times a second, on one line rewritten with '\r';
 * opt_progress_end() finishes the line. Silent otherwise, so logs and
 * test output stay clean.
 */
#ifndef LM_OPT_PROGRESS_H
#define LM_OPT_PROGRESS_H

#include "opt.h"

typedef struct opt_progress {
    int enabled;
    const char *label;
    long total;           /* evaluations expected (0: unknown) */
    double last_draw_s;
    int drawn;
} opt_progress;

void opt_progress_begin(opt_progress *pg, opt_progress_mode mode, const char *label, long total);
void opt_progress_update(opt_progress *pg, long done, double best_f);
void opt_progress_end(opt_progress *pg, long done, double best_f);

#endif
