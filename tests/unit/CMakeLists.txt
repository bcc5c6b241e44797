# SPDX-License-Identifier: Apache-2.0
# One folder per module under test (STYLE.md "Tests").
add_subdirectory(geodesy)
add_subdirectory(gravity)
add_subdirectory(planet)
add_subdirectory(atmos)
add_subdirectory(scenario)
add_subdirectory(dynamics)
add_subdirectory(bus)
add_subdirectory(fsw)
add_subdirectory(plant_app)
add_subdirectory(aero)
add_subdirectory(control)
add_subdirectory(guidance)
