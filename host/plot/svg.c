/*
 * svg.c — the shared drawing pieces (see internal.h) and the tick
 * algorithm (Heckbert, "Nice numbers for graph labels", Graphics Gems,
 * 1990).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "svg.h"
#include "internal.h"

/* ------------------------------------------------------------ ticks */

/* the 1, 2 or 5 × 10^k nearest x (Heckbert's rounded nice number; his
 * first rounding of the whole range up is left out: it makes ranges such
 * as 40–200 fall to three ticks) */
static double nice_num(double x)
{
    double e = floor(log10(x));
    double f = x / pow(10.0, e);
    double nf = (f < 1.5) ? 1.0 : (f < 3.0) ? 2.0 : (f < 7.0) ? 5.0 : 10.0;
    return nf * pow(10.0, e);
}

void svg_nice_ticks(double lo, double hi, int target, svg_ticks *t)
{
    double step;
    int i;
    if (!isfinite(lo) || !isfinite(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (lo > hi) {
        double tmp = lo;
        lo = hi;
        hi = tmp;
    }
    if (hi - lo <= 1e-12 * (fabs(lo) + fabs(hi)) || hi == lo) {
        /* a constant: centre it in a range of ±10 % (±1 around 0) */
        double d = (lo != 0.0) ? 0.1 * fabs(lo) : 1.0;
        lo -= d;
        hi += d;
    }
    if (target < 2) {
        target = 2;
    }
    if (target > SVG_MAX_TICKS - 2) {
        target = SVG_MAX_TICKS - 2;
    }
    step = nice_num((hi - lo) / (target - 1));
    for (;;) {
        double g_lo = floor(lo / step) * step;
        double g_hi = ceil(hi / step) * step;
        double count = floor((g_hi - g_lo) / step + 0.5) + 1.0;
        if (count <= SVG_MAX_TICKS) {
            t->lo = g_lo;
            t->hi = g_hi;
            t->n = (int)count;
            break;
        }
        step = nice_num(step * 2.2); /* too many: the next nice step */
    }
    t->step = step;
    for (i = 0; i < t->n; ++i) {
        double v = t->lo + i * step;
        t->v[i] = (fabs(v) < 1e-9 * step) ? 0.0 : v; /* no "-0" */
    }
    t->decimals = (int)-floor(log10(step) + 1e-9);
    if (t->decimals < 0) {
        t->decimals = 0;
    }
    if (t->decimals > 9) {
        t->decimals = 9;
    }
}

void svg_ticks_restrict(svg_ticks *t, double lo, double hi)
{
    double eps = 1e-9 * t->step;
    int k = 0;
    int i;
    for (i = 0; i < t->n; ++i) {
        if (t->v[i] >= lo - eps && t->v[i] <= hi + eps) {
            t->v[k++] = t->v[i];
        }
    }
    t->n = k;
    t->lo = lo;
    t->hi = hi;
}

/* ------------------------------------------------------------- text */

void svg_escape(FILE *out, const char *s)
{
    if (s == NULL) {
        return;
    }
    for (; *s != '\0'; ++s) {
        unsigned char c = (unsigned char)*s;
        switch (c) {
        case '&':
            fputs("&amp;", out);
            break;
        case '<':
            fputs("&lt;", out);
            break;
        case '>':
            fputs("&gt;", out);
            break;
        case '"':
            fputs("&quot;", out);
            break;
        case '\'':
            fputs("&apos;", out);
            break;
        default:
            if (c >= 0x20 || c == '\t') {
                fputc((int)c, out); /* control characters are not allowed in XML 1.0 */
            }
            break;
        }
    }
}

static int utf8_chars(const char *s)
{
    int n = 0;
    for (; s != NULL && *s != '\0'; ++s) {
        if (((unsigned char)*s & 0xC0u) != 0x80u) {
            n++;
        }
    }
    return n;
}

double svg_text_width_px(const char *text, double size_px)
{
    return 0.62 * size_px * utf8_chars(text);
}

void svg_shorten(char *buf, size_t cap, const char *s, int max_chars)
{
    size_t i = 0;
    int chars = 0;
    if (cap == 0) {
        return;
    }
    if (s == NULL) {
        buf[0] = '\0';
        return;
    }
    if (utf8_chars(s) <= max_chars) {
        snprintf(buf, cap, "%s", s);
        return;
    }
    /* keep max_chars − 1 characters, whole UTF-8 sequences only, then "…" */
    while (s[i] != '\0' && i + 4 < cap) {
        if (((unsigned char)s[i] & 0xC0u) != 0x80u) {
            if (chars == max_chars - 1) {
                break;
            }
            chars++;
        }
        buf[i] = s[i];
        i++;
    }
    while (i > 0 && ((unsigned char)s[i] & 0xC0u) == 0x80u) {
        i--; /* buffer full in the middle of a sequence */
    }
    memcpy(buf + i, "\xE2\x80\xA6", 3);
    buf[i + 3] = '\0';
}

void svg_text(FILE *out, double x, double y, const char *anchor, double size_px, const char *extra, const char *text)
{
    fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\" font-size=\"%.0f\"%s%s>", x, y, anchor, size_px,
            (extra != NULL) ? " " : "", (extra != NULL) ? extra : "");
    svg_escape(out, text);
    fputs("</text>\n", out);
}

void svg_fmt_tick(char *buf, size_t cap, double v, int decimals)
{
    if (fabs(v) >= 1e7 || (v != 0.0 && fabs(v) < 1e-6)) {
        snprintf(buf, cap, "%.3g", v);
    } else {
        snprintf(buf, cap, "%.*f", decimals, v);
    }
}

void svg_fmt_value(char *buf, size_t cap, double v)
{
    double a = fabs(v);
    int decimals;
    char *p;
    if (!isfinite(v)) {
        snprintf(buf, cap, "n/a");
        return;
    }
    if (v != 0.0 && (a < 1e-4 || a >= 1e7)) {
        snprintf(buf, cap, "%.3g", v);
        return;
    }
    decimals = (a > 0.0) ? 3 - (int)floor(log10(a)) : 0;
    if (decimals < 0) {
        decimals = 0;
    }
    snprintf(buf, cap, "%.*f", decimals, v);
    p = strchr(buf, '.');
    if (p != NULL) {
        char *end = buf + strlen(buf) - 1;
        while (end > p && *end == '0') {
            *end-- = '\0';
        }
        if (end == p) {
            *end = '\0';
        }
    }
    if (strcmp(buf, "-0") == 0) {
        snprintf(buf, cap, "0");
    }
}

/* ----------------------------------------------------------- styles */

const char *svg_palette(int i)
{
    /* Okabe & Ito's colour-blind-safe set, without the yellow that is
     * unreadable on white */
    static const char *const colours[8] = { "#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                            "#E69F00", "#56B4E9", "#000000", "#8C8C8C" };
    if (i < 0) {
        i = -i;
    }
    return colours[i % 8];
}

svg_dash svg_dash_resolve(svg_dash d, int index)
{
    if (d != SVG_DASH_AUTO) {
        return d;
    }
    return (index / 8 % 3 == 0) ? SVG_DASH_SOLID : (index / 8 % 3 == 1) ? SVG_DASH_DASHED : SVG_DASH_DOTTED;
}

const char *svg_dash_array(svg_dash d)
{
    switch (d) {
    case SVG_DASH_DASHED:
        return "8 4";
    case SVG_DASH_DOTTED:
        return "2 3";
    case SVG_DASH_SOLID:
    case SVG_DASH_AUTO:
    default:
        return NULL;
    }
}

double svg_map(double v, double lo, double hi, double p0, double p1)
{
    double p = p0 + (v - lo) / (hi - lo) * (p1 - p0);
    double span = fabs(p1 - p0);
    double min_p = ((p0 < p1) ? p0 : p1) - 4.0 * span;
    double max_p = ((p0 < p1) ? p1 : p0) + 4.0 * span;
    if (!(p >= min_p)) {
        return min_p;
    }
    if (p > max_p) {
        return max_p;
    }
    return p;
}

/* ------------------------------------------------------- document */

void svg_doc_begin(FILE *out)
{
    fprintf(out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%d\" height=\"%d\" "
            "viewBox=\"0 0 %d %d\" font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\">\n"
            "<rect x=\"0\" y=\"0\" width=\"%d\" height=\"%d\" fill=\"#ffffff\"/>\n",
            SVG_WIDTH_PX, SVG_HEIGHT_PX, SVG_WIDTH_PX, SVG_HEIGHT_PX, SVG_WIDTH_PX, SVG_HEIGHT_PX);
}

void svg_doc_end(FILE *out)
{
    fputs("</svg>\n", out);
}

void svg_title(FILE *out, const char *title)
{
    double size = SVG_TITLE_FONT_PX;
    double room = SVG_WIDTH_PX - 40.0;
    char buf[512];
    if (title == NULL || title[0] == '\0') {
        return;
    }
    /* shrink a long title to fit, down to 13 px, then shorten it */
    while (size > SVG_FONT_PX && svg_text_width_px(title, size) > room) {
        size -= 1.0;
    }
    svg_shorten(buf, sizeof buf, title, (int)(room / (0.62 * size)));
    svg_text(out, SVG_WIDTH_PX / 2.0, 30.0, "middle", size, "font-weight=\"bold\"", buf);
}

double svg_tick_labels_width_px(const svg_ticks *t)
{
    double w = 0.0;
    int i;
    for (i = 0; i < t->n; ++i) {
        char buf[64];
        double tw;
        svg_fmt_tick(buf, sizeof buf, t->v[i], t->decimals);
        tw = svg_text_width_px(buf, SVG_TICK_FONT_PX);
        if (tw > w) {
            w = tw;
        }
    }
    return w;
}

void svg_y_axis(FILE *out, const svg_frame *f, const svg_ticks *t, const char *label)
{
    int i;
    double label_w = svg_tick_labels_width_px(t);
    fputs("<g stroke=\"#dddddd\" stroke-width=\"1\">\n", out);
    for (i = 0; i < t->n; ++i) {
        double y = svg_map(t->v[i], t->lo, t->hi, f->bottom, f->top);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>\n", f->left, y, f->right, y);
    }
    fputs("</g>\n", out);
    if (t->lo < 0.0 && t->hi > 0.0) {
        double y0 = svg_map(0.0, t->lo, t->hi, f->bottom, f->top);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#777777\" stroke-width=\"1\"/>\n",
                f->left, y0, f->right, y0);
    }
    for (i = 0; i < t->n; ++i) {
        char buf[64];
        double y = svg_map(t->v[i], t->lo, t->hi, f->bottom, f->top);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#000000\"/>\n", f->left - 5.0,
                y, f->left, y);
        svg_fmt_tick(buf, sizeof buf, t->v[i], t->decimals);
        svg_text(out, f->left - 8.0, y + 4.0, "end", SVG_TICK_FONT_PX, NULL, buf);
    }
    if (label != NULL && label[0] != '\0') {
        char attr[128];
        double x = f->left - 8.0 - label_w - 12.0;
        double y = 0.5 * (f->top + f->bottom);
        snprintf(attr, sizeof attr, "transform=\"rotate(-90 %.1f %.1f)\"", x, y);
        svg_text(out, x, y, "middle", SVG_FONT_PX, attr, label);
    }
}

