/*
 * line.c — line plots with several series, marker points and shaded
 * x ranges (see svg.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>

#include "svg.h"
#include "internal.h"

#define MAX_KEYS (SVG_MAX_SERIES + 4 + 8)

static int check_plot(const svg_line_plot *p)
{
    int i;
    if (p->n_series < 0 || p->n_series > SVG_MAX_SERIES || (p->n_series > 0 && p->series == NULL) ||
        p->n_markers < 0 || p->n_markers > 4 || (p->n_markers > 0 && p->markers == NULL) || p->n_bands < 0 ||
        p->n_bands > 8 || (p->n_bands > 0 && p->bands == NULL)) {
        return 0;
    }
    for (i = 0; i < p->n_series; ++i) {
        const svg_series *s = &p->series[i];
        if (s->n < 0 || (s->n > 0 && (s->x == NULL || s->y == NULL))) {
            return 0;
        }
    }
    for (i = 0; i < p->n_markers; ++i) {
        const svg_markers *m = &p->markers[i];
        if (m->n < 0 || (m->n > 0 && (m->x == NULL || m->y == NULL))) {
            return 0;
        }
    }
    if (p->fix_x && !(isfinite(p->x_min) && isfinite(p->x_max) && p->x_min < p->x_max)) {
        return 0;
    }
    if (p->fix_y && !(isfinite(p->y_min) && isfinite(p->y_max) && p->y_min < p->y_max)) {
        return 0;
    }
    return 1;
}

static void widen(double v, double *lo, double *hi)
{
    if (!isfinite(v)) {
        return;
    }
    if (v < *lo) {
        *lo = v;
    }
    if (v > *hi) {
        *hi = v;
    }
}

/* data ranges over every finite point; +inf/−inf when there is none */
static void data_range(const svg_line_plot *p, double *x_lo, double *x_hi, double *y_lo, double *y_hi)
{
    int i;
    int j;
    *x_lo = *y_lo = HUGE_VAL;
    *x_hi = *y_hi = -HUGE_VAL;
    for (i = 0; i < p->n_series; ++i) {
        const svg_series *s = &p->series[i];
        for (j = 0; j < s->n; ++j) {
            if (isfinite(s->x[j]) && isfinite(s->y[j])) {
                widen(s->x[j], x_lo, x_hi);
                widen(s->y[j], y_lo, y_hi);
            }
        }
    }
    for (i = 0; i < p->n_markers; ++i) {
        const svg_markers *m = &p->markers[i];
        for (j = 0; j < m->n; ++j) {
            if (isfinite(m->x[j]) && isfinite(m->y[j])) {
                widen(m->x[j], x_lo, x_hi);
                widen(m->y[j], y_lo, y_hi);
            }
        }
    }
    for (i = 0; i < p->n_bands; ++i) {
        widen(p->bands[i].x0, x_lo, x_hi);
        widen(p->bands[i].x1, x_lo, x_hi);
    }
}

static const char *series_colour(const svg_series *s, int index)
{
    if (s->color != NULL) {
        return s->color;
    }
    return svg_palette((s->palette_slot > 0) ? s->palette_slot - 1 : index);
}

static int collect_keys(const svg_line_plot *p, svg_key *keys)
{
    int n = 0;
    int i;
    for (i = 0; i < p->n_series; ++i) {
        const svg_series *s = &p->series[i];
        if (s->label != NULL) {
            keys[n].kind = SVG_KEY_LINE;
            keys[n].color = series_colour(s, i);
            keys[n].dash = svg_dash_resolve(s->dash, i);
            keys[n].shape = 0;
            keys[n].label = s->label;
            n++;
        }
    }
    for (i = 0; i < p->n_markers; ++i) {
        const svg_markers *m = &p->markers[i];
        if (m->label != NULL) {
            keys[n].kind = SVG_KEY_MARKER;
            keys[n].color = (m->color != NULL) ? m->color : "#000000";
            keys[n].dash = SVG_DASH_SOLID;
            keys[n].shape = i;
            keys[n].label = m->label;
            n++;
        }
    }
    for (i = 0; i < p->n_bands; ++i) {
        if (p->bands[i].label != NULL) {
            keys[n].kind = SVG_KEY_BAND;
            keys[n].color = "#000000";
            keys[n].dash = SVG_DASH_SOLID;
            keys[n].shape = 0;
            keys[n].label = p->bands[i].label;
            n++;
        }
    }
    return n;
}

static void x_axis(FILE *out, const svg_frame *f, const svg_ticks *t, const char *label)
{
    int i;
    fputs("<g stroke=\"#dddddd\" stroke-width=\"1\">\n", out);
    for (i = 0; i < t->n; ++i) {
        double x = svg_map(t->v[i], t->lo, t->hi, f->left, f->right);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>\n", x, f->top, x, f->bottom);
    }
    fputs("</g>\n", out);
    for (i = 0; i < t->n; ++i) {
        char buf[64];
        double x = svg_map(t->v[i], t->lo, t->hi, f->left, f->right);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#000000\"/>\n", x, f->bottom, x,
                f->bottom + 5.0);
        svg_fmt_tick(buf, sizeof buf, t->v[i], t->decimals);
        svg_text(out, x, f->bottom + 20.0, "middle", SVG_TICK_FONT_PX, NULL, buf);
    }
    if (label != NULL && label[0] != '\0') {
        svg_text(out, 0.5 * (f->left + f->right), f->bottom + 44.0, "middle", SVG_FONT_PX, NULL, label);
    }
}

