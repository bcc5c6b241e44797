/* SPDX-License-Identifier: Apache-2.0
 *
 * The Cortex-M7 PIL image's main loop (docs/embedded.md): the FSW node (fsw_node.h: the
 * partition behind the lockstep protocol of bus/lockstep_fsw.h) served over UART0 as a CAN node
 * behind an SLCAN adapter would be (bus/slcan.h): bytes in, SLCAN lines, classic CAN frames of
 * the catalogue reassembled into messages (bus/can_codec.h), the protocol's replies segmented
 * and written back the same way. SLCAN commands (O, C, Sn) are answered as an adapter does.
 * Malformed lines, bad transfers and UART overruns are counted and reported; the plant's
 * re-sends recover the frame. The run ends on Stop, or when the plant is silent for
 * FRAME_TIMEOUT_NS (STARTUP_TIMEOUT_NS before the table), with a report on the console and the
 * exit status through semihosting: 0 after a completed run, 1 otherwise.
 */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "can_codec.h"
#include "fsw_node.h"
#include "lockstep_fsw.h"
#include "m7_board.h"
#include "m7_console.h"
#include "m7_timer.h"
#include "m7_uart.h"
#include "slcan.h"

#define LINE_BAUD          115200u
#define STARTUP_TIMEOUT_NS 30000000000LL /* as edl-fsw's --startup-timeout */
#define FRAME_TIMEOUT_NS   10000000000LL /* as edl-fsw's --frame-timeout */

int m7_main(void);

typedef struct {
    m7_uart_t line;
    m7_timer_t timer;
    slcan_decoder_t slcan;
    can_reassembler_t can_rx;
    uint8_t can_counter[BUS_MSG_CHANNELS]; /* per catalogue entry: next transfer counter */
    lockstep_fsw_t core;
    fsw_node_t node;
    /* message buffers in static RAM, not on the stack (its budget is the partition's) */
    bus_msg_t in, out[LOCKSTEP_FSW_REPLIES_MAX];
    can_wire_frame_t frames[CAN_ID_STRIDE];
} m7_app_t;

static m7_app_t APP; /* the image's one instance: in .bss, its size is the RAM budget's */

static void send_message(m7_app_t *a, const bus_msg_t *msg)
{
    size_t n;
    const can_message_t *cat = can_catalogue(&n);
    const can_message_t *m = can_catalogue_for(msg, BUS_ROLE_FSW);
    if (m == NULL) {
        return;
    }
    size_t count = can_segment(m, msg, false, a->can_counter[m - cat]++, a->frames, CAN_ID_STRIDE);
    for (size_t i = 0u; i < count; i++) {
        char text[SLCAN_FRAME_TEXT_MAX];
        size_t len = slcan_encode(&a->frames[i], text);
        m7_uart_write(&a->line, (const uint8_t *)text, len);
    }
}

/* An adapter's answer to a command: ok to open, close and bit rate; BEL to anything else. */
static void answer_command(const m7_app_t *a, const char *cmd)
{
    bool ok = strcmp(cmd, "O") == 0 || strcmp(cmd, "C") == 0 ||
              (cmd[0] == 'S' && cmd[1] >= '0' && cmd[1] <= '8' && cmd[2] == '\0');
    uint8_t reply = ok ? (uint8_t)'\r' : (uint8_t)'\a';
    m7_uart_write(&a->line, &reply, 1u);
}

/* One received byte through SLCAN, CAN and the protocol; what the protocol said. */
static lockstep_fsw_event_t take_byte(m7_app_t *a, uint8_t byte)
{
    can_wire_frame_t f;
    slcan_event_t ev = slcan_decode_byte(&a->slcan, byte, &f);
    if (ev == SLCAN_COMMAND) {
        answer_command(a, slcan_command(&a->slcan));
    }
    if (ev != SLCAN_FRAME || can_reassemble(&a->can_rx, &f, &a->in) != 1) {
        return LOCKSTEP_FSW_CONTINUE;
    }
    uint32_t n = 0u;
    lockstep_fsw_event_t result = lockstep_fsw_handle(&a->core, &a->in, a->out, &n);
    for (uint32_t i = 0u; i < n; i++) {
        send_message(a, &a->out[i]);
    }
    return result;
}

