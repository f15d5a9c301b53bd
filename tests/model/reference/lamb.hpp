// Lamb's added-mass coefficients of a prolate spheroid and its Munk moment (closed forms).
#pragma once

namespace tl::model::reference {

// Lamb, Hydrodynamics §373; Newman, Marine Hydrodynamics §4.13. Semi-axes a (along the axis)
// > b. With e = sqrt(1 − b²/a²),
//   α0 = 2(1 − e²)/e³ (½ ln((1 + e)/(1 − e)) − e),  β0 = 1/e² − (1 − e²)/(2e³) ln((1 + e)/(1 − e)),
//   k1 = α0/(2 − α0) (axial), k2 = β0/(2 − β0) (transverse),
//   k' = e⁴(β0 − α0) / ((2 − e²)(2e² − (2 − e²)(β0 − α0))) (rotation about a minor axis).
// The added masses are k1 ρV, k2 ρV and k' ρV (a² + b²)/5, with V = 4/3 π a b².
struct Lamb {
  double k1, k2, k_rot;
};
Lamb lamb_coefficients(double a, double b);

// The Munk moment on a spheroid pitched by `pitch` radians in an unbounded stream U:
// M_y = ½ ρ U² V (k2 − k1) sin 2θ about its centre, positive (bow up, destabilizing) for θ > 0;
// no force (d'Alembert).
double munk_moment(double a, double b, double pitch, double speed, double density);

}  // namespace tl::model::reference
