// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerocalc/api/problem.hpp"

namespace aerocalc::api {

/// One failure as valijson reports it: the path ("<root>", "[altitude]",
/// "[3]") and its description.
struct RawSchemaError {
  std::vector<std::string> context;
  std::string description;
};

/// Follow local "$ref"s ("#/definitions/x") from `node` within `root`;
/// nullptr when one does not resolve.
const nlohmann::json* resolve_local_ref(const nlohmann::json& root, const nlohmann::json* node);

/// Turn valijson's failures into JSON pointers and sentences a person can act
/// on, using the schema to say what was expected: wrapper failures ("failed
/// to validate item #3") are dropped in favour of the specific ones beneath.
std::vector<FieldError> describe_schema_errors(const nlohmann::json& schema,
                                               const nlohmann::json& instance,
                                               const std::vector<RawSchemaError>& raw,
                                               std::size_t max_errors);

}  // namespace aerocalc::api
