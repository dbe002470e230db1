// SPDX-License-Identifier: MIT
#include "tabular.hpp"

#include <algorithm>
#include <charconv>

namespace aerocalc::api {

void put_columns(nlohmann::json& body, const std::vector<Column>& columns, UnitSystem system, bool as_array) {
  for (const auto& column : columns) {
    std::vector<double> values(column.si_values.size());
    std::transform(column.si_values.begin(), column.si_values.end(), values.begin(),
                   [&](double v) { return from_si(v, column.quantity, system); });
    if (as_array) body[column.name] = std::move(values);
    else body[column.name] = values.empty() ? 0.0 : values.front();
  }
}

namespace {
void append_number(std::string& out, double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round-trip form
  out.append(buffer, ec == std::errc() ? end : buffer);
}
}  // namespace

std::string columns_to_csv(const nlohmann::json& body, const std::vector<std::pair<std::string, Quantity>>& names,
                           UnitSystem system) {
  std::vector<std::pair<std::string, const nlohmann::json*>> present;
  std::string out;
  for (const auto& [name, quantity] : names) {
    auto it = body.find(name);
    if (it == body.end()) continue;
    out += present.empty() ? "" : ",";
    out += name;
    if (auto unit = unit_symbol(quantity, system); !unit.empty()) out += " [" + unit + "]";
    present.emplace_back(name, &*it);
  }
  out += "\r\n";
  std::size_t rows = 0;
  for (const auto& [_, value] : present) rows = std::max<std::size_t>(rows, value->is_array() ? value->size() : 1);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < present.size(); ++c) {
      if (c) out += ',';
      const nlohmann::json& v = *present[c].second;
      append_number(out, v.is_array() ? v[r].get<double>() : v.get<double>());
    }
    out += "\r\n";
  }
  return out;
}

std::vector<double> as_vector(const nlohmann::json& value) {
  if (value.is_array()) return value.get<std::vector<double>>();
  return {value.get<double>()};
}

}  // namespace aerocalc::api
