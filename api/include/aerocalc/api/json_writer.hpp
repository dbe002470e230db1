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

}  // namespace aerocalc::api
