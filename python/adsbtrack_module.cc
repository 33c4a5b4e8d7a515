// adsbtrack._adsbtrack: the C++ side of the Python package (python/adsbtrack/__init__.py).
//
// A DataFrame crosses the boundary as numpy arrays, one per column (core/io/ingest.h turns
// them into the tracks the command line's readers make of the same rows), and the
// estimates come back as arrays: the estimate CSV that `adsbtrack filter` writes
// (core/pipeline/filter_job.h) read back into columns, so every value is the command line's
// to the last bit, rounding included. A file path is read by the command line's readers.
// Errors carry the readers' messages (InputError and UsageError become ValueError). The GIL
// is released while the C++ code runs.
//
// glog: the module initialises it with no log file and nothing on standard error; every
// message goes to a sink that the package drains after each call into Python's logging
// (logger "adsbtrack").
//
// The argument checks mirror the command line's flag checks (cli/cli_flags.cc, cli_filter.cc,
// cli_tune.cc, cli_simulate.cc) bound for bound, with the argument's name in the message
// where the command line has --NAME; tests/python/test_arguments.py holds the two together.
#include <glog/logging.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/io/ingest.h"
#include "core/io/load_arguments.h"
#include "core/io/load_tracks.h"
#include "core/io/opensky_reader.h"
#include "core/io/params_json.h"
#include "core/isa/isa.h"
#include "core/pipeline/filter_job.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/track_scaling.h"
#include "core/util/errors.h"
#include "core/util/range_check.h"
#include "core/util/two_halves.h"
#include "data/dataset.h"
#include "data/traffic_preset.h"
#include "tuning/search_settings.h"
#include "tuning/tune_job.h"
#include "tuning/tune_result.h"

namespace py = pybind11;

namespace adsbtrack {
namespace {

// Every glog message, held until the package drains it (under the GIL) into logging.
class PythonLogSink : public google::LogSink {
 public:
  struct Record {
    int severity;
    std::string file;
    int line;
    std::string message;
  };

  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line, const google::LogMessageTime& /*time*/,
            const char* message, size_t message_len) override {
    Add(severity, base_filename, line, message, message_len);
  }
  // The overload glog 0.6 keeps for older sinks, recorded the same way.
  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line, const std::tm* /*time*/, const char* message,
            size_t message_len) override {
    Add(severity, base_filename, line, message, message_len);
  }

  std::vector<Record> Drain() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(records_, {});
  }

 private:
  // At most this many records are held between two drains (a call that logs more keeps
  // the first ones and counts the rest).
  static constexpr size_t kMaxRecords = 10000;

  void Add(int severity, const char* file, int line, const char* message, size_t length) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (records_.size() < kMaxRecords) {
      records_.push_back({severity, file != nullptr ? file : "", line,
                          std::string(message, length)});
    } else if (records_.size() == kMaxRecords) {
      records_.push_back({google::GLOG_WARNING, "adsbtrack_module.cc", __LINE__,
                          "more log messages were dropped"});
    }
  }

  std::mutex mutex_;
  std::vector<Record> records_;
};

// Never destroyed: glog may still hold it while the interpreter exits.
PythonLogSink* LogSink() {
  static PythonLogSink* const sink = new PythonLogSink();
  return sink;
}

void RouteGlogToSink() {
  if (!google::IsGoogleLoggingInitialized()) {
    google::InitGoogleLogging("adsbtrack");
    for (int severity = 0; severity < google::NUM_SEVERITIES; ++severity) {
      google::SetLogDestination(severity, "");  // "": no log file
    }
    FLAGS_logtostderr = false;
    FLAGS_alsologtostderr = false;
    FLAGS_stderrthreshold = google::NUM_SEVERITIES;  // nothing reaches standard error
  }
  google::AddLogSink(LogSink());
}

// An RNN model file, loaded once (adsbtrack.load_model).
struct PyModel {
  std::string path;
  rnn::RnnModel model;
};

// Runs `body`, mapping the project's exceptions to Python's.
template <typename Body>
auto MapErrors(Body body) -> decltype(body()) {
  try {
    return body();
  } catch (const InputError& error) {
    throw py::value_error(error.what());
  } catch (const UsageError& error) {
    throw py::value_error(error.what());
  }
}

