/* SPDX-License-Identifier: Apache-2.0
 *
 * The end of the PIL image's run: Arm semihosting SYS_EXIT_EXTENDED (operation 0x20 with the
 * reason ADP_Stopped_ApplicationExit and an exit code; Arm "Semihosting for AArch32 and
 * AArch64", version 2), which QEMU turns into its own exit status when started with
 * -semihosting-config enable=on,target=native. It never returns.
 */
#ifndef EDL_M7_SEMIHOST_H
#define EDL_M7_SEMIHOST_H

__attribute__((noreturn)) void m7_semihost_exit(int code);

#endif
