/* SPDX-License-Identifier: Apache-2.0
 *
 * Auxiliary profile (report section 5.5.1: PROFILE with PROFNEAR / PROFFAR; IAUXPROFILE):
 * a user table that overrides the model's mean temperature, pressure, density and winds near
 * a site. File: '#' comments, then rows "altitude_m latitude_deg longitude_deg temperature_k
 * pressure_pa density_kgm3 wind_east_mps wind_north_mps", altitude strictly increasing
 * (each row carries the site position at that height, as a measured descent profile does).
 * At a height inside the table, the row values are interpolated (T, winds, site linearly;
 * ln P, ln rho linearly) and blended with the model by the great-circle angle d to the site:
 * weight 1 for d <= PROFNEAR, 0 for d >= PROFFAR, 0.5 (1 + cos(pi (d - near)/(far - near)))
 * between; T and winds blend linearly, P and rho in the logarithm. Outside the table's
 * heights the weight is 0.
 */
#include "atmos_internal.h"

#include <math.h>
#include <stdio.h>

#define DEG_TO_RAD (3.14159265358979323846 / 180.0)
#define AUX_COLS   8
/* Columns that must be > 0: temperature, pressure, density (bits 3, 4, 5). */
#define AUX_POSITIVE ((1u << 3) | (1u << 4) | (1u << 5))

int atmos_aux_load(atmos_aux_t *aux, const char *path, char *err, size_t err_len)
{
    double *const cols[AUX_COLS] = {aux->alt_m,         aux->lat_rad,       aux->lon_rad,
                                    aux->temperature_k, aux->ln_pressure,   aux->ln_density,
                                    aux->wind_east_mps, aux->wind_north_mps};
    const double scale[AUX_COLS] = {1.0, DEG_TO_RAD, DEG_TO_RAD, 1.0, 1.0, 1.0, 1.0, 1.0};
    long line[ATMOS_MAX_ROWS];
    if (atmos_read_table(path, AUX_COLS, cols, scale, AUX_POSITIVE, &aux->n_rows, line, err,
                         err_len) != 0) {
        aux->n_rows = 0;
        return -1;
    }
    for (size_t i = 0; i < aux->n_rows; i++) {
        if (fabs(aux->lat_rad[i]) > 90.0 * DEG_TO_RAD) {
            (void)snprintf(err, err_len, "%s:%ld: column 2 (latitude_deg) outside -90..90", path,
                           line[i]);
            aux->n_rows = 0;
            return -1;
        }
        aux->ln_pressure[i] = log(aux->ln_pressure[i]);
        aux->ln_density[i] = log(aux->ln_density[i]);
    }
    return 0;
}

static double lerp(const double *v, size_t i, double u)
{
    return v[i] + (v[i + 1] - v[i]) * u;
}

static double site_weight(const atmos_config_t *c, double d_rad)
{
    if (d_rad <= c->aux_near_rad) {
        return 1.0;
    }
    if (d_rad >= c->aux_far_rad) {
        return 0.0;
    }
    return 0.5 * (1.0 + cos(3.14159265358979323846 * (d_rad - c->aux_near_rad) /
                            (c->aux_far_rad - c->aux_near_rad)));
}

void atmos_aux_blend(const atmos_model_t *m, double alt_m, double lat_rad, double lon_rad,
                     atmos_point_t *p)
{
    const atmos_aux_t *a = &m->aux;
    if (alt_m < a->alt_m[0] || alt_m > a->alt_m[a->n_rows - 1]) {
        return;
    }
    size_t lo = 0;
    size_t hi = a->n_rows - 1;
    while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        if (alt_m < a->alt_m[mid]) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    const double u = (alt_m - a->alt_m[lo]) / (a->alt_m[lo + 1] - a->alt_m[lo]);
    const double site_lat = lerp(a->lat_rad, lo, u);
    const double site_lon = lerp(a->lon_rad, lo, u);
    const double s_lat = sin(0.5 * (lat_rad - site_lat));
    const double s_lon = sin(0.5 * (lon_rad - site_lon));
    const double hav = s_lat * s_lat + cos(lat_rad) * cos(site_lat) * s_lon * s_lon;
    const double w = site_weight(&m->cfg, 2.0 * asin(sqrt(fmin(hav, 1.0))));
    if (w == 0.0) {
        return;
    }
    p->temperature_k += w * (lerp(a->temperature_k, lo, u) - p->temperature_k);
    p->pressure_pa =
        exp(log(p->pressure_pa) + w * (lerp(a->ln_pressure, lo, u) - log(p->pressure_pa)));
    p->density_kgm3 =
        exp(log(p->density_kgm3) + w * (lerp(a->ln_density, lo, u) - log(p->density_kgm3)));
    p->wind_east_mps += w * (lerp(a->wind_east_mps, lo, u) - p->wind_east_mps);
    p->wind_north_mps += w * (lerp(a->wind_north_mps, lo, u) - p->wind_north_mps);
}
