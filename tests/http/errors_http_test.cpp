// SPDX-License-Identifier: MIT
// Bad input of every kind gets problem+json with a pointer, never a 500, and
// the server keeps serving correctly after each one.
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include "http_helpers.hpp"

namespace aerocalc::testing {
namespace {

class ErrorsHttp : public ::testing::Test {
 protected:
  TempDir dir;
  ServerProcess server{dir.file("aerocalc.db")};

  json post(const std::string& body, int status, const std::string& pointer = "<none>") {
    auto c = server.client();
    json doc = expect_problem(post_json(c, "/v1/atmosphere", body), status, pointer);
    expect_still_serving(server);
    return doc;
  }
  json get(const std::string& query, int status, const std::string& pointer = "<none>") {
    auto c = server.client();
    json doc = expect_problem(c.Get(("/v1/atmosphere?" + query).c_str()), status, pointer);
    expect_still_serving(server);
    return doc;
  }
};

TEST_F(ErrorsHttp, MalformedJsonIs400) {
  post(R"({"altitude": 1000)", 400);
  post(R"({"altitude": })", 400);
  post("not json at all", 400);
  post("", 400);
}

TEST_F(ErrorsHttp, NanAndInfinityAreRefusedWithAReason) {
  EXPECT_NE(post(R"({"altitude": NaN})", 400)["detail"].get<std::string>().find("NaN"), std::string::npos);
  post(R"({"altitude": Infinity})", 400);
  post(R"({"altitude": -Infinity})", 400);
  post(R"({"altitude": 1e999})", 400);
  get("altitude=nan", 422, "/altitude");
  get("altitude=inf", 422, "/altitude");
  get("altitude=1,1e400", 422, "/altitude");
}

TEST_F(ErrorsHttp, WrongTypesPointAtTheField) {
  post(R"({"altitude": "1000"})", 422, "/altitude");
  post(R"({"altitude": [0, "x", 2]})", 422, "/altitude/1");
  post(R"({"altitude": 0, "units": 5})", 422, "/units");
  post(R"({"altitude": 0, "temperature_offset": [1]})", 422, "/temperature_offset");
  post(R"({"altitude": true})", 422, "/altitude");
  post(R"({"altitude": null})", 422, "/altitude");
  post(R"([1000])", 422, "");
  get("altitude=abc", 422, "/altitude");
}

TEST_F(ErrorsHttp, MissingAndUnknownFieldsAreNamed) {
  post(R"({})", 422, "");
  json d = post(R"({"altitdue": 1000})", 422, "/altitdue");
  EXPECT_NE(d.dump().find("Did you mean 'altitude'"), std::string::npos) << d.dump();
  post(R"({"altitude": 0, "modle": "us1976"})", 422, "/modle");
  post(R"({"altitude": 0, "pressure": 100})", 422, "");
  get("altitude=0&foo=1", 422, "/foo");
  post(R"({"altitude": 0, "length": 1})", 422, "/length");
}

TEST_F(ErrorsHttp, OutOfRangeAndImpossibleValues) {
  post(R"({"altitude": 95000})", 422, "/altitude");
  post(R"({"altitude": -6000})", 422, "/altitude");
  post(R"({"altitude": [0, 1000, 92000, 5]})", 422, "/altitude/2");
  post(R"({"altitude": 87000, "model": "us1976"})", 422, "/altitude");
  post(R"({"altitude": 0, "temperature_offset": -300})", 422, "/temperature_offset");
  post(R"({"pressure": -5})", 422, "/pressure");
  post(R"({"pressure": 0})", 422, "/pressure");
  post(R"({"pressure": 200000})", 422, "/pressure");
  post(R"({"density": [1.0, -1]})", 422, "/density/1");
  post(R"({"altitude": 0, "velocity": -1})", 422, "/velocity");
  post(R"({"altitude": 0, "velocity": 10, "length": 0})", 422, "/length");
  post(R"({"altitude": 0, "units": "Metric"})", 422, "/units");
  post(R"({"altitude": 0, "model": "icao"})", 422, "/model");
  post(R"({"altitude": [0, 1], "velocity": [1, 2, 3]})", 422, "/velocity");
  const json english = post(R"({"altitude": 400000, "units": "English"})", 422, "/altitude");
  EXPECT_NE(english.dump().find("SI units"), std::string::npos) << english.dump();
}

TEST_F(ErrorsHttp, EmptyAndOverLimitArrays) {
  post(R"({"altitude": []})", 422, "/altitude");
  std::string many = "[";
  for (int i = 0; i <= 100000; ++i) many += (i ? ",0" : "0");
  post(R"({"altitude": )" + many + "]}", 422, "/altitude");
}

TEST_F(ErrorsHttp, DeeplyNestedBodyIs400NotACrash) {
  // 400,000 levels fit in 1 MiB; recursion over them once crashed the server.
  post(std::string(400000, '[') + std::string(400000, ']'), 400);
  post(R"({"altitude": )" + std::string(200000, '[') + std::string(200000, ']') + "}", 400);
  post(R"({"altitude": )" + std::string(65, '[') + "0" + std::string(65, ']') + "}", 400);
  post(R"({"altitude": [[0]]})", 422, "/altitude/0");  // shallow nesting is a type error, not a parse error
}

TEST_F(ErrorsHttp, TwoMebibyteBodyIs413) {
  std::string body = R"({"altitude": [)" + std::string(2 << 20, ' ') + "0]}";
  post(body, 413);
}

TEST_F(ErrorsHttp, WrongMethodIs405WithAllow) {
  auto c = server.client();
  auto r = c.Delete("/v1/atmosphere");
  expect_problem(r, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "GET, HEAD, POST");
  expect_problem(c.Post("/healthz", "{}", "application/json"), 405);
  expect_problem(c.Put("/v1/atmosphere", "{}", "application/json"), 405);
  expect_still_serving(server);
}

TEST_F(ErrorsHttp, UnknownRouteIs404) {
  auto c = server.client();
  expect_problem(c.Get("/v1/nothing-here"), 404);
  expect_problem(c.Get("/v1/schemas/no_such_schema"), 404);
  expect_still_serving(server);
}

TEST_F(ErrorsHttp, WrongContentTypeIs415) {
  auto c = server.client();
  expect_problem(c.Post("/v1/atmosphere", R"({"altitude":0})", "text/plain"), 415);
  expect_problem(c.Post("/v1/atmosphere", "altitude=0", "application/x-www-form-urlencoded"), 415);
  expect_still_serving(server);
}

TEST_F(ErrorsHttp, GarbageOnTheSocketDoesNotHurtTheServer) {
  for (const std::string& junk : {std::string("GARBAGE\r\n\r\n"), std::string("GET / HTTP/9.9\r\n\r\n"),
                                  std::string(100000, 'A') + "\r\n\r\n", std::string("\0\1\2\3", 4)}) {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(server.port()));
    inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
    ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    (void)!write(fd, junk.data(), junk.size());
    shutdown(fd, SHUT_WR);
    char buffer[4096];
    while (read(fd, buffer, sizeof buffer) > 0) {
    }
    close(fd);
    expect_still_serving(server);
  }
}

TEST_F(ErrorsHttp, NoBadRequestEverCausesA500) {
  const std::vector<std::string> bodies = {
      R"({"altitude": 1e308})", R"({"altitude": -1e308})", R"({"altitude": 5e-324})", R"({"altitude": 0, "velocity": 1e308})",
      R"({"altitude": 0, "velocity": 1e308, "velocity_type": "calibrated"})",
      R"({"altitude": 0, "velocity": 1e308, "velocity_type": "equivalent", "length": 1e308})",
      R"({"density": 1e-300})", R"({"density": 1e300})", R"({"pressure": 5e-324})",
      R"({"altitude": 0, "temperature_offset": 100, "velocity": 0})", R"({"altitude": 0, "units": "English", "velocity": 1e300})",
      R"({"altitude": {"a": 1}})", R"({"altitude": [[1]]})", R"("just a string")", R"(null)", R"(12)",
      R"({"altitude": 0, "altitude": 1})", R"({"\u0000": 1})", "{\"altitude\": 0, \"units\": \"\xff\xfe\"}"};
  auto c = server.client();
  for (const auto& body : bodies) {
    auto r = post_json(c, "/v1/atmosphere", body);
    ASSERT_TRUE(r) << body;
    EXPECT_LT(r->status, 500) << body << " -> " << r->body;
    EXPECT_NE(r->status, 0);
  }
  expect_still_serving(server);
}

}  // namespace
}  // namespace aerocalc::testing
