// SPDX-License-Identifier: MIT
// /v1/atmosphere end to end: real server, real SQLite file.
#include <cmath>
#include <fstream>

#include "aerocalc/api/schemas.hpp"
#include "http_helpers.hpp"

namespace aerocalc::testing {
namespace {

// Half a unit in the 5th significant figure (the table's printed precision),
// plus 3e-6 relative for the handbook-vs-1976 constants (g0/R, R) that the
// engine test (tests/engine/atmosphere_test.cpp) accounts for exactly. Here
// the API must deliver those values end to end: any unit or field mix-up fails.
double printed_precision(double v) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - 4) + 3e-6 * std::abs(v);
}

json reference_table() {
  std::ifstream in(std::string(AEROCALC_TEST_DATA_DIR) + "/us1976_pdas_si_2km.json");
  return json::parse(in);
}

class AtmosphereHttp : public ::testing::Test {
 protected:
  TempDir dir;
  ServerProcess server{dir.file("aerocalc.db")};
};

TEST_F(AtmosphereHttp, Us1976MatchesPublishedTable) {
  const json table = reference_table();
  json altitudes = json::array();
  for (const auto& row : table["rows"]) altitudes.push_back(row["geometric_altitude_m"]);
  auto c = server.client();
  auto r = post_json(c, "/v1/atmosphere", json{{"altitude", altitudes}, {"model", "us1976"}}.dump());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json out = body_json(r);
  for (std::size_t i = 0; i < table["rows"].size(); ++i) {
    const json& row = table["rows"][i];
    for (auto [ours, theirs] : std::vector<std::pair<std::string, std::string>>{
             {"temperature", "temperature_K"}, {"pressure", "pressure_Pa"}, {"density", "density_kg_m3"},
             {"speed_of_sound", "speed_of_sound_m_s"}, {"dynamic_viscosity", "dynamic_viscosity_Pa_s"}}) {
      const double expected = row[theirs].get<double>();
      EXPECT_NEAR(out[ours][i].get<double>(), expected, printed_precision(expected))
          << ours << " at " << row["geometric_altitude_m"] << " m";
    }
  }
}

TEST_F(AtmosphereHttp, GetAndPostAnswerTheSameBody) {
  auto c = server.client();
  auto get = c.Get("/v1/atmosphere?altitude=1000,2000&model=us1976&temperature_offset=10");
  auto post = post_json(c, "/v1/atmosphere",
                        R"({"altitude":[1000,2000],"model":"us1976","temperature_offset":10})");
  ASSERT_TRUE(get && post);
  EXPECT_EQ(get->status, 200);
  EXPECT_EQ(get->body, post->body);
  EXPECT_EQ(get->get_header_value("ETag"), post->get_header_value("ETag"));
}

TEST_F(AtmosphereHttp, ScalarInScalarOutArrayInArrayOutInOrder) {
  auto c = server.client();
  auto scalar = body_json(c.Get("/v1/atmosphere?altitude=11000"));
  EXPECT_TRUE(scalar["temperature"].is_number());
  EXPECT_NEAR(scalar["temperature"].get<double>(), 288.15 - 6.5 * scalar["geopotential_altitude"].get<double>() / 1000,
              1e-9);
  auto array = body_json(post_json(server.client(), "/v1/atmosphere", R"({"altitude":[20000, 0, 5000]})"));
  ASSERT_TRUE(array["pressure"].is_array());
  ASSERT_EQ(array["pressure"].size(), 3u);
  EXPECT_DOUBLE_EQ(array["pressure"][1].get<double>(), 101325.0);
  EXPECT_LT(array["pressure"][0].get<double>(), array["pressure"][2].get<double>());
  EXPECT_DOUBLE_EQ(array["geometric_altitude"][2].get<double>(), 5000.0);
}

TEST_F(AtmosphereHttp, EnglishEqualsSiConverted) {
  auto c = server.client();
  const json si = body_json(c.Get("/v1/atmosphere?altitude=3048,9144&velocity=100"));
  const json en = body_json(c.Get("/v1/atmosphere?altitude=10000,30000&velocity=328.0839895013123&units=English"));
  // Table 2.2, from the definitions ft = 0.3048 m and lbf = 4.4482216152605 N
  // (the table's printed pressure and density factors are wrong from the 9th
  // figure: engine/include/aerocalc/constants.hpp).
  const double ft = 0.3048, lbf = 4.4482216152605;
  const std::vector<std::pair<std::string, double>> factors = {
      {"geometric_altitude", 1 / ft},            {"geopotential_altitude", 1 / ft},
      {"temperature", 1.8},                      {"pressure", ft * ft / lbf},
      {"density", ft * ft * ft * ft / lbf},      {"speed_of_sound", 1 / ft},
      {"dynamic_viscosity", ft * ft / lbf},      {"kinematic_viscosity", 1 / (ft * ft)},
      {"gravity", 1 / ft},                       {"theta", 1.0},
      {"delta", 1.0},                            {"sigma", 1.0},
      {"true_airspeed", 1 / ft},                 {"calibrated_airspeed", 1 / ft},
      {"equivalent_airspeed", 1 / ft},           {"mach", 1.0},
      {"dynamic_pressure", ft * ft / lbf}};
  for (const auto& [field, factor] : factors)
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(en[field][i].get<double>(), si[field][i].get<double>() * factor,
                  1e-12 * std::abs(si[field][i].get<double>() * factor) + 1e-300)
          << field;
  EXPECT_EQ(en["meta"]["units"], "English");
  EXPECT_DOUBLE_EQ(en["geometric_altitude"][0].get<double>(), 10000.0);  // exact round trip of the input
}

