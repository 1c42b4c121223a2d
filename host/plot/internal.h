/*
 * internal.h — drawing pieces shared by line.c and bar.c:
 * document head, escaped text, number formats, the palette, the title,
 * the value axis and the legend. Internal to svg*.c.
 */
#ifndef LM_PLOT_INTERNAL_H
#define LM_PLOT_INTERNAL_H

#include <stdio.h>

#include "svg.h"

#define SVG_FONT_PX 13.0
#define SVG_TICK_FONT_PX 12.0
#define SVG_TITLE_FONT_PX 18.0
#define SVG_LEGEND_LABEL_CHARS 30 /* longer legend labels are shortened with "…" */

/* the plot area in pixels */
typedef struct svg_frame {
    double left;
    double top;
    double right;
    double bottom;
} svg_frame;

/* legend entry kinds */
enum { SVG_KEY_LINE = 0, SVG_KEY_MARKER, SVG_KEY_BAND, SVG_KEY_BOX };

typedef struct svg_key {
    int kind;
    const char *color;
    svg_dash dash;
    int shape;         /* marker shape 0..3 */
    const char *label;
} svg_key;

void svg_doc_begin(FILE *out);
void svg_doc_end(FILE *out);

/* width of text in a sans-serif font, estimated (0.62 em per character,
 * counting UTF-8 sequences as one) — generous so labels are not clipped */
double svg_text_width_px(const char *text, double size_px);

/* <text> at (x, y) with anchor "start" | "middle" | "end"; extra is
 * further attributes (may be NULL); text is escaped. */
void svg_text(FILE *out, double x, double y, const char *anchor, double size_px, const char *extra, const char *text);

/* write s escaped for XML text or attributes */
void svg_escape(FILE *out, const char *s);

/* copy s into buf, shortened to at most max_chars characters with "…" */
void svg_shorten(char *buf, size_t cap, const char *s, int max_chars);

void svg_fmt_tick(char *buf, size_t cap, double v, int decimals);
/* about four significant digits, no exponent for 1e-4 <= |v| < 1e7 */
void svg_fmt_value(char *buf, size_t cap, double v);

const char *svg_palette(int i);
/* the concrete dash of series `index` (AUTO: solid, then dashed, dotted
 * for each further eight) and its stroke-dasharray (NULL for solid) */
svg_dash svg_dash_resolve(svg_dash d, int index);
const char *svg_dash_array(svg_dash d);

/* pixel coordinate of v on an axis mapping [lo, hi] onto [p0, p1],
 * limited to a few plot widths outside so that every number stays short
 * and finite (the clip path hides the rest) */
double svg_map(double v, double lo, double hi, double p0, double p1);

void svg_title(FILE *out, const char *title);
/* horizontal grid lines, tick labels and the rotated label of the y axis */
void svg_y_axis(FILE *out, const svg_frame *f, const svg_ticks *t, const char *label);
/* the frame around the plot area */
void svg_frame_box(FILE *out, const svg_frame *f);
/* width the legend needs (0 when there are no entries) */
double svg_legend_width_px(const svg_key *keys, int n);
void svg_legend(FILE *out, double x, double y, const svg_key *keys, int n);
/* set the axis range to exactly [lo, hi] and keep the ticks inside it
 * (for fixed ranges) */
void svg_ticks_restrict(svg_ticks *t, double lo, double hi);
/* widest tick label of an axis */
double svg_tick_labels_width_px(const svg_ticks *t);
/* one marker symbol centred at (x, y) */
void svg_marker(FILE *out, double x, double y, int shape, const char *color);

#endif
