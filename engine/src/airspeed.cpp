// SPDX-License-Identifier: MIT
#include "aerocalc/airspeed.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "aerocalc/constants.hpp"
#include "aerocalc/error.hpp"

// Pitot relations (standard; see NACA Report 1135, "Equations, Tables, and
// Charts for Compressible Flow", Ames Research Staff, 1953):
//  - subsonic, isentropic total-to-static pressure (NACA 1135 eq. 44):
//      p_0 / p = (1 + (gamma - 1)/2 M^2)^(gamma/(gamma - 1)),
//    so q_c = p [(1 + 0.2 M^2)^3.5 - 1] for gamma = 1.4;
//  - supersonic, pitot pressure behind the normal shock ahead of the probe,
//    the Rayleigh pitot-tube formula (NACA 1135 eq. 100):
//      p_02 / p = [(gamma + 1)/2 M^2]^(gamma/(gamma - 1))
//                 [(gamma + 1) / (2 gamma M^2 - (gamma - 1))]^(1/(gamma - 1)),
//    which for gamma = 1.4 is 166.9215801 M^7 / (7 M^2 - 1)^2.5.
// Both give p_0 / p = 1.2^3.5 at M = 1, so q_c(M) is continuous there.
// Calibrated airspeed is the speed that gives the same q_c at standard sea
// level: V_c = a_sl M_c with q_c / p_sl = ratio(M_c) - 1.

namespace aerocalc::airspeed {
namespace {

constexpr double kGamma = constants::kGammaAir;
constexpr double kR = constants::kGasConstantAir;
constexpr double kPsl = constants::kSeaLevelPressure;
constexpr double kTsl = constants::kSeaLevelTemperature;
constexpr double kEps = std::numeric_limits<double>::epsilon();

constexpr double kIsentropicExponent = kGamma / (kGamma - 1.0);  // 3.5
constexpr double kHalfGammaMinusOne = 0.5 * (kGamma - 1.0);      // 0.2

// Standard sea-level speed of sound (H 2.28 at 288.15 K) [m/s].
inline double sea_level_speed_of_sound() { return std::sqrt(kGamma * kR * kTsl); }

// q_c / p as a function of Mach number M >= 0.
double impact_pressure_ratio(double mach) {
  const double m2 = mach * mach;
  if (mach <= 1.0) {
    // (1 + 0.2 M^2)^3.5 - 1 without cancellation at low speed.
    return std::expm1(kIsentropicExponent * std::log1p(kHalfGammaMinusOne * m2));
  }
  // Rayleigh pitot-tube formula.
  const double a = 0.5 * (kGamma + 1.0) * m2;
  const double b = (kGamma + 1.0) / (2.0 * kGamma * m2 - (kGamma - 1.0));
  return std::exp(kIsentropicExponent * std::log(a) + std::log(b) / (kGamma - 1.0)) - 1.0;
}

// Mach number from q_c / p >= 0 (inverse of impact_pressure_ratio).
double mach_from_impact_pressure_ratio(double ratio) {
  static const double sonic_ratio = impact_pressure_ratio(1.0);  // 1.2^3.5 - 1
  if (ratio <= sonic_ratio) {
    // Subsonic branch in closed form.
    const double m2 = std::expm1(std::log1p(ratio) / kIsentropicExponent) / kHalfGammaMinusOne;
    return std::sqrt(m2);
  }
  // Supersonic branch: g(M) = ln(p_02/p)(M) - ln(1 + q_c/p) is increasing
  // for M >= 1, with g'(M) = (2 gamma/(gamma - 1))/M - (4 gamma M/(gamma - 1)) /
  // (2 gamma M^2 - (gamma - 1)) (7/M - 35 M/(7 M^2 - 1) for 1.4). Since
  // p_02/p > c M^2 with c = ((gamma+1)/2)^(gamma/(gamma-1)) ((gamma+1)/(2 gamma))^(1/(gamma-1)),
  // the root lies in [1, sqrt((1 + q_c/p)/c)]. Newton, bisecting whenever a
  // step would leave the bracket.
  const double target = std::log1p(ratio);
  const double c = std::pow(0.5 * (kGamma + 1.0), kIsentropicExponent) *
                   std::pow((kGamma + 1.0) / (2.0 * kGamma), 1.0 / (kGamma - 1.0));
  double lo = 1.0;
  double hi = std::sqrt((1.0 + ratio) / c);
  double m = hi;
  constexpr int kMaxIterations = 200;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double m2 = m * m;
    const double g = kIsentropicExponent * std::log(0.5 * (kGamma + 1.0) * m2) +
                     std::log((kGamma + 1.0) / (2.0 * kGamma * m2 - (kGamma - 1.0))) /
                         (kGamma - 1.0) -
                     target;
    if (g == 0.0) break;
    if (g > 0.0) {
      hi = m;
    } else {
      lo = m;
    }
    const double slope = 2.0 * kIsentropicExponent / m -
                         4.0 * kGamma * m / ((kGamma - 1.0) * (2.0 * kGamma * m2 - (kGamma - 1.0)));
    double next = m - g / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - m) <= 2.0 * kEps * m;
    m = next;
    if (converged || hi - lo <= 2.0 * kEps * m) break;
  }
  return m;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

void check_state(const atmosphere::State& air) {
  const bool ok = std::isfinite(air.pressure) && air.pressure > 0.0 &&
                  std::isfinite(air.density) && air.density > 0.0 &&
                  std::isfinite(air.speed_of_sound) && air.speed_of_sound > 0.0 &&
                  std::isfinite(air.sigma) && air.sigma > 0.0;
  if (!ok) {
    throw Error("atmospheric state must have finite positive pressure, density, speed of sound "
                "and density ratio",
                "atmosphere");
  }
}

}  // namespace

