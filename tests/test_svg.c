/*
 * test_svg.c — the SVG writer's output is checked structurally, not
 * against a stored file: well-formed XML (every tag closed in order,
 * attributes quoted, entities valid), every number finite and on the
 * canvas, every unrotated text inside the canvas, one path per series,
 * legend labels present and escaped, nice ticks, and errors reported.
 *
 * With SVG_EXAMPLE_DIR set, the example plots are also written there
 * (for looking at them rendered).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "host/plot/svg.h"
#include "host/plot/internal.h" /* svg_fmt_value, svg_fmt_tick */
#include "check.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------ capturing output */

typedef struct doc {
    char *text;
    size_t len;
    int rc;
} doc;

static void doc_free(doc *d)
{
    free(d->text);
    d->text = NULL;
}

static doc capture_line(const svg_line_plot *p)
{
    doc d = { NULL, 0, 0 };
    FILE *f = tmpfile();
    long n;
    if (f == NULL) {
        d.rc = -999;
        return d;
    }
    d.rc = svg_line_plot_write(f, p);
    n = ftell(f);
    rewind(f);
    d.text = calloc((size_t)n + 1, 1);
    if (d.text != NULL) {
        d.len = fread(d.text, 1, (size_t)n, f);
    }
    fclose(f);
    return d;
}

static doc capture_bar(const svg_bar_chart *c)
{
    doc d = { NULL, 0, 0 };
    FILE *f = tmpfile();
    long n;
    if (f == NULL) {
        d.rc = -999;
        return d;
    }
    d.rc = svg_bar_chart_write(f, c);
    n = ftell(f);
    rewind(f);
    d.text = calloc((size_t)n + 1, 1);
    if (d.text != NULL) {
        d.len = fread(d.text, 1, (size_t)n, f);
    }
    fclose(f);
    return d;
}

/* ---------------------------------------------- a small XML checker */

typedef struct xml_stats {
    int ok;
    char error[160];
    int elements;
    int paths;          /* <path> elements with a stroke colour and no fill (series lines) */
    int texts;
    int texts_outside;  /* unrotated texts whose estimated extent leaves the canvas */
    int numbers;
    int bad_numbers;    /* non-finite or far off the canvas */
    int roots;
} xml_stats;

static void xml_fail(xml_stats *st, const char *what, size_t at)
{
    if (st->ok) {
        snprintf(st->error, sizeof st->error, "%s at byte %lu", what, (unsigned long)at);
    }
    st->ok = 0;
}

static int is_numeric_attr(const char *name, size_t len)
{
    static const char *const names[] = { "x",  "y",      "x1", "y1",  "x2",        "y2",     "width", "height",
                                         "cx", "cy",     "r",  "d",   "transform", "viewBox", "font-size" };
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        if (strlen(names[i]) == len && strncmp(names[i], name, len) == 0) {
            return 1;
        }
    }
    return 0;
}

/* every number in an attribute value: finite and within a few canvases */
static void check_numbers(xml_stats *st, const char *v, size_t len)
{
    size_t i = 0;
    char buf[64];
    while (i < len) {
        if (isdigit((unsigned char)v[i]) || v[i] == '-' || v[i] == '.' || v[i] == '+') {
            size_t j = i;
            double x;
            while (j < len && (isdigit((unsigned char)v[j]) || v[j] == '-' || v[j] == '.' || v[j] == '+' ||
                               v[j] == 'e' || v[j] == 'E')) {
                j++;
            }
            if (j - i >= sizeof buf) {
                st->bad_numbers++;
                i = j;
                continue;
            }
            memcpy(buf, v + i, j - i);
            buf[j - i] = '\0';
            x = strtod(buf, NULL);
            st->numbers++;
            if (!isfinite(x) || fabs(x) > 10.0 * SVG_WIDTH_PX) {
                st->bad_numbers++;
            }
            i = j;
        } else {
            /* letters in numeric attributes: path commands and rotate() only */
            if (isalpha((unsigned char)v[i]) && strchr("MLZrotate", v[i]) == NULL && strncmp(v + i, "viewBox", 7) != 0) {
                st->bad_numbers++;
            }
            i++;
        }
    }
}

