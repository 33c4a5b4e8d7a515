// `adsbtrack crossval` through the binary on the committed 1500-row OpenSky sample: its
// outputs, their determinism, and the refusals (exit status 2, nothing written).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/json.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;

using adsbtrack::testing::ReadText;

const std::string kSample =
    std::string(ADSBTRACK_SOURCE_DIR) + "/data/samples/opensky-belevingsvlucht-head.csv";

class CrossvalCli : public adsbtrack::testing::TempDirTest {
 protected:
  int Run(const std::string& command_and_args, std::string* err = nullptr) {
    const std::string err_path = (dir_ / "stderr.txt").string();
    const std::string command = std::string(ADSBTRACK_BINARY) + " " + command_and_args + " >" +
                                (dir_ / "stdout.txt").string() + " 2>" + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WEXITSTATUS(status);
  }
};

TEST_F(CrossvalCli, WritesTheSameTablesTwiceForOneSeed) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Run("crossval --inputs=" + kSample + " --out=" + out.string() + " --seed=3"), 0);
  const std::string json = ReadText(out / "crossval.json");
  const std::string markdown = ReadText(out / "crossval.md");
  EXPECT_EQ(ReadText(dir_ / "stdout.txt"), markdown);
  const adsbtrack::Json document = adsbtrack::Json::Parse(json, "crossval.json");
  const adsbtrack::Json& file = document.Find("files")->items().at(0);
  EXPECT_EQ(file.Find("format")->string(), "opensky");
  EXPECT_EQ(file.Find("aircraft")->number(), 1.0);
  EXPECT_GT(file.Find("scored")->number(), 100.0);
  for (const char* method :
       {"raw-interp", "filter-smooth", "kf6d-smoother", "raw-extrap", "filter", "kf6d"}) {
    const adsbtrack::Json* entry = file.Find("methods")->Find(method);
    ASSERT_NE(entry, nullptr) << method;
    EXPECT_TRUE(entry->Find("rms_m")->is_number()) << method;
  }
  EXPECT_NE(markdown.find("| opensky-belevingsvlucht-head.csv |"), std::string::npos);
  ASSERT_EQ(Run("crossval --inputs=" + kSample + " --out=" + out.string() + " --seed=3"), 0);
  EXPECT_EQ(ReadText(out / "crossval.json"), json);
  EXPECT_EQ(ReadText(out / "crossval.md"), markdown);
}

TEST_F(CrossvalCli, BadInputNamesTheFileAndLineAndWritesNothing) {
  const std::string bad = Write(
      "bad.csv",
      "time,icao24,lat,lon,velocity,heading,vertrate,callsign,onground,alert,spi,squawk,"
      "baroaltitude,geoaltitude,lastposupdate,lastcontact,hour\n"
      "1527699601,484506,52.4,north,136.4,174.6,0,TRA051,FALSE,FALSE,FALSE,7051,1828.8,1889.8,"
      "1527699598.707,1527699600.912,1527699600\n");
  const fs::path out = dir_ / "out";
  std::string err;
  EXPECT_EQ(Run("crossval --strict --inputs=" + kSample + "," + bad + " --out=" + out.string(),
                &err),
            2);
  EXPECT_NE(err.find("bad.csv:2: lon"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "crossval.json"));
  EXPECT_FALSE(fs::exists(out / "crossval.md"));
}

TEST_F(CrossvalCli, RefusesMissingFlagsAndPointsBenchToIt) {
  std::string err;
  EXPECT_EQ(Run("crossval --inputs=" + kSample + " --out=" + Path("out") +
                    " --all_phases --hold_out_phase=2",
                &err),
            2);
  EXPECT_NE(err.find("do not give --hold_out_phase"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --out=" + Path("out"), &err), 2);
  EXPECT_NE(err.find("--inputs is required"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --inputs=" + kSample, &err), 2);
  EXPECT_NE(err.find("--out is required"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --inputs=" + kSample + ",," + kSample + " --out=" + Path("out"), &err),
            2);
  EXPECT_NE(err.find("empty file name"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --inputs=" + kSample + ", --out=" + Path("out"), &err), 2);
  EXPECT_NE(err.find("--inputs: an empty file name"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --inputs=-,- --out=" + Path("out"), &err), 2);
  EXPECT_NE(err.find("--inputs: standard input (-) given twice"), std::string::npos) << err;
  EXPECT_EQ(Run("crossval --inputs=" + Path("missing.csv") + " --out=" + Path("out"), &err), 2);
  EXPECT_NE(err.find("missing.csv"), std::string::npos) << err;
  EXPECT_EQ(Run("bench --protocol=crossval --out=" + Path("out"), &err), 2);
  EXPECT_NE(err.find("adsbtrack crossval"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