TEST_F(AtmosphereHttp, InversesRoundTrip) {
  auto c = server.client();
  const json forward = body_json(c.Get("/v1/atmosphere?altitude=1500,25000,60000&model=us1976"));
  json p = forward["pressure"], rho = forward["density"];
  const json from_p = body_json(post_json(c, "/v1/atmosphere", json{{"pressure", p}, {"model", "us1976"}}.dump()));
  const json from_rho = body_json(post_json(c, "/v1/atmosphere", json{{"density", rho}, {"model", "us1976"}}.dump()));
  for (int i = 0; i < 3; ++i) {
    const double h = forward["geometric_altitude"][i].get<double>();
    EXPECT_NEAR(from_p["geometric_altitude"][i].get<double>(), h, 1e-9 * h);
    EXPECT_NEAR(from_rho["geometric_altitude"][i].get<double>(), h, 1e-9 * h);
  }
}

TEST_F(AtmosphereHttp, ResponsesMatchTheirSchemaAndCarryMeta) {
  api::SchemaRegistry schemas;
  auto c = server.client();
  for (const char* query : {"/v1/atmosphere?altitude=0", "/v1/atmosphere?altitude=0,1000&velocity=50&length=2",
                            "/v1/atmosphere?pressure=500&units=English&model=us1976&velocity=300&velocity_type=calibrated"}) {
    auto r = c.Get(query);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << query << ": " << r->body;
    const json body = body_json(r);
    auto errors = schemas.validate("atmosphere_response", body);
    EXPECT_TRUE(errors.empty()) << query << ": " << (errors.empty() ? "" : errors[0].pointer + " " + errors[0].message);
    EXPECT_EQ(r->get_header_value("X-Engine-Version"), body["meta"]["engine_version"].get<std::string>());
    EXPECT_FALSE(r->get_header_value("X-Request-Id").empty());
    EXPECT_NE(std::find(body["meta"]["equations"].begin(), body["meta"]["equations"].end(), "H 2.26"),
              body["meta"]["equations"].end());
  }
}

TEST_F(AtmosphereHttp, ReynoldsAndAirspeedsAtSeaLevel) {
  auto c = server.client();
  const json b = body_json(c.Get("/v1/atmosphere?altitude=0&velocity=100&length=1.5"));
  EXPECT_NEAR(b["calibrated_airspeed"].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(b["equivalent_airspeed"].get<double>(), 100.0, 1e-9);
  const double re = b["density"].get<double>() * 100.0 * 1.5 / b["dynamic_viscosity"].get<double>();
  EXPECT_NEAR(b["reynolds_number"].get<double>(), re, 1e-9 * re);  // H 2.20
  EXPECT_NEAR(b["mach"].get<double>(), 100.0 / b["speed_of_sound"].get<double>(), 1e-12);
}

TEST_F(AtmosphereHttp, CsvHasHeaderWithUnitsAndOneRowPerAltitude) {
  auto c = server.client();
  auto r = c.Get("/v1/atmosphere?altitude=0,1000,2000&units=English", {{"Accept", "text/csv"}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/csv", 0), 0u);
  std::istringstream lines(r->body);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("geometric_altitude [ft],geopotential_altitude [ft],temperature [R],", 0), 0u) << header;
  int rows = 0;
  while (std::getline(lines, line))
    if (!line.empty() && line != "\r") ++rows;
  EXPECT_EQ(rows, 3);
  auto json_r = c.Get("/v1/atmosphere?altitude=0,1000,2000&units=English");
  EXPECT_NE(json_r->get_header_value("ETag"), r->get_header_value("ETag"));  // another representation
}

TEST_F(AtmosphereHttp, HundredThousandAltitudesAnswerInOrder) {
  json altitudes = json::array();
  for (int i = 0; i < 100000; ++i) altitudes.push_back(-4000.0 + 0.5 * i);
  auto c = server.client();
  auto r = post_json(c, "/v1/atmosphere", json{{"altitude", altitudes}}.dump());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 500);
  const json b = body_json(r);
  ASSERT_EQ(b["temperature"].size(), 100000u);
  EXPECT_DOUBLE_EQ(b["geometric_altitude"][99999].get<double>(), -4000.0 + 0.5 * 99999);
}

}  // namespace
}  // namespace aerocalc::testing
