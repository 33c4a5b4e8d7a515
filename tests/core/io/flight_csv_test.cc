// The CSV readers' bulk path: CsvTable::ReadRemainingLines splits as Next does (seekable
// and unseekable streams), and the flight and Cartesian readers, which parse long files in
// two halves on two threads, keep the file-order rules: the first bad row is the one a
// strict read names, skipped lines are listed in order, duplicates and times going back
// are dropped against the previous kept row, and icao24 comes from the first kept row.
#include <gtest/gtest.h>

#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/io/csv_table.h"
#include "core/io/flight_csv.h"
#include "tests/support/temp_dir_test.h"

namespace adsbtrack {
namespace {

// A stream buffer over a string that cannot seek (std::streambuf's default seekoff), as a
// pipe would be.
class UnseekableBuffer : public std::streambuf {
 public:
  explicit UnseekableBuffer(std::string text) : text_(std::move(text)) {
    setg(text_.data(), text_.data(), text_.data() + text_.size());
  }

 private:
  std::string text_;
};

std::vector<std::pair<int, std::vector<std::string>>> RecordsByNext(const std::string& text) {
  std::istringstream in(text);
  CsvTable table(in, "next.csv");
  std::vector<std::pair<int, std::vector<std::string>>> records;
  CsvRecord record;
  while (table.Next(&record)) {
    records.emplace_back(record.line,
                         std::vector<std::string>(record.fields.begin(), record.fields.end()));
  }
  return records;
}

std::vector<std::pair<int, std::vector<std::string>>> RecordsByBulk(std::istream& in) {
  CsvTable table(in, "bulk.csv");
  const CsvLines lines = table.ReadRemainingLines();
  std::vector<std::pair<int, std::vector<std::string>>> records;
  CsvRecord record;
  std::string scratch;
  for (size_t i = 0; i < lines.size(); ++i) {
    lines.Record(i, &record, &scratch);
    EXPECT_EQ(record.line, lines.line_number(i));
    records.emplace_back(record.line,
                         std::vector<std::string>(record.fields.begin(), record.fields.end()));
  }
  EXPECT_FALSE(table.Next(&record));
  return records;
}

// A column named twice would be read from its first field and the second's values lost.
TEST(CsvTable, AColumnNamedTwiceIsRefused) {
  std::istringstream twice("# note\nt_s,icao24,x, icao24 \n1,a,2,b\n");
  try {
    CsvTable table(twice, "twice.csv");
    FAIL() << "a header naming icao24 twice was accepted";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "twice.csv:2: icao24: appears twice in the header");
  }
  std::istringstream unnamed(",a,,b\n1,2,3,4\n");  // unnamed columns (a pandas index) are no name
  EXPECT_NO_THROW(CsvTable(unnamed, "unnamed.csv"));
}

TEST(CsvTable, ReadRemainingLinesSplitsAsNextDoes) {
  const std::string text =
      "# comment before the header\n"
      "a,b,c\r\n"
      "1,2,3\r\n"
      "\n"
      "   \n"
      "# a comment row\n"
      " 4 , \"x,\"\"y\"\"\" ,6\n"
      "7,,\n"
      "8,9,10";  // no line end
  const auto expected = RecordsByNext(text);
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(expected[1].first, 7);
  EXPECT_EQ(expected[1].second[1], "x,\"y\"");
  std::istringstream seekable(text);
  EXPECT_EQ(RecordsByBulk(seekable), expected);
  UnseekableBuffer buffer(text);
  std::istream unseekable(&buffer);
  EXPECT_EQ(RecordsByBulk(unseekable), expected);
}

using CsvReaders = testing::TempDirTest;

// The InputError message a read throws ("no error" when it does not throw).
template <class Read>
std::string ErrorOf(const Read& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// 20000 data rows (lines 2..20001; t = row index), with a bad row in each half, a
// duplicate time and a time going back, both in the second half.
constexpr int kRows = 20000;
constexpr int kBadFirstHalf = 4000;    // line 4001
constexpr int kBadSecondHalf = 15000;  // line 15001
constexpr int kDuplicate = 16000;      // same t as the row before it
constexpr int kBackwards = 17000;      // t earlier than the row before it

std::string CartesianRows(bool with_first_bad) {
  std::string text = "t,x,y,z,vx,vy,vz,tx,ty,tz\n";
  for (int i = 1; i < kRows + 1; ++i) {
    const int t = i == kDuplicate ? i - 1 : i == kBackwards ? i - 5 : i;
    const std::string x = (i == kBadFirstHalf && with_first_bad) ? "abc"
                          : i == kBadSecondHalf                  ? "1e400"
                                                                 : std::to_string(i % 97);
    text += std::to_string(t) + "," + x + ",2,300,10,0,0,1,2,300\n";
  }
  return text;
}

TEST_F(CsvReaders, CartesianLongFileKeepsTheFileOrderRules) {
  const std::string path = Write("long.csv", CartesianRows(true));
  ReadReport report;
  const CartesianTrack track = ReadCartesianCsv(path, CsvReadOptions(), &report);
  EXPECT_EQ(report.rows_read, kRows);
  EXPECT_EQ(report.rows_skipped, 2);
  EXPECT_EQ(report.skipped_lines, (std::vector<int>{kBadFirstHalf + 1, kBadSecondHalf + 1}));
  EXPECT_EQ(report.duplicates, 1);
  EXPECT_EQ(report.out_of_order, 1);
  ASSERT_EQ(track.samples.size(), static_cast<size_t>(kRows - 4));
  EXPECT_EQ(report.rows_used, kRows - 4);
  for (size_t k = 1; k < track.samples.size(); ++k) {
    ASSERT_GT(track.samples[k].t_s, track.samples[k - 1].t_s) << k;
    ASSERT_EQ(track.samples[k].obs(0), (track.samples[k].source_line - 1) % 97) << k;
  }
  EXPECT_EQ(track.samples.back().source_line, kRows + 1);
  EXPECT_TRUE(track.samples.back().has_truth);

  CsvReadOptions strict;
  strict.strict = true;
  EXPECT_EQ(ErrorOf([&] { ReadCartesianCsv(path, strict, &report); }),
            path + ":4001: x: not a number");
  const std::string later = Write("later.csv", CartesianRows(false));
  EXPECT_EQ(ErrorOf([&] { ReadCartesianCsv(later, strict, &report); }),
            later + ":15001: x: not finite");
}

TEST_F(CsvReaders, FlightLongFileTakesIcaoFromTheFirstKeptRow) {
  std::string text = "t_s,icao24,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg\n";
  text += "0,badbad,121.0,95.0,300,20,90,0\n";  // latitude outside [-90, 90]
  for (int i = 1; i < kRows; ++i) {
    const std::string lat = i == kBadSecondHalf ? "x" : "31.0";
    text += std::to_string(i) + "," + (i == 1 ? "a1b2c3" : "ffffff") + "," +
            std::to_string(121.0 + 1e-5 * i) + "," + lat + ",300,20,90,0\n";
  }
  const std::string path = Write("flight.csv", text);
  ReadReport report;
  const Flight flight = ReadFlightCsv(path, CsvReadOptions(), &report);
  EXPECT_EQ(flight.icao24, "a1b2c3");
  EXPECT_EQ(report.skipped_lines, (std::vector<int>{2, kBadSecondHalf + 2}));
  ASSERT_EQ(flight.messages.size(), static_cast<size_t>(kRows - 2));
  EXPECT_EQ(flight.messages.front().source_line, 3);
  EXPECT_EQ(flight.messages.back().t_s, kRows - 1);
  CsvReadOptions strict;
  strict.strict = true;
  EXPECT_EQ(ErrorOf([&] { ReadFlightCsv(path, strict, &report); }),
            path + ":2: lat_deg: latitude outside [-90, 90]");
}

// A truth no position can have (1e160 m, a height of 1e9 m) leaves its row unscored, as a
// missing truth does, instead of overflowing every error figure of the file; the
// observation of the row is kept.
TEST_F(CsvReaders, ATruthBeyondTheEarthIsNoTruth) {
  const std::string cartesian = Write(
      "t.csv",
      "t,x,y,z,vx,vy,vz,tx,ty,tz,tvx\n0,1,2,300,10,0,0,1,2,300,10\n"
      "1,11,2,300,10,0,0,1e160,2,300,10\n2,21,2,300,10,0,0,21,2,300,1e300\n");
  ReadReport report;
  const CartesianTrack track = ReadCartesianCsv(cartesian, CsvReadOptions(), &report);
  ASSERT_EQ(track.samples.size(), 3u);
  EXPECT_TRUE(track.samples[0].has_truth);
  EXPECT_FALSE(track.samples[1].has_truth);
  EXPECT_TRUE(track.samples[2].has_truth);
  EXPECT_EQ(track.samples[2].truth(3), 0.0);  // a velocity beyond it: none
  const std::string flight = Write(
      "f.csv",
      "t_s,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg,true_lon_deg,true_lat_deg,"
      "true_alt_m\n0,121.0,31.0,300,20,90,0,121.0,31.0,300\n"
      "1,121.0001,31.0,300,20,90,0,121.0001,31.0,1e9\n");
  const Flight read = ReadFlightCsv(flight, CsvReadOptions(), &report);
  ASSERT_EQ(read.messages.size(), 2u);
  EXPECT_TRUE(read.messages[0].has_truth);
  EXPECT_FALSE(read.messages[1].has_truth);
}

}  // namespace
}  // namespace adsbtrack
