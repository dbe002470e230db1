// SPDX-License-Identifier: MIT
#pragma once

#include "aerocalc/atmosphere.hpp"

// Airspeed at a given atmospheric state: Mach number (H 2.18), dynamic
// pressure, Reynolds number (H 2.20), and the conversions between true,
// equivalent and calibrated airspeed. Calibrated airspeed follows the
// isentropic pitot relation below Mach 1 and the Rayleigh pitot formula above
// it, referenced to standard sea level (p_sl = 101325 Pa, a_sl from H 2.28 at
// 288.15 K). SI units.

namespace aerocalc::airspeed {

enum class Kind { True, Equivalent, Calibrated };

struct Airspeeds {
  double true_airspeed;        ///< V [m/s]
  double equivalent_airspeed;  ///< V_e = V sqrt(sigma) [m/s]
  double calibrated_airspeed;  ///< V_c [m/s]
  double mach;                 ///< M = V / a (H 2.18)
  double dynamic_pressure;     ///< q = rho V^2 / 2 [Pa]
  double impact_pressure;      ///< q_c = p_total - p [Pa] (compressible)
};

/// Convert `speed` [m/s] of the given kind to every kind at atmospheric state
/// `air`. Throws Error (field "velocity") for a negative or non-finite speed.
Airspeeds from(double speed, Kind kind, const atmosphere::State& air);

/// Reynolds number rho V l / mu (H 2.20) for true airspeed [m/s] and
/// length [m]. Throws Error (field "length") for a negative or non-finite length.
double reynolds_number(double true_airspeed, double length, const atmosphere::State& air);

}  // namespace aerocalc::airspeed
