# SPDX-License-Identifier: Apache-2.0
# Navigation tests (docs/navigation.md): the FSW's zonal gravity against the plant's, the
# strapdown against a fine RK4 truth and closed forms, the error-state EKF (covariance closed
# forms, radar partials, gating, a seeded Monte Carlo NEES), the radar's cross-beam check and
# nav_from_pci against nav_step.
edl_unit_test(test_zonal_gravity SOURCES test_zonal_gravity.c LIBS edl_fswlib edl_gravity)
edl_unit_test(test_strapdown SOURCES test_strapdown.c LIBS edl_fsw)
edl_unit_test(test_nav_ekf SOURCES test_nav_ekf.c LIBS edl_fsw)
edl_unit_test(test_beam_check SOURCES test_beam_check.c LIBS edl_fsw)
set_tests_properties(test_zonal_gravity test_strapdown test_nav_ekf test_beam_check PROPERTIES LABELS unit)
