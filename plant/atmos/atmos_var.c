/* SPDX-License-Identifier: Apache-2.0
 *
 * GRAM-style variability and winds of each body: 1-sigma density (percent of the mean),
 * perturbation correlation scales L_z, L_h, mean winds and 1-sigma winds, as piecewise-linear
 * curves of altitude. Sources (docs/models.md, Atmospheres):
 *   1-sigma density - Venus-, Titan-, Neptune-, Mars- and Earth-GRAM variability as published
 *     in the GRAM series descriptions (Justus et al.; Duvall, Justus and Keller, AIAA
 *     2005-1239); Uranus uses the Neptune curve (same GRAM family); Jupiter and Saturn have
 *     no perturbation model (tables only, report 5.5.5.6-8): sigma 0.
 *   L_z, L_h - Venus, Titan as published; Neptune/Uranus "34-200 km" taken as linear 34 km at
 *     0 km to 200 km at 500 km (assumption); Earth and Mars 10 km with L_h = 100 L_z
 *     (assumption: no published value found).
 *   Mean winds (east = increasing longitude of data/planets.txt, north) - engineering,
 *     latitude-independent profiles: Venus Pioneer Venus probe zonal winds (Counselman et al.
 *     1980, JGR 85:8026; superrotation, westward = negative); Titan Huygens DWE (Bird et al.
 *     2005, Nature 438:800, prograde); Jupiter Galileo probe DWE (Atkinson, Pollack and Seiff
 *     1998, JGR 103:22911); Saturn, Neptune, Uranus Voyager equatorial cloud-tracked winds held
 *     constant with height (Saturn +400 m/s; Neptune -400 m/s retrograde; Uranus retrograde
 *     ~100 m/s, which with Uranus' negative spin rate is +east); Earth and Mars coarse
 *     mid-latitude / low-latitude values, approximate. North winds are 0 (no meridional model).
 *   1-sigma winds - Venus sigma_u = 1 + 7h/30 m/s (0-30 km), 8 (30-45), 25 above 160 km,
 *     sigma_v = sigma_u / 2; Titan sigma_u = 7 + 0.14h m/s, <= 45, sigma_v = sigma_u / 2
 *     (assumed ratio); Earth, Mars, Neptune, Uranus coarse assumed values; Jupiter, Saturn 0.
 *   Composition (% by volume, order H2 He CH4 N2 O2 Ar CO2; homosphere, held at all heights) -
 *     NASA NSSDCA planetary fact sheets (Williams); Jupiter He from the Galileo probe (von Zahn
 *     et al. 1998, JGR 103:22815); Titan CH4 near the surface from Huygens GCMS (Niemann et al.
 *     2005, Nature 438:779). Rounded; minor species omitted, so the sums are just below 100.
 */
#include "atmos_internal.h"

#include <stddef.h>

#define C(...)                                                                                     \
    {                                                                                              \
        sizeof((double[][2]){__VA_ARGS__}) / sizeof(double[2]),                                    \
        {                                                                                          \
            __VA_ARGS__                                                                            \
        }                                                                                          \
    }

