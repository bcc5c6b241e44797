/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: the candump -L log line parser (bus/can_log.c, can_log_parse), on the
 * input as one NUL-terminated line in an exact-size heap buffer, with or without a newline.
 * Invariants: a parsed frame is a valid frame (11-bit identifier, classic <= 8 bytes, FD <= 64),
 * and writing it back with can_log_format and parsing that gives the same frame.
 */
#include <stdbool.h>

#include "can_log.h"
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *line = fuzz_strdup(data, size);
    can_wire_frame_t f;
    if (can_log_parse(line, &f) == 0) {
        FUZZ_CHECK(f.can_id <= 0x7FFu);
        FUZZ_CHECK(f.len <= (f.fd ? CAN_FRAME_DATA_MAX : 8u));
        char again[256];
        int n = can_log_format(again, sizeof again, 1700000000123456000LL, "vcan0", &f);
        FUZZ_CHECK(n > 0 && (size_t)n < sizeof again);
        can_wire_frame_t g;
        FUZZ_CHECK(can_log_parse(again, &g) == 0);
        FUZZ_CHECK(g.can_id == f.can_id && g.len == f.len && g.fd == f.fd);
        FUZZ_CHECK(memcmp(g.data, f.data, f.len) == 0);
    }
    free(line);
    return 0;
}
