#pragma once
// The one way the readers of JSON files (the MakeHuman rig and skin weights) parse them: the whole
// text with nlohmann/json, a top level that must be an object, and a ParseError that names the
// source and the byte where the JSON is broken.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace mnk::io {

nlohmann::json parse_json_object(std::string_view text, const std::string& source);

}  // namespace mnk::io
