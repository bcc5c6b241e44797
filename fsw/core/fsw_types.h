/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW partition's inputs and outputs for one base frame (DESIGN §4): the Sensors the plant
 * delivers, the Commands the partition answers with, and the telemetry it records. Plain
 * fixed-size structs in SI units; the bus carries them, the partition never sees the bus.
 * Telemetry fields are named after the report's outputs (CTRL_*, §5.4.1 Table 5.4.1.2).
 */
#ifndef EDL_FSW_TYPES_H
#define EDL_FSW_TYPES_H

#include <stdint.h>

/* Sensors status flags. */
#define FSW_SENSORS_NAV_PERFECT 0x1u /* navigated state is the truth (report NPC(41)=1) */

typedef struct {
    int64_t t_ns;                    /* simulated time of the sample */
    double pos_pci_m[3];             /* planet-centred inertial position */
    double vel_pci_mps[3];           /* planet-centred inertial velocity */
    double pos_pcpf_m[3];            /* planet-centred planet-fixed position */
    double vel_pcpf_mps[3];          /* planet-relative velocity, PCPF components */
    double sensed_accel_pci_mps2[3]; /* non-gravitational acceleration, PCI components */
    double mass_kg;                  /* vehicle mass estimate */
    uint32_t status_flags;           /* FSW_SENSORS_* */
} fsw_sensors_t;

/* Guidance phases reported in Commands and telemetry (fsw/core/fsw_sequencer). Guidance
 * modes other than theoretical stay in ENTRY. */
typedef enum {
    FSW_PHASE_INIT = 0,
    FSW_PHASE_ENTRY = 1,           /* initial bank, before the deceleration is captured */
    FSW_PHASE_DECEL_HOLD = 2,      /* constant-deceleration feedback */
    FSW_PHASE_LIFT_UP = 3,         /* full lift up */
    FSW_PHASE_HEADING_ALIGN = 4,   /* bank from the azimuth error, limited */
    FSW_PHASE_POWERED_DESCENT = 5, /* gravity turn, execute mode */
    FSW_PHASE_TERMINAL_HOLD = 6,   /* gravity turn, constant-velocity hold */
    FSW_PHASE_TOUCHDOWN = 7        /* on the ground: engines off */
} fsw_phase_t;
#define FSW_PHASE_COUNT 8

/* Health word bits. */
#define FSW_HEALTH_BAD_INPUT 0x1u /* a Sensors field was NaN or out of range: commands held */

typedef struct {
    double bank_rad;           /* bank angle command (positive: lift to the right of velocity) */
    double bank_rate_radps;    /* bank rate */
    double alpha_rad;          /* angle of attack command */
    double sideslip_rad;       /* sideslip command */
    uint32_t use_trim;         /* 1: plant uses trim alpha instead of alpha_rad */
    double throttle;           /* 0..1 */
    uint32_t engine_on;        /* 0/1 */
    uint32_t staging_request;  /* bit mask of staging events requested */
    double thrust_dir_pcpf[3]; /* unit thrust direction, planet-fixed axes (engine_on) */
    uint32_t phase;            /* fsw_phase_t */
    uint32_t health;           /* FSW_HEALTH_* */
} fsw_commands_t;

