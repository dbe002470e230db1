// SPDX-License-Identifier: MIT
#include "aerocalc/airspeed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "aerocalc/atmosphere.hpp"
#include "aerocalc/constants.hpp"
#include "aerocalc/error.hpp"

namespace {

using aerocalc::Error;
using aerocalc::airspeed::Airspeeds;
using aerocalc::airspeed::Kind;
using aerocalc::atmosphere::Model;
using aerocalc::atmosphere::State;
namespace air = aerocalc::airspeed;
namespace atm = aerocalc::atmosphere;

// Round trips through the iterative and closed-form inverses [relative].
constexpr double kRoundTrip = 1e-10;
// Hand formulas below use pow() where the engine uses expm1/log1p and a
// Newton solve: they agree to rounding amplified by (1 + q_c/p) / (q_c/p)
// at moderate speed [relative].
constexpr double kHandFormula = 1e-12;
// The Rayleigh constant printed with 10 significant figures (166.9215801;
// exact 7.2^3.5 / 6 = 166.92158009317) [relative].
constexpr double kRayleighLiteral = 1e-10;

const double kAsl = std::sqrt(1.4 * 287.052874 * 288.15);  // H 2.28 at 288.15 K
constexpr double kPsl = 101325.0;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Isentropic and Rayleigh q_c / p written directly from the textbook forms.
double qc_ratio_subsonic(double m) { return std::pow(1.0 + 0.2 * m * m, 3.5) - 1.0; }
double qc_ratio_supersonic(double m) {
  return 166.9215801 * std::pow(m, 7.0) / std::pow(7.0 * m * m - 1.0, 2.5) - 1.0;
}
double mach_subsonic(double qc_over_p) { return std::sqrt(5.0 * (std::pow(qc_over_p + 1.0, 1.0 / 3.5) - 1.0)); }

// The 10 km row of the US 1976 table (tests/data/us1976_pdas_si_2km.json),
// taken as given: the airspeed relations are checked on this state by hand.
State state_10km_from_table() {
  State s{};
  s.geometric_altitude = 10000.0;
  s.temperature = 223.25;
  s.pressure = 26500.0;
  s.density = 0.41351;
  s.speed_of_sound = 299.53;
  s.dynamic_viscosity = 1.4577e-5;
  s.kinematic_viscosity = s.dynamic_viscosity / s.density;
  s.theta = s.temperature / 288.15;
  s.delta = s.pressure / kPsl;
  s.sigma = s.density / 1.225;
  return s;
}

TEST(Airspeed, SeaLevelStandardCasEqualsTasEqualsEas) {
  for (Model m : {Model::Handbook, Model::US1976}) {
    const State sl = atm::at_geopotential(0.0, m);
    for (double v : {0.0, 1.0, 51.4, 150.0, 340.0, 500.0, 1200.0}) {
      for (Kind kind : {Kind::True, Kind::Equivalent, Kind::Calibrated}) {
        const Airspeeds s = air::from(v, kind, sl);
        EXPECT_NEAR(s.true_airspeed, v, kRoundTrip * v);
        EXPECT_NEAR(s.equivalent_airspeed, v, kRoundTrip * v);
        EXPECT_NEAR(s.calibrated_airspeed, v, kRoundTrip * v);
      }
    }
  }
}

TEST(Airspeed, MachOneAtSeaLevelIsCasOfSeaLevelSpeedOfSound) {
  const State sl = atm::at_geopotential(0.0);
  EXPECT_NEAR(sl.speed_of_sound, 340.294, 5e-4);
  const Airspeeds s = air::from(kAsl, Kind::Calibrated, sl);
  EXPECT_NEAR(s.mach, 1.0, 1e-14);
  EXPECT_LE(rel(s.impact_pressure, kPsl * (std::pow(1.2, 3.5) - 1.0)), kHandFormula);
}

TEST(Airspeed, EquivalentIsTrueTimesRootSigma) {
  for (double z : {-4000.0, 3000.0, 10000.0, 25000.0, 60000.0}) {
    for (double dt : {-30.0, 0.0, 30.0}) {
      const State st = atm::at_geopotential(z, Model::US1976, dt);
      const Airspeeds s = air::from(200.0, Kind::True, st);
      EXPECT_LE(rel(s.equivalent_airspeed, 200.0 * std::sqrt(st.sigma)), 1e-15);
      EXPECT_LE(rel(s.mach, 200.0 / st.speed_of_sound), 1e-15);                  // H 2.18
      EXPECT_LE(rel(s.dynamic_pressure, 0.5 * st.density * 200.0 * 200.0), 1e-15);
      // q = rho_sl V_e^2 / 2 as well.
      EXPECT_LE(rel(s.dynamic_pressure,
                    0.5 * (kPsl / (287.052874 * 288.15)) * s.equivalent_airspeed *
                        s.equivalent_airspeed),
                1e-14);
    }
  }
}

TEST(Airspeed, SubsonicHandCheckAt10km) {
  // 250 kt CAS at 10 km (US 1976 table state): TAS by the textbook formulas.
  const State st = state_10km_from_table();
  const double cas = 250.0 * 1852.0 / 3600.0;
  const double qc = kPsl * qc_ratio_subsonic(cas / kAsl);
  const double mach = mach_subsonic(qc / st.pressure);
  const Airspeeds s = air::from(cas, Kind::Calibrated, st);
  EXPECT_LE(rel(s.impact_pressure, qc), kHandFormula);
  EXPECT_LE(rel(s.mach, mach), kHandFormula);
  EXPECT_LE(rel(s.true_airspeed, mach * st.speed_of_sound), kHandFormula);
  // Plausibility by the pilots' rule of thumb, TAS ~ CAS (1 + 2 % per
  // 1000 ft): 250 kt at 32,808 ft gives 414 kt = 213 m/s; agree within 2 %.
  EXPECT_NEAR(s.true_airspeed, cas * (1.0 + 0.02 * 10000.0 / 0.3048 / 1000.0), 0.02 * 213.0);
  // The other direction.
  const Airspeeds back = air::from(s.true_airspeed, Kind::True, st);
  EXPECT_LE(rel(back.calibrated_airspeed, cas), kRoundTrip);
}

TEST(Airspeed, SupersonicHandCheckRayleighPitot) {
  // M = 2 at 10 km: q_c / p = 166.9215801 * 2^7 / 27^2.5 - 1 = 4.6404408.
  const State st = state_10km_from_table();
  const Airspeeds s = air::from(2.0 * st.speed_of_sound, Kind::True, st);
  EXPECT_LE(rel(s.impact_pressure / st.pressure, qc_ratio_supersonic(2.0)), kRayleighLiteral);
  EXPECT_NEAR(s.impact_pressure / st.pressure, 4.6404408, 1e-7);
  // Its CAS: q_c / p_sl = 4.6404408 * 26500 / 101325 = 1.2136, above the
  // sonic 0.8929, so the Rayleigh branch again, solved by hand by bisection.
  const double target = s.impact_pressure / kPsl;
  double lo = 1.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (qc_ratio_supersonic(mid) < target ? lo : hi) = mid;
  }
  EXPECT_LE(rel(s.calibrated_airspeed, kAsl * 0.5 * (lo + hi)), kRayleighLiteral);
  EXPECT_GT(s.calibrated_airspeed, kAsl);
}

