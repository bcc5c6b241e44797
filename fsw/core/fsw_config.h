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

#define FSW_CONFIG_MAGIC 0x434C4445u /* bytes "EDLC" in little-endian order */
/* Version 2: controller, theoretical, gravity turn; 3: use_trim; 4: HYPAS; 5: NPC; 6: HYPAS exit
 * law (no exit_rdot_min); 7: NPC outer loop. */
#define FSW_CONFIG_VERSION    7u
#define FSW_CONFIG_IMAGE_MAX  1536u /* bytes (the bus carries 32 x 48); checked at encode */
#define FSW_CTRL_SUBSTEPS_MAX 1000u /* controller steps per base frame (loop bound) */

typedef enum {
    FSW_GUIDANCE_NONE = 0,
    FSW_GUIDANCE_CONSTANT_BANK = 1,
    FSW_GUIDANCE_THEORETICAL = 2, /* report §5.2.3 */
    FSW_GUIDANCE_HYPAS = 3,       /* report §5.2.1 */
    FSW_GUIDANCE_NPC = 4          /* numerical predictor-corrector, report §5.2.2 */
} fsw_guidance_mode_t;
typedef enum {
    FSW_CONTROLLER_PERFECT = 0,
    FSW_CONTROLLER_PSEUDO = 1 /* bank pseudo-controller, report §5.4.1 */
} fsw_controller_mode_t;
/* CTRL_OSMODE 0/1/2 (the report's -1 "perfect" is FSW_CONTROLLER_PERFECT). */
typedef enum {
    FSW_CTRL_OS_NORMAL = 0,
    FSW_CTRL_OS_NO_OVERSHOOT = 1,
    FSW_CTRL_OS_NO_WRONG_WAY = 2
} fsw_ctrl_osmode_t;
/* Terminal (powered-descent) guidance the sequencer hands over to. */
typedef enum { FSW_TERMINAL_NONE = 0, FSW_TERMINAL_GRAVITY_TURN = 1 } fsw_terminal_mode_t;
/* GT_MODE, GT_THRUST_PROFILE, GT_THRUST_TYPE (report Table 5.2.3.3). */
typedef enum { FSW_GT_PREDICT = 0, FSW_GT_EXECUTE = 1, FSW_GT_HOLD = 2 } fsw_gt_mode_t;
typedef enum { FSW_GT_PROFILE_CONSTANT = 0, FSW_GT_PROFILE_LINEAR = 1 } fsw_gt_profile_t;
typedef enum { FSW_GT_TYPE_THRUST_TO_MASS = 0, FSW_GT_TYPE_THRUST_TO_WEIGHT = 1 } fsw_gt_type_t;

/* ---- NPC block (numerical predictor-corrector, report §5.2.2): keep at the end. ---- */
#define FSW_NPC_MACH_MAX  8u   /* aero table rows (PC_CAT, PC_CNT, PC_CLT, PC_CDT vs Mach) */
#define FSW_NPC_ATMOS_MAX 16u  /* atmosphere table rows (altitude, ln density, sound speed) */
#define FSW_NPC_ENG_MAX   10u  /* NGMXS engine segments (PC_GTVAC, PC_GISPV, PC_GAEXIT) */
#define FSW_NPC_ITER_MAX  8u   /* corrector iterations per guidance call (loop bound) */
#define FSW_NPC_STEPS_MAX 600u /* predictor RK4 steps per prediction (loop bound) */
#define FSW_NPC_HIST_MAX  64u  /* predicted range-vs-energy samples kept for the outer loop */

