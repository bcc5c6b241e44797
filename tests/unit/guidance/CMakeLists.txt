# SPDX-License-Identifier: Apache-2.0
# Guidance modules (fsw/guidance): gravity-turn closed forms and closed loop, theoretical
# entry guidance gains and laws, the FSW sequencer.
edl_unit_test(test_gravity_turn SOURCES test_gravity_turn.c LIBS edl_fsw)
edl_unit_test(test_theoretical SOURCES test_theoretical.c LIBS edl_fsw)
edl_unit_test(test_hypas SOURCES test_hypas.c LIBS edl_fsw)
