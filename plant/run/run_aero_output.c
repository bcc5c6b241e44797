/* SPDX-License-Identifier: Apache-2.0
 *
 * aero.csv (see run_aero_output.h). Column names: the report's output names in lower case
 * with _nom / _dis suffixes.
 */
#include "run_aero_output.h"

#define RAD_TO_DEG_AERO (180.0 / 3.14159265358979323846)

static const char *const set_names[] = {"ca", "cn", "cy", "cll", "cm", "cw", "cmq", "cwr"};
#define SET_N (sizeof set_names / sizeof set_names[0])

int run_aero_output_open(run_output_t *o, const aero_db_t *db, char *err, size_t err_len)
{
    if (run_output_open_extra(o, "aero.csv", db != NULL, &o->aero, err, err_len) != 0 ||
        db == NULL) {
        return db == NULL ? 0 : -1;
    }
    fputs("time_s,mach,velocity_mps,alpha_deg,beta_deg,alpha_total_deg,knudsen,xcg_over_d",
          o->aero);
    static const char *const suffix[] = {"nom", "dis"};
    for (int k = 0; k < 2; k++) {
        for (size_t i = 0; i < SET_N; i++) {
            fprintf(o->aero, ",%s_%s", set_names[i], suffix[k]);
        }
        fprintf(o->aero, ",cat_%s,cnt_%s,cmt_%s", suffix[k], suffix[k], suffix[k]);
    }
    fputc('\n', o->aero);
    return 0;
}

static void write_set(FILE *f, const aero_set_t *s, const aero_set_t *t)
{
    const double v[SET_N] = {s->ca, s->cn, s->cy, s->cll, s->cm, s->cw, s->cmq, s->cwr};
    for (size_t i = 0; i < SET_N; i++) {
        fprintf(f, ",%.8g", v[i]);
    }
    fprintf(f, ",%.8g,%.8g,%.8g", t->ca, t->cn, t->cm);
}

void run_aero_output_row(run_output_t *o, const aero_db_t *db, int64_t t_ns, const dyn_aux_t *aux,
                         const dyn_controls_t *u)
{
    if (o->aero == NULL) {
        return;
    }
    aero_db_query_t q = {aux->mach,
                         aux->relative.speed_mps,
                         u->alpha_rad,
                         u->beta_rad,
                         aero_db_knudsen(&db->cfg, aux->atmos.density_kgm3),
                         aux->dynamic_pressure_pa};
    aero_db_result_t r;
    aero_db_eval_pure(db, &q, &r);
    fprintf(o->aero, "%.10g,%.8g,%.8g,%.8g,%.8g,%.8g,%.6g,%.8g", (double)t_ns * 1e-9, q.mach,
            q.velocity_mps, u->alpha_rad * RAD_TO_DEG_AERO, u->beta_rad * RAD_TO_DEG_AERO,
            r.alpha_total_rad * RAD_TO_DEG_AERO, r.knudsen, r.xcg_over_d);
    write_set(o->aero, &r.nom, &r.total_nom);
    write_set(o->aero, &r.dis, &r.total_dis);
    fputc('\n', o->aero);
}
