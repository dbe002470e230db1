// SPDX-License-Identifier: MIT
#include "aerocalc/api/json_writer.hpp"

#include <charconv>
#include <cmath>

namespace aerocalc::api {
namespace {

using nlohmann::json;

void write_string(std::string& out, const std::string& s) {
  bool plain = true;
  for (unsigned char c : s)
    if (c < 0x20 || c == '"' || c == '\\' || c >= 0x80) {
      plain = false;
      break;
    }
  if (plain) {
    out += '"';
    out += s;
    out += '"';
    return;
  }
  out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  if (v == 0.0 && std::signbit(v)) {
    out += "-0.0";  // to_chars gives "-0", which parsers read as the integer 0
    return;
  }
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

namespace {

void write(std::string& out, const json& v) {
  switch (v.type()) {
    case json::value_t::object: {
      out += '{';
      bool first = true;
      for (const auto& [key, member] : v.items()) {
        if (!first) out += ',';
        first = false;
        write_string(out, key);
        out += ':';
        write(out, member);
      }
      out += '}';
      return;
    }
    case json::value_t::array: {
      out += '[';
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) out += ',';
        write(out, v[i]);
      }
      out += ']';
      return;
    }
    case json::value_t::number_float: append_json_number(out, v.get<double>()); return;
    case json::value_t::string: write_string(out, v.get_ref<const std::string&>()); return;
    default: out += v.dump(); return;  // integers, booleans, null
  }
}

// A generous guess of the text size, so appends rarely reallocate.
std::size_t estimate(const json& v) {
  if (v.is_array()) return v.empty() ? 2 : v.size() * (estimate(v[0]) + 1) + 2;
  if (v.is_object()) {
    std::size_t n = 2;
    for (const auto& [key, member] : v.items()) n += key.size() + 4 + estimate(member);
    return n;
  }
  return 24;
}

}  // namespace

std::string to_json_text(const json& value) {
  std::string out;
  out.reserve(estimate(value));
  write(out, value);
  return out;
}

void append_json(std::string& out, const json& value) { write(out, value); }

}  // namespace aerocalc::api
