/* SPDX-License-Identifier: Apache-2.0
 * test_inproc.c - cmocka tests of the in-process bus transport (bus/bus_inproc.c) through
 * the public API (bus/bus.h): FIFO order, the bounded queue (depth 64, BUS_E_FULL and no
 * silent drop), receive timeouts, peer close, whole-message copies and a two-thread
 * ping-pong. Expected behaviour: bus.h and docs/design.md §3-§4.
 */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <time.h>

#include <cmocka.h>

#include "bus.h"

#define QUEUE_DEPTH   64u        /* INPROC_QUEUE_DEPTH in bus_inproc.c */
#define SHORT_WAIT_NS 20000000LL /* 20 ms */
#define LONG_WAIT_NS  2000000000LL
#define PING_PONGS    1000u

typedef struct {
    bus_t *plant;
    bus_t *fsw;
} pair_t;

static int pair_setup(void **state)
{
    static pair_t pair;
    if (bus_inproc_open_pair(&pair.plant, &pair.fsw) != BUS_OK) {
        return -1;
    }
    *state = &pair;
    return 0;
}

static int pair_teardown(void **state)
{
    pair_t *p = *state;
    bus_close(p->plant);
    bus_close(p->fsw);
    return 0;
}

static bus_msg_t numbered(uint32_t seq)
{
    bus_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = BUS_MSG_SENSORS;
    m.header.run_id = 0xC0FFEEu;
    m.header.seq = seq;
    m.header.t_ns = (int64_t)seq * 1000;
    m.body.sensors.mass_kg = 1000.0 + seq;
    return m;
}

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void test_fifo_order_and_copy(void **state)
{
    pair_t *p = *state;
    for (uint32_t i = 0u; i < 10u; i++) {
        bus_msg_t m = numbered(i);
        assert_int_equal(bus_send(p->plant, &m), BUS_OK);
    }
    for (uint32_t i = 0u; i < 10u; i++) {
        bus_msg_t out, want = numbered(i);
        assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_OK);
        assert_memory_equal(&out, &want, sizeof out); /* copied whole, bit for bit */
    }
    bus_stats_t s = bus_stats(p->plant), f = bus_stats(p->fsw);
    assert_int_equal(s.sent, 10u);
    assert_int_equal(f.received, 10u);
    assert_int_equal(s.received + f.sent, 0u);
    assert_string_equal(bus_transport_name(p->plant), "inproc");
}

static void test_directions_are_separate(void **state)
{
    pair_t *p = *state;
    bus_msg_t a = numbered(1u), b = numbered(2u), out;
    assert_int_equal(bus_send(p->plant, &a), BUS_OK);
    assert_int_equal(bus_send(p->fsw, &b), BUS_OK);
    /* Nothing a side sends comes back to itself. */
    assert_int_equal(bus_recv(p->plant, &out, 0), BUS_OK);
    assert_int_equal(out.header.seq, 2u);
    assert_int_equal(bus_recv(p->plant, &out, 0), BUS_E_TIMEOUT);
    assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_OK);
    assert_int_equal(out.header.seq, 1u);
}

static void test_full_queue_no_silent_drop(void **state)
{
    pair_t *p = *state;
    for (uint32_t i = 0u; i < QUEUE_DEPTH; i++) {
        bus_msg_t m = numbered(i);
        assert_int_equal(bus_send(p->plant, &m), BUS_OK);
    }
    bus_msg_t extra = numbered(999u), out;
    assert_int_equal(bus_send(p->plant, &extra), BUS_E_FULL);
    assert_int_equal(bus_send(p->plant, &extra), BUS_E_FULL);
    assert_int_equal(bus_stats(p->plant).sent, QUEUE_DEPTH); /* refused sends not counted */
    for (uint32_t i = 0u; i < QUEUE_DEPTH; i++) {
        assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_OK);
        assert_int_equal(out.header.seq, i);
    }
    assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_E_TIMEOUT); /* 999 never went in */
    /* Space freed: the ring wraps and keeps its order. */
    for (uint32_t i = 0u; i < 3u * QUEUE_DEPTH / 2u; i++) {
        bus_msg_t m = numbered(100u + i);
        assert_int_equal(bus_send(p->plant, &m), BUS_OK);
        assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_OK);
        assert_int_equal(out.header.seq, 100u + i);
    }
}

static void test_recv_timeouts(void **state)
{
    pair_t *p = *state;
    bus_msg_t out;
    int64_t t0 = now_ns();
    assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_E_TIMEOUT);
    /* A poll does not wait; 10 ms of allowance covers any scheduling hiccup. */
    assert_true(now_ns() - t0 < 10000000LL);
    t0 = now_ns();
    assert_int_equal(bus_recv(p->fsw, &out, SHORT_WAIT_NS), BUS_E_TIMEOUT);
    int64_t waited = now_ns() - t0;
    /* CLOCK_MONOTONIC deadline: never early; upper bound 1 s is "no hang", not precision. */
    assert_true(waited >= SHORT_WAIT_NS);
    assert_true(waited < 1000000000LL);
    assert_int_equal(bus_recv(p->fsw, &out, -1), BUS_E_ARG);
    assert_int_equal(bus_recv(p->fsw, NULL, 0), BUS_E_ARG);
    assert_int_equal(bus_send(NULL, &out), BUS_E_ARG);
}