void svg_frame_box(FILE *out, const svg_frame *f)
{
    fprintf(out,
            "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#000000\" "
            "stroke-width=\"1\"/>\n",
            f->left, f->top, f->right - f->left, f->bottom - f->top);
}

void svg_marker(FILE *out, double x, double y, int shape, const char *color)
{
    const char *style = "fill=\"#ffffff\" stroke-width=\"2\"";
    switch (shape % 4) {
    case 1: /* square */
        fprintf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"9\" height=\"9\" stroke=\"%s\" %s/>\n", x - 4.5, y - 4.5,
                color, style);
        break;
    case 2: /* triangle */
        fprintf(out, "<path d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\" stroke=\"%s\" %s/>\n", x, y - 6.0, x + 5.5,
                y + 4.0, x - 5.5, y + 4.0, color, style);
        break;
    case 3: /* diamond */
        fprintf(out, "<path d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fL%.1f %.1fZ\" stroke=\"%s\" %s/>\n", x, y - 6.0,
                x + 6.0, y, x, y + 6.0, x - 6.0, y, color, style);
        break;
    default: /* circle */
        fprintf(out, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" stroke=\"%s\" %s/>\n", x, y, color, style);
        break;
    }
}

/* ----------------------------------------------------------- legend */

double svg_legend_width_px(const svg_key *keys, int n)
{
    double w = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        char buf[256];
        double tw;
        svg_shorten(buf, sizeof buf, keys[i].label, SVG_LEGEND_LABEL_CHARS);
        tw = svg_text_width_px(buf, SVG_FONT_PX);
        if (tw > w) {
            w = tw;
        }
    }
    return (n > 0) ? 38.0 + w + 10.0 : 0.0;
}

