// Issue 34, class 7: every text reader reads a line of any length in linear time and bounded
// memory, and counts and skips a line longer than kMaxInputLineBytes.
#include "core/io/bounded_line.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/io/csv_table.h"
#include "core/io/feed_format.h"
#include "core/io/feed_report.h"
#include "core/io/sbs_reader.h"
#include "core/util/errors.h"
#include "tests/support/sbs_feed.h"

namespace adsbtrack {
namespace {

const std::string& LongLine() {
  static const std::string line(3 * kMaxInputLineBytes, 'x');
  return line;
}

TEST(RobustnessMemory, ALongLineKeepsAtMostTheLimitAndTheNextLineIsRead) {
  std::istringstream in("a,b\n" + LongLine() + "\nc,d");
  std::string line;
  EXPECT_EQ(ReadBoundedLine(in, &line), LineRead::kLine);
  EXPECT_EQ(line, "a,b");
  EXPECT_EQ(ReadBoundedLine(in, &line), LineRead::kTooLong);
  EXPECT_EQ(line.size(), kMaxInputLineBytes + 1);
  EXPECT_EQ(ReadBoundedLine(in, &line), LineRead::kLine);
  EXPECT_EQ(line, "c,d");
  EXPECT_EQ(ReadBoundedLine(in, &line), LineRead::kEnd);
  EXPECT_TRUE(in.fail());
}

TEST(RobustnessMemory, ALineOfExactlyTheLimitIsALine) {
  std::istringstream in(std::string(kMaxInputLineBytes, 'y') + "\n");
  std::string line;
  EXPECT_EQ(ReadBoundedLine(in, &line), LineRead::kLine);
  EXPECT_EQ(line.size(), kMaxInputLineBytes);
}

TEST(RobustnessMemory, CsvRecordsMarkALongLineInBothReadingModes) {
  const std::string text = "t,x\n1,2\n" + LongLine() + "\n3,4\n";
  {
    std::istringstream in(text);
    CsvTable table(in, "f.csv");
    CsvRecord record;
    std::vector<int> too_long;
    while (table.Next(&record)) too_long.push_back(record.too_long ? record.line : 0);
    EXPECT_EQ(too_long, (std::vector<int>{0, 3, 0}));
  }
  {
    // Blocks smaller than the long line: it is read on, and kept at the limit.
    std::istringstream in(text);
    CsvTable table(in, "f.csv");
    CsvLines lines;
    std::vector<int> too_long, numbers;
    std::string scratch;
    CsvRecord record;
    while (table.ReadLines(4096, &lines)) {
      for (size_t i = 0; i < lines.size(); ++i) {
        lines.Record(i, &record, &scratch);
        numbers.push_back(record.line);
        too_long.push_back(record.too_long);
      }
    }
    EXPECT_EQ(numbers, (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(too_long, (std::vector<int>{0, 1, 0}));
  }
}

TEST(RobustnessMemory, ACsvHeaderLongerThanTheLimitIsAnInputError) {
  std::istringstream in(LongLine() + "\n1,2\n");
  EXPECT_THROW(CsvTable(in, "f.csv"), InputError);
}

TEST(RobustnessMemory, TheSbsReaderCountsALongLineAndReadsOn) {
  const std::string hex = testing::SbsHex(1);
  std::string text;
  for (int step = 0; step < 3; ++step) text += testing::SbsAircraftSecond(1, step);
  text += "MSG,3," + LongLine() + "\n";
  for (int step = 3; step < 6; ++step) text += testing::SbsAircraftSecond(1, step);
  std::istringstream in(text);
  FeedReport report;
  const std::vector<Flight> flights = ReadSbs(in, "f.sbs", SbsReadOptions(), &report);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].messages.size(), 6u);
  EXPECT_EQ(report.Skipped(SkipReason::kLineTooLong).count, 1);
  EXPECT_EQ(report.Skipped(SkipReason::kLineTooLong).lines, (std::vector<int>{7}));
  SbsReadOptions strict;
  strict.feed.strict = true;
  std::istringstream again(text);
  EXPECT_THROW(ReadSbs(again, "f.sbs", strict, &report), InputError);
}

TEST(RobustnessMemory, FormatDetectionPeeksALongLineCut) {
  std::istringstream in("MSG,3," + LongLine() + "\n" + testing::SbsAircraftSecond(1, 0));
  std::string peeked;
  EXPECT_EQ(DetectFeedFormat(in, "f.sbs", &peeked), FeedFormat::kSbs);
  EXPECT_EQ(peeked.size(), kMaxInputLineBytes + 2);  // the cut line and its line end
}

}  // namespace
}  // namespace adsbtrack
