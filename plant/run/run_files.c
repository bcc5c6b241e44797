/* SPDX-License-Identifier: Apache-2.0
 *
 * Atomic JSON files and the interrupt flag (see run_files.h).
 */
#define _POSIX_C_SOURCE 200809L

#include "run_files.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int run_json_write(const char *path, const cJSON *root, char *err, size_t err_len)
{
    char tmp[1100];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    char *text = root != NULL ? cJSON_Print(root) : NULL;
    if (text == NULL) {
        snprintf(err, err_len, "%s: out of memory building it", path);
        return -1;
    }
    FILE *f = fopen(tmp, "w");
    bool ok = f != NULL && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
    ok = (f != NULL && fclose(f) == 0) && ok;
    free(text);
    if (!ok || rename(tmp, path) != 0) {
        snprintf(err, err_len, "%s: cannot write: %s", path, strerror(errno));
        (void)remove(tmp);
        return -1;
    }
    return 0;
}

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

const volatile sig_atomic_t *run_catch_interrupts(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    return &interrupted;
}
