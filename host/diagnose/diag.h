/*
 * diag.h — the missing-effect workflow (`landing diagnose`): where a model
 * and recorded trials disagree, which effect of the library (effect.h)
 * explains it, what is left, and whether it pays for itself.
 *
 * Gaps. Three plate channels are compared over the window after the
 * kinematic touchdown: the vertical force, the horizontal force and the
 * vertical force's moment about the MP joint's touchdown point (the centre
 * of pressure times the force: smooth where the CoP itself is not). Each
 * channel's gap is the RMS difference as a percentage of the measured peak
 * of that channel (%VGRF of eq. 5.1 is the first); a trial's gap is the
 * RMS of its three, a set's the RMS over its trials.
 *
 * Noise floor. What the comparison cannot resolve: the plate's noise, and
 * what the touchdown state's stated measurement uncertainty (the sidecar's
 * sigma_*) does to the simulated plate series — each input moved by one
 * sigma, the gaps added in quadrature (independent errors). A base model
 * whose gap is within that floor has nothing missing beyond noise.
 *
 * An effect pays for itself when, fitted (its parameters and the base
 * knobs), (1) its information criterion beats the model without it
 * (BIC with the residuals' effective sample count), (2) it closes at least
 * `materiality` × the noise floor of the gap, and (3) fitted without a
 * trial it still closes that trial's gap (held-out check, with two or more
 * trials), on average by at least half its in-sample gain.
 *
 * Rivals are fitted side by side (run.c, rivals.c): of the candidates that
 * pay, the best (A) is named only when every other (B) leaves more of the
 * gap by a margin — gap_B^2 - gap_A^2 at least `rival_margin` (2) standard
 * deviations of how much a touchdown within its stated uncertainty, and
 * the plate's noise, could move that difference (first order, from the
 * floor's one-sigma runs) — and only when no evidence outside the fit
 * contradicts it (the EMG's timing, the colour of the
 * plate's own noise, an input error within its stated uncertainty).
 * Otherwise the round says "A or B: these trials cannot tell them apart"
 * and names the trial that would, with the difference the two predict;
 * nothing is added. A later effect must also close at least half of the
 * gap that is left (what the effects in leave includes their own form's
 * misfit, which a further effect would only soak up), and an added effect
 * that no longer pays once the others are in the model is taken out again
 * (a second effect must not just soak up the misfit of a misnamed first).
 */
#ifndef LM_DIAGNOSE_DIAG_H
#define LM_DIAGNOSE_DIAG_H

#include <pthread.h>
#include <stdio.h>

#include "effect.h"
#include "trial_data.h"
#include "trial_model.h"

#define DIAG_MAX_TRIALS 8
#define DIAG_N_CH 3
/* a round's candidates: the library's 37 (effect, variant) singles, then
 * the pairs of the pair_top (6) best singles, 15 (accept.c make_pairs).
 * Until the ninth session there was room for 4 of them only, and the rest
 * were left out without a word; tests/test_diag_effects.c now checks the
 * room */
#define DIAG_MAX_CAND 52
#define DIAG_MAX_ROUNDS 4
#define DIAG_MAX_KNOBS 4

enum { DIAG_FZ = 0, DIAG_FY = 1, DIAG_MP = 2 };
#define DIAG_FLOOR_INPUTS 11   /* touchdown inputs moved by one sigma for the floor */
#define DIAG_SENS_MAX 512      /* compared samples whose sensitivities are kept (0.5 s at 1 kHz) */
extern const char *const diag_channel_names[DIAG_N_CH];
extern const char *const diag_channel_units[DIAG_N_CH];

