# SPDX-License-Identifier: Apache-2.0
# FSW partition tests: the configuration table codec (fsw/core/fsw_config) and one frame of
# the partition with perfect navigation, constant-bank guidance and the perfect controller.
edl_unit_test(test_fsw_config SOURCES test_fsw_config.c LIBS edl_fsw)
edl_unit_test(test_fsw_partition SOURCES test_fsw_partition.c LIBS edl_fsw)
edl_unit_test(test_fsw_gnc SOURCES test_fsw_gnc.c LIBS edl_fsw)
