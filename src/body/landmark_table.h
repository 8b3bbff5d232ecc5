// The text of src/body/landmarks.csv, compiled into the library (CMake turns the file into a
// string constant, so the table is project data and needs no file at run time).
#pragma once

#include <string_view>

namespace mnk::body {

std::string_view landmark_table_csv();

}  // namespace mnk::body
