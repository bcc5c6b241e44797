/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: FSW table decode (idl/edl_table.c, fsw_table_decode; format in
 * docs/icd.md and docs/generated/icd-blocks.md) and what the partition does with a table it
 * accepts. Byte 0 bit 0 set: the image's trailing CRC-32 is recomputed first (so the mutator
 * reaches the block checks behind the CRC). Invariants: an accepted table re-encodes, and its
 * encoding decodes and re-encodes to the same bytes; a table that passes fsw_table_check
 * starts the partition, which then steps frames (docs/design.md §5: bad input degrades to a
 * reported fault, never a crash).
 */
#include <stdbool.h>

#include "edl_table.h"
#include "fsw_partition.h"
#include "fuzz_common.h"

static void reseal(uint8_t *image, size_t len)
{
    uint32_t crc = fsw_table_body_crc(image, len);
    for (size_t i = 0u; i < 4u; i++) {
        image[len - 4u + i] = (uint8_t)(crc >> (8u * i));
    }
}

/* A few frames of a Mars entry state (radius 3522 km + 125 km, 5.5 km/s, 12 deg down). */
static void fly(const fsw_table_t *t)
{
    static fsw_partition_t p;
    if (fsw_init(&p, t) != FSW_OK) {
        return;
    }
    for (int k = 0; k < 4; k++) {
        fsw_sensors_t s;
        memset(&s, 0, sizeof s);
        s.t_ns = (int64_t)k * t->core.frame_period_ns;
        s.pos_pci_m[0] = 3647.0e3;
        s.vel_pci_mps[0] = -1143.5;
        s.vel_pci_mps[1] = 5380.0;
        s.pos_pcpf_m[0] = 3647.0e3;
        s.vel_pcpf_mps[0] = -1143.5;
        s.vel_pcpf_mps[1] = 5115.0;
        s.sensed_accel_pci_mps2[0] = 0.1 * k;
        s.mass_kg = 830.0;
        fsw_commands_t cmd;
        fsw_telemetry_t tlm;
        bool due;
        FUZZ_CHECK(fsw_step(&p, &s, &cmd, &tlm, &due) == FSW_OK);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1u || size - 1u > 2u * FSW_TABLE_IMAGE_MAX) {
        return 0;
    }
    size_t len = size - 1u;
    uint8_t *image = malloc(len > 0u ? len : 1u); /* exact size: reads past it are reported */
    FUZZ_CHECK(image != NULL);
    if (len > 0u) {
        memcpy(image, data + 1, len);
    }
    if ((data[0] & 1u) != 0u && len >= 4u) {
        reseal(image, len);
    }
    static fsw_table_t t, u;
    fsw_table_status_t st = fsw_table_decode(image, len, &t);
    free(image);
    if (st.code != FSW_TABLE_OK) {
        return 0;
    }
    static uint8_t a[FSW_TABLE_IMAGE_MAX], b[FSW_TABLE_IMAGE_MAX];
    size_t la = fsw_table_encode(&t, a, sizeof a);
    FUZZ_CHECK(la > 0u);
    FUZZ_CHECK(fsw_table_decode(a, la, &u).code == FSW_TABLE_OK);
    size_t lb = fsw_table_encode(&u, b, sizeof b);
    FUZZ_CHECK(la == lb && memcmp(a, b, la) == 0);
    if (fsw_table_check(&t).code == FSW_TABLE_OK) {
        fly(&t);
    }
    return 0;
}
