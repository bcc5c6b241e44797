/* SPDX-License-Identifier: Apache-2.0
 *
 * The propulsion: section (docs/scenarios.md): the engines the plant flies and their
 * propellant. Typed, range-checked, errors with file:line:column like scenario_load.c.
 */
#include "scenario.h"
#include "scenario_yaml.h"

static const scn_range_t POS = {0.0, INFINITY, true, false};
static const scn_range_t NONNEG = {0.0, INFINITY, false, false};

void scn_load_propulsion(const scn_map_t *root, scenario_t *out)
{
    static const char *const keys[] = {
        "engines",      "thrust_per_engine_n", "isp_s", "throttle_min",
        "throttle_max", "propellant_kg",       NULL};
    static const scn_range_t unit = {0.0, 1.0, false, false};
    scenario_propulsion_t *p = &out->propulsion;
    scn_map_t m;
    if (scn_get_map(root, "propulsion", false, keys, &m) != SCN_OK) {
        return;
    }
    p->given = true;
    p->throttle_max = 1.0;
    (void)scn_get_uint32(&m, "engines", true, &p->engines);
    (void)scn_get_number(&m, "thrust_per_engine_n", true, POS, &p->thrust_per_engine_n);
    (void)scn_get_number(&m, "isp_s", true, POS, &p->isp_s);
    (void)scn_get_number(&m, "throttle_min", false, unit, &p->throttle_min);
    (void)scn_get_number(&m, "throttle_max", false, unit, &p->throttle_max);
    (void)scn_get_number(&m, "propellant_kg", true, NONNEG, &p->propellant_kg);
    if (p->engines == 0u || p->engines > 64u) {
        scn_error(m.ctx, scn_map_value(&m, "engines"), "propulsion.engines", "expected 1..64");
    }
    if (p->throttle_min > p->throttle_max) {
        scn_error(m.ctx, scn_map_value(&m, "throttle_min"), "propulsion.throttle_min",
                  "greater than throttle_max");
    }
    if (p->propellant_kg >= out->vehicle.mass_kg && out->vehicle.mass_kg > 0.0) {
        scn_error(m.ctx, scn_map_value(&m, "propellant_kg"), "propulsion.propellant_kg",
                  "must be less than vehicle.mass_kg");
    }
}