static double attr_number(const char *tag, size_t tag_len, const char *name)
{
    size_t n = strlen(name);
    size_t i;
    for (i = 1; i + n + 2 < tag_len; ++i) {
        if (tag[i - 1] == ' ' && strncmp(tag + i, name, n) == 0 && tag[i + n] == '=' && tag[i + n + 1] == '"') {
            return strtod(tag + i + n + 2, NULL);
        }
    }
    return NAN;
}

/* characters as displayed: a UTF-8 sequence or an entity counts as one */
static size_t utf8_len(const char *s, size_t n)
{
    size_t k = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        if (s[i] == '&') {
            while (i < n && s[i] != ';') {
                i++;
            }
            k++;
        } else if (((unsigned char)s[i] & 0xC0u) != 0x80u) {
            k++;
        }
    }
    return k;
}

/* text content between '>' and '<' (no '<', only known entities) */
static void check_content(xml_stats *st, const char *s, size_t from, size_t to)
{
    size_t i;
    for (i = from; i < to; ++i) {
        if (s[i] == '&') {
            static const char *const ents[] = { "&amp;", "&lt;", "&gt;", "&quot;", "&apos;" };
            size_t k;
            int found = 0;
            for (k = 0; k < 5; ++k) {
                if (strncmp(s + i, ents[k], strlen(ents[k])) == 0) {
                    found = 1;
                }
            }
            if (!found) {
                xml_fail(st, "bad entity", i);
            }
        }
    }
}

/* an unrotated <text>: estimated extent inside the canvas, with the
 * writer's 0.62 em a character (DejaVu Sans averages about 0.55 em; the
 * rendered PNGs were looked at for the real thing) */
static void check_text_extent(xml_stats *st, const char *tag, size_t tag_len, const char *content, size_t clen)
{
    double x = attr_number(tag, tag_len, "x");
    double y = attr_number(tag, tag_len, "y");
    double size = attr_number(tag, tag_len, "font-size");
    double w;
    double x0;
    const char *anchor = strstr(tag, "text-anchor=\"");
    const char *title = NULL;
    size_t visible = clen;
    const char *rot = strstr(tag, "rotate(");
    if (rot != NULL && rot < tag + tag_len) {
        /* rotated by −a about its anchor point, anchored at its end (the
         * category labels): it reaches cos a·w left and sin a·w down */
        double a = -strtod(rot + 7, NULL) * PI / 180.0;
        w = 0.62 * ((isnan(size)) ? 13.0 : size) * (double)utf8_len(content, clen);
        if (anchor != NULL && strncmp(anchor + 13, "end", 3) == 0 && a > 0.0 && a < PI / 2.0 &&
            !(x - cos(a) * w >= 0.0 && y + sin(a) * w + size <= SVG_HEIGHT_PX)) {
            st->texts_outside++;
        }
        return;
    }
    title = strstr(content, "<title>");
    if (title != NULL && (size_t)(title - content) < clen) {
        visible = (size_t)(title - content);
    }
    if (isnan(size)) {
        size = 13.0;
    }
    w = 0.62 * size * (double)utf8_len(content, visible);
    x0 = x;
    if (anchor != NULL && anchor < tag + tag_len) {
        if (strncmp(anchor + 13, "middle", 6) == 0) {
            x0 = x - 0.5 * w;
        } else if (strncmp(anchor + 13, "end", 3) == 0) {
            x0 = x - w;
        }
    }
    if (!(x0 >= 0.0 && x0 + w <= SVG_WIDTH_PX && y - size >= 0.0 && y <= SVG_HEIGHT_PX)) {
        st->texts_outside++;
    }
}

