// Pieces of `manikin generate` shared by the single-body and the batch mode.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "manikin/manikin.h"

namespace cli {

// The model path: --model if given, else $MANIKIN_MODEL, else the built-in default model.
std::string model_path(const std::string& option);

// Opens the model at `path` and checks that it holds a shape model; on failure prints why (and,
// for a missing file, how to build one) and returns NULL.
mnk_model* open_shape_model(const std::string& path);

// The model's size item ids ("age", "stature", ...).
std::vector<std::string> size_items(const mnk_model* model);

// "hip-circumference" -> "hip_circumference".
std::string dashes_to_underscores(std::string s);

// "female"/"male" (any case) -> MNK_GENDER_*; -1 otherwise.
int parse_gender(const std::string& s);
const char* gender_string(int gender);

// The requested-vs-achieved table of every item of a body (gender in the heading); `pose` (the
// posture and, seated, the seat report: pose_options.h) follows when it is not null.
void print_item_table(const mnk_body* body, const std::string& model, const std::string& output,
                      const nlohmann::ordered_json& pose = nullptr);
void print_item_json(const mnk_body* body, const std::string& model, const std::string& output,
                     const nlohmann::ordered_json& pose = nullptr);

}  // namespace cli
