/*
 * forceplate.c — see forceplate.h.
 */
#include "forceplate.h"

#include <string.h>

void forceplate_init(forceplate *fp, const forceplate_config *cfg)
{
    memset(fp, 0, sizeof *fp);
    fp->cfg.threshold_n = 25.0;
    fp->cfg.zero_window = 200;
    fp->cfg.pretrigger = 100;
    if (cfg != NULL) { /* a zero field keeps its default */
        if (cfg->threshold_n > 0.0) {
            fp->cfg.threshold_n = cfg->threshold_n;
        }
        if (cfg->zero_window > 0) {
            fp->cfg.zero_window = cfg->zero_window;
        }
        if (cfg->pretrigger > 0) {
            fp->cfg.pretrigger = cfg->pretrigger;
        }
    }
    if (fp->cfg.zero_window > FP_MAX_WINDOW) {
        fp->cfg.zero_window = FP_MAX_WINDOW;
    }
    if (fp->cfg.pretrigger > FP_MAX_PRETRIGGER) {
        fp->cfg.pretrigger = FP_MAX_PRETRIGGER;
    }
    fp->ring_len = fp->cfg.zero_window + fp->cfg.pretrigger;
    fp->touchdown_index = -1;
}

/* mean of the zero window: the oldest zero_window entries of the ring */
static void window_mean(forceplate *fp, double out[6])
{
    int64_t n = fp->n_seen < fp->ring_len ? fp->n_seen : fp->ring_len;
    int64_t use = n - fp->cfg.pretrigger;
    int64_t k;
    int c;
    for (c = 0; c < 6; ++c) {
        out[c] = 0.0;
    }
    if (use <= 0) {
        return;
    }
    /* the entry written k samples ago is at (n_seen - 1 - k) % ring_len */
    for (k = fp->cfg.pretrigger; k < n; ++k) {
        const double *v = fp->ring[(fp->n_seen - 1 - k) % fp->ring_len];
        for (c = 0; c < 6; ++c) {
            out[c] += v[c];
        }
    }
    for (c = 0; c < 6; ++c) {
        out[c] /= (double)use;
    }
}

int forceplate_step(forceplate *fp, const rig_sample *s, double force_n[3], double moment_nm[3])
{
    const unsigned need = (1u << PART_FP_FORCE) | (1u << PART_FP_MOMENT);
    int c;
    int is_touchdown = 0;
    if ((s->parts & need) != need) {
        return 0;
    }
    if (!fp->touched_down) {
        int slot = (int)(fp->n_seen % fp->ring_len);
        for (c = 0; c < 3; ++c) {
            fp->ring[slot][c] = s->force_n[c];
            fp->ring[slot][3 + c] = s->moment_nm[c];
        }
        fp->ring_index[slot] = s->index;
        fp->ring_t_us[slot] = s->t_us;
        fp->n_seen++;
        /* O(window) per sample only before touchdown; 200 adds per ms is cheap */
        window_mean(fp, fp->offset);
        fp->zeroed = fp->n_seen >= fp->ring_len;
        if (fp->zeroed && s->force_n[2] - fp->offset[2] >= fp->cfg.threshold_n) {
            int64_t k;
            fp->touched_down = 1;
            fp->touchdown_index = s->index;
            fp->touchdown_t_us = s->t_us;
            is_touchdown = 1;
            /* keep the pretrigger samples (the ones before this), oldest first */
            fp->n_kept = 0;
            for (k = fp->cfg.pretrigger; k >= 1; --k) {
                int sl = (int)((fp->n_seen - 1 - k) % fp->ring_len);
                fp_kept *kp = &fp->kept[fp->n_kept++];
                kp->index = fp->ring_index[sl];
                kp->t_us = fp->ring_t_us[sl];
                for (c = 0; c < 3; ++c) {
                    kp->force_n[c] = fp->ring[sl][c] - fp->offset[c];
                    kp->moment_nm[c] = fp->ring[sl][3 + c] - fp->offset[3 + c];
                }
            }
        }
    }
    for (c = 0; c < 3; ++c) {
        force_n[c] = s->force_n[c] - fp->offset[c];
        moment_nm[c] = s->moment_nm[c] - fp->offset[3 + c];
    }
    return is_touchdown;
}