static xml_stats xml_check(const char *s, size_t len)
{
    xml_stats st;
    char stack[64][32];
    int depth = 0;
    size_t i = 0;
    memset(&st, 0, sizeof st);
    st.ok = 1;
    if (strncmp(s, "<?xml ", 6) != 0) {
        xml_fail(&st, "no XML declaration", 0);
    }
    while (i < len && st.ok) {
        size_t start;
        size_t end;
        size_t name_len = 0;
        int closing = 0;
        int self_closing = 0;
        if (s[i] != '<') {
            size_t next = i;
            while (next < len && s[next] != '<') {
                next++;
            }
            if (depth == 0) {
                size_t k;
                for (k = i; k < next; ++k) {
                    if (!isspace((unsigned char)s[k])) {
                        xml_fail(&st, "text outside the root", k);
                    }
                }
            }
            check_content(&st, s, i, next);
            i = next;
            continue;
        }
        start = i;
        end = i + 1;
        {
            int in_quote = 0;
            while (end < len && (in_quote || s[end] != '>')) {
                if (s[end] == '"') {
                    in_quote = !in_quote;
                } else if (!in_quote && s[end] == '<') {
                    xml_fail(&st, "'<' inside a tag", end);
                }
                end++;
            }
        }
        if (end >= len) {
            xml_fail(&st, "unterminated tag", start);
            break;
        }
        if (s[start + 1] == '?') {
            i = end + 1;
            continue;
        }
        closing = s[start + 1] == '/';
        self_closing = s[end - 1] == '/';
        {
            size_t k = start + 1 + (size_t)closing;
            while (k < end && (isalnum((unsigned char)s[k]) || s[k] == '-' || s[k] == ':')) {
                k++;
                name_len++;
            }
            if (name_len == 0 || name_len >= sizeof stack[0]) {
                xml_fail(&st, "bad tag name", start);
                break;
            }
        }
        if (closing) {
            if (depth == 0 || strlen(stack[depth - 1]) != name_len ||
                strncmp(stack[depth - 1], s + start + 2, name_len) != 0) {
                xml_fail(&st, "mismatched closing tag", start);
                break;
            }
            depth--;
        } else {
            const char *tag = s + start;
            size_t tag_len = end - start;
            size_t k = start + 1 + name_len;
            st.elements++;
            if (depth == 0) {
                st.roots++;
                if (strncmp(tag, "<svg ", 5) != 0) {
                    xml_fail(&st, "root is not <svg>", start);
                }
            }
            /* attributes: name="value" */
            while (k < end - (size_t)self_closing) {
                size_t a0;
                size_t v0;
                if (isspace((unsigned char)s[k])) {
                    k++;
                    continue;
                }
                a0 = k;
                while (k < end && (isalnum((unsigned char)s[k]) || s[k] == '-' || s[k] == ':')) {
                    k++;
                }
                if (k == a0 || s[k] != '=' || s[k + 1] != '"') {
                    xml_fail(&st, "attribute without a quoted value", k);
                    break;
                }
                v0 = k + 2;
                k = v0;
                while (k < end && s[k] != '"') {
                    k++;
                }
                check_content(&st, s, v0, k);
                if (is_numeric_attr(s + a0, (size_t)(v0 - 2 - a0))) {
                    check_numbers(&st, s + v0, k - v0);
                }
                k++;
            }
            if (strncmp(tag, "<path ", 6) == 0 && strstr(tag, "fill=\"none\"") != NULL &&
                strstr(tag, "fill=\"none\"") < tag + tag_len) {
                st.paths++;
            }
            if (strncmp(tag, "<text ", 6) == 0 && !self_closing) {
                const char *content = s + end + 1;
                const char *stop = strstr(content, "</text>");
                st.texts++;
                if (stop != NULL) {
                    check_text_extent(&st, tag, tag_len, content, (size_t)(stop - content));
                }
            }
            if (!self_closing) {
                if (depth >= 64) {
                    xml_fail(&st, "too deep", start);
                    break;
                }
                memcpy(stack[depth], s + start + 1, name_len);
                stack[depth][name_len] = '\0';
                depth++;
            }
        }
        i = end + 1;
    }
    if (st.ok && depth != 0) {
        xml_fail(&st, "unclosed elements at the end", len);
    }
    if (st.ok && st.roots != 1) {
        xml_fail(&st, "not exactly one root element", len);
    }
    return st;
}

