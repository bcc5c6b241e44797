# SPDX-License-Identifier: Apache-2.0
# Monte Carlo (plant/mc): random streams, dispersion files and draws, statistics, campaign
# directories and the runner.
edl_unit_test(test_mc_rng SOURCES test_mc_rng.c LIBS edl_mc)
edl_unit_test(test_mc_spec SOURCES test_mc_spec.c LIBS edl_mc)
edl_unit_test(test_mc_sample SOURCES test_mc_sample.c LIBS edl_mc)
edl_unit_test(test_mc_stats SOURCES test_mc_stats.c LIBS edl_mc)
edl_unit_test(test_mc_store SOURCES test_mc_store.c LIBS edl_mc)
edl_unit_test(test_mc_runner SOURCES test_mc_runner.c LIBS edl_mc)
