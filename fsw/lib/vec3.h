/* SPDX-License-Identifier: Apache-2.0
 * vec3.h - three-component double vectors for the shared FSW/plant math library.
 * Header-only static inline functions (embedded rules, docs/design.md §5): no state, no
 * allocation, only <math.h>. Components carry whatever unit the caller's name says
 * (r_pci_m, v_pcpf_mps, ...). Plain vector algebra; no external source needed.
 */
#ifndef EDL_VEC3_H
#define EDL_VEC3_H

#include <math.h>

typedef struct {
    double x, y, z;
} vec3_t;

static inline vec3_t vec3_make(double x, double y, double z)
{
    vec3_t v = {x, y, z};
    return v;
}

static inline vec3_t vec3_add(vec3_t a, vec3_t b)
{
    return vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

static inline vec3_t vec3_sub(vec3_t a, vec3_t b)
{
    return vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

static inline vec3_t vec3_scale(vec3_t a, double s)
{
    return vec3_make(a.x * s, a.y * s, a.z * s);
}

static inline double vec3_dot(vec3_t a, vec3_t b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static inline vec3_t vec3_cross(vec3_t a, vec3_t b)
{
    return vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* Euclidean norm; hypot-style scaling is not needed for the magnitudes used here
 * (|r| <= ~1e12 m), so the plain square root of the dot product is exact enough. */
static inline double vec3_norm(vec3_t a)
{
    return sqrt(vec3_dot(a, a));
}

/* Unit vector along a; the zero vector maps to the zero vector (no NaN). */
static inline vec3_t vec3_unit(vec3_t a)
{
    double n = vec3_norm(a);
    if (n > 0.0) {
        return vec3_scale(a, 1.0 / n);
    }
    return vec3_make(0.0, 0.0, 0.0);
}

#endif /* EDL_VEC3_H */
