#include "model/model_test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include <unistd.h>

#include "model/model_format.h"
#include "model/model_sections.h"
#include "support/test_data.h"

namespace mnk::test {

model::ModelWriter small_model_writer() {
  using namespace mnk::model;
  ModelWriter w;
  const TriMesh sphere = icosphere(1);
  add_matrix(w, "template.vertices", sphere.V);
  add_matrix(w, "template.faces", sphere.F);
  const std::int32_t landmarks[5] = {0, 3, 7, 11, 41};
  add_array(w, "landmarks", landmarks, {5});
  std::vector<float> samples(7 * 30);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = 0.01f * static_cast<float>(i % 17) - 0.05f * static_cast<float>(i / 30);
  add_array(w, "gender.female.samples.mean", samples.data(), {30});
  add_float16(w, "gender.female.samples.f16", samples.data(), {7, 30});
  add_quant16(w, "gender.female.samples.iic", samples.data(), 7, 30);
  add_text(w, "measure.items", "stature\nchest circumference\nwaist circumference\n");
  add_key_values(w, kProvenanceSection,
                 {{"build.k", "500"}, {"format.version", "1.0"}, {"input.population.xxh64", "0x0123456789abcdef"}});
  w.add("empty", DType::Bytes, {}, "");
  return w;
}

std::string temp_path(const std::string& leaf) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string file = "manikin-model-test-" + std::to_string(::getpid()) + "-" + info->test_suite_name() +
                           "." + info->name() + "." + leaf;
  return (std::filesystem::temp_directory_path() / file).string();
}

}  // namespace mnk::test