typedef struct diag_options {
    double window_s;          /* compared time after touchdown; 0: the base's duration */
    double materiality;       /* a candidate must close this × the noise floor (1.5) */
    int max_rounds;           /* effects added at most (3) */
    int threads;              /* evaluation threads (0: online processors) */
    int screen_points;        /* grid points of a 1-parameter screen (7); 4 per axis for 2 */
    int refine_top;           /* candidates refined after the screen (3) */
    int refine_evals_per_dim; /* Nelder-Mead evaluations per free parameter (40) */
    int heldout;              /* 1: held-out check when there are >= 2 trials */
    int pair_top;             /* when no single effect pays: pairs of the best N singles (6; 0 = off) */
    double rival_margin;      /* z: a rival whose gap^2 exceeds the best's by less than z standard deviations
                                 of what the touchdown's stated uncertainty could do to that difference
                                 leaves the round undecided (2.0) */
    int n_knobs;
    const effect_def *knobs[DIAG_MAX_KNOBS]; /* base knobs re-fitted with every candidate */
    FILE *progress;           /* one line per step, or NULL */
} diag_options;

void diag_options_defaults(diag_options *o);

/* model runs of one diagnosis (its threads share it) */
typedef struct diag_counter {
    pthread_mutex_t lock;
    long runs;
    long saturated;         /* runs refused: they raised number flags */
    uint32_t saturated_flags; /* the union of those runs' flags (FX_F_*) */
} diag_counter;

/* one trial prepared for the comparison */
typedef struct diag_trial {
    diag_counter *counter;     /* set by diag_run: counts this diagnosis's runs (may be NULL) */
    const trial_data *data;
    trial_model base;          /* the base model with this trial's touchdown */
    int i0;                    /* first compared sample (t >= 0) */
    int n;                     /* compared samples (t <= window) */
    double scale[DIAG_N_CH];   /* measured peak |value| per channel */
    double floor_ch[DIAG_N_CH];/* noise floor per channel, % */
    double floor;              /* combined */
    double noise_pct;          /* the plate noise alone, combined % */
    /* each channel's weight in the combined gap: the set's noise floor
     * over the channel's own (run.c sets it once the floors are known; 0
     * before, read as 1), so that every channel of every trial counts in
     * units of what its touchdown uncertainty and plate noise already
     * explain. Without it one hypersensitive channel (issue 12's back
     * somersault: a 1 deg knee error moves its horizontal force by 64 % of
     * its peak) sets the floor of the whole set and masks every effect. */
    double weight_ch[DIAG_N_CH];
    /* what each touchdown input, moved by one sigma, does to the base
     * model's plate series at the compared samples (N, N m): how far a
     * touchdown within its stated uncertainty could move a comparison
     * (rivals.c) */
    double td_sens[DIAG_FLOOR_INPUTS][DIAG_N_CH][DIAG_SENS_MAX];
} diag_trial;

typedef struct diag_gap {
    double ch[DIAG_N_CH];      /* RMS difference, % of the measured peak */
    double rms[DIAG_N_CH];     /* in N, N, N m */
    double combined;           /* sqrt(mean (weight_ch ch)^2) */
    double trial_value;        /* a per-trial use's first parameter as profiled for this trial
                                  (effect_per_trial); NAN when the model holds none */
} diag_gap;

