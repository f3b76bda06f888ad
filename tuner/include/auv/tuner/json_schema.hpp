#pragma once
/// @file json_schema.hpp
/// A small validator for the subset of JSON Schema (draft 2020-12) that auvtune's report schema
/// uses, and the report schema itself (schema/report.schema.json, compiled in).
///
/// Supported keywords: type, enum, const, required, properties, additionalProperties (bool or
/// schema), items, minItems, minimum, maximum, exclusiveMinimum, pattern, allOf, anyOf, oneOf,
/// if/then/else, $ref to "#/$defs/NAME"; the annotations $schema, $id, $comment, title,
/// description and default are ignored. Any other keyword is rejected when the schema is loaded,
/// so the schema cannot silently rely on a keyword this validator would skip.

#include <string>

namespace auv {

/// The first violation found: JSON path in the document (JSON Pointer, "" = root), the offending
/// value (compact JSON, truncated) and the rule it breaks.
struct SchemaViolation {
  std::string path;
  std::string value;
  std::string rule;
};

/// Validates the JSON text `document` against the JSON Schema text `schema`. Returns true when it
/// conforms; otherwise fills `*violation` (may be null). Throws std::invalid_argument if the schema
/// is malformed or uses an unsupported keyword, and ConfigError(document_name, ...) if the document
/// is not JSON.
bool ValidateJson(const std::string& schema, const std::string& document, const std::string& document_name,
                  SchemaViolation* violation);

/// The text of schema/report.schema.json as compiled into the tool.
const std::string& ReportSchemaText();

/// Validates a report against the report schema; throws ConfigError(file, path, value, rule) on the
/// first violation (malformed JSON included).
void ValidateReport(const std::string& report_text, const std::string& display_name);

}  // namespace auv
