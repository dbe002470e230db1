// SPDX-License-Identifier: MIT
#pragma once

// Physical constants used across the engine, with the handbook section that
// gives each one. SI units throughout.
namespace aerocalc::constants {

inline constexpr double kPi = 3.14159265358979323846;

// H 2.D.1: standard gravity [m/s^2] and the earth radius used by the
// standard atmosphere [m] (H 2.21, 2.22).
inline constexpr double kStandardGravity = 9.806645;
inline constexpr double kEarthRadius = 6356766.0;

// H 2.D.3: gas constant of dry air [J/(kg K)].
inline constexpr double kGasConstantAir = 287.052874;

// H 2.D.4: ratio of specific heats of dry air.
inline constexpr double kGammaAir = 1.4;

// H 2.D.3 / Table 2.1: sea-level standard temperature [K] and pressure [Pa].
inline constexpr double kSeaLevelTemperature = 288.150;
inline constexpr double kSeaLevelPressure = 101325.0;

// H 2.D.5 (2.29): Sutherland's law reference values.
inline constexpr double kSutherlandReferenceViscosity = 0.00001716;  // mu_0 [kg/(m s)]
inline constexpr double kSutherlandReferenceTemperature = 273.15;    // T_0 [K]
inline constexpr double kSutherlandConstant = 110.4;                 // C_S [K]

// Table 2.2: SI to English conversion factors (divide or multiply as noted).
inline constexpr double kMetersPerFoot = 0.3048;                     // ft = m / 0.3048
inline constexpr double kRankinePerKelvin = 1.8;                     // R = K * 1.8
inline constexpr double kPsfPerPascal = 0.020885434304801722;        // lbf/ft^2 = Pa * this
inline constexpr double kSlugPerFt3PerKgPerM3 = 0.00194032032363104; // slug/ft^3 = kg/m^3 * this
inline constexpr double kPascalSecondPerSlugPerFtS = 47.88025898;    // slug/(ft s) = Pa s / this

}  // namespace aerocalc::constants