void svg_legend(FILE *out, double x, double y, const svg_key *keys, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        const svg_key *k = &keys[i];
        double yc = y + 22.0 * i;
        char buf[256];
        svg_shorten(buf, sizeof buf, k->label, SVG_LEGEND_LABEL_CHARS);
        switch (k->kind) {
        case SVG_KEY_MARKER:
            svg_marker(out, x + 14.0, yc, k->shape, k->color);
            break;
        case SVG_KEY_BAND:
            fprintf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"28\" height=\"12\" fill=\"#000000\" "
                         "fill-opacity=\"0.10\" stroke=\"none\"/>\n",
                    x, yc - 6.0);
            break;
        case SVG_KEY_BOX:
            fprintf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"28\" height=\"12\" fill=\"%s\"/>\n", x, yc - 6.0,
                    k->color);
            break;
        case SVG_KEY_LINE:
        default: {
            const char *dash = svg_dash_array(k->dash);
            fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2.5\"",
                    x, yc, x + 28.0, yc, k->color);
            if (dash != NULL) {
                fprintf(out, " stroke-dasharray=\"%s\"", dash);
            }
            fputs("/>\n", out);
            break;
        }
        }
        fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%.0f\">", x + 38.0, yc + 4.5, SVG_FONT_PX);
        svg_escape(out, buf);
        if (strcmp(buf, k->label) != 0) {
            fputs("<title>", out); /* the full label as a tooltip */
            svg_escape(out, k->label);
            fputs("</title>", out);
        }
        fputs("</text>\n", out);
    }
}
