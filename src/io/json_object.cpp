#include "io/json_object.h"

#include "core/error.h"

namespace mnk::io {

nlohmann::json parse_json_object(std::string_view text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(source + ": byte " + std::to_string(e.byte) + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object()) throw ParseError(source + ": the top level is not a JSON object");
  return doc;
}

}  // namespace mnk::io
