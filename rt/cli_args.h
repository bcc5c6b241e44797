/* SPDX-License-Identifier: Apache-2.0
 *
 * Option-value parsing shared by the edl, edl-plant and edl-fsw commands: whole numbers and
 * durations in seconds, strictly checked, with a message naming the option on error.
 */
#ifndef EDL_CLI_ARGS_H
#define EDL_CLI_ARGS_H

#include <stddef.h>
#include <stdint.h>

/* 0 ok; -1 with "OPTION: 'TEXT' is not ..." in err. */
int cli_parse_u32(const char *option, const char *text, uint32_t *out, char *err, size_t err_len);
/* A duration in seconds, > 0 and <= 1 day, returned in ns. */
int cli_parse_seconds(const char *option, const char *text, int64_t *out_ns, char *err,
                      size_t err_len);

#endif
