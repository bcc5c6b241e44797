# SPDX-License-Identifier: Apache-2.0
# Plant: planet constants, gravity, atmospheres, aerodynamics, dynamics, events, the edl-plant app.
add_subdirectory(planet)
add_subdirectory(gravity)
add_subdirectory(atmos)
add_subdirectory(aero)
add_subdirectory(trim)
add_subdirectory(dynamics)
add_subdirectory(app)
