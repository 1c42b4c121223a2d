/*
 * bar.c — grouped bar charts, e.g. the thesis's numbers beside ours
 * (see svg.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>

#include "svg.h"
#include "internal.h"

#define MAX_CATEGORIES 64
#define MAX_GROUPS 8
#define CATEGORY_LABEL_CHARS 28
#define VALUE_FONT_PX 10.0
#define ROTATE_DEG 40.0
#define DEG (3.14159265358979323846 / 180.0)

static int check_chart(const svg_bar_chart *c)
{
    int i;
    if (c->n_categories < 1 || c->n_categories > MAX_CATEGORIES || c->n_groups < 1 || c->n_groups > MAX_GROUPS ||
        c->categories == NULL || c->groups == NULL || c->values == NULL) {
        return 0;
    }
    for (i = 0; i < c->n_groups; ++i) {
        if (c->groups[i] == NULL) {
            return 0;
        }
    }
    return 1;
}

static double category_width_px(const svg_bar_chart *c, int i)
{
    char buf[256];
    svg_shorten(buf, sizeof buf, c->categories[i], CATEGORY_LABEL_CHARS);
    return svg_text_width_px(buf, SVG_TICK_FONT_PX);
}

/* Left edge of the plot area that keeps every rotated category label on
 * the canvas: label i ends at its slot centre and reaches cos(a)·w to
 * the left. */
static double left_for_rotated(const svg_bar_chart *c, double left, double right)
{
    int pass;
    int i;
    for (pass = 0; pass < 4; ++pass) {
        double slot = (right - left) / c->n_categories;
        double need = left;
        for (i = 0; i < c->n_categories; ++i) {
            double l = cos(ROTATE_DEG * DEG) * category_width_px(c, i) - slot * (i + 0.5) + 6.0;
            if (l > need) {
                need = l;
            }
        }
        if (need <= left) {
            break;
        }
        left = need;
    }
    return left;
}

static double widest_category_px(const svg_bar_chart *c)
{
    double w = 0.0;
    int i;
    for (i = 0; i < c->n_categories; ++i) {
        char buf[256];
        double tw;
        svg_shorten(buf, sizeof buf, c->categories[i], CATEGORY_LABEL_CHARS);
        tw = svg_text_width_px(buf, SVG_TICK_FONT_PX);
        if (tw > w) {
            w = tw;
        }
    }
    return w;
}

static void category_labels(FILE *out, const svg_bar_chart *c, const svg_frame *f, double slot, int rotate)
{
    int i;
    for (i = 0; i < c->n_categories; ++i) {
        char buf[256];
        double x = f->left + slot * (i + 0.5);
        svg_shorten(buf, sizeof buf, c->categories[i], CATEGORY_LABEL_CHARS);
        if (rotate) {
            char attr[96];
            double y = f->bottom + 16.0;
            snprintf(attr, sizeof attr, "transform=\"rotate(-%.0f %.1f %.1f)\"", ROTATE_DEG, x, y);
            svg_text(out, x, y, "end", SVG_TICK_FONT_PX, attr, buf);
        } else {
            svg_text(out, x, f->bottom + 20.0, "middle", SVG_TICK_FONT_PX, NULL, buf);
        }
    }
}

/* The font size at which every value label fits its bar, or 0: labels
 * on some bars only would read as if the others had no value. */
static double value_font_px(const svg_bar_chart *c, double bar_w)
{
    static const double sizes[2] = { VALUE_FONT_PX, VALUE_FONT_PX - 1.5 };
    int k;
    int i;
    if (!c->show_values) {
        return 0.0;
    }
    for (k = 0; k < 2; ++k) {
        int fits = 1;
        for (i = 0; i < c->n_categories * c->n_groups; ++i) {
            char buf[64];
            if (!isfinite(c->values[i])) {
                continue;
            }
            svg_fmt_value(buf, sizeof buf, c->values[i]);
            if (svg_text_width_px(buf, sizes[k]) > bar_w + 4.0) {
                fits = 0;
            }
        }
        if (fits) {
            return sizes[k];
        }
    }
    return 0.0;
}

