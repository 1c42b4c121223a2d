/*
 * axes.c — see axes.h.
 */
#include "axes.h"

#include <string.h>

int io_axis_parse(const char *s)
{
    static const char *const names[] = { "x", "y", "z" };
    int sign = 1;
    int i;
    if (*s == '+' || *s == '-') {
        sign = *s == '-' ? -1 : 1;
        s++;
    }
    for (i = 0; i < 3; ++i) {
        if (strcmp(s, names[i]) == 0 || (s[0] == names[i][0] - 32 && s[1] == '\0')) {
            return sign * (i + 1);
        }
    }
    return 0;
}

const char *io_axis_name(int code)
{
    static const char *const names[7] = { "-z", "-y", "-x", "?", "+x", "+y", "+z" };
    return (code >= -3 && code <= 3) ? names[code + 3] : "?";
}

int io_axes_check(const io_axes *a)
{
    int f = a->forward < 0 ? -a->forward : a->forward;
    int u = a->up < 0 ? -a->up : a->up;
    return (f >= 1 && f <= 3 && u >= 1 && u <= 3 && f != u) ? 0 : -1;
}

static void unit(int code, double e[3])
{
    int i = (code < 0 ? -code : code) - 1;
    e[0] = e[1] = e[2] = 0.0;
    e[i] = code < 0 ? -1.0 : 1.0;
}

void io_axes_apply(const io_axes *a, const double in[3], double out[3])
{
    double f[3];
    double u[3];
    double x[3];
    unit(a->forward, f);
    unit(a->up, u);
    /* x = forward × up: the bus is right-handed (x, y = forward, z = up) */
    x[0] = f[1] * u[2] - f[2] * u[1];
    x[1] = f[2] * u[0] - f[0] * u[2];
    x[2] = f[0] * u[1] - f[1] * u[0];
    out[0] = x[0] * in[0] + x[1] * in[1] + x[2] * in[2];
    out[1] = f[0] * in[0] + f[1] * in[1] + f[2] * in[2];
    out[2] = u[0] * in[0] + u[1] * in[1] + u[2] * in[2];
}
