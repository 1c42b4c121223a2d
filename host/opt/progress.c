/*
 * progress.c — the progress bar (see progress.h).
 */
#include "progress.h"
#include "hal/clock.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

#define BAR_WIDTH 30

void opt_progress_begin(opt_progress *pg, opt_progress_mode mode, const char *label, long total)
{
    pg->enabled = (mode == OPT_PROGRESS_ON) || (mode == OPT_PROGRESS_AUTO && isatty(fileno(stderr)));
    pg->label = label;
    pg->total = total;
    pg->last_draw_s = -1.0;
    pg->drawn = 0;
}

static void draw(opt_progress *pg, long done, double best_f)
{
    char bar[BAR_WIDTH + 1];
    int i;
    if (pg->total > 0) {
        double frac = (double)done / (double)pg->total;
        int full;
        if (frac > 1.0) {
            frac = 1.0;
        }
        full = (int)(frac * BAR_WIDTH + 0.5);
        for (i = 0; i < BAR_WIDTH; ++i) {
            bar[i] = (i < full) ? '#' : '.';
        }
        bar[BAR_WIDTH] = '\0';
        fprintf(stderr, "\r%s [%s] %3d%% %ld/%ld evals, best %.6g  ", pg->label, bar, (int)(frac * 100.0 + 0.5),
                done, pg->total, best_f);
    } else {
        /* no evaluation limit: a spinner-free count is all we can honestly show */
        fprintf(stderr, "\r%s %ld evals, best %.6g  ", pg->label, done, best_f);
    }
    fflush(stderr);
    pg->drawn = 1;
}

void opt_progress_update(opt_progress *pg, long done, double best_f)
{
    double t;
    if (!pg->enabled) {
        return;
    }
    t = clock_mono_s();
    if (pg->last_draw_s >= 0.0 && t - pg->last_draw_s < 0.1) {
        return;
    }
    pg->last_draw_s = t;
    draw(pg, done, best_f);
}

void opt_progress_end(opt_progress *pg, long done, double best_f)
{
    if (!pg->enabled) {
        return;
    }
    draw(pg, done, best_f);
    fputc('\n', stderr);
    fflush(stderr);
}
