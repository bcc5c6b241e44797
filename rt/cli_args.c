/* SPDX-License-Identifier: Apache-2.0
 *
 * Option-value parsing (see cli_args.h).
 */
#include "cli_args.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int cli_parse_u32(const char *option, const char *text, uint32_t *out, char *err, size_t err_len)
{
    char *end = NULL;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 0);
    if (errno != 0 || end == text || *end != '\0' || text[0] == '-' || v > UINT32_MAX) {
        snprintf(err, err_len, "%s: '%s' is not a whole number 0..%u", option, text, UINT32_MAX);
        return -1;
    }
    *out = (uint32_t)v;
    return 0;
}

int cli_parse_seconds(const char *option, const char *text, int64_t *out_ns, char *err,
                      size_t err_len)
{
    char *end = NULL;
    errno = 0;
    double s = strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0' || !isfinite(s) || s <= 0.0 || s > 86400.0) {
        snprintf(err, err_len, "%s: '%s' is not a duration in seconds (0 < s <= 86400)", option,
                 text);
        return -1;
    }
    *out_ns = (int64_t)llround(s * 1e9);
    return 0;
}
