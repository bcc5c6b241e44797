# SPDX-License-Identifier: Apache-2.0
# FSW partition tests: the configuration table image (idl/edl_table.c) and frames of
# the partition with perfect navigation, constant-bank guidance and the perfect controller.
edl_unit_test(test_fsw_table SOURCES test_fsw_table.c LIBS edl_fsw)
edl_unit_test(test_fsw_partition SOURCES test_fsw_partition.c LIBS edl_fsw)
edl_unit_test(test_fsw_gnc SOURCES test_fsw_gnc.c LIBS edl_fsw)
