#include "common/board_log.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace navbench {
namespace {

// The seed's Listing 5.1 (the PDF's extra spaces removed).
const char* kListing51[] = {
    "933,7F5,7F9,840,886,7FD,7FB,224,269,58E,7CC,5D9", "92A,7F0,7FB,856,886,7FE,7FA,22E,269,590,7D1,5D2",
    "930,7F9,7F8,84C,884,7F3,7FE,231,26A,59A,7D8,5CD", "930,7ED,7F2,848,886,7E8,7F5,22F,269,580,7D6,5D9",
    "934,7E6,7FC,846,889,7EA,7FA,226,259,593,7D5,5D4", "935,7F6,7F2,83B,885,7F1,7F7,22E,253,589,7D3,5D6",
    "92D,7F1,7EF,847,883,7F6,800,22D,259,595,7C4,5D7", "92B,7ED,7E7,852,886,7F6,7FE,224,259,59A,7DD,5D3"};

std::filesystem::path write_log_file(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(BoardLog, DecodesListing51ToExactIntegers) {
  std::string why;
  const auto first = parse_board_line(kListing51[0], &why);
  ASSERT_TRUE(first) << why;
  const std::uint16_t expected[12] = {0x933, 0x7F5, 0x7F9, 0x840, 0x886, 0x7FD, 0x7FB, 0x224, 0x269, 0x58E, 0x7CC, 0x5D9};
  for (int c = 0; c < 12; ++c) EXPECT_EQ(first->counts[static_cast<std::size_t>(c)], expected[c]) << log_column_name(c);
  EXPECT_EQ((*first)[LogColumn::kTemperature], 2355);
  EXPECT_EQ((*first)[LogColumn::kAccelZ], 2112);
  EXPECT_EQ((*first)[LogColumn::kGyroY], 2182);
}

TEST(BoardLog, FormatRoundTripsEveryListingLine) {
  for (const char* line : kListing51) {
    std::string why;
    const auto sample = parse_board_line(line, &why);
    ASSERT_TRUE(sample) << why;
    EXPECT_EQ(format_board_line(*sample), std::string(line) + "\r\n");
  }
}

TEST(BoardLog, ReaderDropsFirstAndLastLineAndReportsDamage) {
  // GIVEN a log with a cut first line, CR LF endings, one damaged line and a cut last line
  std::string text = "7CC,5D9\r\n";
  for (const char* line : kListing51) text += std::string(line) + "\r\n";
  text.insert(text.find(kListing51[3]), "930,7ED,7F2,848,G86,7E8,7F5\r\n");  // line 5: damaged
  text += "92B,7ED,7";
  const auto path = write_log_file("navbench_reader_test.log", text);
  // WHEN it is read
  const BoardLog log = read_board_log(path);
  // THEN every complete line is a slot, the damaged one kept as an invalid slot
  ASSERT_EQ(log.slots.size(), 9u);
  EXPECT_EQ(log.report.samples, 8);
  EXPECT_EQ(log.report.damaged, 1);
  EXPECT_EQ(log.report.lines_read, 11);
  ASSERT_EQ(log.report.first_damages.size(), 1u);
  EXPECT_EQ(log.report.first_damages[0].line, 5);
  EXPECT_NE(log.report.first_damages[0].reason.find("gyro_y"), std::string::npos) << log.report.first_damages[0].reason;
  EXPECT_FALSE(log.slots[3].valid);
  EXPECT_TRUE(log.slots[0].valid);
  EXPECT_EQ(log.slots[0].sample[LogColumn::kTemperature], 0x933);
  EXPECT_EQ(log.slots.back().sample[LogColumn::kTemperature], 0x92B);
  EXPECT_NE(describe_damage("x.log", log.report).find("x.log:5:"), std::string::npos);
}

TEST(BoardLog, RejectsShortLinesAndOutOfRangeValues) {
  std::string why;
  EXPECT_FALSE(parse_board_line("933,7F5,7F9", &why));
  EXPECT_NE(why.find("found 3"), std::string::npos) << why;
  EXPECT_FALSE(parse_board_line("1933,7F5,7F9,840,886,7FD,7FB,224,269,58E,7CC,5D9", &why));
  EXPECT_NE(why.find("12-bit"), std::string::npos) << why;
  EXPECT_FALSE(parse_board_line("933,,7F9,840,886,7FD,7FB,224,269,58E,7CC,5D9", &why));
  EXPECT_NE(why.find("accel_y"), std::string::npos) << why;
  EXPECT_FALSE(parse_board_line("933,7F5,7F9,840,886,7FD,7FB,224,269,58E,7CC,5D9,1", &why));
}

// A junk file's bytes are quoted as printable text, shortened: never sent to the terminal raw.
TEST(BoardLog, DamageMessagesQuoteBinaryBytesPrintably) {
  std::string junk = "\x1b[2J";
  for (int i = 0; i < 200; ++i) junk += static_cast<char>(0x80 + i % 100);
  std::string why;
  EXPECT_FALSE(parse_board_line(junk + ",7F5,7F9,840,886,7FD,7FB,224,269,58E,7CC,5D9", &why));
  for (char c : why) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "raw byte " << int(static_cast<unsigned char>(c)) << " in: " << why;
  EXPECT_NE(why.find("\\x1B[2J"), std::string::npos) << why;
  EXPECT_NE(why.find("(204 bytes)"), std::string::npos) << why;
  EXPECT_LT(why.size(), 200u) << why;
}

TEST(BoardLog, ReaderAcceptsBareLineFeeds) {
  std::string text = "cut\n";
  for (const char* line : kListing51) text += std::string(line) + "\n";
  const BoardLog log = read_board_log(write_log_file("navbench_lf_test.log", text));
  EXPECT_EQ(log.report.samples, 7);  // the last complete line is dropped like a cut one
  EXPECT_EQ(log.report.damaged, 0);
}

TEST(BoardLog, MissingFileIsAnInputError) {
  EXPECT_THROW(read_board_log("/nonexistent/board.log"), std::runtime_error);
}

}  // namespace
}  // namespace navbench
