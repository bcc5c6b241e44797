# SPDX-License-Identifier: Apache-2.0
# rt/ tests: timing histogram, executive (injected sim clock) and RT knobs.
edl_unit_test(test_timing_hist SOURCES test_timing_hist.c LIBS edl_rt)
edl_unit_test(test_rt_exec SOURCES test_rt_exec.c LIBS edl_rt)
edl_unit_test(test_rt_knobs SOURCES test_rt_knobs.c LIBS edl_rt)
edl_unit_test(test_fsw_exec SOURCES test_fsw_exec.c LIBS edl_fsw_app)