static void bars(FILE *out, const svg_bar_chart *c, const svg_frame *f, const svg_ticks *t, double slot)
{
    double bar_w = 0.8 * slot / c->n_groups;
    double font_px = value_font_px(c, bar_w);
    double y0 = svg_map(0.0, t->lo, t->hi, f->bottom, f->top);
    int i;
    int g;
    for (i = 0; i < c->n_categories; ++i) {
        for (g = 0; g < c->n_groups; ++g) {
            double v = c->values[i * c->n_groups + g];
            double x = f->left + slot * (i + 0.1) + bar_w * g;
            char buf[64];
            double y;
            if (!isfinite(v)) {
                svg_text(out, x + 0.5 * bar_w, y0 - 4.0, "middle", VALUE_FONT_PX, "fill=\"#777777\"", "n/a");
                continue;
            }
            y = svg_map(v, t->lo, t->hi, f->bottom, f->top);
            fprintf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>\n", x,
                    (y < y0) ? y : y0, bar_w, fabs(y0 - y), svg_palette(g));
            if (font_px > 0.0) {
                /* above a positive bar, below a negative one */
                svg_fmt_value(buf, sizeof buf, v);
                svg_text(out, x + 0.5 * bar_w, (v >= 0.0) ? y - 4.0 : y + font_px + 2.0, "middle", font_px, NULL, buf);
            }
        }
    }
}

int svg_bar_chart_write(FILE *out, const svg_bar_chart *c)
{
    svg_key keys[MAX_GROUPS];
    svg_ticks t;
    svg_frame f;
    double lo = 0.0;
    double hi = 0.0;
    double legend_w;
    double label_w;
    double slot;
    int rotate;
    int i;
    if (out == NULL || c == NULL || !check_chart(c)) {
        return -EINVAL;
    }
    for (i = 0; i < c->n_categories * c->n_groups; ++i) {
        double v = c->values[i];
        if (isfinite(v)) {
            lo = (v < lo) ? v : lo;
            hi = (v > hi) ? v : hi;
        }
    }
    svg_nice_ticks(lo, hi, 7, &t);
    for (i = 0; i < c->n_groups; ++i) {
        keys[i].kind = SVG_KEY_BOX;
        keys[i].color = svg_palette(i);
        keys[i].dash = SVG_DASH_SOLID;
        keys[i].shape = 0;
        keys[i].label = c->groups[i];
    }
    legend_w = svg_legend_width_px(keys, c->n_groups);
    f.left = 16.0 + SVG_FONT_PX + 12.0 + svg_tick_labels_width_px(&t) + 8.0;
    f.top = 52.0;
    f.right = SVG_WIDTH_PX - legend_w - 24.0;
    slot = (f.right - f.left) / c->n_categories;
    label_w = widest_category_px(c);
    rotate = label_w > slot - 6.0;
    if (rotate) {
        f.left = left_for_rotated(c, f.left, f.right);
        slot = (f.right - f.left) / c->n_categories;
    }
    f.bottom = SVG_HEIGHT_PX - (rotate ? 30.0 + sin(ROTATE_DEG * DEG) * label_w : 44.0);
    if (f.bottom < 0.55 * SVG_HEIGHT_PX) {
        f.bottom = 0.55 * SVG_HEIGHT_PX; /* the 28-character limit keeps this from happening */
    }

    svg_doc_begin(out);
    svg_title(out, c->title);
    svg_y_axis(out, &f, &t, c->y_label);
    bars(out, c, &f, &t, slot);
    category_labels(out, c, &f, slot, rotate);
    svg_frame_box(out, &f);
    svg_legend(out, f.right + 16.0, f.top + 8.0, keys, c->n_groups);
    svg_doc_end(out);
    return ferror(out) ? -EIO : 0;
}
