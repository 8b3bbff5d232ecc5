#include <gtest/gtest.h>

#include "body/landmark_rules.h"
#include "body/landmark_table.h"
#include "core/error.h"
#include "support/shared_fixtures.h"
#include "support/test_data.h"

namespace {

using mnk::measure::landmark_position;


TEST(Landmarks, CommittedTableIsWhatTheRulesGive) {
  const auto g = mnk::body::load_template_geometry(mnk::test::shared_dir());
  const std::string expected = mnk::body::landmarks_csv_text(mnk::body::place_landmarks(g));
  EXPECT_EQ(std::string(mnk::body::landmark_table_csv()), expected)
      << "src/body/landmarks.csv is stale: run manikin_landmark_tool --write";
}

TEST(Landmarks, TheIssuesLandmarksExist) {
  const auto& L = mnk::test::template_body().landmarks;
  for (const char* id : {"sellion", "menton", "glabella", "opisthocranion", "tragion_l", "tragion_r", "cervicale",
                         "suprasternale", "acromion_l", "acromion_r", "axilla_front_l", "axilla_back_r",
                         "bust_point_l", "omphalion", "radiale_l", "olecranon_l", "wrist_ulnar_l", "wrist_radial_r",
                         "dactylion_l", "trochanterion_r", "crotch", "knee_l", "malleolus_lat_l", "malleolus_med_r",
                         "heel_l", "toe_tip_r", "neck_lateral_l", "neck_lateral_r", "top_of_head"})
    EXPECT_GE(L.find(id), 0) << id;
}

TEST(Landmarks, LeftAndRightAreMirrorImages) {
  const auto& t = mnk::test::template_body();
  const auto& L = t.landmarks;
  int pairs = 0;
  for (std::size_t i = 0; i < L.size(); ++i) {
    const std::string& id = L[i].id;
    if (L[i].face < 0 || id.size() < 2 || id.substr(id.size() - 2) != "_l") continue;
    const int j = L.index(id.substr(0, id.size() - 2) + "_r");
    Eigen::Vector3d pl = landmark_position(L[i], t.mesh.V), pr = landmark_position(L[j], t.mesh.V);
    pr.x() = -pr.x();
    EXPECT_LT((pl - pr).norm(), 0.01) << id;
    EXPECT_GT(pl.x(), 0) << id;
    ++pairs;
  }
  EXPECT_GE(pairs, 18);
}

TEST(Landmarks, MidlineLandmarksLieOnTheMidline) {
  const auto& t = mnk::test::template_body();
  for (const char* id : {"sellion", "menton", "glabella", "opisthocranion", "cervicale", "suprasternale", "omphalion",
                         "crotch", "top_of_head", "buttock_point"})
    EXPECT_NEAR(landmark_position(t.landmarks[t.landmarks.index(id)], t.mesh.V).x(), 0.0, 0.01) << id;
}

TEST(Landmarks, AnatomicalOrderOfHeights) {
  const auto& t = mnk::test::template_body();
  auto y = [&](const char* id) { return landmark_position(t.landmarks[t.landmarks.index(id)], t.mesh.V).y(); };
  EXPECT_GT(y("top_of_head"), y("glabella"));
  EXPECT_GT(y("glabella"), y("sellion"));
  EXPECT_GT(y("sellion"), y("menton"));
  EXPECT_GT(y("menton"), y("suprasternale"));
  EXPECT_GT(y("acromion_l"), y("axilla_l"));
  EXPECT_GT(y("axilla_l"), y("bust_point_l"));
  EXPECT_GT(y("bust_point_l"), y("omphalion"));
  EXPECT_GT(y("omphalion"), y("crotch"));
  EXPECT_GT(y("crotch"), y("knee_l"));
  EXPECT_GT(y("knee_l"), y("malleolus_lat_l"));
  EXPECT_GT(y("olecranon_l"), y("wrist_ulnar_l"));
}

TEST(Landmarks, CsvRoundTrips) {
  const auto& t = mnk::test::template_body();
  mnk::measure::LandmarkSet surface;
  for (const auto& l : t.landmarks.all())
    if (l.face >= 0) surface.add(l);
  const std::string text = mnk::measure::format_landmarks_csv(surface, "test");
  const auto back = mnk::measure::parse_landmarks_csv(text, t.mesh.F, "round trip");
  ASSERT_EQ(back.size(), surface.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].id, surface[i].id);
    EXPECT_EQ(back[i].face, surface[i].face);
  }
}

TEST(Landmarks, MalformedCsvIsAParseErrorWithTheLine) {
  const auto& F = mnk::test::template_body().mesh.F;
  EXPECT_THROW(mnk::measure::parse_landmarks_csv("id,face,b0,b1,b2,rule\nx,notanint,1,0,0,r\n", F, "bad"), mnk::ParseError);
  EXPECT_THROW(mnk::measure::parse_landmarks_csv("id,face,b0,b1,b2,rule\nx,99999999,1,0,0,r\n", F, "bad"), mnk::ParseError);
  EXPECT_THROW(mnk::measure::parse_landmarks_csv("id,face,b0,b1,b2,rule\nx,1,0.5,0,0,r\n", F, "bad"), mnk::ParseError);
  try {
    mnk::measure::parse_landmarks_csv("id,face,b0,b1,b2,rule\nx,1,1,0,0,r\nx,2,1,0,0,r\n", F, "dup.csv");
    FAIL();
  } catch (const mnk::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.csv:3"), std::string::npos) << e.what();
  }
}

}  // namespace
