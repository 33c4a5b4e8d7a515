#include "plots/estimate_rows.h"

#include <gtest/gtest.h>

#include <string>

#include "core/util/errors.h"
#include "tests/support/temp_dir_test.h"

namespace adsbtrack {
namespace plots {
namespace {

class EstimateRows : public testing::TempDirTest {
 protected:
  // Three aircraft in five segments, their rows interleaved, columns in an order no writer
  // uses: bbbbbb has 2 + 3 rows in segments 0 and 1 (written 1 first), aaaaaa 2 rows in
  // one segment, cccccc 1 + 1 + 2 rows in three.
  std::string ThreeAircraftInFiveSegments() const {
    return Write("est.csv",
                 "segment,z_m,callsign,y_m,x_m,t_s,icao24\n"
                 "0,100,AAA1,0,0,10,aaaaaa\n"
                 "1,100,BBB2,0,0,50,bbbbbb\n"
                 "0,100,,0,0,1,cccccc\n"
                 "1,100,BBB2,0,0,51,bbbbbb\n"
                 "1,100,BBB2,0,0,52,bbbbbb\n"
                 "0,100,BBB1,0,0,20,bbbbbb\n"
                 "0,100,BBB1,0,0,21,bbbbbb\n"
                 "1,100,CCC,0,0,5,cccccc\n"
                 "0,100,AAA1,0,0,11,aaaaaa\n"
                 "2,100,CCC,0,0,9,cccccc\n"
                 "2,100,CCC,0,0,10,cccccc\n");
  }
};

TEST_F(EstimateRows, GroupsEverySegmentOfAnAircraftLongestFirst) {
  const std::string path = ThreeAircraftInFiveSegments();
  AircraftChoice choice = ChooseAircraft(path, "", 20);
  ASSERT_EQ(choice.drawn.size(), 3u);
  EXPECT_EQ(choice.left_out.count, 0u);
  EXPECT_EQ(choice.drawn[0].icao24, "bbbbbb");
  EXPECT_EQ(choice.drawn[1].icao24, "cccccc");  // 4 rows
  EXPECT_EQ(choice.drawn[2].icao24, "aaaaaa");  // 2 rows
  ReadAircraftRows(path, "", &choice.drawn);
  const AircraftRows& b = choice.drawn[0];
  ASSERT_EQ(b.rows(), 5u);
  // Ordered by segment, file order inside one: segment 0 (t 20, 21), then 1 (50, 51, 52).
  EXPECT_EQ(b.Column("t_s"), (std::vector<double>{20, 21, 50, 51, 52}));
  EXPECT_EQ(b.lines, (std::vector<int>{7, 8, 3, 5, 6}));
  EXPECT_EQ(b.SegmentRanges(), (std::vector<std::pair<size_t, size_t>>{{0, 2}, {2, 5}}));
  EXPECT_EQ(b.callsigns, (std::vector<std::string>{"BBB2", "BBB1"}));
  EXPECT_EQ(choice.drawn[1].SegmentRanges().size(), 3u);
  EXPECT_EQ(choice.drawn[1].callsigns, (std::vector<std::string>{"CCC"}));
  EXPECT_EQ(choice.drawn[2].SegmentRanges().size(), 1u);
}

TEST_F(EstimateRows, TheCapKeepsTheAircraftWithTheMostRowsAndReportsTheOthers) {
  const std::string path = ThreeAircraftInFiveSegments();
  const AircraftChoice choice = ChooseAircraft(path, "", 1);
  ASSERT_EQ(choice.drawn.size(), 1u);
  EXPECT_EQ(choice.drawn[0].icao24, "bbbbbb");  // not aaaaaa, the lowest code and first row
  EXPECT_EQ(choice.left_out.count, 2u);
  ASSERT_EQ(choice.left_out.named.size(), 2u);
  EXPECT_EQ(choice.left_out.named[0].icao24, "cccccc");
  EXPECT_EQ(choice.left_out.named[0].rows, 4u);
  EXPECT_EQ(choice.left_out.named[1].icao24, "aaaaaa");
  EXPECT_EQ(choice.left_out.named[1].rows, 2u);
}

// Equal row counts: the aircraft whose first row comes first. Beyond kMaxNamedLeftOut the
// left-out aircraft are counted, not named.
TEST_F(EstimateRows, TiesGoToTheFirstInTheFileAndTheLeftOutAreCountedBeyondTheNamed) {
  std::string csv = "icao24,t_s,x_m,y_m,z_m\nzzzzzz,0,0,0,0\nyyyyyy,0,0,0,0\n";
  for (size_t i = 0; i < kMaxNamedLeftOut + 5; ++i) csv += "x" + std::to_string(i) + ",0,0,0,0\n";
  const AircraftChoice choice = ChooseAircraft(Write("ties.csv", csv), "", 1);
  ASSERT_EQ(choice.drawn.size(), 1u);
  EXPECT_EQ(choice.drawn[0].icao24, "zzzzzz");
  EXPECT_EQ(choice.left_out.count, kMaxNamedLeftOut + 6);
  ASSERT_EQ(choice.left_out.named.size(), kMaxNamedLeftOut);
  EXPECT_EQ(choice.left_out.named[0].icao24, "yyyyyy");
  EXPECT_EQ(choice.left_out.named[1].icao24, "x0");
}

TEST_F(EstimateRows, ASelectionOfOneSegmentReadsOnlyItsRows) {
  const std::string path = ThreeAircraftInFiveSegments();
  AircraftChoice choice = ChooseAircraft(path, "cccccc:2", 20);
  ASSERT_EQ(choice.drawn.size(), 1u);
  ReadAircraftRows(path, "cccccc:2", &choice.drawn);
  EXPECT_EQ(choice.drawn[0].Column("t_s"), (std::vector<double>{9, 10}));
  EXPECT_EQ(AircraftFilePrefix("cccccc", "cccccc:2"), "cccccc-2");
  EXPECT_EQ(AircraftFilePrefix("cccccc", "cccccc"), "cccccc");
  EXPECT_EQ(AircraftFilePrefix("", ""), "track");
  EXPECT_EQ(AircraftFilePrefix("a.b", ""), "a~2Eb");
  EXPECT_THROW(ChooseAircraft(path, "dddddd", 20), InputError);
}

TEST_F(EstimateRows, AFileWithoutIcao24OrSegmentIsOneAircraftInOneSegment) {
  const std::string path = Write("plain.csv", "t_s,x_m,y_m,z_m\n0,0,0,0\n1,1,1,1\n");
  AircraftChoice choice = ChooseAircraft(path, "", 20);
  ASSERT_EQ(choice.drawn.size(), 1u);
  ReadAircraftRows(path, "", &choice.drawn);
  EXPECT_EQ(choice.drawn[0].icao24, "");
  EXPECT_EQ(choice.drawn[0].SegmentRanges().size(), 1u);
  EXPECT_TRUE(choice.drawn[0].callsigns.empty());
}

// A row cut short or run on would put its values under other columns: it names its line.
TEST_F(EstimateRows, ARowWithoutTheHeadersFieldsNamesItsLine) {
  for (const char* row : {"1,1,1\n", "1,1,1,1,9,9\n", "xxxx\n"}) {
    const std::string path =
        Write("short.csv", std::string("t_s,x_m,y_m,z_m\n0,0,0,0\n") + row + "2,2,2,2\n");
    try {
      ChooseAircraft(path, "", 20);
      FAIL() << row;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("short.csv:3: "), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find(" fields ("), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find(" of 4)"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
