// The contract under hostile input (docs/interfaces.md: exit status 2 for bad input with file,
// line and field; never a crash, a hang, a NaN, a destroyed input or a partial output), one
// suite per class of failure. Each test drives the mechanism that closes its class, mostly
// through the binary as a user would.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/io/csv_table.h"
#include "core/io/json.h"
#include "plots/ticks.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;

using adsbtrack::testing::ReadText;

class Robustness : public adsbtrack::testing::TempDirTest {
 protected:
  // Runs `adsbtrack ARGS` through the shell (so ARGS may hold a pipe before it as
  // `prefix`); returns the exit status; stderr into *err.
  int Run(const std::string& args, std::string* err = nullptr, const std::string& prefix = "") {
    const std::string err_path = Path("stderr.txt");
    const std::string command =
        prefix + std::string(ADSBTRACK_BINARY) + " " + args + " 2>" + err_path;
    const int status = std::system(command.c_str());
    if (err != nullptr) *err = ReadText(err_path);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // A short straight flight in the flight CSV form, `rows` messages at 1 s.
  std::string Flight(const std::string& name, int rows = 30) {
    std::ostringstream csv;
    csv.precision(10);
    csv << "t_s,lon_deg,lat_deg,alt_m,speed_mps,heading_deg,pitch_deg\n";
    for (int k = 0; k < rows; ++k) {
      csv << k << "," << 118.8 + 0.0003 * k << ",32.0,500,25,90,0\n";
    }
    return Write(name, csv.str());
  }
  bool NoTemporariesIn(const fs::path& dir) const {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }
  static constexpr const char* kSbs = ADSBTRACK_SOURCE_DIR "/tests/core/io/data/sbs_sample.txt";
};

// --- crash: a document the gate cannot judge is bad input, not a segfault.
TEST_F(Robustness, CrashGateOnAMethodWithoutItsTotalIsExitTwo) {
  const std::string results = Write("r.json", R"({"summary":{"raw":{}}})");
  const std::string baseline = Write("b.json", R"({"summary":{"raw":{"rmse_total_m":19.2}}})");
  std::string err;
  EXPECT_EQ(Run("gate --results=" + results + " --baseline=" + baseline, &err), 2);
  EXPECT_NE(err.find("r.json:1: summary.raw.rmse_total_m: missing"), std::string::npos) << err;
}

// --- output: a method name from a document reaches the report as \u00XX, not as a terminal
// escape or a second line.
TEST_F(Robustness, GateShowsControlCharactersOfMethodNamesEscaped) {
  const std::string results =
      Write("r.json", R"({"summary":{"\u001b[31mred\nx":{"rmse_total_m":30}}})");
  const std::string baseline =
      Write("b.json", R"({"summary":{"\u001b[31mred\nx":{"rmse_total_m":19.2}}})");
  EXPECT_EQ(Run("gate --results=" + results + " --baseline=" + baseline + " >" + Path("out.txt")),
            1);
  const std::string out = ReadText(Path("out.txt"));
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << out;
  EXPECT_NE(out.find("gate: REGRESSION \\u001b[31mred\\u000ax"), std::string::npos) << out;
  EXPECT_NE(out.find("gate: \\u001b[31mred\\u000ax total RMSE 30 m"), std::string::npos) << out;
}

// --- hang: axis ranges whose span overflows, or too narrow for their magnitude.
TEST_F(Robustness, HangTicksOfRangesThatOverflowAreFewAndInside) {
  for (const auto& [lo, hi] : {std::pair{-1e308, 1e308}, std::pair{1e300, 1e300 * (1 + 1e-15)},
                                std::pair{-1.7e308, -1e-300}, std::pair{4.9e-324, 4.9e-324}}) {
    const adsbtrack::plots::Ticks ticks = adsbtrack::plots::LinearTicks(lo, hi, 6);
    ASSERT_GE(ticks.major.size(), 2u) << lo << " " << hi;
    EXPECT_LE(ticks.major.size(), adsbtrack::plots::kMaxTicks + 1);
    const auto range = adsbtrack::plots::SafeRange(lo, hi);
    EXPECT_TRUE(std::isfinite(range.second - range.first));
    EXPECT_LT(range.first, range.second);
    for (double tick : ticks.major) EXPECT_TRUE(tick >= range.first && tick <= range.second);
    if (lo > 0.0) {
      const adsbtrack::plots::Ticks log = adsbtrack::plots::LogTicks(lo, hi, 6);
      EXPECT_LE(log.major.size() + log.minor.size(), 10000u);
    }
  }
}

// --- silent wrong number: a number too large for a double, with or without an exponent.
TEST_F(Robustness, SilentWrongNumberThatOverflowsIsNotFiniteInEveryReader) {
  const std::string big = "1" + std::string(309, '0');
  std::string why;
  EXPECT_FALSE(adsbtrack::ParseFiniteDouble(big, &why).has_value());
  EXPECT_EQ(why, "not finite");
  EXPECT_FALSE(adsbtrack::ParseFiniteDouble("-" + big + ".5", &why).has_value());
  ASSERT_TRUE(adsbtrack::ParseFiniteDouble("1e-400", &why).has_value());  // underflow: 0
  EXPECT_EQ(*adsbtrack::ParseFiniteDouble("1e-400", &why), 0.0);
  EXPECT_EQ(*adsbtrack::ParseFiniteDouble("0." + std::string(400, '0') + "1", &why), 0.0);

  std::string flight = ReadText(Flight("f.csv"));
  flight.replace(flight.find("118.8003"), 8, big);
  Write("big.csv", flight);
  std::string err;
  EXPECT_EQ(Run("filter --strict --input=" + Path("big.csv") + " --output=" + Path("o.csv"), &err),
            2);
  EXPECT_NE(err.find("big.csv:3: lon_deg: not finite"), std::string::npos) << err;

  const std::string opensky = Write(
      "os.csv",
      "time,icao24,lat,lon,velocity,heading,vertrate,onground,baroaltitude,geoaltitude,"
      "lastposupdate\n1000,abc123,52.0,5.0,100,90,0,false,1000,1050,999.5\n1001,abc123,52.0," +
          big + ",100,90,0,false,1000,1050,1000.5\n");
  EXPECT_EQ(Run("filter --strict --input=" + opensky + " --output=" + Path("o2.csv"), &err), 2);
  EXPECT_NE(err.find("os.csv:3: lon: not finite"), std::string::npos) << err;
}

// --- silent data loss: a pipe is opened once; detection does not eat its first lines.
TEST_F(Robustness, SilentDataLossPipedInputIsReadWhole) {
  ASSERT_EQ(Run(std::string("filter --input=") + kSbs + " --output=" + Path("file.csv") +
                " --metrics=" + Path("file.json")),
            0);
  const std::string from_file = ReadText(Path("file.csv"));
  for (const std::string& input : {std::string("/dev/stdin"), std::string("-")}) {
    std::string err;
    ASSERT_EQ(Run("filter --input=" + input + " --output=" + Path("pipe.csv") + " --metrics=" +
                      Path("pipe.json"),
                  &err, std::string("cat ") + kSbs + " | "),
              0)
        << err;
    EXPECT_EQ(ReadText(Path("pipe.csv")), from_file) << input;
    const adsbtrack::Json a = adsbtrack::Json::ParseFile(Path("file.json"));
    const adsbtrack::Json b = adsbtrack::Json::ParseFile(Path("pipe.json"));
    EXPECT_EQ(a.Find("rows_read")->number(), b.Find("rows_read")->number()) << input;
  }
  // A flight CSV through a pipe too (its header is the line detection reads).
  const std::string flight = Flight("f.csv");
  ASSERT_EQ(Run("filter --input=- --output=" + Path("f_pipe.csv"), nullptr, "cat " + flight + " | "),
            0);
  ASSERT_EQ(Run("filter --input=" + flight + " --output=" + Path("f_file.csv")), 0);
  EXPECT_EQ(ReadText(Path("f_pipe.csv")), ReadText(Path("f_file.csv")));
}

// --- input destroyed: no output may be an input, under any name.
TEST_F(Robustness, InputDestroyedNeverAnOutputThatIsAnInput) {
  const std::string input = Flight("x.csv");
  const std::string original = ReadText(input);
  fs::create_symlink(input, dir_ / "link.csv");
  const std::string params = Write("p.json", R"({"sigma_vw": [1, 1, 1]})");
  std::string err;
  for (const std::string& args :
       {"filter --input=" + input + " --output=" + input,
        "filter --input=" + input + " --output=" + Path("o.csv") + " --metrics=" + input,
        "filter --input=" + input + " --output=" + Path("link.csv"),
        "filter --input=" + input + " --output=" + (dir_ / "." / "x.csv").string(),
        "filter --input=" + input + " --params=" + params + " --output=" + params,
        "tune --objective=likelihood --max_iterations=1 --input=" + input + " --output=" + input}) {
    EXPECT_EQ(Run(args, &err), 2) << args;
    EXPECT_NE(err.find("is an input of this command"), std::string::npos) << args << "\n" << err;
    EXPECT_EQ(ReadText(input), original) << args;
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_FALSE(fs::exists(Path("o.csv")));
}

// --- wrong or partial outputs: distinct outputs, all or none, nothing left on a signal.
TEST_F(Robustness, PartialOutputsNeverTwoOutputsInOneFileNorTemporariesAfterASignal) {
  const std::string input = Flight("x.csv");
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + Path("o.csv") + " --metrics=" +
                    Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("already another output"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("o.csv")));

  // A flight long enough to be killed while its estimates are being written.
  std::ofstream big(Path("big.csv"));
  big << "t,x,y,z,vx,vy,vz\n";
  for (int k = 0; k < 400000; ++k) big << k << "," << 10.0 * k << ",0,100,10,0,0\n";
  big.close();
  for (const int signal_number : {SIGTERM, SIGINT}) {
    fs::create_directories(dir_ / "out");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const std::string output = "--output=" + (dir_ / "out" / "e.csv").string();
      const std::string metrics = "--metrics=" + (dir_ / "out" / "m.json").string();
      const std::string in = "--input=" + Path("big.csv");
      execl(ADSBTRACK_BINARY, ADSBTRACK_BINARY, "filter", in.c_str(), output.c_str(),
            metrics.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    // Until its temporary exists (the run has started writing), then the signal.
    for (int wait_ms = 0; wait_ms < 20000; wait_ms += 5) {
      bool started = false;
      for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
        started = started || entry.path().filename().string().find(".tmp.") != std::string::npos;
      }
      if (started) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(child, signal_number);
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), signal_number);
      EXPECT_FALSE(fs::exists(dir_ / "out" / "e.csv"));
    }
    EXPECT_TRUE(NoTemporariesIn(dir_ / "out")) << "signal " << signal_number;
    fs::remove_all(dir_ / "out");
  }
}

// --- special files: a FIFO or a device is never replaced by a regular file.
TEST_F(Robustness, SpecialFilesAreRefusedAndLeftAlone) {
  const std::string input = Flight("x.csv");
  ASSERT_EQ(mkfifo(Path("fifo").c_str(), 0600), 0);
  std::string err;
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + Path("fifo"), &err), 2);
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
  struct stat info {};
  ASSERT_EQ(stat(Path("fifo").c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + Path("o.csv") + " --metrics=/dev/null",
                &err),
            2);
  ASSERT_EQ(stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  EXPECT_EQ(Run("filter --input=" + input + " --output=" + dir_.string(), &err), 2);
}

