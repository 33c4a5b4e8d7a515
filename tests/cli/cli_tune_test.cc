// `adsbtrack tune` through the binary: the written JSON reproduces the reported RMSE in
// `adsbtrack filter --params`, joint and likelihood fits run, and bad input exits 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/json.h"
#include "tests/support/temp_dir_test.h"
#include "tests/support/text_file.h"
#include "tuning/rmse_dispatch.h"
#include "tuning/synthetic_track.h"

namespace adsbtrack {
namespace {

namespace fs = std::filesystem;

class CliTune : public testing::TempDirTest {
 protected:
  // Cartesian CSV (docs/interfaces.md), 17 significant digits so the binary reads these values.
  std::string WriteTrack(const std::string& name, const CartesianTrack& track, bool truth) {
    std::ofstream out(Path(name));
    out.precision(17);
    out << "t,x,y,z,vx,vy,vz" << (truth ? ",tx,ty,tz,tvx,tvy,tvz" : "") << "\n";
    for (const CartesianSample& s : track.samples) {
      out << s.t_s;
      for (int i = 0; i < 6; ++i) out << "," << s.obs(i);
      if (truth) {
        for (int i = 0; i < 6; ++i) out << "," << s.truth(i);
      }
      out << "\n";
    }
    return Path(name);
  }