static void check_doc(const doc *d, xml_stats *st_out)
{
    xml_stats st;
    CHECK(d->rc == 0);
    CHECK(d->text != NULL && d->len > 0);
    if (d->text == NULL) {
        return;
    }
    st = xml_check(d->text, d->len);
    CHECK_MSG(st.ok, "not well-formed: %s", st.error);
    CHECK_MSG(st.bad_numbers == 0, "%d bad numbers of %d", st.bad_numbers, st.numbers);
    CHECK_MSG(st.texts_outside == 0, "%d of %d texts leave the canvas", st.texts_outside, st.texts);
    CHECK(st.numbers > 50);
    CHECK(strstr(d->text, "nan") == NULL && strstr(d->text, "inf") == NULL);
    *st_out = st;
}

static void write_example(const char *name, const doc *d)
{
    const char *dir = getenv("SVG_EXAMPLE_DIR");
    char path[512];
    FILE *f;
    if (dir == NULL || d->text == NULL) {
        return;
    }
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "w");
    if (f != NULL) {
        fwrite(d->text, 1, d->len, f);
        fclose(f);
    }
}

/* ------------------------------------------------------------- data */

#define N_T 121 /* 0..0.12 s at 1 kHz */

static double t_s[N_T];
static double vgrf_meas[N_T];
static double vgrf_sim[N_T];
static double hgrf_meas[N_T];
static double hgrf_sim[N_T];

/* landing-like force curves: a rise to a peak near 50 ms and a decay */
static void make_forces(void)
{
    int i;
    for (i = 0; i < N_T; ++i) {
        double t = 0.001 * i;
        double u = t / 0.052;
        t_s[i] = t;
        vgrf_meas[i] = 8107.0 * u * u * exp(2.0 * (1.0 - u)) * 0.5 * (1.0 + u * exp(1.0 - u)) + 600.0 * (t > 0.08);
        vgrf_sim[i] = 7600.0 * pow(t / 0.049, 2.0) * exp(2.0 * (1.0 - t / 0.049)) + 800.0 * (t > 0.085);
        hgrf_meas[i] = -1395.0 * (t / 0.058) * exp(1.0 - t / 0.058);
        hgrf_sim[i] = -1250.0 * (t / 0.061) * exp(1.0 - t / 0.061);
    }
    vgrf_sim[40] = NAN; /* a failed sample: the line must break, not print "nan" */
}

/* ------------------------------------------------------------ cases */

static void ticks(void)
{
    static const double ranges[][2] = { { 0, 0.12 },      { -1395, 8107 }, { 0.0011, 0.0097 }, { -3, -2 },
                                        { 5, 5 },         { 0, 0 },        { 123456, 987654 }, { -0.5, 0.5 },
                                        { 1e-9, 3e-9 },   { 80, 180 } };
    size_t r;
    TEST_CASE("nice ticks: 1/2/5 steps, cover the range, evenly spaced, no -0");
    for (r = 0; r < sizeof ranges / sizeof ranges[0]; ++r) {
        svg_ticks t;
        double mant;
        int i;
        svg_nice_ticks(ranges[r][0], ranges[r][1], 7, &t);
        CHECK(t.n >= 2 && t.n <= SVG_MAX_TICKS);
        CHECK(t.lo <= ranges[r][0] && t.hi >= ranges[r][1]);
        CHECK(t.lo < t.hi);
        mant = t.step / pow(10.0, floor(log10(t.step)));
        CHECK_MSG(fabs(mant - 1.0) < 1e-9 || fabs(mant - 2.0) < 1e-9 || fabs(mant - 5.0) < 1e-9,
                  "step %g for [%g, %g]", t.step, ranges[r][0], ranges[r][1]);
        for (i = 1; i < t.n; ++i) {
            CHECK_NEAR(t.v[i] - t.v[i - 1], t.step, 1e-9 * t.step);
        }
        for (i = 0; i < t.n; ++i) {
            CHECK(!(t.v[i] == 0.0 && signbit(t.v[i])));
        }
        /* labels with t.decimals tell neighbouring ticks apart */
        for (i = 1; i < t.n; ++i) {
            char a[64];
            char b[64];
            svg_fmt_tick(a, sizeof a, t.v[i - 1], t.decimals);
            svg_fmt_tick(b, sizeof b, t.v[i], t.decimals);
            CHECK(strcmp(a, b) != 0);
        }
    }
}

