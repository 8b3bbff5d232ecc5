#include "support/makehuman_bodies.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <string>

#include "io/mesh_io.h"
#include "io/target_format.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

constexpr int64_t kBaseVertexCount = 19158;  // all of base.obj; the body is its first 13,380

std::string macro_dir() { return shared_dir() + "/data/makehuman-hm08/targets/macrodetails/"; }

// Weights of the anchors (min, average, max) at 0, 0.5, 1 for a value in [0, 1].
std::array<double, 3> hat3(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return {std::max(0.0, 1.0 - 2.0 * x), 1.0 - std::abs(2.0 * x - 1.0), std::max(0.0, 2.0 * x - 1.0)};
}

// Targets are read once per process and restricted to body vertices.
const io::MorphTarget& body_target(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, io::MorphTarget> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  io::MorphTarget t = io::read_target(macro_dir() + name, kBaseVertexCount);
  const auto n_body = static_cast<int32_t>(makehuman_base_body().V.rows());
  const auto keep = static_cast<Eigen::Index>(
      std::lower_bound(t.index.begin(), t.index.end(), n_body) - t.index.begin());
  t.index.resize(static_cast<std::size_t>(keep));
  t.delta.conservativeResize(keep, 3);
  return cache.emplace(name, std::move(t)).first->second;
}

void add_target(MatrixX3d& V, const std::string& name, double c) {
  if (c == 0.0) return;
  const io::MorphTarget& t = body_target(name);
  for (std::size_t k = 0; k < t.index.size(); ++k)
    V.row(t.index[k]) += c * t.delta.row(static_cast<Eigen::Index>(k));
}

}  // namespace

const TriMesh& makehuman_base_body() {
  static const TriMesh body = [] {
    io::ReadOptions options;
    options.group = "body";
    return io::read_mesh(makehuman_base_obj(), options);
  }();
  return body;
}

MatrixX3d makehuman_body(const MakehumanMacro& m) {
  MatrixX3d V = makehuman_base_body().V;
  const std::array<const char*, 2> genders = {"female", "male"};
  const std::array<double, 2> gw = {1.0 - m.gender, m.gender};
  const std::array<std::pair<const char*, double>, 3> races = {
      {{"african", m.african}, {"asian", m.asian}, {"caucasian", m.caucasian}}};
  const std::array<const char*, 3> levels = {"min", "average", "max"};
  const auto mw = hat3(m.muscle), ww = hat3(m.weight);
  for (int g = 0; g < 2; ++g) {
    for (const auto& [race, share] : races)
      add_target(V, std::string(race) + "-" + genders[g] + "-young.target", share * gw[g]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        add_target(V,
                   std::string("universal-") + genders[g] + "-young-" + levels[a] + "muscle-" +
                       levels[b] + "weight.target",
                   gw[g] * mw[a] * ww[b]);
  }
  return V;
}

std::vector<MatrixX3d> makehuman_bodies(int k) {
  std::vector<MatrixX3d> out;
  out.reserve(static_cast<std::size_t>(std::max(k, 0)));
  // Additive-recurrence (golden-ratio) sequences spread the macros without clustering.
  const std::array<double, 4> step = {0.6180339887, 0.7548776662, 0.5698402910, 0.4655712319};
  for (int i = 0; i < k; ++i) {
    auto frac = [&](int d) { return std::fmod(0.5 + (i + 1) * step[d], 1.0); };
    MakehumanMacro m;
    m.gender = frac(0);
    m.muscle = 0.15 + 0.7 * frac(1);
    m.weight = 0.15 + 0.7 * frac(2);
    const double a = frac(3), rest = 1.0 - a;
    m.african = a;
    m.asian = rest * (1.0 - m.gender * 0.5);
    m.caucasian = 1.0 - m.african - m.asian;
    out.push_back(makehuman_body(m));
  }
  return out;
}

}  // namespace mnk::test
