// The tape on MakeHuman bodies other than the template: the kind of bodies the population fit
// will measure by the thousand (base + macro targets, same topology). A grid of 108 bodies:
// gender x age (young, old) x muscle x weight (min, average, max) x race (african, asian,
// caucasian). Every item must come out Ok, except torso girths of bodies whose arms touch the
// chest, which must say so (LoopOutsideRegion) rather than include the arm.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "body/template.h"
#include "io/target_format.h"
#include "measure/tape.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;

class Bodies {
 public:
  explicit Bodies(const mnk::body::Template& t) : t_(t) {}
  mnk::MatrixX3d make(const std::vector<std::string>& targets) {
    // Base positions in base.obj units (decimetres), plus the offsets, then the frame map.
    mnk::MatrixX3d V = t_.mesh.V;
    V.col(1).array() -= t_.y_shift;
    V /= t_.scale;
    for (const auto& name : targets) {
      const auto& target = get(name);
      for (std::size_t k = 0; k < target.index.size(); ++k)
        if (target.index[k] < V.rows()) V.row(target.index[k]) += target.delta.row(static_cast<Eigen::Index>(k));
    }
    return mnk::body::to_body_frame(V, t_);
  }

 private:
  const mnk::io::MorphTarget& get(const std::string& name) {
    auto it = cache_.find(name);
    if (it != cache_.end()) return it->second;
    const std::string dir = mnk::test::shared_dir() + "/data/makehuman-hm08/targets/macrodetails/";
    return cache_[name] = mnk::io::read_target(dir + name, 19158);
  }
  const mnk::body::Template& t_;
  std::map<std::string, mnk::io::MorphTarget> cache_;
};

TEST(MakeHumanBodies, AGridOfMacroVariationsMeasures) {
  const auto t = mnk::body::load_template(mnk::test::shared_dir());
  const Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  Bodies bodies(t);
  int n = 0, merged = 0;
  for (std::string g : {"female", "male"})
    for (std::string a : {"young", "old"})
      for (std::string m : {"minmuscle", "averagemuscle", "maxmuscle"})
        for (std::string w : {"minweight", "averageweight", "maxweight"})
          for (std::string race : {"african", "asian", "caucasian"}) {
            const std::string body = g + " " + a + " " + m + " " + w + " " + race;
            const auto r = tape.measure(bodies.make({race + "-" + g + "-" + a + ".target",
                                                     "universal-" + g + "-" + a + "-" + m + "-" + w + ".target"}));
            ++n;
            for (std::size_t k = 0; k < r.results.size(); ++k) {
              const auto& item = tape.items()[r.items[k]];
              const auto& res = r.results[k];
              if (item.def.kind == Kind::Conditioning || res.status == ItemStatus::Ok) continue;
              const bool torso = item.id == "chest_circumference" || item.id == "chest_girth_at_scye";
              if (torso && res.status == ItemStatus::LoopOutsideRegion && w == "maxweight") {
                ++merged;
                std::printf("%s: %s: %s\n", body.c_str(), item.id.c_str(), res.message.c_str());
              } else {
                ADD_FAILURE() << body << ": " << item.id << ": " << item_status_name(res.status) << ": " << res.message;
              }
            }
          }
  std::printf("%d bodies, %d torso girths refused because an arm touches the chest\n", n, merged);
  EXPECT_EQ(n, 108);
  EXPECT_LE(merged, 10);
}

TEST(MakeHumanBodies, HeavierBodiesMeasureLarger) {
  const auto t = mnk::body::load_template(mnk::test::shared_dir());
  const Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  Bodies bodies(t);
  for (std::string g : {"female", "male"}) {
    std::map<std::string, double> last;
    for (std::string w : {"minweight", "averageweight", "maxweight"}) {
      const auto r = tape.measure(
          bodies.make({"caucasian-" + g + "-young.target", "universal-" + g + "-young-averagemuscle-" + w + ".target"}));
      for (const char* id : {"waist_circumference", "hip_circumference", "thigh_circumference", "weight"}) {
        const auto& res = r.results[tape.find_item(id)];
        ASSERT_EQ(res.status, ItemStatus::Ok) << g << " " << w << " " << id;
        EXPECT_GT(res.value, last[id]) << g << " " << w << " " << id;
        last[id] = res.value;
      }
      // The weight targets hardly change stature.
      const double stature = r.results[tape.find_item("stature")].value;
      if (last.count("stature")) {
        EXPECT_NEAR(stature, last["stature"], 10.0) << g << " " << w;
      }
      last["stature"] = stature;
    }
  }
}

}  // namespace
