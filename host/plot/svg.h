/*
 * svg.h — the harness's plots, drawn by our own code as SVG 1.1 written to
 * a FILE*: line plots of time histories (GRF, joint angles, activations,
 * forces, torques) and grouped bar charts (thesis beside ours).
 *
 * Every plot has the fixed size SVG_WIDTH_PX × SVG_HEIGHT_PX, a title,
 * axes with "nice" tick values (1, 2 or 5 × 10^k), axis labels (put the
 * unit in them: "time (s)"), a legend to the right of the plot area, and a
 * palette that stays distinguishable for colour-blind readers (Okabe & Ito
 * 2002); after eight series the colours repeat with dashes. Text is
 * XML-escaped; non-finite data points are left out (a line breaks there),
 * so the file never contains "nan" or "inf".
 *
 * Return values: 0, -EINVAL for bad arguments, -EIO when writing failed.
 */
#ifndef LM_PLOT_SVG_H
#define LM_PLOT_SVG_H

#include <stdio.h>

#define SVG_WIDTH_PX 900
#define SVG_HEIGHT_PX 540
#define SVG_MAX_SERIES 32
#define SVG_MAX_TICKS 16

typedef enum svg_dash {
    SVG_DASH_AUTO = 0, /* solid for the first eight series, then dashed, dotted */
    SVG_DASH_SOLID,
    SVG_DASH_DASHED,
    SVG_DASH_DOTTED
} svg_dash;

typedef struct svg_series {
    const char *label;  /* legend text; NULL: not in the legend */
    const double *x;    /* n values, e.g. time */
    const double *y;    /* n values */
    int n;
    const char *color;  /* "#rrggbb"; NULL: a palette colour, see palette_slot */
    int palette_slot;   /* 0: the colour of the series' index; k >= 1: palette
                           colour k − 1 (give a measured and a simulated curve
                           the same slot and different dashes) */
    svg_dash dash;
} svg_series;

/* Individual points drawn as symbols, e.g. the thesis's peaks. */
typedef struct svg_markers {
    const char *label;               /* legend text */
    const double *x;
    const double *y;
    int n;
    const char *const *point_labels; /* NULL, or a short text beside each point */
    const char *color;               /* NULL: black */
} svg_markers;

/* A shaded x range, e.g. the passive phase of a landing. */
typedef struct svg_band {
    double x0;
    double x1;
    const char *label;               /* legend text; NULL: none */
} svg_band;

typedef struct svg_line_plot {
    const char *title;
    const char *x_label;
    const char *y_label;
    const svg_series *series;
    int n_series;                    /* 0..SVG_MAX_SERIES */
    const svg_markers *markers;
    int n_markers;                   /* 0..4 (four symbol shapes) */
    const svg_band *bands;
    int n_bands;
    int fix_x;                       /* 1: axis range x_min..x_max, else from the data */
    double x_min;
    double x_max;
    int fix_y;
    double y_min;
    double y_max;
} svg_line_plot;

int svg_line_plot_write(FILE *out, const svg_line_plot *p);

/* Grouped bars: for each category one bar per group (e.g. groups
 * "thesis", "ours"). The value axis always includes 0. */
typedef struct svg_bar_chart {
    const char *title;
    const char *y_label;
    const char *const *categories;
    int n_categories;                /* 1..64 */
    const char *const *groups;
    int n_groups;                    /* 1..8 */
    const double *values;            /* values[c·n_groups + g]; NaN: missing, drawn "n/a" */
    int show_values;                 /* write each value at its bar when there is room */
} svg_bar_chart;

int svg_bar_chart_write(FILE *out, const svg_bar_chart *c);

/* Tick values for an axis covering [lo, hi] with about `target` ticks:
 * step = 1, 2 or 5 × 10^k; the axis is widened to whole steps
 * (t->lo, t->hi); decimals is what the labels need to tell them apart.
 * Exposed for tests and for callers that want matching axes. */
typedef struct svg_ticks {
    double lo;
    double hi;
    double step;
    int n;
    double v[SVG_MAX_TICKS];
    int decimals;
} svg_ticks;

void svg_nice_ticks(double lo, double hi, int target, svg_ticks *t);

#endif
