#include "population/ansur_items.h"

#include "core/error.h"

namespace mnk::population {
namespace {

std::vector<AnsurItem> make_items() {
  const double height = 4, girth_small = 4, breadth = 4, segment = 5, girth_large = 9, foot = 2, head = 2;
  return {
      {"ankle_circumference", "mm", "small girth", girth_small, "anklecircumference"},
      {"spine_to_shoulder", "mm", "segment length", segment, "sleevelengthspinewrist - sleeveoutseam"},
      {"spine_to_elbow", "mm", "segment length", segment,
       "sleevelengthspinewrist - sleeveoutseam + shoulderelbowlength"},
      {"arm_length_spine_wrist", "mm", "segment length", segment, "sleevelengthspinewrist"},
      {"arm_length_shoulder_wrist", "mm", "segment length", segment, "sleeveoutseam"},
      {"arm_length_shoulder_elbow", "mm", "segment length", segment, "shoulderelbowlength"},
      {"bizygomatic_breadth", "mm", "head", head, "bizygomaticbreadth"},
      {"chest_circumference", "mm", "large girth", girth_large, "chestcircumference"},
      {"crotch_height", "mm", "height", height, "crotchheight"},
      {"face_length", "mm", "head", head, "mentonsellionlength"},
      {"foot_length", "mm", "foot", foot, "footlength"},
      {"head_breadth", "mm", "head", head, "headbreadth"},
      {"head_circumference", "mm", "head", head, "headcircumference"},
      {"head_length", "mm", "head", head, "headlength"},
      {"hip_circumference", "mm", "large girth", girth_large, "buttockcircumference"},
      {"knee_height", "mm", "height", height, "kneeheightmidpatella"},
      {"neck_base_circumference", "mm", "small girth", girth_small, "neckcircumferencebase"},
      {"shoulder_breadth", "mm", "breadth", breadth, "bideltoidbreadth"},
      {"stature", "mm", "height", height, "stature"},
      {"thigh_circumference", "mm", "large girth", girth_large, "thighcircumference"},
      {"thumb_tip_reach", "mm", "segment length", segment, "thumbtipreach"},
      {"vertical_trunk_circumference", "mm", "large girth", girth_large, "verticaltrunkcircumferenceusa"},
      {"waist_front_length", "mm", "segment length", segment, "waistfrontlengthsitting"},
      {"weight", "kg", "-", 0, "weightkg / 10"},
      {"waist_circumference", "mm", "large girth", girth_large, "waistcircumference"},
  };
}

}  // namespace

const std::vector<AnsurItem>& ansur_items() {
  static const std::vector<AnsurItem> items = make_items();
  return items;
}

std::size_t ansur_item_index(const std::string& id) {
  const auto& items = ansur_items();
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].id == id) return k;
  throw NotFoundError("no ANSUR II item '" + id + "'");
}

std::vector<double> ansur_item_values(const io::AnsurTable& table, const io::AnsurSubject& s) {
  const double spine_wrist = table.value(s, "sleevelengthspinewrist");
  const double outseam = table.value(s, "sleeveoutseam");
  std::vector<double> out;
  for (const auto& item : ansur_items()) {
    if (item.id == "spine_to_shoulder") out.push_back(spine_wrist - outseam);
    else if (item.id == "spine_to_elbow") out.push_back(spine_wrist - outseam + table.value(s, "shoulderelbowlength"));
    else if (item.id == "weight") out.push_back(table.value(s, "weightkg") / 10.0);
    else out.push_back(table.value(s, item.source));
  }
  return out;
}

}  // namespace mnk::population