Airspeeds from(double speed, Kind kind, const atmosphere::State& air) {
  if (!std::isfinite(speed) || speed < 0.0) {
    throw Error("velocity must be a finite non-negative number of m/s (got " + number(speed) + ")",
                "velocity");
  }
  check_state(air);
  const double a_sl = sea_level_speed_of_sound();
  const double sqrt_sigma = std::sqrt(air.sigma);
  Airspeeds out{};
  switch (kind) {
    case Kind::True:
      out.true_airspeed = speed;
      out.equivalent_airspeed = speed * sqrt_sigma;  // V_e = V sqrt(sigma)
      out.mach = speed / air.speed_of_sound;         // H 2.18
      out.impact_pressure = air.pressure * impact_pressure_ratio(out.mach);
      out.calibrated_airspeed = a_sl * mach_from_impact_pressure_ratio(out.impact_pressure / kPsl);
      break;
    case Kind::Equivalent:
      out.equivalent_airspeed = speed;
      out.true_airspeed = speed / sqrt_sigma;
      out.mach = out.true_airspeed / air.speed_of_sound;  // H 2.18
      out.impact_pressure = air.pressure * impact_pressure_ratio(out.mach);
      out.calibrated_airspeed = a_sl * mach_from_impact_pressure_ratio(out.impact_pressure / kPsl);
      break;
    case Kind::Calibrated:
      out.calibrated_airspeed = speed;
      out.impact_pressure = kPsl * impact_pressure_ratio(speed / a_sl);
      out.mach = mach_from_impact_pressure_ratio(out.impact_pressure / air.pressure);
      out.true_airspeed = out.mach * air.speed_of_sound;  // H 2.18
      out.equivalent_airspeed = out.true_airspeed * sqrt_sigma;
      break;
    default:
      throw Error("unknown airspeed kind; use true, equivalent or calibrated", "kind");
  }
  out.dynamic_pressure = 0.5 * air.density * out.true_airspeed * out.true_airspeed;  // q
  if (!(std::isfinite(out.true_airspeed) && std::isfinite(out.calibrated_airspeed) &&
        std::isfinite(out.impact_pressure) && std::isfinite(out.dynamic_pressure))) {
    throw Error("velocity " + number(speed) + " m/s is too large to convert at this altitude",
                "velocity");
  }
  return out;
}

double reynolds_number(double true_airspeed, double length, const atmosphere::State& air) {
  if (!std::isfinite(length) || length < 0.0) {
    throw Error("length must be a finite non-negative number of metres (got " + number(length) +
                    ")",
                "length");
  }
  if (!std::isfinite(true_airspeed) || true_airspeed < 0.0) {
    throw Error("velocity must be a finite non-negative number of m/s (got " +
                    number(true_airspeed) + ")",
                "velocity");
  }
  if (!(std::isfinite(air.density) && air.density > 0.0 && std::isfinite(air.dynamic_viscosity) &&
        air.dynamic_viscosity > 0.0)) {
    throw Error("atmospheric state must have finite positive density and viscosity", "atmosphere");
  }
  return air.density * true_airspeed * length / air.dynamic_viscosity;  // H 2.20
}

}  // namespace aerocalc::airspeed
