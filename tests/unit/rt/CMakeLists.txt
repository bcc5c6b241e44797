# SPDX-License-Identifier: Apache-2.0
# rt/ tests: timing histogram percentiles, bucket bounds and merging.
edl_unit_test(test_timing_hist SOURCES test_timing_hist.c LIBS edl_rt)