static void test_closed_peer_after_drain(void **state)
{
    pair_t *p = *state;
    for (uint32_t i = 0u; i < 3u; i++) {
        bus_msg_t m = numbered(i);
        assert_int_equal(bus_send(p->plant, &m), BUS_OK);
    }
    bus_close(p->plant);
    p->plant = NULL;
    bus_msg_t out;
    for (uint32_t i = 0u; i < 3u; i++) {
        assert_int_equal(bus_recv(p->fsw, &out, SHORT_WAIT_NS), BUS_OK);
        assert_int_equal(out.header.seq, i);
    }
    int64_t t0 = now_ns();
    assert_int_equal(bus_recv(p->fsw, &out, LONG_WAIT_NS), BUS_E_CLOSED);
    assert_true(now_ns() - t0 < LONG_WAIT_NS / 2); /* reported at once, not after the wait */
    assert_int_equal(bus_recv(p->fsw, &out, 0), BUS_E_CLOSED); /* a poll sees it too */
    bus_msg_t m = numbered(7u);
    assert_int_equal(bus_send(p->fsw, &m), BUS_E_CLOSED);
}

typedef struct {
    bus_t *bus;
    bus_status_t status;
    uint32_t errors;
} peer_arg_t;

/* Waits for Sensors(i), answers Commands(i) with bank = i, PING_PONGS times. */
static void *echo_thread(void *arg)
{
    peer_arg_t *a = arg;
    a->status = BUS_OK;
    for (uint32_t i = 0u; i < PING_PONGS && a->status == BUS_OK; i++) {
        bus_msg_t in;
        a->status = bus_recv(a->bus, &in, LONG_WAIT_NS);
        if (a->status != BUS_OK) {
            break;
        }
        if (in.type != BUS_MSG_SENSORS || in.header.seq != i || in.body.sensors.mass_kg != i) {
            a->errors++;
        }
        bus_msg_t out;
        memset(&out, 0, sizeof out);
        out.type = BUS_MSG_COMMANDS;
        out.header = in.header;
        out.body.commands.cmd.bank_rad = (double)i;
        a->status = bus_send(a->bus, &out);
    }
    return NULL;
}

static void test_two_thread_ping_pong(void **state)
{
    pair_t *p = *state;
    peer_arg_t arg = {p->fsw, BUS_OK, 0u};
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, echo_thread, &arg), 0);
    uint32_t bad = 0u;
    for (uint32_t i = 0u; i < PING_PONGS; i++) {
        bus_msg_t m;
        memset(&m, 0, sizeof m);
        m.type = BUS_MSG_SENSORS;
        m.header.seq = i;
        m.body.sensors.mass_kg = (double)i;
        assert_int_equal(bus_send(p->plant, &m), BUS_OK);
        bus_msg_t r;
        assert_int_equal(bus_recv(p->plant, &r, LONG_WAIT_NS), BUS_OK);
        if (r.type != BUS_MSG_COMMANDS || r.header.seq != i ||
            r.body.commands.cmd.bank_rad != (double)i) {
            bad++;
        }
    }
    assert_int_equal(pthread_join(th, NULL), 0);
    assert_int_equal(arg.status, BUS_OK);
    assert_int_equal(arg.errors, 0u);
    assert_int_equal(bad, 0u);
    assert_int_equal(bus_stats(p->plant).sent, PING_PONGS);
    assert_int_equal(bus_stats(p->plant).received, PING_PONGS);
}

static void *close_later(void *arg)
{
    bus_t *bus = arg;
    struct timespec d = {0, (long)SHORT_WAIT_NS};
    nanosleep(&d, NULL);
    bus_close(bus);
    return NULL;
}

/* A reader blocked in bus_recv is woken by the peer's close, not left to its timeout. */
static void test_close_wakes_waiting_reader(void **state)
{
    pair_t *p = *state;
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, close_later, p->plant), 0);
    bus_msg_t out;
    int64_t t0 = now_ns();
    bus_status_t st = bus_recv(p->fsw, &out, LONG_WAIT_NS);
    int64_t waited = now_ns() - t0;
    assert_int_equal(pthread_join(th, NULL), 0);
    p->plant = NULL;
    assert_int_equal(st, BUS_E_CLOSED);
    assert_true(waited < LONG_WAIT_NS / 2);
}

static void test_pump_requires_inproc(void **state)
{
    pair_t *p = *state;
    assert_int_equal(bus_inproc_set_pump(NULL, NULL, NULL), BUS_E_ARG);
    assert_int_equal(bus_inproc_set_pump(p->plant, NULL, NULL), BUS_OK);
    assert_int_equal(bus_inproc_open_pair(NULL, &p->fsw), BUS_E_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_fifo_order_and_copy, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_directions_are_separate, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_full_queue_no_silent_drop, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_recv_timeouts, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_closed_peer_after_drain, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_close_wakes_waiting_reader, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_two_thread_ping_pong, pair_setup, pair_teardown),
        cmocka_unit_test_setup_teardown(test_pump_requires_inproc, pair_setup, pair_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
