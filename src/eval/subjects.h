// ANSUR II subjects as the evaluation sees them: every item of measure::standard_items() with
// the subject's real value (NaN for items without an ANSUR II value: gender, armscye
// circumference, chest girth at scye).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "io/ansur_table.h"

namespace mnk::eval {

enum class Genders { Both = 0, Female = 1, Male = 2 };

struct Subject {
  int64_t id = 0;
  bool male = false;
  Eigen::VectorXd truth;  // per standard item; age in years, weight in kg, the rest in mm
};

// The standard item indices with a real value to compare against, gender excluded (age is
// one of them: it can be given, but it is not a body dimension).
const std::vector<int>& known_items();
// known_items() without age: the items errors are reported for.
const std::vector<int>& body_items();
int age_item();
int gender_item();

// The subject's truth vector (population::ansur_item_values mapped onto standard_items()).
Subject make_subject(const io::AnsurTable& table, const io::AnsurSubject& s);

// The subjects of one split and gender choice, in table order. limit > 0 keeps `limit` of them
// spread evenly over the choice (the table lists men first, so the first N would all be men).
std::vector<Subject> split_subjects(const io::AnsurTable& table, const std::unordered_map<int64_t, io::Split>& split,
                                    io::Split which, std::size_t limit = 0, Genders genders = Genders::Both);

}  // namespace mnk::eval
