// SPDX-License-Identifier: MIT
#include "aerocalc/api/api.hpp"

#include "aerocalc/error.hpp"
#include "aerocalc/version.hpp"
#include "aerocalc/api/json_writer.hpp"
#include "aerocalc/api/problem.hpp"
#include "route_families.hpp"
#include "tabular.hpp"

namespace aerocalc::api {
namespace {

using nlohmann::json;

// Split "/v1/schemas/{name}" or a request path into segments.
std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start < path.size()) {
    if (path[start] == '/') {
      ++start;
      continue;
    }
    auto end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    out.push_back(path.substr(start, end - start));
    start = end;
  }
  return out;
}

bool path_matches(std::string_view pattern, std::string_view path, PathParams& params) {
  auto want = segments(pattern);
  auto have = segments(path);
  if (want.size() != have.size()) return false;
  PathParams found;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (want[i].size() > 2 && want[i].front() == '{' && want[i].back() == '}')
      found[std::string(want[i].substr(1, want[i].size() - 2))] = std::string(have[i]);
    else if (want[i] != have[i])
      return false;
  }
  params = std::move(found);
  return true;
}

// Every number as a double, so 1000, 1000.0 and 1e3 key one cache entry.
json canonical(const json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_array()) {
    json out = json::array();
    for (const auto& v : value) out.push_back(canonical(v));
    return out;
  }
  if (value.is_object()) {
    json out = json::object();
    for (const auto& [k, v] : value.items()) out[k] = canonical(v);
    return out;
  }
  return value;
}

}  // namespace

Api::Api() {
  register_atmosphere_routes(*this);
  register_document_routes(*this);
}

void Api::add(Route route) { routes_.push_back(std::move(route)); }

const Route* Api::match(std::string_view method, std::string_view path, PathParams& params,
                        std::vector<std::string>& allowed) const {
  const std::string_view wanted = method == "HEAD" ? std::string_view("GET") : method;
  allowed.clear();
  for (const auto& route : routes_) {
    PathParams found;
    if (!path_matches(route.path, path, found)) continue;
    if (route.method == wanted) {
      params = std::move(found);
      return &route;
    }
    allowed.push_back(route.method);
    if (route.method == "GET") allowed.push_back("HEAD");
  }
  return nullptr;
}

json Api::prepare(const Route& route, json request) const {
  if (route.request_schema.empty()) return request;
  auto errors = schemas_.validate(route.request_schema, request);
  if (!errors.empty()) throw invalid_request(std::move(errors));
  schemas_.apply_defaults(route.request_schema, request);
  return request;
}

std::string Api::cache_key_material(const Route& route, const json& input, Format format) const {
  return route.name + '\n' + (format == Format::Csv ? "csv" : "json") + '\n' + to_json_text(canonical(input)) +
         '\n' + kEngineVersion;
}

std::string Api::render(const Route& route, const json& input, Format format) const {
  Computed computed;
  try {
    computed = route.compute(input);
  } catch (const aerocalc::Error& e) {
    // An engine error not pinned to an element by the handler: point at its field.
    const std::string pointer = e.field().empty() ? "" : "/" + pointer_token(e.field());
    throw invalid_request({{pointer, e.what()}});
  }
  auto& meta = computed.fields["meta"];
  meta["engine_version"] = kEngineVersion;
  if (input.contains("units")) meta["units"] = input["units"];
  if (format == Format::Csv && route.offers_csv) return render_csv(computed);
  return render_json(computed);
}

}  // namespace aerocalc::api
