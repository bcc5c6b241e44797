/* SPDX-License-Identifier: Apache-2.0
 *
 * A QEMU TCG plugin that counts the guest instructions of each guidance cycle (scripts/pil-cycles,
 * docs/embedded.md): every translated block adds its instruction count to a counter when it
 * executes; a block starting at begin= (fsw_part_guidance's address) marks the start of a cycle
 * and the next block starting at end= (fsw_part_control's: the rate group after guidance) its
 * end. The count of each cycle goes to out= (one number a line). The cycle boundaries are
 * block starts, so a count may include or miss the instructions of one block at either end.
 * The plugin API (QEMU's docs/devel/tcg-plugins.rst, plugin API version 1 as in Debian 12's
 * QEMU 7.2) is declared here for the few calls it makes. Host code, loaded by
 * qemu-system-arm and qemu-aarch64 with -plugin.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
typedef struct qemu_info_t qemu_info_t; /* not read */
enum { QEMU_PLUGIN_CB_NO_REGS = 0 };
enum { QEMU_PLUGIN_INLINE_ADD_U64 = 0 };
typedef void (*trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*exec_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*exit_cb_t)(qemu_plugin_id_t id, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *tb, exec_cb_t cb, int flags,
                                          void *userdata);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, int op, void *ptr,
                                              uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, exit_cb_t cb, void *userdata);

#define EXPORT __attribute__((visibility("default")))
EXPORT extern int qemu_plugin_version;
EXPORT int qemu_plugin_version = 1;
EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv);

typedef struct {
    uint64_t begin, end; /* block addresses (Thumb bit cleared) */
    uint64_t executed;   /* instructions so far (the inline counter) */
    uint64_t at_begin;
    bool in_cycle;
    FILE *out;
    uint64_t cycles;
} counter_t;

static counter_t COUNTER; /* one guest CPU: the plugin's whole state */

static void on_begin(unsigned int vcpu, void *data)
{
    (void)vcpu;
    counter_t *c = data;
    c->at_begin = c->executed;
    c->in_cycle = true;
}

static void on_end(unsigned int vcpu, void *data)
{
    (void)vcpu;
    counter_t *c = data;
    if (c->in_cycle) {
        fprintf(c->out, "%" PRIu64 "\n", c->executed - c->at_begin);
        c->cycles++;
        c->in_cycle = false;
    }
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    counter_t *c = &COUNTER;
    uint64_t pc = qemu_plugin_tb_vaddr(tb);
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &c->executed,
                                             qemu_plugin_tb_n_insns(tb));
    if (pc == c->begin) {
        qemu_plugin_register_vcpu_tb_exec_cb(tb, on_begin, QEMU_PLUGIN_CB_NO_REGS, c);
    } else if (pc == c->end) {
        qemu_plugin_register_vcpu_tb_exec_cb(tb, on_end, QEMU_PLUGIN_CB_NO_REGS, c);
    }
}

static void on_exit(qemu_plugin_id_t id, void *data)
{
    (void)id;
    counter_t *c = data;
    fclose(c->out);
}

int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    (void)info;
    counter_t *c = &COUNTER;
    const char *out = NULL;
    for (int i = 0; i < argc; i++) {
        if (strncmp(argv[i], "begin=", 6) == 0) {
            c->begin = strtoull(argv[i] + 6, NULL, 0) & ~1ull;
        } else if (strncmp(argv[i], "end=", 4) == 0) {
            c->end = strtoull(argv[i] + 4, NULL, 0) & ~1ull;
        } else if (strncmp(argv[i], "out=", 4) == 0) {
            out = argv[i] + 4;
        }
    }
    if (c->begin == 0u || c->end == 0u || out == NULL || (c->out = fopen(out, "w")) == NULL) {
        fprintf(stderr, "insn_count: needs begin=ADDR,end=ADDR,out=FILE\n");
        return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, on_exit, c);
    return 0;
}
