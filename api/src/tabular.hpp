// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerocalc/api/units.hpp"

// Column-shaped results (one value per input element), written as JSON
// fields (scalars for a scalar request, arrays for an array request) or as
// CSV with a header row of names and units.
namespace aerocalc::api {

struct Column {
  std::string name;
  Quantity quantity;
  std::vector<double> si_values;  ///< one per row, SI units
};

/// Put each column into `body` as `name`: converted to `system`, an array
/// when `as_array`, else the single value.
void put_columns(nlohmann::json& body, const std::vector<Column>& columns, UnitSystem system, bool as_array);

/// CSV of the fields of `body` named in `names` (those present), rows in
/// order; header "name [unit]" using `quantities` for the units.
std::string columns_to_csv(const nlohmann::json& body, const std::vector<std::pair<std::string, Quantity>>& names,
                           UnitSystem system);

/// A request field that is a number or an array of numbers, as a vector.
std::vector<double> as_vector(const nlohmann::json& value);

}  // namespace aerocalc::api