  // `environment`: NAME=VALUE assignments put before the command.
  int Run(const std::string& args, const std::string& environment = "") {
    const std::string command = (environment.empty() ? "" : environment + " ") +
                                std::string(ADSBTRACK_BINARY) + " " + args + " >" +
                                Path("stdout.txt") + " 2>" + Path("stderr.txt");
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string Stderr() const { return adsbtrack::testing::ReadText(Path("stderr.txt")); }

  static CartesianTrack Flight(int steps, std::uint64_t seed, int gap_before_step = -1) {
    SyntheticTrackOptions options;
    options.steps = steps;
    options.position_seed = seed;
    options.velocity_seed = seed + 1;
    options.gap_before_step = gap_before_step;
    return MakeSyntheticTrack(options);
  }

};

TEST_F(CliTune, TunedRmseIsWhatFilterWithTheWrittenParametersGives) {
  const std::string input = WriteTrack("flight.csv", Flight(400, 3, 150), true);
  ASSERT_EQ(Run("tune --input=" + input + " --output=" + Path("p.json") +
                " --starts=2 --max_iterations=15 --polish_iterations=30 --kicks=1"),
            0)
      << Stderr();
  // One progress line per start by default; the solver's iteration lines only with --v=1.
  EXPECT_NE(Stderr().find("tune: start 1/2"), std::string::npos) << Stderr();
  EXPECT_EQ(Stderr().find("] iteration "), std::string::npos) << Stderr();
  const Json params = Json::ParseFile(Path("p.json"));
  ASSERT_NE(params.Find("comment"), nullptr);
  const double tuned = params.Find("comment")->Find("rmse_total_m")->number();
  EXPECT_EQ(params.Find("comment")->Find("kind")->string(), "oracle");
  // The Jet passes ran in the best module this CPU runs (tuning/rmse_dispatch.h).
  EXPECT_EQ(params.Find("comment")->Find("isa")->string(),
            isa::IsaName(isa::ResolveRmseIsa(isa::Isa::kAuto)));
  ASSERT_EQ(Run("filter --input=" + input + " --output=" + Path("e.csv") + " --params=" +
                Path("p.json") + " --metrics=" + Path("m.json")),
            0)
      << Stderr();
  const double filtered = Json::ParseFile(Path("m.json")).Find("rmse_total_m")->number();
  EXPECT_NEAR(tuned, filtered, 1e-9 * filtered);
  EXPECT_LT(tuned, params.Find("comment")->Find("rmse_total_m_before")->number());
}

// --output=- is standard output, as for filter: the parameters JSON alone on stdout, no file
// named "-".
TEST_F(CliTune, OutputDashWritesTheParametersToStandardOutput) {
  const std::string input = WriteTrack("flight.csv", Flight(200, 4), true);
  ASSERT_EQ(Run("tune --input=" + input + " --output=- --starts=1 --max_iterations=3 "
                "--polish_iterations=3 --perturbation_rounds=0"),
            0)
      << Stderr();
  const Json params = Json::ParseFile(Path("stdout.txt"));
  EXPECT_EQ(params.Find("r_sigma")->size(), 6u);
  EXPECT_EQ(params.Find("comment")->Find("kind")->string(), "oracle");
  EXPECT_FALSE(fs::exists("-"));
}

TEST_F(CliTune, JointFitOverSeveralFilesAndInitStart) {
  const std::string a = WriteTrack("a.csv", Flight(200, 5), true);
  const std::string b = WriteTrack("b.csv", Flight(200, 9), true);
  // No kicks (the command's default has two): the bound below counts the starts and polish.
  const std::string short_solves = " --max_iterations=8 --polish_iterations=8 --kicks=0";
  ASSERT_EQ(Run("tune --input=" + a + " --output=" + Path("a.json") + " --starts=1" +
                short_solves),
            0)
      << Stderr();
  ASSERT_EQ(Run("tune --input=" + a + "," + b + " --output=" + Path("j.json") +
                " --starts=2 --threads=2 --init=" + Path("a.json") + short_solves),
            0)
      << Stderr();
  const Json joint = Json::ParseFile(Path("j.json"));
  EXPECT_EQ(joint.Find("comment")->Find("kind")->string(), "joint");
  EXPECT_EQ(joint.Find("comment")->Find("inputs")->size(), 2u);
  EXPECT_EQ(joint.Find("comment")->Find("truth_rows")->number(), 400.0);
  // Two starts and the polish, each at most 8 iterations (Ceres counts iteration 0 too).
  EXPECT_LE(joint.Find("comment")->Find("iterations")->number(), 3 * 9);
}

TEST_F(CliTune, InputWithoutTruthIsAnInputErrorForRmseButFineForLikelihood) {
  const std::string input = WriteTrack("notruth.csv", Flight(150, 4), false);
  EXPECT_EQ(Run("tune --input=" + input + " --output=" + Path("p.json")), 2);
  EXPECT_NE(Stderr().find("notruth.csv"), std::string::npos) << Stderr();
  EXPECT_FALSE(fs::exists(Path("p.json")));
  EXPECT_EQ(Run("tune --objective=likelihood --starts=1 --input=" + input + " --output=" +
                Path("p.json")),
            0)
      << Stderr();
  const Json params = Json::ParseFile(Path("p.json"));
  EXPECT_EQ(params.Find("comment")->Find("objective")->string(), "likelihood");
  EXPECT_TRUE(params.Find("comment")->Find("rmse_total_m")->is_null());
}

// Without --params a likelihood fit builds its design around the track's own noise estimate
// (where `filter`'s default stands), runs the objective's default of 2 starts, and names in
// "at_bounds" (and on standard error) any sigma that ended on a bound. A height held exactly
// (z constant, vz 0) makes the likelihood grow without limit as its sigmas shrink: they end
// on their lower bounds.
TEST_F(CliTune, LikelihoodStartsFromTheTrackEstimateAndReportsBounds) {
  CartesianTrack track = Flight(300, 4);
  for (CartesianSample& sample : track.samples) {
    sample.obs(2) = 1000.0;
    sample.obs(5) = 0.0;
  }
  const std::string input = WriteTrack("notruth.csv", track, false);
  ASSERT_EQ(Run("tune --objective=likelihood --input=" + input + " --output=" + Path("p.json")),
            0)
      << Stderr();
  const Json comment = *Json::ParseFile(Path("p.json")).Find("comment");
  EXPECT_EQ(comment.Find("base")->string(), "track noise estimate");
  EXPECT_EQ(comment.Find("starts")->size(), 2u);
  ASSERT_TRUE(comment.Find("at_bounds")->is_array());
  EXPECT_GE(comment.Find("at_bounds")->size(), 1u) << Stderr();
  for (size_t i = 0; i < comment.Find("at_bounds")->size(); ++i) {
    const std::string sigma = comment.Find("at_bounds")->items()[i].string();
    EXPECT_NE(Stderr().find("tune: " + sigma + " ended on its bound"), std::string::npos)
        << sigma << "\n" << Stderr();
  }
  // With --params the design is built around them, and --starts is honoured.
  ASSERT_EQ(Run("tune --objective=likelihood --starts=1 --params=" + Path("p.json") +
                " --input=" + input + " --output=" + Path("q.json")),
            0)
      << Stderr();
  const Json given = *Json::ParseFile(Path("q.json")).Find("comment");
  EXPECT_EQ(given.Find("base")->string(), "params");
  EXPECT_EQ(given.Find("starts")->size(), 1u);
}

TEST_F(CliTune, VerboseOneShowsTheSolverIterations) {
  const std::string input = WriteTrack("flight.csv", Flight(120, 5), true);
  ASSERT_EQ(Run("tune --input=" + input + " --output=" + Path("p.json") +
                " --starts=1 --max_iterations=2 --polish_iterations=1 --perturbation_rounds=0 "
                "--kicks=0 --final_cloud_samples=0 --v=1"),
            0)
      << Stderr();
  EXPECT_NE(Stderr().find("] iteration 1: rmse_total"), std::string::npos) << Stderr();
}

// The default log is one line per start (with an ETA), round, kick and cloud: a handful,
// where the solver's per-iteration lines (--v=1) are several times as many.
TEST_F(CliTune, DefaultLogIsShortWithOneLinePerStartAndAnEta) {
  const std::string input = WriteTrack("flight.csv", Flight(200, 5), true);
  const std::string args = "tune --input=" + input + " --output=" + Path("p.json") +
                           " --starts=3 --max_iterations=10 --polish_iterations=20 --kicks=1"
                           " --perturbation_rounds=1 --perturbation_samples=8"
                           " --final_cloud_samples=8";
  auto lines = [&] {
    const std::string text = Stderr();
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  };
  ASSERT_EQ(Run(args), 0) << Stderr();
  const int quiet = lines();
  EXPECT_LE(quiet, 25) << Stderr();
  for (int s = 1; s <= 3; ++s) {
    EXPECT_NE(Stderr().find("tune: start " + std::to_string(s) + "/3 ["), std::string::npos)
        << Stderr();
  }
  EXPECT_NE(Stderr().find("3/3 done, ETA 0 s"), std::string::npos) << Stderr();
  ASSERT_EQ(Run(args + " --v=1"), 0) << Stderr();
  EXPECT_GE(lines(), quiet + 20) << Stderr();
}

TEST_F(CliTune, HelpGivesEachCommandItsOwnFlagTextsAndDefaultsAsWritten) {
  ASSERT_EQ(Run("train --help"), 0);
  const std::string help = adsbtrack::testing::ReadText(Path("stdout.txt"));
  EXPECT_NE(help.find("--lr (double, default \"3e-4\")"), std::string::npos) << help;
  EXPECT_NE(help.find("the network's initial weights derive from it"), std::string::npos);
  EXPECT_EQ(help.find("missions and every noise source"), std::string::npos) << help;
  EXPECT_EQ(help.find("tune: threads running the local solves"), std::string::npos);
}

TEST_F(CliTune, BadFlagsExitTwo) {
  const std::string input = WriteTrack("flight.csv", Flight(50, 1), true);
  const std::string out = " --output=" + Path("p.json");
  EXPECT_EQ(Run("tune --input=" + input + out + " --objective=mae"), 2);
  EXPECT_EQ(Run("tune --input=" + input + out + " --starts=-1"), 2);
  EXPECT_EQ(Run("tune --input=" + input + out + " --threads=0"), 2);
  EXPECT_EQ(Run("tune --input=" + input + out + " --max_iterations=0"), 2);
  EXPECT_NE(Stderr().find("--max_iterations"), std::string::npos);
  EXPECT_EQ(Run("tune --input=" + input + out + " --final_cloud_samples=-1"), 2);
  EXPECT_NE(Stderr().find("--final_cloud_samples must be in [0, 100000] (got -1)"), std::string::npos) << Stderr();
  EXPECT_EQ(Run("tune --input=" + input + out + " --polish_iterations=0"), 2);
  EXPECT_EQ(Run("tune --input=" + input + out + " --no_such_flag=1"), 2);
  EXPECT_EQ(Run("tune --input=" + input + out, "ADSBTRACK_ISA=avx9"), 2);
  EXPECT_NE(Stderr().find("ADSBTRACK_ISA must be"), std::string::npos) << Stderr();
  EXPECT_EQ(Run("tune --input=" + input), 2);
  EXPECT_EQ(Run("tune --input=" + input + ",," + out), 2);
  EXPECT_EQ(Run("tune --input=" + input + "," + out), 2);
  EXPECT_NE(Stderr().find("--input: an empty file name"), std::string::npos) << Stderr();
  EXPECT_EQ(Run("tune --input=-,-" + out), 2);
  EXPECT_NE(Stderr().find("--input: standard input (-) given twice"), std::string::npos)
      << Stderr();
  EXPECT_EQ(Run("tune --input=" + Path("missing.csv") + out), 2);
  EXPECT_FALSE(fs::exists(Path("p.json")));
}

}  // namespace
}  // namespace adsbtrack
