// SPDX-License-Identifier: MIT
#include "aerocalc/api/schemas.hpp"

#include <algorithm>
#include <stdexcept>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "aerocalc/api/embedded_schemas.hpp"
#include "schema_messages.hpp"

namespace aerocalc::api {

struct SchemaRegistry::Entry {
  std::string name;
  nlohmann::json document;
  valijson::Schema schema;
};

SchemaRegistry::SchemaRegistry() {
  for (const auto& embedded : embedded_schemas()) {
    auto entry = std::make_unique<Entry>();
    entry->name = std::string(embedded.name);
    try {
      entry->document = nlohmann::json::parse(embedded.text);
      valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
      valijson::adapters::NlohmannJsonAdapter adapter(entry->document);
      parser.populateSchema(adapter, entry->schema);
    } catch (const std::exception& e) {
      throw std::logic_error("schema '" + entry->name + "' is invalid: " + e.what());
    }
    entries_.push_back(std::move(entry));
  }
}

SchemaRegistry::~SchemaRegistry() = default;

const SchemaRegistry::Entry* SchemaRegistry::find(std::string_view name) const {
  for (const auto& e : entries_)
    if (e->name == name) return e.get();
  return nullptr;
}

std::vector<std::string> SchemaRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e->name);
  std::sort(out.begin(), out.end());
  return out;
}

const nlohmann::json* SchemaRegistry::document(std::string_view name) const {
  const Entry* e = find(name);
  return e ? &e->document : nullptr;
}

std::vector<FieldError> SchemaRegistry::validate(std::string_view name, const nlohmann::json& instance,
                                                 std::size_t max_errors) const {
  const Entry* e = find(name);
  if (!e) throw std::logic_error("no schema named '" + std::string(name) + "'");
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(instance);
  if (validator.validate(e->schema, target, &results)) return {};
  std::vector<RawSchemaError> raw;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) raw.push_back({error.context, error.description});
  return describe_schema_errors(e->document, instance, raw, max_errors);
}

namespace {

const nlohmann::json* resolve_ref(const nlohmann::json& root, const nlohmann::json* node) {
  for (int depth = 0; node && node->is_object() && node->contains("$ref") && depth < 16; ++depth) {
    const std::string ref = (*node)["$ref"].get<std::string>();
    if (ref.rfind("#", 0) != 0) return nullptr;
    try {
      node = &root.at(nlohmann::json::json_pointer(ref.substr(1)));
    } catch (const std::exception&) {
      return nullptr;
    }
  }
  return node;
}

void fill_defaults(const nlohmann::json& root, const nlohmann::json& schema, nlohmann::json& instance) {
  const nlohmann::json* node = resolve_ref(root, &schema);
  if (!node || !node->is_object() || !instance.is_object()) return;
  auto props = node->find("properties");
  if (props == node->end()) return;
  for (const auto& [key, sub] : props->items()) {
    const nlohmann::json* prop = resolve_ref(root, &sub);
    if (!prop || !prop->is_object()) continue;
    if (!instance.contains(key)) {
      if (auto def = prop->find("default"); def != prop->end()) instance[key] = *def;
    } else if (instance[key].is_object()) {
      fill_defaults(root, *prop, instance[key]);
    }
  }
}

}  // namespace

void SchemaRegistry::apply_defaults(std::string_view name, nlohmann::json& instance) const {
  const Entry* e = find(name);
  if (!e) throw std::logic_error("no schema named '" + std::string(name) + "'");
  fill_defaults(e->document, e->document, instance);
}

}  // namespace aerocalc::api
