/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW configuration table (DESIGN §5): everything the partition needs, as one plain
 * struct, versioned and CRC-32 checked. Built on the host from the scenario, encoded to a
 * fixed little-endian byte image, transferred at start (TableLoad) and decoded here; on a
 * target it could equally be linked in as a const image. Limits are checked by
 * fsw_config_validate(), never assumed.
 */
#ifndef EDL_FSW_CONFIG_H
#define EDL_FSW_CONFIG_H

#include <stddef.h>
#include <stdint.h>

#define FSW_CONFIG_MAGIC     0x434C4445u /* bytes "EDLC" in little-endian order */
#define FSW_CONFIG_VERSION   2u          /* 2: use_trim */
#define FSW_CONFIG_IMAGE_MAX 512u /* bytes; the encoded image is smaller, checked at encode */

typedef enum { FSW_GUIDANCE_NONE = 0, FSW_GUIDANCE_CONSTANT_BANK = 1 } fsw_guidance_mode_t;
typedef enum { FSW_CONTROLLER_PERFECT = 0 } fsw_controller_mode_t;

typedef struct {
    int64_t frame_period_ns;    /* base frame */
    uint32_t telemetry_divisor; /* telemetry every N base frames (>= 1) */
    uint32_t guidance_mode;     /* fsw_guidance_mode_t */
    uint32_t guidance_divisor;  /* guidance every N base frames (>= 1) */
    double bank_cmd_rad;        /* constant_bank */
    double alpha_cmd_rad;       /* constant_bank */
    uint32_t controller_mode;   /* fsw_controller_mode_t */
    double eq_radius_m;         /* navigation ellipsoid */
    double polar_radius_m;
    double omega_radps; /* planet rotation rate used by navigation (0 when off) */
    double g0_mps2;     /* standard gravity for g-load telemetry */
    uint32_t use_trim;  /* constant_bank: 1 asks the plant to fly its aerodynamic trim */
} fsw_config_t;

typedef enum {
    FSW_CONFIG_OK = 0,
    FSW_CONFIG_E_SIZE,    /* image too short / too long */
    FSW_CONFIG_E_MAGIC,   /* not a configuration table */
    FSW_CONFIG_E_VERSION, /* version this build does not know */
    FSW_CONFIG_E_CRC,     /* CRC-32 mismatch */
    FSW_CONFIG_E_RANGE    /* a value out of its allowed range */
} fsw_config_status_t;

/* Encodes cfg into image (header: magic, version, length; body; trailing CRC-32 of all bytes
 * before it). Returns the image length, or 0 if cap is too small. */
size_t fsw_config_encode(const fsw_config_t *cfg, uint8_t *image, size_t cap);

/* Decodes and checks an image: size, magic, version, CRC, then fsw_config_validate(). */
fsw_config_status_t fsw_config_decode(const uint8_t *image, size_t len, fsw_config_t *cfg);

/* Range checks of every field. */
fsw_config_status_t fsw_config_validate(const fsw_config_t *cfg);

/* CRC-32 stored in an encoded image (its last four bytes); 0 for a too-short image. */
uint32_t fsw_config_image_crc(const uint8_t *image, size_t len);

const char *fsw_config_strerror(fsw_config_status_t status);

#endif