TEST(Airspeed, SubsonicAndSupersonicBranchesMeetAtMachOne) {
  EXPECT_LE(rel(qc_ratio_subsonic(1.0), qc_ratio_supersonic(1.0)), kRayleighLiteral);
  const State st = atm::at_geopotential(8000.0);
  const double a = st.speed_of_sound;
  const Airspeeds below = air::from(a * (1.0 - 1e-12), Kind::True, st);
  const Airspeeds at = air::from(a, Kind::True, st);
  const Airspeeds above = air::from(a * (1.0 + 1e-12), Kind::True, st);
  EXPECT_LE(rel(below.impact_pressure, at.impact_pressure), 1e-11);
  EXPECT_LE(rel(above.impact_pressure, at.impact_pressure), 1e-11);
  EXPECT_LE(rel(below.calibrated_airspeed, above.calibrated_airspeed), 1e-11);
  // Same where the CAS crosses Mach 1 at sea level (the inverse switches
  // branch at q_c / p_sl = 1.2^3.5 - 1).
  const Airspeeds c_below = air::from(kAsl * (1.0 - 1e-12), Kind::Calibrated, st);
  const Airspeeds c_above = air::from(kAsl * (1.0 + 1e-12), Kind::Calibrated, st);
  EXPECT_LE(rel(c_below.true_airspeed, c_above.true_airspeed), 1e-11);
}

