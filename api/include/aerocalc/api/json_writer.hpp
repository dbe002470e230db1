// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace aerocalc::api {

/// Compact JSON text of `value`, with numbers in their shortest round-trip
/// form (std::to_chars). Several times faster than json::dump for large
/// numeric arrays, which dominate the cost of big responses
/// (bench/pipeline_bench.cpp). Object keys come out sorted (nlohmann's map);
/// strings are escaped as json::dump does, invalid UTF-8 replaced by U+FFFD;
/// a non-finite number (never produced on purpose) is written as null.
std::string to_json_text(const nlohmann::json& value);

/// Append the JSON text of `value` to `out` (as to_json_text).
void append_json(std::string& out, const nlohmann::json& value);

/// Append a number as to_json_text writes it (shortest round trip, -0.0, null if not finite).
void append_json_number(std::string& out, double value);

}  // namespace aerocalc::api