// The same without the GIL.
template <typename Body>
auto WithoutGil(Body body) -> decltype(body()) {
  return MapErrors([&] {
    py::gil_scoped_release release;
    return body();
  });
}

AltitudeSource AltitudeFromArgument(const std::string& altitude) {
  if (altitude == "auto") return AltitudeSource::kGeometricElseBarometric;
  if (altitude == "geo") return AltitudeSource::kGeometric;
  if (altitude == "baro") return AltitudeSource::kBarometric;
  throw UsageError("altitude must be auto, geo or baro (got '" + altitude + "')");
}

void CheckVelocityAge(double max_velocity_age_s) {
  IngestOptions options;
  options.max_velocity_age_s = max_velocity_age_s;
  ValidateIngestOptions(options);
}

// cli_filter.cc's checks of method, model and smooth.
void CheckFilterRequest(const std::string& method, bool has_model, bool smooth) {
  if (method != "raw" && method != "imm" && method != "adaptive" && method != "rnn" &&
      method != "kf6d" && method != "kf6d-smoother") {
    throw UsageError("method must be raw, imm, rnn, adaptive, kf6d or kf6d-smoother (got '" +
                     method + "')");
  }
  if (method == "rnn" && !has_model) {
    throw UsageError("method rnn needs model= (adsbtrack.load_model)");
  }
  if (smooth && method != "imm" && method != "adaptive") {
    throw UsageError("smooth applies to method imm or adaptive (got '" + method +
                     "'; kf6d's smoother is method='kf6d-smoother')");
  }
}

void CheckFilterArguments(const std::string& method, bool has_model, bool smooth,
                          std::optional<double> central_meridian_deg, double gap_s,
                          const std::string& origin, const std::string& altitude,
                          double max_velocity_age_s, const std::string& format,
                          const std::string& kf6d_dt, const std::string& noise, bool has_params,
                          bool noise_estimate) {
  CheckFilterRequest(method, has_model, smooth);
  CheckGridAndGap("", central_meridian_deg, gap_s);  // None: unset, NaN: refused
  GridPerTrackFromOrigin("", origin);
  AltitudeFromArgument(altitude);
  CheckVelocityAge(max_velocity_age_s);
  ParseFeedFormat(format);
  if (kf6d_dt != "real" && kf6d_dt != "unit") {
    throw UsageError("kf6d_dt must be real or unit (got '" + kf6d_dt + "')");
  }
  if (noise != "estimate" && noise != "broadcast") {
    throw UsageError("noise must be estimate or broadcast (got '" + noise + "')");
  }
  // filter_job.cc's ValidateFilterRequest, in the module's argument names.
  if (noise == "broadcast" &&
      ((method != "imm" && method != "adaptive") || has_params || !noise_estimate)) {
    throw UsageError("noise='broadcast' puts the broadcast categories over each track's noise "
                     "estimate: it needs method imm or adaptive without params and with "
                     "noise_estimate");
  }
}

// adsbtrack.tune's search keywords.
SearchSettings SearchKeywords(double max_iterations, double polish_iterations,
                              double perturbation_rounds, double perturbation_samples,
                              double kicks, double kick_factor, double final_cloud_samples) {
  SearchSettings settings;
  settings.max_iterations = max_iterations;
  settings.polish_iterations = polish_iterations;
  settings.perturbation_rounds = perturbation_rounds;
  settings.perturbation_samples = perturbation_samples;
  settings.kicks = kicks;
  settings.kick_factor = kick_factor;
  settings.final_cloud_samples = final_cloud_samples;
  return settings;
}

// cli_tune.cc's RunTuneCommand and ValidateIterationFlags, in their order.
void CheckTuneArguments(const std::string& objective, double starts, double threads,
                        double max_iterations, double polish_iterations,
                        double perturbation_rounds, double perturbation_samples, double kicks,
                        double final_cloud_samples, double kick_factor,
                        std::optional<double> central_meridian_deg, double gap_s,
                        const std::string& format) {
  if (objective != "rmse" && objective != "likelihood") {
    throw UsageError("objective must be rmse or likelihood (got '" + objective + "')");
  }
  RequireInRange("starts", starts, 0, 1000);
  RequireInRange("threads", threads, 1, 1024);
  CheckSearchSettings(SearchKeywords(max_iterations, polish_iterations, perturbation_rounds,
                                     perturbation_samples, kicks, kick_factor,
                                     final_cloud_samples),
                      "");
  CheckGridAndGap("", central_meridian_deg, gap_s);  // None: unset, NaN: refused
  ParseFeedFormat(format);
}

