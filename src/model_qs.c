/* model_qs.c -- the quasi-spherical constraint circle of the l = 2 modes
 * (docs/model_levels.md; the paper's Eqs. (2)-(5)).
 *
 * On the circle Delta_S = 2 u20^2 + 4 r^2 write
 *     u20 = -sqrt(Delta_S/2) sin chi,   r = (sqrt(Delta_S)/2) cos chi,
 * chi in [0, pi/2] the half u20 <= 0 that the ellipsoid family covers
 * (chi = pi/2 the oblate, r = 0; chi = 0 the end u20 = 0 where r is
 * largest; chi < 0 continues onto u20 > 0 as s < 0 does for the table).
 * The amplitude is alpha = K r = am cos chi, and in the regular coordinate
 * s = sqrt(am - alpha):  cos chi = 1 - s^2/am,  chi = 2 asin(s / sqrt(2 am)).
 *
 * The only cubic rotation invariant of the l = 2 shape tensor Q is
 * det Q ~ u20 (u20^2 - 6 r^2) ~ -(Delta_S/2)^(3/2) sin 3chi (u2+-1 = 0), so to
 * third order F = 8 pi + 6 Delta_S - C3 Delta_S^(3/2) sin 3chi: the harmonic
 * part (kappa/2) E_2 sum |u|^2 = 6 Delta_S is constant on the circle, the
 * prolate (chi = pi/6) is the minimum and the oblate (pi/2) the maximum. */
#include "model_qs_internal.h"

#include <math.h>

#define QS_PI 3.14159265358979323846

double vf__qs_delta_s(double vstar) {
  return 4.0 * QS_PI * (pow(vstar, -2.0 / 3.0) - 1.0);
}

double vf__qs_alpha_max(double vstar) {
  return VF_QS_K * sqrt(vf__qs_delta_s(vstar)) / 2.0;
}

void vf__qs_cubic_energy(double am, double delta_s, double s, double *F,
                         double *Fs, double *Fss) {
  double amp = VF_QS_C3 * delta_s * sqrt(delta_s);
  double w = 2.0 * am - s * s;                /* > 0 for |s| < sqrt(2 am) */
  double chi = 2.0 * asin(s / sqrt(2.0 * am));
  double dchi = 2.0 / sqrt(w), d2chi = 2.0 * s / (w * sqrt(w));
  double s3 = sin(3.0 * chi), c3 = cos(3.0 * chi);
  if (F) *F = 8.0 * QS_PI + 6.0 * delta_s - amp * s3;
  if (Fs) *Fs = -3.0 * amp * c3 * dchi;
  if (Fss) *Fss = 9.0 * amp * s3 * dchi * dchi - 3.0 * amp * c3 * d2chi;
}