static void line_plot(void)
{
    static const double peak_t[2] = { 0.052, 0.058 };
    static const double peak_f[2] = { 8107.0, -1395.0 };
    static const char *const peak_labels[2] = { "8107 N at 52 ms", "\xE2\x88\x92" "1395 N at 58 ms" };
    svg_series s[4];
    svg_markers m;
    svg_band band;
    svg_line_plot p;
    xml_stats st;
    doc d;
    TEST_CASE("line plot: GRF with markers, a band, a gap; well-formed and complete");
    memset(s, 0, sizeof s);
    memset(&p, 0, sizeof p);
    s[0].label = "VGRF measured";
    s[0].x = t_s;
    s[0].y = vgrf_meas;
    s[0].n = N_T;
    s[1].label = "VGRF model 3 & mat <ours>";
    s[1].x = t_s;
    s[1].y = vgrf_sim;
    s[1].n = N_T;
    s[1].dash = SVG_DASH_DASHED;
    s[1].palette_slot = 1;
    s[2].label = "HGRF measured";
    s[2].x = t_s;
    s[2].y = hgrf_meas;
    s[2].n = N_T;
    s[2].palette_slot = 3;
    s[3].label = "HGRF model 3 (ours), a long label that will be shortened";
    s[3].x = t_s;
    s[3].y = hgrf_sim;
    s[3].n = N_T;
    s[3].dash = SVG_DASH_DASHED;
    s[3].palette_slot = 3;
    m.label = "thesis peaks (Table 4.21)";
    m.x = peak_t;
    m.y = peak_f;
    m.n = 2;
    m.point_labels = peak_labels;
    m.color = NULL;
    band.x0 = 0.0;
    band.x1 = 0.1;
    band.label = "passive phase";
    p.title = "Back somersault: ground reaction forces, measured and simulated";
    p.x_label = "time from touchdown (s)";
    p.y_label = "force (N)";
    p.series = s;
    p.n_series = 4;
    p.markers = &m;
    p.n_markers = 1;
    p.bands = &band;
    p.n_bands = 1;
    d = capture_line(&p);
    check_doc(&d, &st);
    CHECK(st.paths == 4);
    CHECK(strstr(d.text, "VGRF model 3 &amp; mat &lt;ours&gt;") != NULL);
    CHECK(strstr(d.text, "<title>HGRF model 3 (ours), a long label that will be shortened</title>") != NULL);
    CHECK(strstr(d.text, "force (N)") != NULL && strstr(d.text, "time from touchdown (s)") != NULL);
    CHECK(strstr(d.text, "8107 N at 52 ms") != NULL);
    CHECK(strstr(d.text, "stroke-dasharray") != NULL);
    CHECK(strstr(d.text, "clip-path=\"url(#plot-area)\"") != NULL);
    /* the NaN sample splits the simulated VGRF into two sub-paths */
    {
        const char *second = strstr(strstr(d.text, "d=\"M") + 1, "d=\"M");
        const char *end = (second != NULL) ? strchr(second + 4, '"') : NULL;
        int moves = 0;
        const char *q;
        for (q = second; q != NULL && q < end; ++q) {
            moves += (*q == 'M');
        }
        CHECK(moves == 2);
    }
    write_example("grf.svg", &d);
    doc_free(&d);
}