// cli_simulate.cc's checks and SimulateDataset's (data/dataset.cc).
void CheckSimulateArguments(double count, const std::string& preset, double noise_scale) {
  RequireInRange("count", count, 1, 100000);
  if (!TrafficPresetFromName(preset)) {
    throw UsageError("preset must be " + TrafficPresetList() + ", not '" + preset + "'");
  }
  if (!(noise_scale > 0.0 && noise_scale <= 1000.0)) {
    throw UsageError("noise_scale must be in (0, 1000]");
  }
}

// A parameters JSON from the package: its text, the name its messages give it (the file,
// or the argument for a dict) and what the metrics say it was ("file P.json", "given").
using ParamsText = std::tuple<std::string, std::string, std::string>;

ImmParameters ParametersFromJson(const ParamsText& params) {
  const std::string& name = std::get<1>(params);
  return ParseImmParameters(Json::Parse(std::get<0>(params), name), name);
}

LoadOptions MakeLoadOptions(double gap_s, bool strict, std::optional<double> central_meridian_deg,
                            bool grid_per_track, const std::string& altitude) {
  LoadOptions options;
  options.altitude = AltitudeFromArgument(altitude);
  options.csv.strict = strict;
  options.gap_s = gap_s;
  if (central_meridian_deg && std::isfinite(*central_meridian_deg)) {
    options.grid.central_meridian_deg = *central_meridian_deg;
  }
  options.grid_per_track = grid_per_track;
  return options;
}

// A table from the package (adsbtrack/__init__.py, _Spec): its arrays, held so that
// the pointers in `table` stay valid while the GIL is released.
struct PyTable {
  IngestTable table;
  IngestOptions options;
  std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> arrays;
  py::array_t<int32_t, py::array::c_style | py::array::forcecast> aircraft;
  py::array_t<int8_t, py::array::c_style | py::array::forcecast> on_ground;
  py::array_t<int32_t, py::array::c_style | py::array::forcecast> callsign;
};

IngestLayout LayoutFromName(const std::string& layout) {
  if (layout == "feed") return IngestLayout::kFeed;
  if (layout == "flight") return IngestLayout::kFlight;
  if (layout == "cartesian") return IngestLayout::kCartesian;
  throw UsageError("unknown table layout '" + layout + "'");
}

// spec: {"layout": "feed" | "flight" | "cartesian", "rows": n, "source": name in messages,
//        "columns": {role: (name, float64 array of n)}, "aircraft": int32 array or None,
//        "aircraft_names": [str], "aircraft_column": str, "on_ground": int8 array or None,
//        "on_ground_column": str, "merge_velocity_rows": bool}
std::unique_ptr<PyTable> TableFromSpec(const py::dict& spec, const LoadOptions& load,
                                       const std::string& altitude, double max_velocity_age_s) {
  auto out = std::make_unique<PyTable>();
  IngestTable& table = out->table;
  table.source = spec["source"].cast<std::string>();
  table.layout = LayoutFromName(spec["layout"].cast<std::string>());
  table.rows = spec["rows"].cast<size_t>();
  const auto require_rows = [&](const py::array& array, const std::string& name) {
    if (!array || array.ndim() != 1 || static_cast<size_t>(array.shape(0)) != table.rows) {
      throw UsageError("column " + name + ": expected " + std::to_string(table.rows) +
                       " values");
    }
  };
  const py::dict columns = spec["columns"].cast<py::dict>();
  out->arrays.reserve(columns.size());
  for (const auto& item : columns) {
    const std::string role = item.first.cast<std::string>();
    const py::tuple entry = item.second.cast<py::tuple>();
    const std::string name = entry[0].cast<std::string>();
    out->arrays.push_back(
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(entry[1]));
    require_rows(out->arrays.back(), name);
    table.columns[role] = IngestColumn{name, out->arrays.back().data()};
  }
  if (!spec["aircraft"].is_none()) {
    out->aircraft =
        py::array_t<int32_t, py::array::c_style | py::array::forcecast>::ensure(spec["aircraft"]);
    require_rows(out->aircraft, "icao24");
    table.aircraft = out->aircraft.data();
    table.aircraft_names = spec["aircraft_names"].cast<std::vector<std::string>>();
    table.aircraft_column = spec["aircraft_column"].cast<std::string>();
  }
  if (!spec["on_ground"].is_none()) {
    out->on_ground =
        py::array_t<int8_t, py::array::c_style | py::array::forcecast>::ensure(spec["on_ground"]);
    require_rows(out->on_ground, "onground");
    table.on_ground = out->on_ground.data();
    table.on_ground_column = spec["on_ground_column"].cast<std::string>();
  }
  if (spec.contains("callsign") && !spec["callsign"].is_none()) {
    out->callsign =
        py::array_t<int32_t, py::array::c_style | py::array::forcecast>::ensure(spec["callsign"]);
    require_rows(out->callsign, "callsign");
    table.callsign = out->callsign.data();
    table.callsign_names = spec["callsign_names"].cast<std::vector<std::string>>();
  }
  out->options.load = load;
  out->options.altitude = AltitudeFromArgument(altitude);
  out->options.merge_velocity_rows = spec["merge_velocity_rows"].cast<bool>();
  out->options.max_velocity_age_s = max_velocity_age_s;
  return out;
}

