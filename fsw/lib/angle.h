/* SPDX-License-Identifier: Apache-2.0
 * angle.h - angle wrapping shared by the bank controller and the guidance (header-only,
 * embedded rules, docs/design.md §5).
 */
#ifndef EDL_ANGLE_H
#define EDL_ANGLE_H

#include <math.h>

#define ANGLE_PI 3.14159265358979323846

/* Wraps an angle to (-pi, pi]; an angle already there is returned unchanged (bit-exact). */
static inline double angle_wrap_pi(double a_rad)
{
    if (a_rad > -ANGLE_PI && a_rad <= ANGLE_PI) {
        return a_rad;
    }
    double w = fmod(a_rad + ANGLE_PI, 2.0 * ANGLE_PI);
    if (w <= 0.0) {
        w += 2.0 * ANGLE_PI;
    }
    return w - ANGLE_PI;
}

#endif