// --- --strict: every reader honours it.
TEST_F(Robustness, StrictIsHonouredByTheOpenSkyAndSbsReaders) {
  const std::string header =
      "time,icao24,lat,lon,velocity,heading,vertrate,onground,baroaltitude,geoaltitude,"
      "lastposupdate\n";
  std::string good;
  for (int k = 0; k < 5; ++k) {
    good += std::to_string(1002 + k) + ",abc123,52.0," + std::to_string(5.003 + 0.0015 * k) +
            ",100,90,0,false,1000,1050," + std::to_string(1001.5 + k) + "\n";
  }
  for (const char* bad : {"1001,abc123,91,5.0015,100,90,0,false,1000,1050,1000.5\n",
                          "1001,abc123,abc,5.0015,100,90,0,false,1000,1050,1000.5\n"}) {
    const std::string file = Write(
        "os.csv", header + "1000,abc123,52.0,5.0,100,90,0,false,1000,1050,999.5\n" + bad + good);
    std::string err;
    EXPECT_EQ(Run("filter --input=" + file + " --output=" + Path("o.csv"), &err), 0) << err;
    EXPECT_EQ(Run("filter --strict --input=" + file + " --output=" + Path("s.csv"), &err), 2);
    EXPECT_NE(err.find("os.csv:3: lat:"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(Path("s.csv")));
  }
  std::string sbs = ReadText(kSbs);
  const size_t msg3 = sbs.find("MSG,3,");
  const size_t line_end = sbs.find('\n', msg3);
  std::string line = sbs.substr(msg3, line_end - msg3);
  // Field 15 (latitude) of the first airborne position.
  size_t at = 0;
  for (int comma = 0; comma < 14; ++comma) at = line.find(',', at) + 1;
  const size_t end = line.find(',', at);
  if (end > at) {
    line.replace(at, end - at, "91");
    sbs.replace(msg3, line_end - msg3, line);
    const std::string file = Write("bad.sbs", sbs);
    std::string err;
    EXPECT_EQ(Run("filter --strict --input=" + file + " --output=" + Path("s.csv"), &err), 2);
    EXPECT_NE(err.find("bad.sbs:"), std::string::npos) << err;
  }
}

// --- non-finite state: never an empty estimate field, never thousands of failed updates.
TEST_F(Robustness, NonFiniteStateIsRefusedOrRestartedNeverWrittenEmpty) {
  std::string err;
  const std::string input = Flight("x.csv");
  const std::string huge = Write("huge.json", R"({"sigma_vw": [1e300, 1, 1]})");
  EXPECT_EQ(Run("filter --input=" + input + " --params=" + huge + " --output=" + Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("huge.json:1: sigma_vw: sigmas must be in [1e-9, 1e6]"), std::string::npos)
      << err;

  std::string model = ReadText(ADSBTRACK_SOURCE_DIR "/tests/fuzz/corpus/model_file/tiny_lstm.json");
  const size_t std_at = model.find("\"std\": [");
  ASSERT_NE(std_at, std::string::npos);
  const size_t first = model.find_first_of("0123456789", std_at);
  model.replace(first, model.find_first_of(",\n", first) - first, "1e-300");
  Write("model.json", model);
  EXPECT_EQ(Run("filter --method=rnn --model=" + Path("model.json") + " --input=" + input +
                    " --output=" + Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("normalisation.std[0]"), std::string::npos) << err;

  // Time stamps 1e300 apart: every step is a gap, every row a finite restart.
  const std::string far = Write("far.csv",
                                "t,x,y,z,vx,vy,vz\n0,0,0,100,10,0,0\n1e300,5,0,100,10,0,0\n"
                                "2e300,9,0,100,10,0,0\n");
  ASSERT_EQ(Run("filter --input=" + far + " --output=" + Path("far_out.csv"), &err), 0) << err;
  std::istringstream rows(ReadText(Path("far_out.csv")));
  std::string row;
  std::getline(rows, row);  // header
  int data_rows = 0;
  while (std::getline(rows, row)) {
    ++data_rows;
    // t_s, x_m .. vz_mps: the first seven fields are all present.
    std::istringstream fields(row);
    std::string field;
    for (int c = 0; c < 7 && std::getline(fields, field, ','); ++c) {
      EXPECT_FALSE(field.empty()) << row;
    }
  }
  EXPECT_EQ(data_rows, 3);
}

// --- validation gaps: every flag bounded, every gate document checked.
TEST_F(Robustness, ValidationGapsOutOfRangeFlagsAndDocumentsAreRefused) {
  const std::string input = Flight("x.csv");
  std::string err;
  EXPECT_EQ(Run("filter --central_meridian_deg=400 --input=" + input + " --output=" + Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("--central_meridian_deg must be in [-180, 180]"), std::string::npos) << err;
  // NaN is the flag's "unset" default, but written by the user it is a bad value.
  for (const char* command : {"filter --output=", "tune --output="}) {
    EXPECT_EQ(Run(std::string(command) + Path("nan.out") + " --central_meridian_deg=nan --input=" +
                      input, &err),
              2) << command;
    EXPECT_NE(err.find("--central_meridian_deg must be in [-180, 180] (got nan)"),
              std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(Path("nan.out")));
  }
  EXPECT_EQ(Run("tune --kicks=1000000 --input=" + input + " --output=" + Path("p.json"), &err), 2);
  EXPECT_NE(err.find("--kicks"), std::string::npos) << err;
  const std::string dataset = ADSBTRACK_SOURCE_DIR "/data/uav10/dataset.json";
  EXPECT_EQ(Run("train --window=100000 --dataset=" + dataset + " --output=" + Path("m.json"), &err),
            2);
  EXPECT_NE(err.find("--window"), std::string::npos) << err;
  const std::string baseline = Write("b.json", R"({"summary":{"raw":{"rmse_total_m":19.2}}})");
  for (const char* results : {R"({"summary":{}})",
                                    R"({"summary":{"raw":{"rmse_total_m":-1}}})",
                                    R"({"summary":{"raw":{"rmse_total_m":"1"}}})", "[]"}) {
    Write("r.json", results);
    EXPECT_EQ(Run("gate --results=" + Path("r.json") + " --baseline=" + baseline, &err), 2)
        << results << "\n" << err;
  }
  EXPECT_FALSE(fs::exists(Path("o.csv")));
  EXPECT_FALSE(fs::exists(Path("p.json")));
}

// --- names: an output named after its input never merges two inputs into one file, and a
// legal name stays legal with its temporary.
TEST_F(Robustness, NamesOfOutputsAreUniquePerInputAndLegalWithTheirTemporaries) {
  std::string err;
  // Aircraft whose icao24 differ in punctuation only: the figures of each, and the overview.
  Write("names.csv",
        "icao24,t_s,x_m,y_m,z_m,segment\na.b,0,0,0,0,0\na.b,1,1,1,1,0\na-b,0,0,0,0,0\n"
        "a-b,1,1,1,1,0\n");
  ASSERT_EQ(Run("plot --estimates=" + Path("names.csv") + " --out=" + Path("figures"), &err), 0)
      << err;
  size_t pngs = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "figures")) {
    pngs += entry.path().extension() == ".png";
  }
  EXPECT_EQ(pngs, 11u);
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "a~2Eb_top.png"));
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "a~2Db_top.png"));

  // One fit per recording when recordings are tuned one by one: folders tell stems apart,
  // and the driver's own summary.json is never a fit.
  ASSERT_EQ(Run("tune --list_outputs --out=" + Path("fits") + " --input=" + Path("a/flight01.csv") +
                    "," + Path("b/flight01.csv") + "," + Path("rec/summary.txt") + " >" +
                    Path("listing.json"),
                &err),
            0)
      << err;
  const adsbtrack::Json listing = adsbtrack::Json::ParseFile(Path("listing.json"));
  std::vector<std::string> outputs;
  for (const adsbtrack::Json& output : listing.Find("outputs")->items()) {
    outputs.push_back(fs::path(output.Find("output")->string()).filename().string());
  }
  EXPECT_EQ(outputs, (std::vector<std::string>{"a-flight01.json", "b-flight01.json",
                                               "rec-summary.json"}));
  EXPECT_EQ(Run("tune --list_outputs --out=" + Path("fits") + " --input=" + Path("x.csv") + "," +
                    Path("./x.csv"),
                &err),
            2);
  EXPECT_NE(err.find("given twice"), std::string::npos) << err;

  // A 251-byte file name: its temporary is cut to fit the 255-byte limit.
  const std::string name = std::string(247, 'n') + ".csv";
  ASSERT_EQ(Run("filter --input=" + Flight("f.csv") + " --output=" + Path(name), &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir_ / name));
  EXPECT_TRUE(NoTemporariesIn(dir_));
}

