# SPDX-License-Identifier: Apache-2.0
# CAN frame tools: edl-candecode (logs and live traffic to messages).
if(EDL_WITH_CAN)
  add_executable(edl-candecode edl_candecode.c)
  target_link_libraries(edl-candecode PRIVATE edl_bus edl_rt)
endif()
