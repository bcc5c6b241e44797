# SPDX-License-Identifier: Apache-2.0
# Bank pseudo-controller (fsw/control, report §5.4.1): minimum-time manoeuvre, limits,
# direction and overshoot modes, perfect mode.
edl_unit_test(test_bank_pseudo_controller SOURCES test_bank_pseudo_controller.c LIBS edl_fsw)
