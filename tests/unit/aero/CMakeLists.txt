# SPDX-License-Identifier: Apache-2.0
edl_unit_test(test_aero SOURCES test_aero.c LIBS edl_aero)
edl_unit_test(test_aero_db SOURCES test_aero_db.c LIBS edl_aero edl_trim edl_aero_panels)
