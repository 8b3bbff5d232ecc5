#include "measure/definition_text.h"

#include <gtest/gtest.h>

#include <fstream>

#include "body/template.h"
#include "core/error.h"
#include "measure/tape.h"
#include "support/test_data.h"

namespace mnk::measure {
namespace {

TEST(DefinitionText, ItemsRoundTripExactly) {
  const std::string text = format_items(standard_items());
  const std::vector<ItemDef> back = parse_items(text, "items");
  ASSERT_EQ(back.size(), standard_items().size());
  EXPECT_EQ(format_items(back), text);
  EXPECT_EQ(back[22].id, standard_items()[22].id);
}

TEST(DefinitionText, MalformedItemsNameTheLine) {
  auto message = [](const std::string& t) {
    try {
      parse_items(t, "m.txt");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("[a]\nkind=spiral\n"), "m.txt:2: unknown value 'spiral'");
  EXPECT_EQ(message("kind=height\n"), "m.txt:1: a field before the first [item]");
  EXPECT_EQ(message("[a]\nregion=- -\n"), "m.txt:2: a region needs 6 bounds");
  EXPECT_EQ(message("[a]\nrange=x - \n"), "m.txt:2: bound 'x' lacks '@offset'");
  EXPECT_EQ(message("[a]\n[a]\n"), "m.txt:2: item 'a' appears twice");
  EXPECT_EQ(message("[a]\ncolour=red\n"), "m.txt:2: unknown key 'colour'");
  EXPECT_EQ(message(""), "m.txt: no items");
}

TEST(DefinitionText, TemplateLandmarksRoundTripAndMeasureTheSame) {
  if (!std::ifstream(test::makehuman_base_obj())) GTEST_SKIP() << "no shared data";
  const body::Template t = body::load_template(test::shared_dir());
  const std::string text = format_landmark_set(t.landmarks);
  const LandmarkSet back = parse_landmark_set(text, "landmarks");
  EXPECT_EQ(format_landmark_set(back), text);
  const Tape original(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  const Tape rebuilt(t.mesh.F, t.mesh.V.rows(), back, parse_items(format_items(standard_items()), "items"));
  const MeasureResult a = original.measure(t.mesh.V), b = rebuilt.measure(t.mesh.V);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].status, b.results[i].status) << i;
    if (a.results[i].status == ItemStatus::Ok) {
      EXPECT_EQ(a.results[i].value, b.results[i].value) << i;
    }
  }
}

TEST(DefinitionText, MalformedLandmarks) {
  EXPECT_THROW(parse_landmark_set("a|0|1 0|0:1|r\n", "l"), ParseError);
  EXPECT_THROW(parse_landmark_set("a|x|1 0 0|0:1|r\n", "l"), ParseError);
  EXPECT_THROW(parse_landmark_set("a|-1||0:0.5|r\n", "l"), ParseError);  // weights do not sum to 1
  EXPECT_THROW(parse_landmark_set("a|-1||0:1|r\na|-1||1:1|r\n", "l"), ParseError);
  const LandmarkSet ok = parse_landmark_set("a|-1||0:0.25 1:0.75|rule with | bar\n", "l");
  EXPECT_EQ(ok[0].rule, "rule with | bar");
}

}  // namespace
}  // namespace mnk::measure
