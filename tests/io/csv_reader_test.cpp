#include "io/csv_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mnk::io {
namespace {

using Fields = std::vector<std::string>;

std::string error_of(const std::string& csv) {
  try {
    parse_csv(csv, "p.csv");
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError for:\n" << csv;
  return {};
}

TEST(CsvReader, ReadsRfc4180QuotingAndEveryLineEnd) {
  const auto r = parse_csv("a,\"b,c\",\"say \"\"hi\"\"\"\r\n\"two\nlines\",,x\n\rlast,\"\"", "p.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].fields, (Fields{"a", "b,c", "say \"hi\""}));
  EXPECT_EQ(r[0].line, 1u);
  EXPECT_EQ(r[0].columns, (std::vector<std::size_t>{1, 3, 9}));
  EXPECT_EQ(r[1].fields, (Fields{"two\nlines", "", "x"}));
  EXPECT_EQ(r[1].line, 2u);
  EXPECT_EQ(r[2].fields, (Fields{"last", ""}));  // after a blank line (a lone CR)
  EXPECT_EQ(r[2].line, 5u);
}

TEST(CsvReader, KeepsSpacesAndSkipsBlankLines) {
  const auto r = parse_csv("\n  \n a , b\n\t\n,\n", "p.csv");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].fields, (Fields{" a ", " b"}));
  EXPECT_EQ(r[0].line, 3u);
  EXPECT_EQ(r[1].fields, (Fields{"", ""}));  // a lone comma is two empty fields, not a blank line
  EXPECT_EQ(r[1].line, 5u);
  EXPECT_EQ(parse_csv("\"\"\n", "p.csv").size(), 1u);  // a quoted empty field is a record
  EXPECT_TRUE(parse_csv("", "p.csv").empty());
}

TEST(CsvReader, CommentLinesAreSkippedWholeOnlyWhenAsked) {
  CsvReader reader("# a \"quoted\", note\n  # indented\r\na,\"#not\"\n#last", "p.csv", '#');
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.fields, (Fields{"a", "#not"}));
  EXPECT_EQ(r.line, 3u);
  EXPECT_FALSE(reader.next(r));
  EXPECT_EQ(parse_csv("#x,y\n", "p.csv")[0].fields, (Fields{"#x", "y"}));  // no comments by default
}

TEST(CsvReader, BrokenQuotingNamesLineAndColumn) {
  EXPECT_EQ(error_of("a,b\nc,d\"e\n"), "p.csv:2:4: a quote inside an unquoted field (quote the whole field and double the quote)");
  EXPECT_EQ(error_of("a,\"b\"c\n"), "p.csv:1:6: text after the closing quote of a field");
  EXPECT_EQ(error_of("a\nb,\"open\n\nstill open"), "p.csv:2:3: the quoted field never ends (a closing \" is missing)");
}

TEST(CsvReader, FailNamesAFieldsPosition) {
  CsvReader reader("id,stature\n7,  tall\n", "p.csv");
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  ASSERT_TRUE(reader.next(r));
  try {
    reader.fail(r, 1, "not a number");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "p.csv:2:3: not a number");
  }
  EXPECT_FALSE(reader.next(r));
}

}  // namespace
}  // namespace mnk::io