typedef struct {
    /* Planet (PC_GRE, PC_GRP, PC_GMU, PC_GJ2-4, PC_GOMEGA, PC_GGO). */
    double gre_m, grp_m, gmu_m3s2, gj2, gj3, gj4, gomega_radps, ggo_mps2;
    /* Vehicle: nominal mass, PC_GSREF. */
    double mass_kg, gsref_m2;
    /* Target (GVRC(3) geocentric latitude, GVRC(4) longitude). */
    double target_lat_rad, target_lon_rad;
    /* Segments. */
    double seg1_accel_g;      /* segment 1 ends when |sensed accel| reaches this (1.25 g) */
    double seg3_velocity_mps; /* segment 3 below this speed (2000 m/s) */
    double bank_nominal_rad;  /* bank held below seg3_velocity during segment 2 */
    double bank_min_rad;      /* corrector bounds on the bank magnitude */
    double bank_max_rad;
    double gvrc1_bank_rate_radps; /* GVRC(1): max bank change rate between calls (0: none) */
    double dalt_m;                /* PC_DALT: engine-initiation (predictor end) altitude */
    double daltd_mps;             /* PC_DALTD: desired altitude rate there (reported only) */
    double dveltd_mps;            /* PC_DVELTD: predictor also stops below this speed */
    double eng_start_m;           /* PC_ENG_START: range to go at engine start */
    double eng_mult;              /* PC_ENG_MULT: throttle in terminal descent */
    double galpha_rad;            /* PC_GALPHA: alpha authority in terminal descent */
    double rng_res_m;             /* PC_RNG_RES: range tolerance (corrector deadband) */
    double azi_res_gain;          /* PC_AZI_RES_GAIN: heading alignment bank/azimuth error */
    double bcontrol;              /* PC_BCONTROL: sideslip multiplier of the bank command */
    double delzt_rad;     /* PC_DELZT: reversal when |pred. crossrange| > tan(DELZT)*range */
    double dusttau;       /* PC_DUSTTAU: dust opacity, scales the table (npc.h) */
    double gjdate_days;   /* PC_GJDATE: carried for telemetry (the table is mean) */
    double alpha_nom_rad; /* angle of attack the aero table was sampled at */
    /* Predictor / corrector / estimator. */
    double step_s;             /* RK4 step */
    double trust_rad;          /* corrector trust region per iteration */
    double tol_m;              /* corrector convergence tolerance on the range miss */
    double est_gain;           /* first-order filter gain of the estimators, (0, 1] */
    double est_min, est_max;   /* bounds of the density and L/D scale factors */
    double est_accel_min_mps2; /* estimators update above this sensed acceleration */
    double outer_gain;         /* outer loop between calls: fraction of the range error, 0 off */
    double outer_dcos_max;     /* outer loop: bound on the cos(bank) correction */
    /* Bank pseudo-controller inside NPC (BNKMODE_PC, PSEUDO_CTRL_PC, MAXRATE_PC, MAXACCEL_PC). */
    double maxrate_pc_radps, maxaccel_pc_radps2;
    int32_t bnkmode_pc;                           /* -2..2 as CTRL_IDIR_FLAG */
    int32_t pseudo_ctrl_pc;                       /* -1 perfect, 0/1/2 as CTRL_OSMODE */
    uint32_t iter_max;                            /* corrector iterations, 1..FSW_NPC_ITER_MAX */
    uint32_t flgvelr, profile_alt_vel, rcalc_set; /* PC_FLGVELR, PC_PROFILE_ALT_VEL, PC_RCALC_SET */
    int32_t bank_sign_init;                       /* +1 right, -1 left */
    /* Tables. */
    uint32_t n_mach;
    float mach[FSW_NPC_MACH_MAX], cat[FSW_NPC_MACH_MAX], cnt[FSW_NPC_MACH_MAX];
    float clt[FSW_NPC_MACH_MAX], cdt[FSW_NPC_MACH_MAX];
    uint32_t n_atmos;
    float atm_alt_m[FSW_NPC_ATMOS_MAX], atm_ln_rho[FSW_NPC_ATMOS_MAX];
    float atm_sound_mps[FSW_NPC_ATMOS_MAX];
    uint32_t n_eng;
    float gtvac_n[FSW_NPC_ENG_MAX], gispv_s[FSW_NPC_ENG_MAX], gaexit_m2[FSW_NPC_ENG_MAX];
} fsw_npc_config_t;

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

    /* Bank pseudo-controller (report Table 5.4.1.1). */
    int64_t ctrl_dt_ns; /* CTRL_DT: step of the controller's own states; divides the frame */
    double ctrl_maxaccel_radps2; /* CTRL_MAXACCEL */
    double ctrl_maxrate_radps;   /* CTRL_MAXRATE */
    uint32_t ctrl_osmode;        /* CTRL_OSMODE, fsw_ctrl_osmode_t */
    int32_t ctrl_idir; /* CTRL_IDIR_FLAG: -2 under, -1 left, 0 shortest, 1 right, 2 over */

    /* Theoretical entry guidance (report Table 5.2.3.1 and guidance notes §3). */
    double th_bank_init_rad;         /* TH_BANK_INIT: flown until the deceleration is captured */
    double th_decel_target_mps2;     /* D*: constant-deceleration target */
    double th_capture_decel_mps2;    /* drag at which the D* feedback starts */
    double th_omega_n_radps;         /* designed natural frequency of the drag loop */
    double th_zeta;                  /* designed damping ratio */
    double th_scale_height_m;        /* density scale height used by the gains and h_dot* */
    double th_lift_drag;             /* vehicle L/D known to guidance */
    double th_vel_liftup_mps;        /* full lift up below this speed */
    double th_vel_ha_mps;            /* TH_VEL_HA: heading alignment below this speed */
    double th_bank_gain_ha;          /* TH_BANK_GAIN_HA [rad bank / rad azimuth error] */
    double th_bank_limit_ha_rad;     /* TH_BANK_LIMIT_HA */
    double th_target_lat_rad;        /* landing target, geodetic latitude */
    double th_target_lon_rad;        /* landing target, longitude */
    double th_crrng_offset_m;        /* TH_GUID_CRRNG_OFFSET: divert, + to the right of the track */
    double th_delaz_deadband_rad;    /* bank reversal when |TH_GUID_DELAZ| exceeds this */
    double th_gm_m3s2;               /* planet GM for the gravity term of the drag law */
    uint32_t th_guid_pick_bnkdir;    /* TH_GUID_PICK_BNKDIR */
    int32_t th_bnkdir;               /* TH_BNKDIR: 1 right, -1 left */
    uint32_t th_ha_init;             /* TH_HA_INIT: heading alignment from the start */
    uint32_t th_lock_azim_pd;        /* TH_LOCK_AZIM_PD: wings level at powered descent */
    uint32_t th_set_delaz_past_targ; /* TH_SET_DELAZ_PAST_TARG */

    /* Terminal descent: gravity turn (report Table 5.2.3.3, guidance notes §4). */
    uint32_t terminal_mode;     /* fsw_terminal_mode_t */
    uint32_t gt_mode;           /* GT_MODE at start (0 predict; 1/2 start powered) */
    uint32_t gt_thrust_profile; /* GT_THRUST_PROFILE */
    uint32_t gt_thrust_type;    /* GT_THRUST_TYPE */
    double gt_g_mps2;           /* GT_G */
    double gt_htarg_m;          /* GT_HTARG */
    double gt_vtarg_mps;        /* GT_VTARG */
    double gt_isp_s;            /* GT_ISP */
    double gt_min_thrust_n;     /* GT_MIN_THRUST */
    double gt_max_thrust_n;     /* thrust at ETA = 1 (all engines) */
    double gt_profile_c0;       /* nominal profile: T/m [m/s^2] or T/W [-] at ignition */
    double gt_profile_c1;       /* linear profile slope [per s] */
    double gt_arm_velocity_mps; /* the predictor runs below this speed */
    uint32_t gt_staging_mask;   /* staging requests raised at ignition */

    /* ---- HYPAS aerocapture guidance (report Table 5.2.1.1, guidance notes §1) ---- */
    uint32_t hp_ac_phase;          /* HP_AC_PHASE at start: 0 entry, 1 capture, 2 exit */
    uint32_t hp_flag1;             /* HP_FLAG1 input: 1 limits the bank to [min, max] */
    uint32_t hp_iflag_rev;         /* HP_IFLAG_REV at start (1: a reversal is in progress) */
    int32_t hp_bnkdir;             /* initial bank side: 1 right, -1 left */
    double hp_phi_no_wedge_rad;    /* HP_PHI_NO_WEDGE: bank flown in the entry phase */
    double hp_hsguid_m;            /* HP_HSGUID: a-priori density scale height */
    double hp_lift_drag;           /* C_L/C_D known to guidance */
    double hp_beta_kgm2;           /* m/(C_D S) known to guidance (density estimator) */
    double hp_gm_m3s2;             /* planet GM */
    double hp_target_apo_radius_m; /* exit-orbit apoapsis radius to reach */
    double hp_target_inc_rad;      /* target orbit inclination */
    double hp_capture_decel_mps2;  /* entry -> capture when the drag exceeds this */
    double hp_cos_ref;             /* cos(bank) of equilibrium glide at the reference drag */
    double hp_gain_drag;           /* K_D: drag-error gain, dimensionless */
    double hp_gain_hdot;           /* K_hdot capture [Pa s/m] */
    double hp_gain_hdot_exit;      /* K_hdot exit [Pa s/m] */
    double hp_rho_gain;            /* density filter gain (0, 1] */
    double hp_hs_dh_min_m;         /* altitude change between scale-height updates */
    double hp_bank_min_rad;        /* bank limits when HP_FLAG1 */
    double hp_bank_max_rad;
    double hp_corridor_c0_rad;     /* HP_AIMAX = c0 + c1 V, HP_AIMIN = -HP_AIMAX */
    double hp_corridor_c1_radpmps; /* [rad/(m/s)] */

    /* NPC block (report §5.2.2): keep at the end of the table. */
    fsw_npc_config_t npc;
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
