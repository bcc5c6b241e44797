/* SPDX-License-Identifier: Apache-2.0
 *
 * The FSW node's protocol hooks (see fsw_node.h).
 */
#include "fsw_node.h"

/* Decodes and checks the table, starts the partition and its rate groups on the sim clock. */
static fsw_table_status_t configure(void *ctx, const uint8_t *image, uint32_t len)
{
    fsw_node_t *n = ctx;
    fsw_table_status_t s = fsw_table_decode(image, len, &n->table);
    if (s.code == FSW_TABLE_OK) {
        s = fsw_table_check(&n->table);
    }
    if (s.code == FSW_TABLE_OK && fsw_init(&n->partition, &n->table) != FSW_OK) {
        s = fsw_table_status(FSW_TABLE_E_START);
    }
    rt_clock_t sim = rt_sim_clock(&n->sim_clock);
    if (s.code == FSW_TABLE_OK &&
        fsw_exec_init(&n->exec, &sim, &n->exec_io, &n->partition, RT_POLICY_SKIP, 0u, NULL) != 0) {
        s = fsw_table_status(FSW_TABLE_E_START);
    }
    return s;
}

/* Lockstep: the Sensors drive the sim clock and name the frame the executive runs. */
static bool run_frame(void *ctx, uint32_t seq, const fsw_sensors_t *sensors, fsw_commands_t *cmd,
                      fsw_telemetry_t *tlm)
{
    fsw_node_t *n = ctx;
    n->exec_io.sensors = *sensors;
    rt_sim_clock_set_frame(&n->sim_clock, seq, n->exec.period_ns);
    rt_exec_run_frame(&n->exec, seq);
    *cmd = n->exec_io.commands;
    if (n->exec_io.telemetry_due) {
        *tlm = n->exec_io.telemetry;
    }
    return n->exec_io.telemetry_due;
}

lockstep_fsw_hooks_t fsw_node_hooks(fsw_node_t *n)
{
    lockstep_fsw_hooks_t hooks = {configure, run_frame, n};
    return hooks;
}
