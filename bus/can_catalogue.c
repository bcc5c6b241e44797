/* SPDX-License-Identifier: Apache-2.0
 *
 * CAN frame catalogue and payload codec (see can_catalogue.h). Identifiers, by priority:
 *   0x080 Stop          plant -> FSW      0x280 TableLoad      plant -> FSW
 *   0x100 Commands      FSW -> plant      0x300 Hello          plant -> FSW
 *   0x180 Sensors       plant -> FSW      0x380 Hello          FSW -> plant
 *   0x200 TableAck      FSW -> plant      0x400 FswTelemetry   FSW -> plant
 * Field lists mirror idl/edl.idl (checked by tests/integration/check_idl.py).
 */
#include "can_catalogue.h"

#include <string.h>

#include "byte_codec.h"

#define F(type_, member, ft, n)                                                                    \
    {                                                                                              \
#member, offsetof(type_, member), ft, n                                                    \
    }

static const can_field_t STOP[] = {F(bus_stop_t, reason, CAN_F_U32, 1)};

static const can_field_t COMMANDS[] = {
    F(bus_commands_t, cmd.bank_rad, CAN_F_F64, 1),
    F(bus_commands_t, cmd.bank_rate_radps, CAN_F_F64, 1),
    F(bus_commands_t, cmd.alpha_rad, CAN_F_F64, 1),
    F(bus_commands_t, cmd.sideslip_rad, CAN_F_F64, 1),
    F(bus_commands_t, cmd.use_trim, CAN_F_U32, 1),
    F(bus_commands_t, cmd.throttle, CAN_F_F64, 1),
    F(bus_commands_t, cmd.engine_on, CAN_F_U32, 1),
    F(bus_commands_t, cmd.staging_request, CAN_F_U32, 1),
    F(bus_commands_t, cmd.thrust_dir_pcpf, CAN_F_F64, 3),
    F(bus_commands_t, cmd.phase, CAN_F_U32, 1),
    F(bus_commands_t, cmd.health, CAN_F_U32, 1),
    F(bus_commands_t, telemetry_follows, CAN_F_U32, 1),
};

static const can_field_t SENSORS[] = {
    F(fsw_sensors_t, t_ns, CAN_F_I64, 1),
    F(fsw_sensors_t, pos_pci_m, CAN_F_F64, 3),
    F(fsw_sensors_t, vel_pci_mps, CAN_F_F64, 3),
    F(fsw_sensors_t, pos_pcpf_m, CAN_F_F64, 3),
    F(fsw_sensors_t, vel_pcpf_mps, CAN_F_F64, 3),
    F(fsw_sensors_t, sensed_accel_pci_mps2, CAN_F_F64, 3),
    F(fsw_sensors_t, mass_kg, CAN_F_F64, 1),
    F(fsw_sensors_t, status_flags, CAN_F_U32, 1),
};

static const can_field_t TABLE_ACK[] = {
    F(bus_table_ack_t, table_crc, CAN_F_U32, 1),
    F(bus_table_ack_t, status, CAN_F_U32, 1),
};

static const can_field_t TABLE_LOAD[] = {
    F(bus_table_load_t, table_len, CAN_F_U32, 1),
    F(bus_table_load_t, table_crc, CAN_F_U32, 1),
    F(bus_table_load_t, segment_index, CAN_F_U32, 1),
    F(bus_table_load_t, segment_count, CAN_F_U32, 1),
    F(bus_table_load_t, segment_len, CAN_F_U32, 1),
    F(bus_table_load_t, bytes, CAN_F_U8, BUS_TABLE_SEGMENT_BYTES),
};

static const can_field_t HELLO[] = {
    F(bus_hello_t, role, CAN_F_U32, 1),
    F(bus_hello_t, protocol_version, CAN_F_U32, 1),
    F(bus_hello_t, table_len, CAN_F_U32, 1),
    F(bus_hello_t, table_crc, CAN_F_U32, 1),
};