static void report_counter(const char *name, uint64_t value)
{
    m7_console_text(name);
    m7_console_u64(value);
}

static void report(const m7_app_t *a, const char *why)
{
    const lockstep_fsw_t *c = &a->core;
    m7_console_text("edl-fsw-m7: ");
    m7_console_text(why);
    report_counter(" (", c->frames);
    report_counter(" frames; ", c->resent_commands);
    report_counter(" re-sent Sensors answered from the cache; ignored: ",
                   c->counters.foreign_ignored);
    report_counter(" foreign, ", c->counters.stale_ignored);
    report_counter(" stale, ", c->counters.unexpected);
    m7_console_line(" unexpected)");
    report_counter("edl-fsw-m7: serial: ", a->slcan.counters.frames);
    report_counter(" SLCAN frames; rejected ", a->slcan.counters.rejected_syntax);
    report_counter(" malformed, ", a->slcan.counters.rejected_long);
    report_counter(" overlong lines; ", a->line.overruns);
    m7_console_line(" UART overruns");
    const can_rx_counters_t *r = &a->can_rx.counters;
    report_counter("edl-fsw-m7: can: ", r->transfers);
    report_counter(" transfers received; rejected ", r->rejected_crc);
    report_counter(" CRC, ", r->rejected_sequence);
    report_counter(" sequence, ", r->rejected_length);
    report_counter(" length, ", r->unknown_id);
    m7_console_line(" unknown id");
}

static int end_of_run(const m7_app_t *a, lockstep_fsw_event_t ev)
{
    if (ev == LOCKSTEP_FSW_STOP_OK) {
        report(a, "Stop received");
        return 0;
    }
    if (ev == LOCKSTEP_FSW_VERSION || ev == LOCKSTEP_FSW_LAYOUT) {
        report(a, ev == LOCKSTEP_FSW_VERSION
                      ? "the plant speaks another bus protocol version: refusing to run"
                      : "the plant was built with other message layouts: refusing to run");
    } else if (a->core.table_status.code != FSW_TABLE_OK) {
        report(a, "the plant stopped the run: this FSW rejected its table");
    } else {
        report(a, "the plant aborted the run");
    }
    return 1;
}

int m7_main(void)
{
    m7_app_t *a = &APP;
    m7_console_init();
    m7_uart_init(&a->line, M7_UART0_BASE, LINE_BAUD);
    m7_timer_init(&a->timer);
    slcan_decoder_init(&a->slcan);
    can_reassembler_init(&a->can_rx, BUS_ROLE_PLANT, false);
    lockstep_fsw_hooks_t hooks = fsw_node_hooks(&a->node);
    lockstep_fsw_init(&a->core, 0u, &hooks);
    m7_console_line("edl-fsw-m7: up; serving the plant on UART0 (SLCAN, classic CAN frames)");
    int64_t last_ns = m7_timer_now_ns(&a->timer);
    for (;;) {
        uint8_t byte;
        int64_t now_ns = m7_timer_now_ns(&a->timer);
        if (m7_uart_read(&a->line, &byte)) {
            last_ns = now_ns;
            lockstep_fsw_event_t ev = take_byte(a, byte);
            if (ev != LOCKSTEP_FSW_CONTINUE) {
                return end_of_run(a, ev);
            }
        } else if (now_ns - last_ns >
                   (a->core.configured ? FRAME_TIMEOUT_NS : STARTUP_TIMEOUT_NS)) {
            report(a, "plant silent; FSW stops");
            return 1;
        }
    }
}