static void many_series(void)
{
    static const char *const names[10] = { "ankle measured",   "ankle model 3", "knee measured",
                                           "knee model 3",     "hip measured",  "hip model 3",
                                           "shoulder measured", "shoulder model 3", "trunk measured",
                                           "trunk model 3" };
    static double y[10][N_T];
    svg_series s[10];
    svg_line_plot p;
    xml_stats st;
    doc d;
    int k;
    int i;
    TEST_CASE("line plot: ten series in five colour pairs, fixed y range clips");
    memset(s, 0, sizeof s);
    memset(&p, 0, sizeof p);
    for (k = 0; k < 10; ++k) {
        for (i = 0; i < N_T; ++i) {
            double base = 60.0 + 12.0 * k;
            y[k][i] = base + 25.0 * sin(2.0 * PI * t_s[i] / 0.2 + k) + ((k % 2) ? 3.0 : 0.0);
        }
        s[k].label = names[k];
        s[k].x = t_s;
        s[k].y = y[k];
        s[k].n = N_T;
        s[k].palette_slot = 1 + k / 2; /* a joint's pair shares a colour */
        s[k].dash = (k % 2) ? SVG_DASH_DASHED : SVG_DASH_SOLID;
    }
    y[9][5] = 1e300; /* far outside the fixed range: clipped, still a short finite number */
    p.title = "Joint angles";
    p.x_label = "time (s)";
    p.y_label = "angle (\xC2\xB0)";
    p.series = s;
    p.n_series = 10;
    p.fix_y = 1;
    p.y_min = 40.0;
    p.y_max = 200.0;
    d = capture_line(&p);
    check_doc(&d, &st);
    CHECK(st.paths == 10);
    CHECK(strstr(d.text, "angle (\xC2\xB0)") != NULL);
    write_example("angles.svg", &d);
    doc_free(&d);
}

static void bar_chart(void)
{
    static const char *const skills[12] = {
        "front somersault, model 1", "front somersault, model 2", "front somersault, model 3",
        "back somersault, model 1",  "back somersault, model 2",  "back somersault, model 3",
        "handspring, model 1",       "handspring, model 2",       "handspring, model 3",
        "Tsukahara, model 1",        "Tsukahara, model 2",        "Tsukahara, model 3"
    };
    static const char *const groups[2] = { "thesis (Table 5.3)", "ours" };
    /* thesis values of Table 5.3 beside made-up "ours"; one missing */
    static const double v[24] = { 11.9, 12.4, 13.9, 15.0, 10.1, 9.8,  18.2, 19.9, 17.6, NAN, 16.2, 17.1,
                                  17.1, 16.0, 22.1, 25.3, 17.2, 18.8, 20.6, 21.0, 23.9, 22.2, 23.6, 26.4 };
    svg_bar_chart c;
    xml_stats st;
    doc d;
    TEST_CASE("bar chart: 12 categories × thesis/ours, rotated labels, n/a");
    memset(&c, 0, sizeof c);
    c.title = "Evaluation scores, eq. 5.1";
    c.y_label = "score (%)";
    c.categories = skills;
    c.n_categories = 12;
    c.groups = groups;
    c.n_groups = 2;
    c.values = v;
    c.show_values = 1;
    d = capture_bar(&c);
    check_doc(&d, &st);
    CHECK(strstr(d.text, "n/a") != NULL);
    CHECK(strstr(d.text, "rotate(-40") != NULL);
    CHECK(strstr(d.text, "thesis (Table 5.3)") != NULL);
    write_example("scores.svg", &d);
    doc_free(&d);
}

static void bar_negative(void)
{
    static const char *const cats[4] = { "front", "back", "handspring", "Tsukahara" };
    static const char *const groups[3] = { "measured (Table 4.21)", "thesis model 3", "ours" };
    static const double v[12] = { -1212, -900, -1010, -1395, -831, -1500, -1818, -1320, -1700, -2590, -2100, -2710 };
    svg_bar_chart c;
    xml_stats st;
    doc d;
    TEST_CASE("bar chart: negative values hang from 0, short labels stay horizontal");
    memset(&c, 0, sizeof c);
    c.title = "Peak horizontal GRF";
    c.y_label = "force (N)";
    c.categories = cats;
    c.n_categories = 4;
    c.groups = groups;
    c.n_groups = 3;
    c.values = v;
    c.show_values = 1;
    d = capture_bar(&c);
    check_doc(&d, &st);
    CHECK(strstr(d.text, "rotate(-40") == NULL);
    CHECK(strstr(d.text, ">-2710<") != NULL);
    write_example("hgrf_bars.svg", &d);
    doc_free(&d);
}

