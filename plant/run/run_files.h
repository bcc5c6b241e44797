/* SPDX-License-Identifier: Apache-2.0
 *
 * What the plant-side commands share around files and signals: a JSON document written
 * atomically (a temporary file, then rename: a reader never sees half of it), and the one
 * interrupt flag that SIGINT and SIGTERM set (the only state a signal handler may touch,
 * C11 7.14.1.1, hence a process-wide static; runs read it through their options).
 */
#ifndef EDL_RUN_FILES_H
#define EDL_RUN_FILES_H

#include <signal.h>
#include <stddef.h>

#include <cjson/cJSON.h>

/* Writes root, printed, to path; 0, or -1 with a message. */
int run_json_write(const char *path, const cJSON *root, char *err, size_t err_len);

/* Installs the SIGINT/SIGTERM handlers; the flag they set. */
const volatile sig_atomic_t *run_catch_interrupts(void);

#endif
