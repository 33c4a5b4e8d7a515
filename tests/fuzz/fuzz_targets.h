// The fuzz entry points: one per reader, shared by the libFuzzer executables
// (tests/fuzz/*_fuzzer.cc, built with ADSBTRACK_FUZZ=ON and clang) and the regression
// replay (tests/fuzz/fuzz_regression_test.cc, always built), so that an input that once
// crashed a target is replayed through exactly the same code on every test run.
//
// Contract of every entry point, for arbitrary bytes:
//   - InputError and UsageError are the expected outcomes of bad input: caught, ignored;
//   - a successfully returned value satisfies the reader's documented invariants, checked
//     here: every numeric field finite (NaN only where the type documents "absent"), times
//     strictly increasing, values inside the documented limits; a violation throws
//     FuzzInvariantError;
//   - anything else (another exception, a crash, a sanitizer report) escapes: a bug.
// Path-taking readers get the bytes through a file in a private scratch directory
// (ScratchDirectory), rewritten for every input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace adsbtrack::fuzz {

// A returned value broke a documented invariant (e.g. a NaN in a returned Flight).
class FuzzInvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

using FuzzEntry = void (*)(const std::uint8_t* data, std::size_t size);

struct FuzzTarget {
  const char* name;  // the corpus and regressions folder name, and `fuzz_<name>`
  FuzzEntry run;
};

void FuzzFlightCsv(const std::uint8_t* data, std::size_t size);      // ReadFlightCsv
void FuzzCartesianCsv(const std::uint8_t* data, std::size_t size);   // ReadCartesianCsv
void FuzzOpenSky(const std::uint8_t* data, std::size_t size);        // ReadOpenSky (stream)
void FuzzSbs(const std::uint8_t* data, std::size_t size);            // ReadSbs (stream)
void FuzzParamsJson(const std::uint8_t* data, std::size_t size);     // ParseImmParameters
void FuzzDatasetManifest(const std::uint8_t* data, std::size_t size);  // ReadDatasetManifest
void FuzzModelFile(const std::uint8_t* data, std::size_t size);      // rnn::ModelFromJson
void FuzzLoadTracks(const std::uint8_t* data, std::size_t size);     // LoadTracks + RunImm
void FuzzResultsJson(const std::uint8_t* data, std::size_t size);    // the gate's checks
void FuzzAxisTicks(const std::uint8_t* data, std::size_t size);      // plots/ticks.h
// core/live/line_splitter.h (adsbtrack track's lines out of socket reads): any cut of the
// chunks gives the same lines and rejects as one chunk; no line over the limit.
void FuzzLineSplitter(const std::uint8_t* data, std::size_t size);
// core/pipeline/feed_stream.h against the loaded path (LoadTracksFromText + FilterTracks): both
// refuse the feed, or both give the same estimate CSV and metrics bytes.
void FuzzFeedStream(const std::uint8_t* data, std::size_t size);
// plots/estimate_figures.h (`plot --estimates`): any estimate CSV is drawn or refused.
void FuzzEstimateFigures(const std::uint8_t* data, std::size_t size);

// core/live/feed_input.h (adsbtrack track's AVR, Beast and detected feeds, through the
// tracker): any cut of the reads gives the same estimates, counts and refusal as one read;
// the counts balance; one line per estimate, no non-finite number as text; only detection
// may refuse (InputError).
void FuzzLiveAvr(const std::uint8_t* data, std::size_t size);
void FuzzLiveBeast(const std::uint8_t* data, std::size_t size);
void FuzzLiveAuto(const std::uint8_t* data, std::size_t size);
// core/live/feed_recorder.h (`filter --connect`'s recording of a detected feed): any cut of
// the reads gives the same recording, format and refusal as one read; the recording holds no
// non-finite number, and `filter`'s reader of its format reads it or refuses it (InputError).
void FuzzFeedRecorder(const std::uint8_t* data, std::size_t size);

// Every target, in a fixed order.
const std::vector<FuzzTarget>& FuzzTargets();
// The target called `name`; throws std::invalid_argument when there is none.
const FuzzTarget& FindFuzzTarget(const std::string& name);

// Raises glog's threshold so that the readers' per-line warnings do not flood the fuzzer's
// output (errors still print).
void QuietLogging();

// A private directory (mkdtemp under $TMPDIR or /tmp), created on first use and removed at
// process exit.
const std::string& ScratchDirectory();

}  // namespace adsbtrack::fuzz
