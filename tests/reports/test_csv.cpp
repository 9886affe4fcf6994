#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "instances/input_error.h"
#include "reports/csv.h"
#include "tests/temp_folder.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

InputError parse_error(std::string_view text) {
  try {
    parse_csv(text, "t.csv");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "parsed without an error: " << text;
  return InputError("", 0, "");
}

TEST(Csv, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");
  EXPECT_EQ(csv_row({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(Csv, RoundTripsAwkwardFields) {
  const std::vector<std::string> header = {"name", "note", "value"};
  const std::vector<std::vector<std::string>> rows = {
      {"p4.2.a", "plain", "206"},
      {"with,comma", "say \"hi\"", ""},
      {"multi\nline", "\r\n crlf inside", " lead and trail "},
      {"", "", ""},
      {"unicode ±—", "\"", ","}};
  std::ostringstream out;
  CsvWriter writer(out, header);
  for (const auto& row : rows) writer.row(row);
  const CsvTable table = parse_csv(out.str(), "round-trip.csv");
  EXPECT_EQ(table.header, header);
  EXPECT_EQ(table.rows, rows);
  EXPECT_EQ(table.lines, (std::vector<int>{2, 3, 4, 7, 8}));  // the third row spans lines 4..6
}

TEST(Csv, ReadsCrlfBomAndBlankLines) {
  const CsvTable table = parse_csv("\xEF\xBB\xBFinstance,bks\r\np1.2.a,0\r\n\r\np1.2.b,15\r\n", "bks.csv");
  EXPECT_EQ(table.header, (std::vector<std::string>{"instance", "bks"}));
  ASSERT_EQ(table.rows.size(), 2U);
  EXPECT_EQ(table.at(1, "bks"), "15");
  EXPECT_EQ(table.lines[1], 4);
  EXPECT_EQ(table.column("instance"), 0U);
}

TEST(Csv, LastLineWithoutNewline) {
  const CsvTable table = parse_csv("a,b\n1,\"2\"", "t.csv");
  ASSERT_EQ(table.rows.size(), 1U);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"1", "2"}));
}

TEST(Csv, ErrorsNameFileAndLine) {
  InputError error = parse_error("a,b\n1,2\n3,\"never closed\n4,5\n");
  EXPECT_EQ(error.line(), 3);
  EXPECT_NE(std::string(error.what()).find("t.csv:3"), std::string::npos) << error.what();

  error = parse_error("a,b\n1,2\n3\n");
  EXPECT_EQ(error.line(), 3);
  EXPECT_NE(std::string(error.what()).find("1 fields, header has 2"), std::string::npos);

  EXPECT_EQ(parse_error("a,b\n1,x\"y\n").line(), 2);
  EXPECT_EQ(parse_error("a,b\n\"1\"x,2\n").line(), 2);
  EXPECT_NE(std::string(parse_error("").what()).find("empty"), std::string::npos);
  EXPECT_NE(std::string(parse_error("\n\n").what()).find("empty"), std::string::npos);
}

TEST(Csv, MissingColumnIsAnInputError) {
  const CsvTable table = parse_csv("a,b\n1,2\n", "t.csv");
  EXPECT_THROW(table.column("c"), InputError);
  EXPECT_THROW(table.at(0, "c"), InputError);
}

TEST(Csv, WriterRejectsRowsOfTheWrongWidth) {
  std::ostringstream out;
  CsvWriter writer(out, {"a", "b"});
  EXPECT_THROW(writer.row({"1"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(out, {}), std::invalid_argument);
}

TEST(Csv, ReadsAFile) {
  const testing::TempFolder folder;
  const auto path = folder.path() / "shard.csv";
  std::ofstream(path) << "instance,score\np4.2.a,206\n";
  const CsvTable table = read_csv_file(path);
  EXPECT_EQ(table.file, path.string());
  EXPECT_EQ(table.at(0, "score"), "206");
  EXPECT_THROW(read_csv_file(folder.path() / "absent.csv"), InputError);
}

// The real best-known-scores table, when the shared data is there (it is not public in one file).
TEST(Csv, ReadsTheChaoBestKnownScores) {
  const std::filesystem::path path = std::filesystem::path(UAVCOVER_SOURCE_DIR) / ".." / "shared" / "data" / "chao" / "bks.csv";
  UAVCOVER_NEED_FILE(path);
  const CsvTable table = read_csv_file(path);
  EXPECT_EQ(table.header, (std::vector<std::string>{"instance", "bks", "proven_optimal", "source"}));
  EXPECT_EQ(table.rows.size(), 387U);
  bool found = false;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.at(r, "instance") == "p4.2.a") found = table.at(r, "bks") == "206";
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace uavcover