// What became of a file's rows, as its reader's ReadReport tells: for a feed every row
// (the invariant of core/io/feed_report.h), in the table readers' reason names.
IngestCounts CountsFromReport(const ReadReport& report) {
  IngestCounts counts;
  counts.rows = report.rows_read;
  counts.used = report.rows_used;
  counts.velocity_rows = report.velocity_records;
  if (report.rows_skipped > 0) counts.dropped.emplace_back("skipped", report.rows_skipped);
  AddFeedDropped(report, &counts);
  return counts;
}

struct FilterOutput {
  bool from_table = false;
  EstimateColumnsData columns;
  std::string metrics_json;
  IngestCounts counts;
  // Per estimate row: the table row it came from (0-based; empty for a file).
  std::vector<int64_t> rows;
  // Per estimate row, the velocity as ADS-B reports it (ground speed, track from true
  // north, vertical rate; GaussKrugerGrid::VelocityToReport at the estimate's position);
  // empty for Cartesian input.
  std::vector<double> ground_speed_mps, track_deg, vrate_mps;
};

FilterOutput Filter(const LoadedTracks& inputs, const IngestCounts& counts, bool from_table,
                    const std::string& method, const std::optional<ParamsText>& params_json,
                    const PyModel* model, double gap_s, bool noise_estimate, bool smooth,
                    Kf6dDt kf6d_dt, NoiseSource noise_source) {
  FilterRequest request;
  request.method = method;
  request.kf6d_dt = kf6d_dt;
  request.noise_source = noise_source;
  if (params_json) {
    request.params = ParametersFromJson(*params_json);
    request.params_source = std::get<2>(*params_json);
  }
  if (method == "rnn") {
    request.model = &model->model;
    request.model_source = model->path;
  }
  request.run.gap_s = gap_s;
  request.noise_estimate = noise_estimate;
  request.smooth = smooth;
  request.isa = isa::IsaFromEnvironment();
  std::ostringstream estimates;
  const FilterResult result = FilterTracks(inputs, request, estimates);
  FilterOutput out;
  out.from_table = from_table;
  out.columns = ReadEstimateColumns(estimates.str());
  out.metrics_json = FilterMetricsJson(inputs, result, request).Dump();
  out.counts = counts;
  // Every row with its track's grid, for the velocity reports (two halves of the rows).
  std::vector<std::pair<const EstimateRow*, const GaussKrugerGrid*>> geodetic;
  for (size_t i = 0; i < inputs.tracks.size(); ++i) {
    if (from_table) {
      for (const CartesianSample& sample : inputs.tracks[i].samples) {
        out.rows.push_back(sample.source_line - 1);
      }
    }
    if (!inputs.grids[i]) continue;
    for (const EstimateRow& row : result.runs[i].rows) {
      geodetic.emplace_back(&row, &*inputs.grids[i]);
    }
  }
  out.ground_speed_mps.resize(geodetic.size());
  out.track_deg.resize(geodetic.size());
  out.vrate_mps.resize(geodetic.size());
  ForTwoHalves(geodetic.size(), kTwoHalvesFrom, [&](size_t begin, size_t end, int) {
    for (size_t k = begin; k < end; ++k) {
      const EstimateRow& row = *geodetic[k].first;
      const GaussKrugerGrid& grid = *geodetic[k].second;
      const GeodeticPoint p = grid.ToGeodetic(row.state.head<3>());
      const VelocityReport report =
          grid.VelocityToReport(p, row.state.segment<3>(3));
      out.ground_speed_mps[k] = report.ground_speed_mps;
      out.track_deg[k] = report.heading_deg;
      out.vrate_mps[k] = report.vrate_mps;
    }
  });
  if ((from_table && out.rows.size() != out.columns.rows) ||
      (!out.ground_speed_mps.empty() && out.ground_speed_mps.size() != out.columns.rows)) {
    throw std::logic_error("estimate rows and tracks' samples differ in number");
  }
  return out;
}