// --- hang: a path named inside a file is read only when it is a regular file; a FIFO
// named on the command line is the user's and is read.
TEST_F(Robustness, HangNoFifoNamedInsideAFileIsOpened) {
  ASSERT_EQ(mkfifo(Path("fifo.csv").c_str(), 0600), 0);
  std::string err;
  Write("results.json",
        R"({"methods": ["raw"], "summary": {"raw": {"rmse_x_m": 1, "rmse_y_m": 1,
  "rmse_z_m": 1, "rmse_total_m": 1}}, "flights": [{"name": "f", "split": "test",
  "methods": {"raw": {"estimate_csv": "fifo.csv"}}}]})");
  EXPECT_EQ(Run("plot --results=" + Path("results.json") + " --out=" + Path("figures"), &err,
                "timeout 60 "),
            2);
  EXPECT_NE(err.find("results.json:3: flights[0].methods.raw.estimate_csv: not a regular file: "),
            std::string::npos)
      << err;
  Write("dataset.json", R"({"name": "f", "flights": [{"file": "fifo.csv", "split": "test"}]})");
  EXPECT_EQ(Run("bench --dataset=" + Path("dataset.json") + " --out=" + Path("bench"), &err,
                "timeout 60 "),
            2);
  EXPECT_NE(err.find("dataset.json:1: flights.file: not a regular file: "), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir_ / "figures" / "trajectory_top.png"));

  Write("p.json", R"({"sigma_vw": [1, 1, 1]})");
  ASSERT_EQ(mkfifo(Path("params.fifo").c_str(), 0600), 0);
  EXPECT_EQ(Run("filter --input=" + Flight("f.csv") + " --params=" + Path("params.fifo") +
                    " --output=" + Path("o.csv"),
                &err, "cat " + Path("p.json") + " >" + Path("params.fifo") + " & timeout 60 "),
            0)
      << err;
}