TEST(Airspeed, LowSpeedImpactPressureFollowsCompressibilitySeries) {
  // q_c = q (1 + M^2/4 + M^4/40 + M^6/1600 + ...) for gamma = 1.4; the
  // engine must keep full precision down to very low Mach numbers.
  const State st = atm::at_geopotential(2000.0);
  for (double m : {1e-6, 1e-4, 0.01, 0.1, 0.3}) {
    const Airspeeds s = air::from(m * st.speed_of_sound, Kind::True, st);
    const double m2 = m * m;
    const double series = s.dynamic_pressure * (1.0 + m2 / 4.0 + m2 * m2 / 40.0 + m2 * m2 * m2 / 1600.0);
    EXPECT_LE(rel(s.impact_pressure, series), 1e-14 + 1e-4 * std::pow(m, 8.0)) << m;
  }
}

TEST(Airspeed, RoundTripsAcrossAltitudesSpeedsAndModels) {
  for (Model m : {Model::Handbook, Model::US1976}) {
    for (double z : {-5000.0, 0.0, 5000.0, 11000.0, 15000.0, 30000.0, 50000.0, 70000.0, 84000.0}) {
      for (double dt : {-30.0, 0.0, 30.0}) {
        const State st = atm::at_geopotential(z, m, dt);
        for (double v = 0.5; v < 3000.0; v *= 1.37) {
          const Airspeeds t = air::from(v, Kind::True, st);
          const Airspeeds c = air::from(t.calibrated_airspeed, Kind::Calibrated, st);
          const Airspeeds e = air::from(t.equivalent_airspeed, Kind::Equivalent, st);
          EXPECT_LE(rel(c.true_airspeed, v), kRoundTrip) << "z " << z << " v " << v;
          EXPECT_LE(rel(e.true_airspeed, v), kRoundTrip) << "z " << z << " v " << v;
          EXPECT_LE(rel(c.equivalent_airspeed, t.equivalent_airspeed), kRoundTrip);
          EXPECT_LE(rel(e.calibrated_airspeed, t.calibrated_airspeed), kRoundTrip);
          EXPECT_LE(rel(c.impact_pressure, t.impact_pressure), kRoundTrip);
        }
      }
    }
  }
}

TEST(Airspeed, ZeroSpeed) {
  const Airspeeds s = air::from(0.0, Kind::Calibrated, atm::at_geopotential(20000.0));
  EXPECT_EQ(s.true_airspeed, 0.0);
  EXPECT_EQ(s.mach, 0.0);
  EXPECT_EQ(s.impact_pressure, 0.0);
  EXPECT_EQ(s.dynamic_pressure, 0.0);
}

TEST(Airspeed, ReynoldsNumber) {
  const State sl = atm::at_geopotential(0.0, Model::US1976);
  // H 2.20 with the table's sea-level density and viscosity (5 s.f.):
  // 1.225 * 100 * 2 / 1.7894e-5 = 1.36917e7.
  EXPECT_NEAR(air::reynolds_number(100.0, 2.0, sl), 1.36917e7, 1.36917e7 * 1e-4);
  EXPECT_LE(rel(air::reynolds_number(100.0, 2.0, sl), sl.density * 200.0 / sl.dynamic_viscosity),
            1e-15);
  EXPECT_EQ(air::reynolds_number(0.0, 2.0, sl), 0.0);
}

void expect_error(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no aerocalc::Error thrown (expected field " << field << ")";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}

TEST(Airspeed, Errors) {
  const State sl = atm::at_geopotential(0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {-1.0, nan, inf}) {
    expect_error([&] { air::from(bad, Kind::True, sl); }, "velocity");
    expect_error([&] { air::from(bad, Kind::Calibrated, sl); }, "velocity");
    expect_error([&] { air::reynolds_number(10.0, bad, sl); }, "length");
    expect_error([&] { air::reynolds_number(bad, 1.0, sl); }, "velocity");
  }
  expect_error([&] { air::from(1e300, Kind::Calibrated, sl); }, "velocity");
  State broken = sl;
  broken.pressure = 0.0;
  expect_error([&] { air::from(10.0, Kind::True, broken); }, "atmosphere");
}

}  // namespace