static void draw_series(FILE *out, const svg_frame *f, const svg_ticks *tx, const svg_ticks *ty, const svg_series *s,
                        int index)
{
    const char *dash = svg_dash_array(svg_dash_resolve(s->dash, index));
    int pen_down = 0;
    int j;
    fprintf(out, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"2\" stroke-linejoin=\"round\"",
            series_colour(s, index));
    if (dash != NULL) {
        fprintf(out, " stroke-dasharray=\"%s\"", dash);
    }
    fputs(" d=\"", out);
    for (j = 0; j < s->n; ++j) {
        if (!isfinite(s->x[j]) || !isfinite(s->y[j])) {
            pen_down = 0; /* a gap: the line breaks here */
            continue;
        }
        fprintf(out, "%s%.1f %.1f", pen_down ? "L" : "M", svg_map(s->x[j], tx->lo, tx->hi, f->left, f->right),
                svg_map(s->y[j], ty->lo, ty->hi, f->bottom, f->top));
        pen_down = 1;
    }
    fputs("\"/>\n", out);
}

static void draw_markers(FILE *out, const svg_frame *f, const svg_ticks *tx, const svg_ticks *ty,
                         const svg_markers *m, int shape)
{
    const char *color = (m->color != NULL) ? m->color : "#000000";
    int j;
    for (j = 0; j < m->n; ++j) {
        double x;
        double y;
        if (!isfinite(m->x[j]) || !isfinite(m->y[j]) || m->x[j] < tx->lo || m->x[j] > tx->hi || m->y[j] < ty->lo ||
            m->y[j] > ty->hi) {
            continue;
        }
        x = svg_map(m->x[j], tx->lo, tx->hi, f->left, f->right);
        y = svg_map(m->y[j], ty->lo, ty->hi, f->bottom, f->top);
        svg_marker(out, x, y, shape, color);
        if (m->point_labels != NULL && m->point_labels[j] != NULL) {
            double w = svg_text_width_px(m->point_labels[j], 11.0);
            int right_side = x + 9.0 + w <= f->right;
            double ty_px = (y - 9.0 < f->top + 12.0) ? y + 18.0 : y - 9.0;
            svg_text(out, right_side ? x + 9.0 : x - 9.0, ty_px, right_side ? "start" : "end", 11.0, NULL,
                     m->point_labels[j]);
        }
    }
}

int svg_line_plot_write(FILE *out, const svg_line_plot *p)
{
    svg_key keys[MAX_KEYS];
    svg_ticks tx;
    svg_ticks ty;
    svg_frame f;
    double x_lo;
    double x_hi;
    double y_lo;
    double y_hi;
    double legend_w;
    int n_keys;
    int i;
    if (out == NULL || p == NULL || !check_plot(p)) {
        return -EINVAL;
    }
    data_range(p, &x_lo, &x_hi, &y_lo, &y_hi);
    if (p->fix_x) {
        x_lo = p->x_min;
        x_hi = p->x_max;
    }
    if (p->fix_y) {
        y_lo = p->y_min;
        y_hi = p->y_max;
    }
    svg_nice_ticks(x_lo, x_hi, 8, &tx);
    svg_nice_ticks(y_lo, y_hi, 7, &ty);
    if (p->fix_x) { /* exactly the range asked for, ticks inside it */
        svg_ticks_restrict(&tx, p->x_min, p->x_max);
    }
    if (p->fix_y) {
        svg_ticks_restrict(&ty, p->y_min, p->y_max);
    }
    n_keys = collect_keys(p, keys);
    legend_w = svg_legend_width_px(keys, n_keys);
    f.left = 16.0 + SVG_FONT_PX + 12.0 + svg_tick_labels_width_px(&ty) + 8.0;
    f.top = 52.0;
    f.right = SVG_WIDTH_PX - ((legend_w > 0.0) ? legend_w + 24.0 : 36.0);
    f.bottom = SVG_HEIGHT_PX - 62.0;

    svg_doc_begin(out);
    svg_title(out, p->title);
    fprintf(out, "<defs><clipPath id=\"plot-area\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"/>"
                 "</clipPath></defs>\n",
            f.left, f.top, f.right - f.left, f.bottom - f.top);
    fputs("<g clip-path=\"url(#plot-area)\">\n", out);
    for (i = 0; i < p->n_bands; ++i) {
        double a = svg_map(p->bands[i].x0, tx.lo, tx.hi, f.left, f.right);
        double b = svg_map(p->bands[i].x1, tx.lo, tx.hi, f.left, f.right);
        if (isfinite(p->bands[i].x0) && isfinite(p->bands[i].x1)) {
            fprintf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#000000\" "
                         "fill-opacity=\"0.10\"/>\n",
                    (a < b) ? a : b, f.top, fabs(b - a), f.bottom - f.top);
        }
    }
    fputs("</g>\n", out);
    svg_y_axis(out, &f, &ty, p->y_label);
    x_axis(out, &f, &tx, p->x_label);
    fputs("<g clip-path=\"url(#plot-area)\">\n", out);
    for (i = 0; i < p->n_series; ++i) {
        draw_series(out, &f, &tx, &ty, &p->series[i], i);
    }
    fputs("</g>\n", out);
    for (i = 0; i < p->n_markers; ++i) {
        draw_markers(out, &f, &tx, &ty, &p->markers[i], i);
    }
    svg_frame_box(out, &f);
    svg_legend(out, f.right + 16.0, f.top + 8.0, keys, n_keys);
    svg_doc_end(out);
    return ferror(out) ? -EIO : 0;
}
