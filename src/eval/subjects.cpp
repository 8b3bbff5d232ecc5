#include "eval/subjects.h"

#include <limits>

#include "core/error.h"
#include "measure/items.h"
#include "population/ansur_items.h"

namespace mnk::eval {
namespace {

int standard_index(const std::string& id) {
  const auto& items = measure::standard_items();
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].id == id) return static_cast<int>(k);
  throw NotFoundError("no standard item '" + id + "'");
}

// standard index of each population::ansur_items() entry
const std::vector<int>& ansur_to_standard() {
  static const std::vector<int> map = [] {
    std::vector<int> m;
    for (const auto& it : population::ansur_items()) m.push_back(standard_index(it.id));
    return m;
  }();
  return map;
}

}  // namespace

int age_item() {
  static const int k = standard_index("age");
  return k;
}
int gender_item() {
  static const int k = standard_index("gender");
  return k;
}

const std::vector<int>& known_items() {
  static const std::vector<int> items = [] {
    std::vector<bool> known(measure::standard_items().size(), false);
    known[static_cast<std::size_t>(age_item())] = true;
    for (int k : ansur_to_standard()) known[static_cast<std::size_t>(k)] = true;
    std::vector<int> out;
    for (std::size_t k = 0; k < known.size(); ++k)
      if (known[k]) out.push_back(static_cast<int>(k));
    return out;
  }();
  return items;
}

const std::vector<int>& body_items() {
  static const std::vector<int> items = [] {
    std::vector<int> out;
    for (int k : known_items())
      if (k != age_item()) out.push_back(k);
    return out;
  }();
  return items;
}

Subject make_subject(const io::AnsurTable& table, const io::AnsurSubject& s) {
  Subject out;
  out.id = s.id;
  out.male = s.male;
  out.truth = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(measure::standard_items().size()),
                                        std::numeric_limits<double>::quiet_NaN());
  out.truth[age_item()] = s.age_years;
  const auto values = population::ansur_item_values(table, s);
  const auto& map = ansur_to_standard();
  for (std::size_t k = 0; k < values.size(); ++k) out.truth[map[k]] = values[k];
  return out;
}

std::vector<Subject> split_subjects(const io::AnsurTable& table, const std::unordered_map<int64_t, io::Split>& split,
                                    io::Split which, std::size_t limit, Genders genders) {
  std::vector<const io::AnsurSubject*> chosen;
  for (const auto& s : table.subjects) {
    const auto it = split.find(s.id);
    if (it == split.end())
      throw InvalidInputError("ANSUR II subject " + std::to_string(s.id) + " is not in the split file");
    const bool gender_ok = genders == Genders::Both || (genders == Genders::Male) == s.male;
    if (it->second == which && gender_ok) chosen.push_back(&s);
  }
  std::vector<Subject> out;
  const std::size_t n = chosen.size();
  const std::size_t m = limit == 0 || limit > n ? n : limit;
  out.reserve(m);
  for (std::size_t i = 0; i < m; ++i) out.push_back(make_subject(table, *chosen[i * n / m]));
  return out;
}

}  // namespace mnk::eval
