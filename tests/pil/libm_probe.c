/* SPDX-License-Identifier: Apache-2.0
 *
 * The libm probe (see libm_probe.h). Arguments from a 64-bit linear congruential generator
 * (Knuth's MMIX constants), mapped onto each function's range of use in fsw/: angles of a few
 * turns, cosines in [-1, 1], exponents of density models, the powers of the gravity turn.
 */
#include "libm_probe.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

typedef enum {
    F_SIN,
    F_COS,
    F_TAN,
    F_ASIN,
    F_ACOS,
    F_ATAN,
    F_ATAN2,
    F_EXP,
    F_LOG,
    F_POW,
    F_SQRT,
    F_CBRT,
    F_HYPOT,
    F_FMOD,
    F_COUNT
} fn_t;

static const char *const NAMES[F_COUNT] = {"sin", "cos", "tan", "asin", "acos", "atan",  "atan2",
                                           "exp", "log", "pow", "sqrt", "cbrt", "hypot", "fmod"};

static double uniform(uint64_t *state, double lo, double hi)
{
    *state = *state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * ((double)(*state >> 11) * (1.0 / 9007199254740992.0));
}

static double evaluate(fn_t f, uint64_t *s)
{
    switch (f) {
    case F_SIN:
        return sin(uniform(s, -20.0, 20.0));
    case F_COS:
        return cos(uniform(s, -20.0, 20.0));
    case F_TAN:
        return tan(uniform(s, -1.5, 1.5));
    case F_ASIN:
        return asin(uniform(s, -1.0, 1.0));
    case F_ACOS:
        return acos(uniform(s, -1.0, 1.0));
    case F_ATAN:
        return atan(uniform(s, -50.0, 50.0));
    case F_ATAN2: {
        double y = uniform(s, -1e4, 1e4);
        return atan2(y, uniform(s, -1e4, 1e4));
    }
    case F_EXP:
        return exp(uniform(s, -30.0, 10.0));
    case F_LOG:
        return log(uniform(s, 1e-6, 1e7));
    case F_POW: {
        double b = uniform(s, 1e-3, 50.0);
        return pow(b, uniform(s, -4.0, 4.0));
    }
    case F_SQRT:
        return sqrt(uniform(s, 0.0, 1e8));
    case F_CBRT:
        return cbrt(uniform(s, -1e6, 1e6));
    case F_HYPOT: {
        double a = uniform(s, -1e7, 1e7);
        return hypot(a, uniform(s, -1e7, 1e7));
    }
    default: {
        double a = uniform(s, -1e3, 1e3);
        return fmod(a, uniform(s, 0.1, 7.0));
    }
    }
}

static char *put_text(char *p, const char *text)
{
    size_t n = strlen(text);
    memcpy(p, text, n);
    return p + n;
}

static char *put_decimal(char *p, uint32_t v)
{
    char digits[10];
    int n = 0;
    do {
        digits[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    while (n > 0) {
        *p++ = digits[--n];
    }
    return p;
}

void libm_probe(void (*emit)(const char *line))
{
    for (int f = 0; f < F_COUNT; f++) {
        uint64_t state = 0x9E3779B97F4A7C15ull + (uint64_t)f;
        for (uint32_t i = 0u; i < PROBE_POINTS; i++) {
            double y = evaluate((fn_t)f, &state);
            uint64_t bits;
            memcpy(&bits, &y, sizeof bits);
            char line[64];
            char *p = put_text(line, NAMES[f]);
            p = put_text(p, " ");
            p = put_decimal(p, i);
            p = put_text(p, " 0x");
            for (int k = 15; k >= 0; k--) {
                *p++ = "0123456789abcdef"[(bits >> (4 * k)) & 0xFu];
            }
            p = put_text(p, "\n");
            *p = '\0';
            emit(line);
        }
    }
}