static const can_field_t TELEMETRY[] = {
    F(fsw_telemetry_t, frame, CAN_F_U32, 1),
    F(fsw_telemetry_t, phase, CAN_F_U32, 1),
    F(fsw_telemetry_t, guidance_bank_cmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, ctrl_bnkcmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, ctrl_bnkang_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, ctrl_bnkdot_radps, CAN_F_F64, 1),
    F(fsw_telemetry_t, nav_altitude_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, nav_velocity_mps, CAN_F_F64, 1),
    F(fsw_telemetry_t, nav_sensed_accel_g, CAN_F_F64, 1),
    F(fsw_telemetry_t, health, CAN_F_U32, 1),
    F(fsw_telemetry_t, th_total_range_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_crossrange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_downrang_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_targ_az_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_delaz_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_guid_total_range_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_guid_crossrange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_guid_downrang_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_guid_targ_az_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_guid_delaz_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_bnkcmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_lat_guid_init_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_lon_guid_init_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_drag_mps2, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_drag_ref_mps2, CAN_F_F64, 1),
    F(fsw_telemetry_t, th_reversals, CAN_F_U32, 1),
    F(fsw_telemetry_t, gt_mode, CAN_F_U32, 1),
    F(fsw_telemetry_t, eta, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_accel_cmd_mps2, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_thrust_cmd_n, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_alt_loss_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_time_to_go_s, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_prop_pred_kg, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_altitude_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_velr_mps, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_mass_kg, CAN_F_F64, 1),
    F(fsw_telemetry_t, gt_asmx_mps2, CAN_F_F64, 3),
    F(fsw_telemetry_t, hp_ac_phase, CAN_F_U32, 1),
    F(fsw_telemetry_t, hp_flag1, CAN_F_U32, 1),
    F(fsw_telemetry_t, hp_iflag_rev, CAN_F_U32, 1),
    F(fsw_telemetry_t, hp_ibnknum, CAN_F_U32, 1),
    F(fsw_telemetry_t, hp_bnk_sum, CAN_F_U32, 1),
    F(fsw_telemetry_t, hp_bnkcmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_cos_phi_cmd, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_bnk_rate_radps, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_phi_no_wedge_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_drag_ref_n, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_rdot_ref_mps, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_wedge_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_cp1, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_cp2, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_cp3, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_aimin_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_aimax_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_rho_est_kgm3, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_hs_est_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, hp_href_est_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_segment, CAN_F_U32, 1),
    F(fsw_telemetry_t, pc_bnkcmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_alpha_cmd_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_alt_lan_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_ca, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_cn, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_cl, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_cd, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_drange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_crange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_trange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_razimuth_rad, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_pred_miss_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_pred_crange_m, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_k_rho, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_k_ld, CAN_F_F64, 1),
    F(fsw_telemetry_t, pc_iterations, CAN_F_U32, 1),
    F(fsw_telemetry_t, pc_reversals, CAN_F_U32, 1),
    F(fsw_telemetry_t, pc_engine_on, CAN_F_U32, 1),
    F(fsw_telemetry_t, pc_throttle, CAN_F_F64, 1),
    F(fsw_telemetry_t, rg_frames_run, CAN_F_U32, 1),
    F(fsw_telemetry_t, rg_cycle_slips, CAN_F_U32, 1),
    F(fsw_telemetry_t, rg_frames_skipped, CAN_F_U32, 1),
    F(fsw_telemetry_t, rg_frames_caught_up, CAN_F_U32, 1),
    F(fsw_telemetry_t, rg_over_budget, CAN_F_U32, 1),
    F(fsw_telemetry_t, rg_max_frame_us, CAN_F_U32, 1),
};

#define N(a) (sizeof(a) / sizeof((a)[0]))

static const can_message_t CATALOGUE[] = {
    {BUS_MSG_STOP, BUS_ROLE_PLANT, "Stop", 0x080u, STOP, N(STOP)},
    {BUS_MSG_COMMANDS, BUS_ROLE_FSW, "Commands", 0x100u, COMMANDS, N(COMMANDS)},
    {BUS_MSG_SENSORS, BUS_ROLE_PLANT, "Sensors", 0x180u, SENSORS, N(SENSORS)},
    {BUS_MSG_TABLE_ACK, BUS_ROLE_FSW, "TableAck", 0x200u, TABLE_ACK, N(TABLE_ACK)},
    {BUS_MSG_TABLE_LOAD, BUS_ROLE_PLANT, "TableLoad", 0x280u, TABLE_LOAD, N(TABLE_LOAD)},
    {BUS_MSG_HELLO, BUS_ROLE_PLANT, "Hello", 0x300u, HELLO, N(HELLO)},
    {BUS_MSG_HELLO, BUS_ROLE_FSW, "Hello", 0x380u, HELLO, N(HELLO)},
    {BUS_MSG_TELEMETRY, BUS_ROLE_FSW, "FswTelemetry", 0x400u, TELEMETRY, N(TELEMETRY)},
};

