// The items of ../shared/docs/anthropometry.md that have an ANSUR II column (directly or
// derived), with their ISO 20685-1 class and maximum allowable error. The item ids are the
// measurement engine's item ids.
#pragma once

#include <string>
#include <vector>

#include "io/ansur_table.h"

namespace mnk::population {

struct AnsurItem {
  std::string id;         // e.g. "hip_circumference"
  std::string unit;       // "mm" or "kg"
  std::string iso_class;  // "large girth", ...; "-" for weight
  double iso_limit;       // ISO 20685-1 limit in `unit`; 0 when the item has none (weight)
  std::string source;     // how the value comes from ANSUR II, e.g. "buttockcircumference"
};

// The 25 measured items with an ANSUR II value (gender and age are conditioning variables;
// armscye circumference and chest girth at scye have no ANSUR II column).
const std::vector<AnsurItem>& ansur_items();

// The index of an item id in ansur_items(); NotFoundError when there is none.
std::size_t ansur_item_index(const std::string& id);

// The subject's value of every item of ansur_items(), in the item's unit: derived items
// (spine_to_shoulder = sleevelengthspinewrist - sleeveoutseam, spine_to_elbow = that +
// shoulderelbowlength) computed, weight converted from kg x 10 to kg.
std::vector<double> ansur_item_values(const io::AnsurTable& table, const io::AnsurSubject& s);

}  // namespace mnk::population