static void empty_plot(void)
{
    static const double xs[3] = { NAN, NAN, NAN };
    svg_series s;
    svg_line_plot p;
    xml_stats st;
    doc d;
    TEST_CASE("line plot: no finite data still gives a valid, labelled empty plot");
    memset(&s, 0, sizeof s);
    memset(&p, 0, sizeof p);
    s.label = "all NaN";
    s.x = xs;
    s.y = xs;
    s.n = 3;
    p.title = "nothing to show";
    p.x_label = "time (s)";
    p.y_label = "force (N)";
    p.series = &s;
    p.n_series = 1;
    d = capture_line(&p);
    CHECK(d.rc == 0 && d.text != NULL);
    if (d.text != NULL) {
        st = xml_check(d.text, d.len);
        CHECK_MSG(st.ok, "not well-formed: %s", st.error);
        CHECK(st.bad_numbers == 0 && st.texts_outside == 0);
        CHECK(strstr(d.text, "nan") == NULL);
        CHECK(strstr(d.text, "all NaN") != NULL);
    }
    doc_free(&d);
}

static void formats_and_errors(void)
{
    char buf[64];
    svg_line_plot p;
    svg_bar_chart c;
    svg_series s;
    FILE *ro;
    static const char *const one[1] = { "a" };
    static const double val[1] = { 1.0 };
    TEST_CASE("value formats; bad arguments and write errors are reported");
    /* formats: the text is the test's own expectation, not stored output */
    {
        svg_fmt_value(buf, sizeof buf, 8107.0);
        CHECK(strcmp(buf, "8107") == 0);
        svg_fmt_value(buf, sizeof buf, 12.3);
        CHECK(strcmp(buf, "12.3") == 0);
        svg_fmt_value(buf, sizeof buf, 0.052);
        CHECK(strcmp(buf, "0.052") == 0);
        svg_fmt_value(buf, sizeof buf, -1395.0);
        CHECK(strcmp(buf, "-1395") == 0);
        svg_fmt_value(buf, sizeof buf, 0.0);
        CHECK(strcmp(buf, "0") == 0);
        svg_fmt_value(buf, sizeof buf, NAN);
        CHECK(strcmp(buf, "n/a") == 0);
    }
    memset(&p, 0, sizeof p);
    memset(&s, 0, sizeof s);
    CHECK(svg_line_plot_write(NULL, &p) == -EINVAL);
    s.n = 3; /* no arrays */
    p.series = &s;
    p.n_series = 1;
    CHECK(svg_line_plot_write(stdout, &p) == -EINVAL);
    p.n_series = 0;
    p.fix_x = 1;
    p.x_min = 1.0;
    p.x_max = 1.0;
    CHECK(svg_line_plot_write(stdout, &p) == -EINVAL);
    memset(&c, 0, sizeof c);
    CHECK(svg_bar_chart_write(stdout, &c) == -EINVAL);
    c.categories = one;
    c.n_categories = 1;
    c.groups = one;
    c.n_groups = 1;
    c.values = val;
    ro = fopen("/dev/null", "r");
    CHECK(ro != NULL);
    if (ro != NULL) {
        CHECK(svg_bar_chart_write(ro, &c) == -EIO);
        fclose(ro);
    }
}

int main(void)
{
    (void)check_rand_uniform;
    make_forces();
    ticks();
    line_plot();
    many_series();
    bar_chart();
    bar_negative();
    empty_plot();
    formats_and_errors();
    return test_summary("test_svg");
}
