/* SPDX-License-Identifier: Apache-2.0
 *
 * Shared pieces of the libFuzzer harnesses (docs/testing.md#fuzzing): the input as a
 * NUL-terminated string in a heap buffer of exactly its size (so AddressSanitizer sees a read
 * one byte past it), a check that aborts with a message (a harness's own invariants are
 * crashes to libFuzzer), and the source tree the harness was built from.
 */
#ifndef EDL_FUZZ_COMMON_H
#define EDL_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef EDL_SOURCE_DIR
#error "EDL_SOURCE_DIR: the harnesses read shipped data from the source tree"
#endif

/* libFuzzer's entry point (declared here for -Wmissing-prototypes). */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* data as a string: a malloc'd copy of exactly size + 1 bytes; the caller frees it. */
static inline char *fuzz_strdup(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1u);
    if (s == NULL) {
        abort();
    }
    if (size > 0u) {
        memcpy(s, data, size);
    }
    s[size] = '\0';
    return s;
}

/* An invariant of the code under test: its failure is a finding, reported as a crash. */
#define FUZZ_CHECK(cond)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond);           \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

#endif
