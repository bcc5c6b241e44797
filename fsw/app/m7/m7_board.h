/* SPDX-License-Identifier: Apache-2.0
 *
 * The memory map of QEMU's mps2-an500 board (Arm MPS2 with the AN500 Cortex-M7 FPGA image) that
 * the PIL image uses, from Arm's AN500 application note and the CMSDK technical reference manual
 * (DDI0479): the APB UARTs and timers, their registers, and the 25 MHz peripheral clock; plus
 * the Cortex-M7 system control registers (Armv7-M architecture reference manual, B3.2).
 */
#ifndef EDL_M7_BOARD_H
#define EDL_M7_BOARD_H

#include <stdint.h>

#define M7_PCLK_HZ 25000000u /* APB peripheral clock of the MPS2 board */

#define M7_UART0_BASE  0x40004000u /* the serial line to the plant */
#define M7_UART1_BASE  0x40005000u /* the console */
#define M7_TIMER0_BASE 0x40000000u

/* CMSDK APB UART registers (word offsets of 4 bytes) */
#define M7_UART_DATA         0x00u
#define M7_UART_STATE        0x04u
#define M7_UART_CTRL         0x08u
#define M7_UART_BAUDDIV      0x10u
#define M7_UART_STATE_TXFULL 0x1u
#define M7_UART_STATE_RXFULL 0x2u
#define M7_UART_STATE_RXOVR  0x8u
#define M7_UART_CTRL_TX_EN   0x1u
#define M7_UART_CTRL_RX_EN   0x2u

/* CMSDK APB timer registers */
#define M7_TIMER_CTRL    0x00u
#define M7_TIMER_VALUE   0x04u
#define M7_TIMER_RELOAD  0x08u
#define M7_TIMER_CTRL_EN 0x1u

/* System control block: coprocessor access (FPU: CP10, CP11 full access) */
#define M7_SCB_CPACR 0xE000ED88u

static inline volatile uint32_t *m7_reg(uint32_t base, uint32_t offset)
{
    return (volatile uint32_t *)(uintptr_t)(base + offset);
}

#endif