static size_t field_bytes(const can_field_t *f)
{
    size_t each = f->type == CAN_F_U8 ? 1u : f->type == CAN_F_U32 ? 4u : 8u;
    return each * f->count;
}

size_t can_payload_bytes(const can_message_t *m)
{
    size_t bytes = sizeof(uint32_t) * 2u + sizeof(int64_t); /* header */
    for (size_t k = 0u; k < m->n_fields; k++) {
        bytes += field_bytes(&m->fields[k]);
    }
    return bytes;
}

const can_message_t *can_catalogue(size_t *n)
{
    *n = N(CATALOGUE);
    return CATALOGUE;
}

const can_message_t *can_catalogue_find(bus_msg_type_t type, bus_role_t sender)
{
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    for (size_t i = 0u; i < n; i++) {
        if (c[i].type == type && c[i].sender == sender) {
            return &c[i];
        }
    }
    return NULL;
}

const can_message_t *can_catalogue_by_id(uint32_t can_id)
{
    size_t n;
    const can_message_t *c = can_catalogue(&n);
    for (size_t i = 0u; i < n; i++) {
        if (can_id >= c[i].base_id && can_id < c[i].base_id + CAN_ID_STRIDE) {
            return &c[i];
        }
    }
    return NULL;
}

size_t can_payload_encode(const can_message_t *m, const bus_msg_t *msg, uint8_t *buf)
{
    byte_writer_t w = byte_writer(buf, can_payload_bytes(m));
    byte_put_u32(&w, msg->header.run_id);
    byte_put_u32(&w, msg->header.seq);
    byte_put_i64(&w, msg->header.t_ns);
    const uint8_t *body = (const uint8_t *)&msg->body;
    for (size_t k = 0u; k < m->n_fields; k++) {
        const can_field_t *f = &m->fields[k];
        for (uint32_t j = 0u; j < f->count; j++) {
            const uint8_t *p = body + f->offset;
            if (f->type == CAN_F_U8) {
                buf[w.pos++] = p[j];
            } else if (f->type == CAN_F_U32) {
                uint32_t v;
                memcpy(&v, p + 4u * j, sizeof v);
                byte_put_u32(&w, v);
            } else {
                uint64_t v; /* int64 and double alike: the 8 bytes, bit-exact */
                memcpy(&v, p + 8u * j, sizeof v);
                byte_put_u64(&w, v);
            }
        }
    }
    return w.pos;
}

void can_payload_decode(const can_message_t *m, const uint8_t *buf, bus_msg_t *msg)
{
    memset(msg, 0, sizeof *msg);
    msg->type = m->type;
    byte_reader_t r = byte_reader(buf, can_payload_bytes(m));
    msg->header.run_id = byte_get_u32(&r);
    msg->header.seq = byte_get_u32(&r);
    msg->header.t_ns = byte_get_i64(&r);
    uint8_t *body = (uint8_t *)&msg->body;
    for (size_t k = 0u; k < m->n_fields; k++) {
        const can_field_t *f = &m->fields[k];
        for (uint32_t j = 0u; j < f->count; j++) {
            uint8_t *p = body + f->offset;
            if (f->type == CAN_F_U8) {
                p[j] = buf[r.pos++];
            } else if (f->type == CAN_F_U32) {
                uint32_t v = byte_get_u32(&r);
                memcpy(p + 4u * j, &v, sizeof v);
            } else {
                uint64_t v = byte_get_u64(&r);
                memcpy(p + 8u * j, &v, sizeof v);
            }
        }
    }
}