// A vector handed to numpy without a copy.
template <class T>
py::array_t<T> ToArray(std::vector<T>&& values) {
  auto* held = new std::vector<T>(std::move(values));
  py::capsule owner(held, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(static_cast<py::ssize_t>(held->size()), held->data(), owner);
}

py::dict CountsToPython(const IngestCounts& counts) {
  py::dict out;
  out["rows"] = counts.rows;
  out["used"] = counts.used;
  out["velocity_rows"] = counts.velocity_rows;
  py::list dropped;
  for (const auto& [reason, rows] : counts.dropped) dropped.append(py::make_tuple(reason, rows));
  out["dropped"] = dropped;
  return out;
}

py::dict FilterOutputToPython(FilterOutput&& out) {
  py::dict result;
  py::list columns;
  EstimateColumnsData& data = out.columns;
  for (size_t j = 0; j < data.header.size(); ++j) {
    const std::string& name = data.header[j];
    if (name == "icao24") {
      columns.append(py::make_tuple(name, ToArray(std::move(data.icao24))));
    } else if (name == "segment") {
      columns.append(py::make_tuple(name, ToArray(std::move(data.segment))));
    } else if (!data.texts[j].empty() || IsEstimateTextColumn(name)) {
      columns.append(py::make_tuple(name, py::cast(std::move(data.texts[j]))));
    } else {
      columns.append(py::make_tuple(name, ToArray(std::move(data.numbers[j]))));
    }
  }
  result["columns"] = columns;
  result["icao24_names"] = data.names;
  result["rows"] =
      out.from_table ? py::object(ToArray(std::move(out.rows))) : py::object(py::none());
  result["metrics_json"] = out.metrics_json;
  result["counts"] = CountsToPython(out.counts);
  result["ground_speed_mps"] = ToArray(std::move(out.ground_speed_mps));
  result["track_deg"] = ToArray(std::move(out.track_deg));
  result["vrate_mps"] = ToArray(std::move(out.vrate_mps));
  return result;
}

// Returns the parameters JSON text `tune --output` writes (with its "comment" record).
std::string Tune(std::vector<LoadedTracks> inputs,
                 const std::vector<std::string>& names, const std::string& objective,
                 const std::optional<ParamsText>& params_json,
                 const std::optional<ParamsText>& init_json, int starts, int threads,
                 int max_iterations, int polish_iterations, int perturbation_rounds,
                 int perturbation_samples, int kicks, double kick_factor,
                 int final_cloud_samples, double gap_s) {
  if (inputs.empty()) throw UsageError("no flight to tune on");
  const TuneObjective kind =
      objective == "rmse" ? TuneObjective::kRmse : TuneObjective::kLikelihood;
  std::optional<ImmParameters> params;
  if (params_json) params = ParametersFromJson(*params_json);
  TuneOptions options;
  options.starts = starts;
  options.threads = threads;
  ApplySearchSettings(SearchKeywords(max_iterations, polish_iterations, perturbation_rounds,
                                     perturbation_samples, kicks, kick_factor,
                                     final_cloud_samples),
                      &options);
  options.run.gap_s = gap_s;
  options.progress = false;
  options.isa = isa::IsaFromEnvironment();
  if (init_json) options.init = ParametersFromJson(*init_json).noise;
  std::vector<CartesianTrack> tracks;
  const size_t n_inputs = inputs.size();
  for (size_t i = 0; i < n_inputs; ++i) AddTuneInput(std::move(inputs[i]), names[i], kind, &tracks);
  const TuneResult result = RunTune(tracks, names.front(), kind, params, options);
  Json json = ImmParametersToJson(result.parameters);
  const Json info = TuneRecord(result, "adsbtrack.tune (Python)", Json(), n_inputs, gap_s);
  json.Set("comment", info);
  return json.Dump();
}

// Simulates into out_dir (dataset.json and the flight CSVs); returns dataset.json's path.
std::string Simulate(const std::string& out_dir, std::uint64_t seed, int count,
                     const std::string& preset, double noise_scale) {
  SimulationOptions options;
  options.out_dir = out_dir;
  options.seed = seed;
  options.count = count;
  options.preset = preset;
  options.noise_scale = noise_scale;
  SimulateDataset(options);
  return out_dir + "/dataset.json";
}

}  // namespace
}  // namespace adsbtrack