// --- silent data loss in messages: a key holding U+0000 is shown whole.
TEST_F(Robustness, SilentDataLossMessageOfAKeyWithANulIsWhole) {
  std::string err;
  const std::string input = Flight("f.csv");
  Write("bad.json", "{\"sigma_vw\": [1, 1, 1],\n \"a\\u0000b\": [1,]}");
  EXPECT_EQ(Run("filter --input=" + input + " --params=" + Path("bad.json") + " --output=" +
                    Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("bad.json:2: \"a\\u0000b\"[1]: invalid JSON: syntax error"),
            std::string::npos)
      << err;
  Write("unknown.json", "{\"sigma_vw\": [1, 1, 1],\n \"a\\u0000b\": 1}");
  EXPECT_EQ(Run("filter --input=" + input + " --params=" + Path("unknown.json") + " --output=" +
                    Path("o.csv"),
                &err),
            2);
  EXPECT_NE(err.find("unknown.json:2: a\\u0000b: unknown key (expected sigma_vw"),
            std::string::npos)
      << err;
}

// --- wrong exit status: bad input is 2, whatever layer finds it.
TEST_F(Robustness, ExitStatusOfBadInputIsTwo) {
  std::string err;
  fs::create_symlink("loop.csv", dir_ / "loop.csv");
  const std::string manifest = Write(
      "dataset.json", R"({"name": "loop", "flights": [{"file": "loop.csv", "split": "train"}]})");
  EXPECT_EQ(Run("train --dataset=" + manifest + " --output=" + Path("m.json"), &err), 2) << err;
  EXPECT_NE(err.find("dataset.json:1: flights.file"), std::string::npos) << err;
  const std::string dataset = ADSBTRACK_SOURCE_DIR "/data/uav10/dataset.json";
  EXPECT_EQ(Run("train --lr=1e300 --dataset=" + dataset + " --output=" + Path("m.json"), &err), 2);
  const std::string file = Write("existing", "x");
  EXPECT_EQ(Run("bench --dataset=" + dataset + " --out=" + file, &err), 2);
  EXPECT_NE(err.find("exists and is not a directory"), std::string::npos) << err;
  EXPECT_EQ(Run("simulate --count=1 --out=" + file, &err), 2);
  EXPECT_EQ(ReadText(file), "x");
}

}  // namespace