typedef struct diag_candidate {
    const effect_def *def;     /* a pair: the first member's (see pair) */
    int variant;
    int is_pair;               /* 1: two effects fitted together (neither alone paid) */
    int member[2];             /* a pair: the singles' indices in the round */
    char id[64];
    const char *why_not;       /* non-NULL: not applicable to this base */
    int n_uses;
    effect_use uses[TM_MAX_USES]; /* the fitted model's uses (accepted, knobs, this one) */
    int k_params;              /* free parameters of the fit */
    double fit_value;          /* the fitted objective (mean log gap^2, run.c) */
    double screen_gap;         /* after the grid screen */
    double gap;                /* after refinement (or the screen's if not refined) */
    int refined;
    double dbic;               /* BIC(with) - BIC(without) */
    double gain;               /* the round's null gap - gap, % points */
    int heldout_folds;
    double heldout_gain;       /* mean over folds of the held-out trial's gain */
    double heldout_in_gain;    /* mean in-sample gain of the same trials */
    int pays;                  /* 1: meets every criterion */
    int contender;             /* pays on BIC and materiality, and nothing outside the fit contradicts it */
    char contra[160];          /* what contradicts it ("": nothing) */
    double sigmas;             /* an input: its fitted error / the stated uncertainty (0: none stated) */
    double phase_gap[DIAG_N_CH]; /* its vertical force's gap left per phase (impact, loading, unloading), % */
    double resid_lag_ms;       /* the time shift its residual still shows (vertical force) */
    double trial_value_mean;   /* a per-trial use's value, mean over the trials (NAN: none) */
    double peak_err_pct;       /* its vertical peak against the measured, % (mean over trials) */
    double rival_sd;           /* a contender after the best: the standard deviation of gap^2 - best gap^2
                                  under the touchdown's uncertainty (%^2) */
    char verdict[160];
} diag_candidate;

/* A trial that is not among the diagnosed ones: trial `trial`'s
 * conditions with one changed (rivals.c proposes it to tell two rivals
 * apart; the self-test can record it, selftest_case.c) */
enum diag_probe_kind { DIAG_PROBE_NONE = 0, DIAG_PROBE_SLOWER, DIAG_PROBE_FASTER, DIAG_PROBE_SOFTER_MAT }; /* NONE: a zeroed probe */
typedef struct diag_probe {
    int kind;     /* enum diag_probe_kind */
    int trial;    /* whose conditions it changes */
    double value; /* SLOWER, FASTER: the vertical touchdown (impact) velocity, m/s; SOFTER_MAT: the mat
                     springs' stiffness factor */
} diag_probe;

/* tm (a trial's model) moved to the probe's conditions */
void diag_probe_apply(trial_model *tm, const diag_probe *p);

typedef struct diag_round {
    int n_cand;
    diag_candidate cand[DIAG_MAX_CAND];
    int winner;                /* best refined candidate (-1: none) */
    int accepted;              /* the winner paid and was added */
    int n_null_uses;
    effect_use null_uses[TM_MAX_USES]; /* the model before this round (knobs refitted) */
    double null_gap;
    diag_gap null_trial[DIAG_MAX_TRIALS];
    double neff;               /* effective sample count of the null residuals */
    int n_rivals;              /* undecided: the winner and these rivals explain the trials alike */
    int rival[3];
    char tell_apart[800];      /* undecided: the trial that would tell them apart */
    double tell_apart_pct;     /*   and how far apart the two predict plate forces there (%; 0: identical) */
    diag_probe probe;          /*   that trial, when the two differ there by the floor or more */
    char reason[256];
} diag_round;

/* evidence outside the fitted plate channels (rivals.c) */
typedef struct diag_evidence {
    int emg_channels;          /* trial x channel envelopes compared (0: no EMG) */
    double emg_lag_ms;         /* the recorded EMG's lag behind the base model's activation (+: later) */
    double emg_lag_se_ms;      /* its standard error (spread of the channels' own lags) */
    int noise_samples;         /* plate noise samples before touchdown (Fz and Fy) */
    double noise_rho1;         /* their lag-1 autocorrelation, detrended (white noise: 0) */
    double noise_rho1_se;
    double noise_var_n2;       /* their variance */
} diag_evidence;

