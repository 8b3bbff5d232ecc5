// Scan landmarks as a CSV file: one `name,x,y,z` row per landmark, in the scan's file units
// (converted with the scan's units), with the template's landmark names (measure.h,
// mnk_template_landmark), read with the one CSV reader (io/csv_reader.h: RFC 4180 quoting).
// '#' lines and blank lines are skipped; a first row `name,x,y,z` is a header. Spaces around
// fields are allowed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace mnk::scan {

struct NamedPoint {
  std::string name;
  Eigen::Vector3d position;
};

inline constexpr std::size_t kMaxLandmarkRows = 10000;
inline constexpr std::size_t kMaxLandmarkName = 128;

// ParseError ("name:LINE:COLUMN: ...") for a row without four fields, a name that is empty, longer
// than kMaxLandmarkName or not printable, a coordinate that is not a finite number, a
// duplicate name, or more than kMaxLandmarkRows rows.
std::vector<NamedPoint> parse_landmark_csv(std::string_view text, std::string_view name);

}  // namespace mnk::scan