PYBIND11_MODULE(_adsbtrack, m) {
  using namespace adsbtrack;  // NOLINT(build/namespaces)
  m.doc() = "adsbtrack's C++ core (use the adsbtrack package, not this module)";
  RouteGlogToSink();
  m.def("_drain_log", [] {
    py::list records;
    for (PythonLogSink::Record& record : LogSink()->Drain()) {
      records.append(py::make_tuple(record.severity, record.file, record.line, record.message));
    }
    return records;
  });
  m.def("_set_library_dir", [](const std::string& directory) { isa::SetModuleDirectory(directory); });
  m.def("_check_filter_arguments", [](const std::string& method, bool has_model, bool smooth,
                                      std::optional<double> central_meridian_deg, double gap_s,
                                      const std::string& origin, const std::string& altitude,
                                      double max_velocity_age_s, const std::string& format,
                                      const std::string& kf6d_dt, const std::string& noise,
                                      bool has_params, bool noise_estimate) {
    WithoutGil([&] {
      CheckFilterArguments(method, has_model, smooth, central_meridian_deg, gap_s, origin,
                           altitude, max_velocity_age_s, format, kf6d_dt, noise, has_params,
                           noise_estimate);
      return 0;
    });
  });
  m.def("_check_tune_arguments", [](const std::string& objective, double starts, double threads,
                                    double max_iterations, double polish_iterations,
                                    double perturbation_rounds, double perturbation_samples,
                                    double kicks, double final_cloud_samples, double kick_factor,
                                    std::optional<double> central_meridian_deg, double gap_s,
                                    const std::string& format) {
    WithoutGil([&] {
      CheckTuneArguments(objective, starts, threads, max_iterations, polish_iterations,
                         perturbation_rounds, perturbation_samples, kicks, final_cloud_samples,
                         kick_factor, central_meridian_deg, gap_s, format);
      return 0;
    });
  });
  m.def("_check_simulate_arguments",
        [](double count, const std::string& preset, double noise_scale) {
          WithoutGil([&] {
            CheckSimulateArguments(count, preset, noise_scale);
            return 0;
          });
        });
  py::class_<PyModel, std::shared_ptr<PyModel>>(m, "Model")
      .def_readonly("path", &PyModel::path)
      .def_property_readonly("features",
                             [](const PyModel& model) {
                               return std::string(rnn::FeatureSetName(
                                   rnn::ModelFeatureSet(model.model, model.path)));
                             })
      .def_property_readonly("sigma_base",
                             [](const PyModel& model) {
                               return std::string(rnn::SigmaBaseName(
                                   rnn::ModelSigmaBase(model.model, model.path)));
                             })
      .def_property_readonly("training_json",
                             [](const PyModel& model) { return model.model.training.Dump(); })
      .def("__repr__", [](const PyModel& model) { return "<adsbtrack.Model " + model.path + ">"; });
  m.def("_load_model", [](const std::string& path) {
    return WithoutGil([&] {
      auto model = std::make_shared<PyModel>();
      model->path = path;
      model->model = rnn::LoadModel(path);
      return model;
    });
  });
  // data: a table spec (dict, TableFromSpec) or a file path (str) with its format.
  m.def("_filter",
        [](const py::object& data, const std::string& format, const std::string& method,
           const std::optional<ParamsText>& params_json, const std::shared_ptr<PyModel>& model,
           double gap_s, bool strict, bool noise_estimate, bool smooth,
           std::optional<double> central_meridian_deg, const std::string& origin,
           const std::string& altitude, double max_velocity_age_s, const std::string& kf6d_dt,
           const std::string& noise) {
          std::unique_ptr<PyTable> table;
          std::string path;
          Kf6dDt dt = Kf6dDt::kReal;
          NoiseSource noise_source = NoiseSource::kEstimate;
          const LoadOptions load = MapErrors([&] {
            CheckFilterArguments(method, model != nullptr, smooth, central_meridian_deg, gap_s,
                                 origin, altitude, max_velocity_age_s, format, kf6d_dt, noise,
                                 params_json.has_value(), noise_estimate);
            dt = ParseKf6dDt(kf6d_dt);
            noise_source = ParseNoiseSource(noise);
            const LoadOptions options = MakeLoadOptions(
                gap_s, strict, central_meridian_deg, GridPerTrackFromOrigin("", origin), altitude);
            if (py::isinstance<py::dict>(data)) {
              table = TableFromSpec(data.cast<py::dict>(), options, altitude, max_velocity_age_s);
            } else {
              path = data.cast<std::string>();
            }
            return options;
          });
          FilterOutput out = WithoutGil([&] {
            if (table) {
              const IngestedTable ingested = IngestColumns(table->table, table->options);
              return Filter(ingested.loaded, ingested.counts, true, method, params_json,
                            model.get(), gap_s, noise_estimate, smooth, dt, noise_source);
            }
            const LoadedTracks loaded = LoadTracks(path, format, load);
            return Filter(loaded, CountsFromReport(loaded.report), false, method, params_json,
                          model.get(), gap_s, noise_estimate, smooth, dt, noise_source);
          });
          return FilterOutputToPython(std::move(out));
        });
  // inputs: table specs or file paths, as _filter's data.
  m.def("_tune",
        [](const py::list& inputs, const std::vector<std::string>& names,
           const std::string& format, const std::string& objective,
           const std::optional<ParamsText>& params_json,
           const std::optional<ParamsText>& init_json, int starts, int threads,
           int max_iterations, int polish_iterations, int perturbation_rounds,
           int perturbation_samples, int kicks, double kick_factor, int final_cloud_samples,
           double gap_s, bool strict, std::optional<double> central_meridian_deg,
           const std::string& altitude, double max_velocity_age_s) {
          std::vector<std::unique_ptr<PyTable>> tables(inputs.size());
          std::vector<std::string> paths(inputs.size());
          const LoadOptions load = MapErrors([&] {
            CheckTuneArguments(objective, starts, threads, max_iterations, polish_iterations,
                               perturbation_rounds, perturbation_samples, kicks,
                               final_cloud_samples, kick_factor, central_meridian_deg, gap_s,
                               format);
            const LoadOptions options = MakeLoadOptions(gap_s, strict, central_meridian_deg, false, altitude);
            for (size_t i = 0; i < inputs.size(); ++i) {
              if (py::isinstance<py::dict>(inputs[i])) {
                tables[i] = TableFromSpec(inputs[i].cast<py::dict>(), options, altitude,
                                          max_velocity_age_s);
              } else {
                paths[i] = inputs[i].cast<std::string>();
              }
            }
            return options;
          });
          return WithoutGil([&] {
            std::vector<LoadedTracks> loaded(tables.size());
            for (size_t i = 0; i < tables.size(); ++i) {
              loaded[i] = tables[i] ? IngestColumns(tables[i]->table, tables[i]->options).loaded
                                    : LoadTracks(paths[i], format, load);
            }
            return Tune(std::move(loaded), names, objective, params_json, init_json, starts, threads,
                        max_iterations, polish_iterations, perturbation_rounds,
                        perturbation_samples, kicks, kick_factor, final_cloud_samples, gap_s);
          });
        });
  m.def("_simulate", [](const std::string& out_dir, std::uint64_t seed, int count,
                        const std::string& preset, double noise_scale) {
    return WithoutGil([&] {
      CheckSimulateArguments(count, preset, noise_scale);
      return Simulate(out_dir, seed, count, preset, noise_scale);
    });
  });
}