typedef struct diag_result {
    int n_rounds;
    diag_round round[DIAG_MAX_ROUNDS];
    int n_final_uses;
    effect_use final_uses[TM_MAX_USES]; /* accepted effects and refitted knobs */
    int n_added;                        /* effects added (not knobs) */
    diag_gap before[DIAG_MAX_TRIALS];   /* the base (knobs at their start values) */
    diag_gap after[DIAG_MAX_TRIALS];    /* the final model */
    double gap_before, gap_after;
    double floor;                       /* set-level noise floor */
    int within_noise;                   /* the base's gap was within materiality x floor */
    int n_undecided;                    /* the last round's rivals it could not tell apart */
    char undecided[4][64];
    char tell_apart[800];
    double tell_apart_pct;              /* the most the rivals differ on any trial tried (%) */
    diag_probe probe;                   /* the trial that would tell them apart (kind NONE: none does) */
    char stopped[200];                  /* why the rounds stopped after an addition ("": a round's reason) */
    char base_error[900];               /* why nothing was compared (diag_run returned -1), or "" */
    int n_pruned;                       /* added, then taken out: no longer paid with the others in */
    char pruned[2][64];
    diag_evidence ev;
    long sims;
    long saturated_runs;                /* candidate runs refused: they saturated (diag_eval_uses) */
    uint32_t saturated_flags;           /* the union of their number flags (FX_F_*) */
    double seconds;
} diag_result;

/* --- compare.c --- */
/* Prepare trial t (base model built by the caller, touchdown set). */
int diag_trial_prepare(diag_trial *dt, const trial_data *t, const trial_model *base, double window_s);
/* Gap between the trial and a simulated record; resid (may be NULL) gets
 * the normalised residuals, [ch][k], k < dt->n. */
void diag_compare(const diag_trial *dt, const sim_record *r, diag_gap *g, double (*resid)[TRIAL_MAX_SAMPLES]);
/* Simulated channel value at sample k of the trial (interpolated). */
double diag_sim_at(const diag_trial *dt, const sim_record *r, int ch, int k);
/* Run the base with uses, compare. Returns 0; -1 if the run failed (a
 * non-finite force, or out of memory); DIAG_RUN_SATURATED if it raised
 * number flags (the fixed-point range left, a division by zero, a square
 * root of a negative number: in the double build the values that would
 * have saturated). Such a run's gap measures the saturation, not the
 * effect, so the fits take it as failed (fit.c) and the trial's counter
 * counts it. g is filled in every case. */
#define DIAG_RUN_SATURATED 2
int diag_eval_uses(const diag_trial *dt, const effect_use *uses, int n_uses, diag_gap *g, sim_record *rec);
/* The per-trial use of uses (effect_per_trial) put on the mean of the n
 * trials' values it profiled to, when every one stays in its window. */
void diag_recentre_per_trial(effect_use *uses, int n_uses, const double *values, int n);
/* The noise floor of each trial (fills floor_ch, floor, noise_pct). */
void diag_floors(diag_trial *trials, int n, int threads);
/* Each channel's weight in the combined gap (diag_trial.weight_ch): the
 * set's floor over the channel's own; call after diag_floors. */
void diag_set_weights(diag_trial *trials, int n, double set_floor);
/* weight_ch of ch, 1 while unset */
double diag_weight(const diag_trial *dt, int ch);
/* Effective number of independent residual samples (AR(1) per channel). */
double diag_neff(const diag_trial *trials, int n, const effect_use *uses, int n_uses);
/* set-level gap: sqrt(mean over trials of combined^2) */
double diag_set_gap(const diag_gap *g, int n);

/* --- run.c --- */
/* The whole workflow. Returns 0, or -1 when nothing could be compared. */
int diag_run(const diag_options *o, diag_trial *trials, int n_trials, diag_result *res);

/* A base model whose own run failed (diag_base_gap): the first such
 * trial, and how (a non-finite force, or the sticky number flags of the
 * run: saturation or overflow of the fixed-point range, in the double
 * build the values that would have saturated; FX_F_* of core/fx.h) */
typedef struct diag_base_fault {
    int trial;          /* index of the first failed trial, -1: none */
    int nonfinite;      /* its force went non-finite */
    uint32_t num_flags; /* its run's number flags */
} diag_base_fault;

/* the number flags (core/fx.h FX_F_*) in words, ", "-separated ("" for none) */
void diag_flag_words(uint32_t flags, char *buf, size_t n);