static const struct atmos_var_spec k_specs[] = {
    {.kind = ATMOS_EARTH_US76,
     .body = "earth",
     .mole_pct = {0.0, 0.0, 0.0, 78.08, 20.95, 0.93, 0.04},
     .gamma = 1.4,
     .sigma_pct = C({0.0, 2.4}, {10.0, 1.0}, {30.0, 1.0}, {40.0, 3.0}, {80.0, 6.0}, {100.0, 15.0},
                    {120.0, 8.0}, {150.0, 7.0}),
     .lz_km = C({0.0, 10.0}),
     .lh_over_lz = 100.0,
     .wind_east_mps = C({0.0, 5.0}, {12.0, 25.0}, {20.0, 10.0}, {50.0, 30.0}, {80.0, 0.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 2.0}, {10.0, 5.0}, {30.0, 5.0}, {60.0, 10.0}, {100.0, 20.0}),
     .sigma_north_over_east = 1.0},
    {.kind = ATMOS_MARS_MEAN,
     .body = "mars",
     .mole_pct = {0.0, 0.0, 0.0, 2.6, 0.16, 1.9, 95.3},
     .gamma = 1.29,
     .sigma_pct = C({0.0, 2.0}, {20.0, 3.0}, {40.0, 5.0}, {60.0, 10.0}, {80.0, 17.0}, {100.0, 30.0},
                    {120.0, 40.0}, {130.0, 45.0}),
     .lz_km = C({0.0, 10.0}),
     .lh_over_lz = 100.0,
     .wind_east_mps = C({0.0, 5.0}, {20.0, 15.0}, {60.0, 30.0}, {100.0, 40.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 2.0}, {20.0, 4.0}, {60.0, 10.0}, {100.0, 20.0}),
     .sigma_north_over_east = 1.0},
    {.kind = ATMOS_VENUS_MEAN,
     .body = "venus",
     .mole_pct = {0.0, 0.0, 0.0, 3.5, 0.0, 0.007, 96.5},
     .gamma = 1.45,
     .sigma_pct = C({50.0, 2.0}, {150.0, 15.0}),
     .lz_km = C({0.0, 32.0}, {65.0, 10.0}, {150.0, 10.0}, {250.0, 70.0}),
     .lh_over_lz = 60.0,
     .wind_east_mps = C({0.0, 0.0}, {10.0, -3.0}, {20.0, -15.0}, {40.0, -45.0}, {50.0, -60.0},
                        {65.0, -100.0}, {80.0, -80.0}, {100.0, -30.0}, {120.0, 0.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 1.0}, {30.0, 8.0}, {45.0, 8.0}, {160.0, 25.0}),
     .sigma_north_over_east = 0.5},
    {.kind = ATMOS_TITAN_MEAN,
     .body = "titan",
     .mole_pct = {0.0, 0.0, 1.5, 98.4, 0.0, 0.0, 0.0},
     .gamma = 1.47,
     .sigma_pct = C({0.0, 3.0}, {60.0, 15.0}, {150.0, 10.0}),
     .lz_km = C({0.0, 40.0}, {350.0, 110.0}, {700.0, 110.0}, {1300.0, 230.0}),
     .lh_over_lz = 5.0,
     .wind_east_mps = C({0.0, 0.0}, {20.0, 5.0}, {60.0, 35.0}, {80.0, 10.0}, {120.0, 120.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 7.0}, {1900.0 / 7.0, 45.0}),
     .sigma_north_over_east = 0.5,
     .has_fminmax = 1},
    {.kind = ATMOS_NEPTUNE_MEAN,
     .body = "neptune",
     .mole_pct = {79.5, 19.0, 1.5, 0.0, 0.0, 0.0, 0.0}, /* NSSDCA 80 +- 3.2 H2, renormalised */
     .gamma = 1.45,
     .sigma_pct = C({0.0, 2.0}, {80.0, 15.0}, {300.0, 10.0}, {500.0, 10.0}, {550.0, 13.5}),
     .lz_km = C({0.0, 34.0}, {500.0, 200.0}),
     .lh_over_lz = 5.0,
     .wind_east_mps = C({0.0, -400.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 10.0}, {500.0, 20.0}),
     .sigma_north_over_east = 0.5,
     .has_fminmax = 1},
    {.kind = ATMOS_URANUS_MEAN,
     .body = "uranus",
     .mole_pct = {82.5, 15.2, 2.3, 0.0, 0.0, 0.0, 0.0},
     .gamma = 1.45,
     .sigma_pct = C({0.0, 2.0}, {80.0, 15.0}, {300.0, 10.0}, {500.0, 10.0}, {550.0, 13.5}),
     .lz_km = C({0.0, 34.0}, {500.0, 200.0}),
     .lh_over_lz = 5.0,
     .wind_east_mps = C({0.0, 100.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 10.0}, {500.0, 20.0}),
     .sigma_north_over_east = 0.5},
    {.kind = ATMOS_JUPITER_MEAN,
     .body = "jupiter",
     .mole_pct = {86.2, 13.6, 0.18, 0.0, 0.0, 0.0, 0.0},
     .gamma = 1.4348,
     .sigma_pct = C({0.0, 0.0}),
     .lz_km = C({0.0, 10.0}),
     .lh_over_lz = 5.0,
     .wind_east_mps = C({-40.0, 170.0}, {0.0, 90.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 0.0}),
     .sigma_north_over_east = 0.0},
    {.kind = ATMOS_SATURN_MEAN,
     .body = "saturn",
     .mole_pct = {96.3, 3.25, 0.45, 0.0, 0.0, 0.0, 0.0},
     .gamma = 1.45,
     .sigma_pct = C({0.0, 0.0}),
     .lz_km = C({0.0, 10.0}),
     .lh_over_lz = 5.0,
     .wind_east_mps = C({0.0, 400.0}),
     .wind_north_mps = C({0.0, 0.0}),
     .sigma_east_mps = C({0.0, 0.0}),
     .sigma_north_over_east = 0.0},
};

const struct atmos_var_spec *atmos_var_find(atmos_kind_t kind)
{
    for (size_t i = 0; i < sizeof k_specs / sizeof k_specs[0]; i++) {
        if (k_specs[i].kind == kind) {
            return &k_specs[i];
        }
    }
    return NULL;
}

double atmos_curve_eval(const atmos_curve_t *c, double alt_m)
{
    const double h = alt_m * 1e-3;
    if (h <= c->node[0].alt_km) {
        return c->node[0].value;
    }
    size_t i = 1;
    while (i < c->n && h > c->node[i].alt_km) {
        i++;
    }
    if (i == c->n) {
        return c->node[c->n - 1].value;
    }
    const double u = (h - c->node[i - 1].alt_km) / (c->node[i].alt_km - c->node[i - 1].alt_km);
    return c->node[i - 1].value + (c->node[i].value - c->node[i - 1].value) * u;
}
