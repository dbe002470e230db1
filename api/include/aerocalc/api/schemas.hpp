// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerocalc/api/problem.hpp"

namespace aerocalc::api {

/// The JSON Schemas compiled into the binary (schemas/*.json), parsed once,
/// with validation that reports each failure as a JSON pointer and a sentence
/// a person can act on. Thread-safe after construction.
class SchemaRegistry {
 public:
  /// Parses every embedded schema. Throws std::logic_error if one is not a
  /// valid schema (a build defect, caught by the tests).
  SchemaRegistry();
  ~SchemaRegistry();
  SchemaRegistry(const SchemaRegistry&) = delete;
  SchemaRegistry& operator=(const SchemaRegistry&) = delete;

  std::vector<std::string> names() const;
  /// The schema document, or nullptr when there is none of that name.
  const nlohmann::json* document(std::string_view name) const;

  /// Validate `instance` against schema `name`; empty when valid. At most
  /// `max_errors` are returned, most specific first.
  std::vector<FieldError> validate(std::string_view name, const nlohmann::json& instance,
                                   std::size_t max_errors = 20) const;

  /// Fill in every absent property that the schema gives a "default" for
  /// (recursively through "properties" of nested objects).
  void apply_defaults(std::string_view name, nlohmann::json& instance) const;

 private:
  struct Entry;
  std::vector<std::unique_ptr<Entry>> entries_;
  const Entry* find(std::string_view name) const;
};

}  // namespace aerocalc::api
