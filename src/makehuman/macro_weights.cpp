#include "makehuman/macro_weights.h"

#include <array>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::makehuman {
namespace {

// Category anchors of each slider, as in the target file names.
const std::array<double, 4> kAgeAnchors = {0.0, 0.1875, 0.5, 1.0};
const std::array<const char*, 4> kAgeNames = {"baby", "child", "young", "old"};
const std::array<double, 4> kAgeYears = {1.0, 11.0, 25.0, 90.0};
const std::array<double, 3> kLevelAnchors = {0.0, 0.5, 1.0};
const std::array<const char*, 3> kLevelNames = {"min", "average", "max"};
const std::array<const char*, 2> kGenderNames = {"female", "male"};
const std::array<const char*, 3> kRaceNames = {"african", "asian", "caucasian"};

// Hat-function weights of `v` over increasing anchors: the two anchors around v share 1.
template <std::size_t N>
std::array<double, N> hat_weights(double v, const std::array<double, N>& anchors) {
  std::array<double, N> w{};
  for (std::size_t k = 0; k + 1 < N; ++k) {
    if (v <= anchors[k + 1] || k + 2 == N) {
      const double t = (v - anchors[k]) / (anchors[k + 1] - anchors[k]);
      w[k] = 1.0 - t;
      w[k + 1] = t;
      return w;
    }
  }
  return w;
}

double piecewise_linear(double x, const std::array<double, 4>& from, const std::array<double, 4>& to) {
  for (std::size_t k = 0; k + 1 < from.size(); ++k)
    if (x <= from[k + 1] || k + 2 == from.size())
      return to[k] + (x - from[k]) * (to[k + 1] - to[k]) / (from[k + 1] - from[k]);
  return to.back();
}

void check_unit(double v, const char* name) {
  if (!(v >= 0.0 && v <= 1.0))
    throw RangeError(std::string("macro variable ") + name + " = " + std::to_string(v) +
                     " is outside [0, 1]");
}

std::string body_key(std::size_t g, std::size_t a, std::size_t mu, std::size_t we) {
  return std::string(kGenderNames[g]) + "-" + kAgeNames[a] + "-" + kLevelNames[mu] + "muscle-" +
         kLevelNames[we] + "weight";
}

}  // namespace

void check_macro(const MacroParams& m) {
  check_unit(m.gender, "gender");
  check_unit(m.age, "age");
  check_unit(m.muscle, "muscle");
  check_unit(m.weight, "weight");
  check_unit(m.height, "height");
  check_unit(m.proportions, "proportions");
  check_unit(m.african, "african");
  check_unit(m.asian, "asian");
  check_unit(m.caucasian, "caucasian");
  const double sum = m.african + m.asian + m.caucasian;
  if (std::abs(sum - 1.0) > 1e-6)
    throw RangeError("ethnic shares african + asian + caucasian = " + std::to_string(sum) +
                     ", they must sum to 1");
}

double age_slider_from_years(double years) {
  if (!(years >= kAgeYears.front() && years <= kAgeYears.back()))
    throw RangeError("age " + std::to_string(years) + " years is outside [1, 90]");
  return piecewise_linear(years, kAgeYears, kAgeAnchors);
}

double age_years_from_slider(double slider) {
  check_unit(slider, "age");
  return piecewise_linear(slider, kAgeAnchors, kAgeYears);
}

std::vector<WeightedTarget> macro_targets(const MacroParams& m) {
  check_macro(m);
  const std::array<double, 2> wg = {1.0 - m.gender, m.gender};
  const auto wa = hat_weights(m.age, kAgeAnchors);
  const auto wm = hat_weights(m.muscle, kLevelAnchors);
  const auto ww = hat_weights(m.weight, kLevelAnchors);
  const std::array<double, 3> wr = {m.african, m.asian, m.caucasian};
  // Signed distance of a slider from neutral picks the lower or the upper target family.
  const double hs = 2.0 * std::abs(m.height - 0.5);
  const char* hname = m.height < 0.5 ? "minheight" : "maxheight";
  const double ps = 2.0 * std::abs(m.proportions - 0.5);
  const char* pname = m.proportions < 0.5 ? "uncommonproportions" : "idealproportions";

  std::vector<WeightedTarget> out;
  for (std::size_t g = 0; g < 2; ++g) {
    for (std::size_t a = 0; a < 4; ++a) {
      const double ga = wg[g] * wa[a];
      if (ga == 0.0) continue;
      for (std::size_t r = 0; r < 3; ++r)
        if (wr[r] != 0.0)
          out.push_back({std::string("macrodetails/") + kRaceNames[r] + "-" + kGenderNames[g] + "-" +
                             kAgeNames[a], wr[r] * ga});
      for (std::size_t mu = 0; mu < 3; ++mu) {
        for (std::size_t we = 0; we < 3; ++we) {
          const double body = ga * wm[mu] * ww[we];
          if (body == 0.0) continue;
          const std::string key = body_key(g, a, mu, we);
          out.push_back({"macrodetails/universal-" + key, body});
          if (hs != 0.0) out.push_back({"macrodetails/height/" + key + "-" + hname, body * hs});
          // The data have no proportions targets for babies.
          if (ps != 0.0 && a != 0)
            out.push_back({"macrodetails/proportions/" + key + "-" + pname, body * ps});
        }
      }
    }
  }
  return out;
}

std::vector<std::string> all_macro_target_names(double min_age_years) {
  std::vector<std::string> names;
  const std::size_t first_age = min_age_years < kAgeYears[1] ? 0 : 1;
  for (std::size_t g = 0; g < 2; ++g) {
    for (std::size_t a = first_age; a < 4; ++a) {
      for (const char* r : kRaceNames)
        names.push_back(std::string("macrodetails/") + r + "-" + kGenderNames[g] + "-" + kAgeNames[a]);
      for (std::size_t mu = 0; mu < 3; ++mu) {
        for (std::size_t we = 0; we < 3; ++we) {
          const std::string key = body_key(g, a, mu, we);
          names.push_back("macrodetails/universal-" + key);
          names.push_back("macrodetails/height/" + key + "-minheight");
          names.push_back("macrodetails/height/" + key + "-maxheight");
          if (a != 0) {
            names.push_back("macrodetails/proportions/" + key + "-uncommonproportions");
            names.push_back("macrodetails/proportions/" + key + "-idealproportions");
          }
        }
      }
    }
  }
  return names;
}

}  // namespace mnk::makehuman