typedef struct {
    uint32_t frame;               /* base frames run since start */
    uint32_t phase;               /* fsw_phase_t */
    double guidance_bank_cmd_rad; /* what guidance asked for */
    double ctrl_bnkcmd_rad;       /* CTRL_BNKCMD: command into the bank controller */
    double ctrl_bnkang_rad;       /* CTRL_BNKANG: bank angle out of the controller */
    double ctrl_bnkdot_radps;     /* CTRL_BNKDOT: bank rate out of the controller */
    double nav_altitude_m;        /* geodetic altitude from the navigated state */
    double nav_velocity_mps;      /* planet-relative speed */
    double nav_sensed_accel_g;    /* |sensed acceleration| / g0 */
    uint32_t health;              /* FSW_HEALTH_* */
    /* Theoretical guidance (report Table 5.2.3.2). */
    double th_total_range_m;      /* TH_TOTAL_RANGE (every frame) */
    double th_crossrange_m;       /* TH_CROSSRANGE */
    double th_downrang_m;         /* TH_DOWNRANG */
    double th_targ_az_rad;        /* TH_TARG_AZ */
    double th_delaz_rad;          /* TH_DELAZ */
    double th_guid_total_range_m; /* TH_GUID_TOTAL_RANGE (guidance cycles only) */
    double th_guid_crossrange_m;  /* TH_GUID_CROSSRANGE */
    double th_guid_downrang_m;    /* TH_GUID_DOWNRANG */
    double th_guid_targ_az_rad;   /* TH_GUID_TARG_AZ */
    double th_guid_delaz_rad;     /* TH_GUID_DELAZ */
    double th_bnkcmd_rad;         /* TH_BNKCMD */
    double th_lat_guid_init_rad;  /* TH_LAT_GUID_INIT */
    double th_lon_guid_init_rad;  /* TH_LON_GUID_INIT */
    double th_drag_mps2;          /* drag used by the constant-deceleration law */
    double th_drag_ref_mps2;      /* its target D* */
    uint32_t th_reversals;        /* bank reversals commanded */
    /* Gravity turn (report Table 5.2.3.4). */
    uint32_t gt_mode;         /* GT_MODE */
    double eta;               /* ETA: throttle */
    double gt_accel_cmd_mps2; /* GT_ACCEL_CMD */
    double gt_thrust_cmd_n;   /* GT_THRUST_CMD */
    double gt_alt_loss_m;     /* GT_ALT_LOSS: predicted for the nominal profile */
    double gt_time_to_go_s;   /* predicted burn time for the nominal profile */
    double gt_prop_pred_kg;   /* predicted propellant for it (GT_ISP) */
    double gt_altitude_m;     /* GT_ALTITUDE */
    double gt_velr_mps;       /* GT_VELR */
    double gt_mass_kg;        /* GT_MASS */
    double gt_asmx_mps2[3];   /* GT_ASMX1..3: sensed acceleration used (PCI) */
    /* ---- HYPAS aerocapture guidance (report Table 5.2.1.2) ---- */
    uint32_t hp_ac_phase;       /* HP_AC_PHASE: 0 entry, 1 capture, 2 exit */
    uint32_t hp_flag1;          /* HP_FLAG1: bank limit acted */
    uint32_t hp_iflag_rev;      /* HP_IFLAG_REV: reversal in progress */
    uint32_t hp_ibnknum;        /* HP_IBNKNUM: reversal in progress (0: none) */
    uint32_t hp_bnk_sum;        /* HP_BNK_SUM: reversals so far */
    double hp_bnkcmd_rad;       /* HP_BNKCMD */
    double hp_cos_phi_cmd;      /* HP_COS_PHI_CMD */
    double hp_bnk_rate_radps;   /* HP_BNK_RATE */
    double hp_phi_no_wedge_rad; /* HP_PHI_NO_WEDGE */
    double hp_drag_ref_n;       /* HP_DRAG_REF */
    double hp_rdot_ref_mps;     /* HP_RDOT_REF */
    double hp_wedge_rad;        /* HP_WEDGE: inclination error */
    double hp_cp1;              /* HP_CP1: equilibrium-glide cos(bank) term */
    double hp_cp2;              /* HP_CP2: drag-error term */
    double hp_cp3;              /* HP_CP3: radial-rate-error term */
    double hp_aimin_rad;        /* HP_AIMIN */
    double hp_aimax_rad;        /* HP_AIMAX */
    double hp_rho_est_kgm3;     /* HP_RHO_EST */
    double hp_hs_est_m;         /* HP_HS_EST */
    double hp_href_est_m;       /* HP_HREF_EST */
    /* NPC guidance (report Table 5.2.2.3). */
    uint32_t pc_segment;     /* NPC segment 1..4 */
    double pc_bnkcmd_rad;    /* NPC bank command */
    double pc_alpha_cmd_rad; /* NPC angle-of-attack command */
    double pc_alt_lan_m;     /* PC_ALT_LAN */
    double pc_ca;            /* PC_CA */
    double pc_cn;            /* PC_CN */
    double pc_cl;            /* PC_CL (L/D-corrected) */
    double pc_cd;            /* PC_CD */
    double pc_drange_m;      /* PC_DRANGE: downrange to go */
    double pc_crange_m;      /* PC_CRANGE: crossrange, + right */
    double pc_trange_m;      /* PC_TRANGE: range to target */
    double pc_razimuth_rad;  /* PC_RAZIMUTH: azimuth to target */
    double pc_pred_miss_m;   /* predicted range miss at the end condition */
    double pc_pred_crange_m; /* predicted crossrange at the end condition */
    double pc_k_rho;         /* density estimator scale factor */
    double pc_k_ld;          /* L/D estimator scale factor */
    uint32_t pc_iterations;  /* predictions run in the last cycle */
    uint32_t pc_reversals;   /* bank reversals commanded */
    uint32_t pc_engine_on;   /* terminal descent: engines started */
    double pc_throttle;      /* PC_ENG_MULT once started */
    /* Rate-group executive (fsw/app/fsw_exec, rt/rt_exec; anchors F Prime ActiveRateGroup
     * RgCycleSlips / RgMaxTime and cFS SCH skipped / multiple-slot counts). Filled by the app
     * layer; on the sim clock of a lockstep run the times are 0. */
    uint32_t rg_frames_run;       /* base frames run before this one */
    uint32_t rg_cycle_slips;      /* wake-ups that found whole periods gone */
    uint32_t rg_frames_skipped;   /* frames never run (slip policy) */
    uint32_t rg_frames_caught_up; /* missed frames run late (bounded catch-up) */
    uint32_t rg_over_budget;      /* group runs longer than their budget, all groups */
    uint32_t rg_max_frame_us;     /* longest frame execution so far */
} fsw_telemetry_t;

#endif
