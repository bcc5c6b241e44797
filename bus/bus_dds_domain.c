/* SPDX-License-Identifier: Apache-2.0
 *
 * Choosing the DDS domain id for a process (see bus.h): the --domain argument, else the
 * environment variable EDL_DDS_DOMAIN, else 0. Shared by edl, edl-plant and edl-fsw.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "bus.h"

int bus_dds_choose_domain(const char *arg, uint32_t *domain, char *err, size_t err_len)
{
    const char *env = getenv("EDL_DDS_DOMAIN");
    const char *text = arg != NULL ? arg : (env != NULL && env[0] != '\0' ? env : "0");
    const char *what = arg != NULL ? "--domain" : "EDL_DDS_DOMAIN";
    char *end = NULL;
    errno = 0;
    unsigned long v = strtoul(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || text[0] == '-' || v > BUS_DDS_DOMAIN_MAX) {
        snprintf(err, err_len, "%s: '%s' is not a DDS domain id (0..%u)", what, text,
                 BUS_DDS_DOMAIN_MAX);
        return -1;
    }
    *domain = (uint32_t)v;
    return 0;
}
