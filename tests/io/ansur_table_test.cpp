#include "io/ansur_table.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "population/ansur_items.h"
#include "support/test_data.h"

namespace mnk::io {
namespace {

const std::string kHeader = "SubjectId,stature,weightkg,Gender,Age,DODRace,Ethnicity\r\n";

std::string expect_parse_error(const std::string& csv) {
  try {
    parse_ansur_csv(csv, "t.csv");
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError for:\n" << csv;
  return {};
}

TEST(AnsurCsv, ParsesCrlfLatin1AndEitherIdSpelling) {
  const std::string csv = kHeader + "10027,1755,815,Male,41,1,M\xe9tis Creole\r\n" +
                          "10032,1630,650,Female,23,2,\r\n";
  const AnsurTable t = parse_ansur_csv(csv, "t.csv");
  ASSERT_EQ(t.subjects.size(), 2u);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"stature", "weightkg"}));
  EXPECT_EQ(t.subjects[0].id, 10027);
  EXPECT_TRUE(t.subjects[0].male);
  EXPECT_FALSE(t.subjects[1].male);
  EXPECT_DOUBLE_EQ(t.subjects[1].age_years, 23);
  EXPECT_EQ(t.subjects[1].dod_race, 2);
  EXPECT_DOUBLE_EQ(t.value(t.subject(10032), "stature"), 1630);
  EXPECT_THROW(t.subject(1), NotFoundError);
  EXPECT_THROW(t.column("span"), NotFoundError);
  // The male file's lower-case id column and LF line ends read the same.
  const AnsurTable lf = parse_ansur_csv("subjectid,stature,weightkg,Gender,Age,DODRace\n1,1,2,Male,30,1\n", "lf.csv");
  EXPECT_EQ(lf.subjects.at(0).id, 1);
}

TEST(AnsurCsv, MalformedInputNamesLineAndColumn) {
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,815,Male,41,1,x\r\n2,17x5,815,Male,41,1,x\r\n").find("t.csv:3:3: column stature"),
            std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,815,Male,41,1\r\n").find("6 fields"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,815,Unknown,41,1,x\r\n").find("Gender"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,815,Male,,1,x\r\n").find("Age"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,0,Male,41,1,x\r\n").find("positive"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1,1,Male,41,1,x\r\n1,1,1,Male,41,1,x\r\n").find("twice"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader).find("no subject rows"), std::string::npos);
  EXPECT_NE(expect_parse_error("id,stature,Gender,Age,DODRace\r\n").find("subjectid"), std::string::npos);
  EXPECT_NE(expect_parse_error("SubjectId,stature,Age,DODRace\r\n").find("Gender"), std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "1,1755,\"81\"5,Male,41,1,x\r\n").find("t.csv:2:12: text after the closing quote"),
            std::string::npos);
  EXPECT_NE(expect_parse_error(kHeader + "-4,1,1,Male,41,1,x\r\n").find("positive integer"), std::string::npos);
}

TEST(AnsurCsv, QuotedFieldsReadAsTheirText) {
  // RFC 4180: a quoted header name, a quoted number, and a comma inside a quoted text column.
  const AnsurTable t = parse_ansur_csv(
      "SubjectId,\"stature\",weightkg,Gender,Age,DODRace,Ethnicity\r\n1,\"1755\",815,Male,41,1,\"Mexican, \"\"Creole\"\"\"\r\n",
      "q.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"stature", "weightkg"}));
  EXPECT_DOUBLE_EQ(t.value(t.subject(1), "stature"), 1755);
}

TEST(AnsurSplit, ParsesAndRejects) {
  const auto s = parse_split_csv("subjectid,gender,split\n10027,Male,train\n10032,Male,test\n", "s.csv");
  EXPECT_EQ(s.at(10027), Split::Train);
  EXPECT_EQ(s.at(10032), Split::Test);
  EXPECT_THROW(parse_split_csv("subjectid,gender,split\n1,Male,dev\n", "s.csv"), ParseError);
  EXPECT_THROW(parse_split_csv("subjectid,gender,split\n1,Male,test\n1,Male,test\n", "s.csv"), ParseError);
  EXPECT_THROW(parse_split_csv("a,b,c\n1,Male,test\n", "s.csv"), ParseError);
  EXPECT_THROW(parse_split_csv("subjectid,gender,split\n1,Male\n", "s.csv"), ParseError);
}

TEST(AnsurFiles, TheSharedDataReadsWholeWithItsDocumentedMeans) {
  const std::string dir = mnk::test::shared_dir() + "/data/ansur2";
  const AnsurTable t = read_ansur(dir);
  const auto split = read_split(dir + "/split.csv");
  ASSERT_EQ(t.subjects.size(), 6068u);
  EXPECT_EQ(t.columns.size(), 93u);
  EXPECT_EQ(split.size(), 6068u);
  double male_stature = 0, female_weight = 0;
  int males = 0, females = 0;
  for (const auto& s : t.subjects) {
    ASSERT_EQ(split.count(s.id), 1u) << s.id;
    if (s.male) male_stature += t.value(s, "stature"), ++males;
    else female_weight += t.value(s, "weightkg"), ++females;
  }
  EXPECT_EQ(males, 4082);
  EXPECT_EQ(females, 1986);
  EXPECT_NEAR(male_stature / males, 1756.2, 0.1);   // SOURCE.txt
  EXPECT_NEAR(female_weight / females, 677.6, 0.1);
  // Derived items: spine-to-shoulder = spine-wrist sleeve - outseam; weight in kg.
  const auto& s0 = t.subjects[0];
  const auto v = population::ansur_item_values(t, s0);
  EXPECT_DOUBLE_EQ(v[population::ansur_item_index("spine_to_shoulder")],
                   t.value(s0, "sleevelengthspinewrist") - t.value(s0, "sleeveoutseam"));
  EXPECT_DOUBLE_EQ(v[population::ansur_item_index("weight")], t.value(s0, "weightkg") / 10);
  EXPECT_DOUBLE_EQ(v[population::ansur_item_index("hip_circumference")], t.value(s0, "buttockcircumference"));
  EXPECT_THROW(read_ansur("/nonexistent"), IoError);
}

}  // namespace
}  // namespace mnk::io
