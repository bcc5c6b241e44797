# SPDX-License-Identifier: Apache-2.0
# Atmosphere model tests. test_atmos_mars and test_atmos_bodies link the profile generator core
# (plant/atmos, edl_gen_atmos) to check each data/atmos/<body>_mean.txt byte for byte.
edl_unit_test(test_atmos_us76 SOURCES test_atmos_us76.c LIBS edl_atmos)
edl_unit_test(test_atmos_exponential SOURCES test_atmos_exponential.c LIBS edl_atmos)
edl_unit_test(test_atmos_mars SOURCES test_atmos_mars.c LIBS edl_atmos edl_gen_atmos)
edl_unit_test(test_atmos_errors SOURCES test_atmos_errors.c LIBS edl_atmos)
edl_unit_test(test_atmos_bodies SOURCES test_atmos_bodies.c LIBS edl_atmos edl_gen_atmos)
edl_unit_test(test_atmos_pert SOURCES test_atmos_pert.c LIBS edl_atmos)