/* diag_run's first step: every trial's floor and weights, the base model's
 * gap per trial (before[n_trials]) and for the set, the set's floor (both
 * in %); -1 when out of memory. fault (may be NULL) says whether a base
 * run failed (its gap is then no measure of anything). */
int diag_base_gap(diag_trial *trials, int n_trials, int threads, diag_gap *before, double *gap_pct,
                  double *floor_pct, diag_base_fault *fault);

/* --- rivals.c --- */
/* The evidence outside the plate channels, against the base model. */
void diag_measure_evidence(const diag_trial *trials, int n, diag_evidence *ev);
/* The lag-1 autocorrelation a plate-chain effect predicts for the plate's
 * noise (white noise of variance var_n2 plus the bus's quantisation). */
double diag_predicted_rho1(const effect_use *u, double var_n2);

/* --- shape.c: what the disagreement looks like --- */
typedef struct diag_shape {
    int ch;
    int phase;                 /* 0 impact, 1 loading, 2 unloading */
    double t0_s, t1_s;
    double rms;                /* N or N m */
    double pct;                /* % of the channel's peak */
    double bias;               /* mean(measured - model) */
    double lag_ms;             /* best shift of the model (+: the measurement is later) */
    double lag_explains;       /* fraction of the RMS removed by that shift */
    double gain;               /* best scale of the model */
    double gain_explains;
    double osc_hz;             /* residual oscillation frequency (0: none) */
    int peak_missing;          /* +1: measured peak the model lacks; -1: model peak not measured */
    double peak_t_s, peak_value;
    char words[160];           /* "the model is 6.0 ms early", ... */
} diag_shape;

#define DIAG_N_PHASES 3
extern const char *const diag_phase_names[DIAG_N_PHASES];
/* Describe each channel x phase of a trial against a simulated record. */
int diag_shapes(const diag_trial *dt, const sim_record *r, diag_shape out[DIAG_N_CH * DIAG_N_PHASES]);

/* EMG: measured envelope against the one the model's neural activation
 * predicts (landings). rms_pct[c]: RMS difference (% MVC) over the window;
 * noise_pct[c]: the envelope's own spread before touchdown; lag_ms[c]:
 * best shift. Returns the number of channels compared. */
int diag_emg(const diag_trial *dt, const effect_use *uses, int n_uses, double rms_pct[TRIAL_N_EMG],
             double noise_pct[TRIAL_N_EMG], double lag_ms[TRIAL_N_EMG]);
/* The envelope (% MVC) the model predicts for EMG channel c at the trial's
 * samples (pred[0..t->n)); 0 when the channel has no MVC / no EMG. */
int diag_emg_predict(const diag_trial *dt, const effect_use *uses, int n_uses, int c, double *pred);
/* mean squared difference of the recorded envelope and pred shifted by j
 * samples (the recording j ms later), over the compared window */
double diag_emg_misfit(const diag_trial *dt, int c, const double *pred, int j);

/* --- report.c --- */
struct model_spec;
typedef struct diag_report_files {
    const char *dir;           /* where the SVGs and the spec go (NULL: none) */
    const char *spec_path;     /* the extended model spec (NULL: dir/extended.ini) */
} diag_report_files;

/* Markdown report to out; SVG overlays and the extended spec into files.
 * base_spec (may be NULL) is written back with the accepted effects. */
int diag_report(FILE *out, const diag_options *o, diag_trial *trials, int n_trials, const diag_result *res,
                const struct model_spec *base_spec, const diag_report_files *files);

/* --- par.c: a parallel map --- */
typedef void (*diag_task_fn)(void *ctx, int index);
/* run fn(ctx, i) for i < n on `threads` threads (1: in this thread) */
void diag_parallel(diag_task_fn fn, void *ctx, int n, int threads);

/* counted simulations (all threads) */
void diag_count_sims(long n);
long diag_sims_total(void);

#endif
