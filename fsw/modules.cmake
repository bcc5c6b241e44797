# SPDX-License-Identifier: Apache-2.0
# The FSW modules of this build, one folder per line (docs/adding-a-guidance-mode.md). Each folder
# holds a module.toml (its table block, scenario keys and telemetry) and the module's C sources,
# all of which are built. The order is that of the telemetry groups (fsw.csv columns) and of the
# mode names a slot accepts.
set(EDL_FSW_MODULES
  guidance/constant_bank
  guidance/theoretical
  guidance/gravity_turn
  guidance/hypas
  guidance/npc
  control/bank_pc
)
