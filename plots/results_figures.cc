#include "plots/results_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/util/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/csv_table.h"
#include "core/io/file_names.h"
#include "plots/figures.h"
#include "plots/study_figures.h"

namespace adsbtrack {
namespace plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kRequiredColumns[] = {"t_s", "x_m", "y_m", "z_m"};
const char* const kOptionalColumns[] = {
    "sigma_vw_x",      "sigma_vw_y",      "sigma_vw_z",      "sigma_jw_x",
    "sigma_jw_y",      "sigma_jw_z",      "r_sigma_x_m",     "r_sigma_y_m",
    "r_sigma_z_m",     "r_sigma_vx_mps",  "r_sigma_vy_mps",  "r_sigma_vz_mps",
    "true_x_m",        "true_y_m",        "true_z_m",        "noise_sigma_h_m",
    "noise_sigma_v_m", "noise_sigma_vel_mps"};
const char* const kSigmaColumns[] = {
    "sigma_vw_x", "sigma_vw_y", "sigma_vw_z", "sigma_jw_x", "sigma_jw_y", "sigma_jw_z",
    "r_sigma_x_m", "r_sigma_y_m", "r_sigma_z_m", "r_sigma_vx_mps", "r_sigma_vy_mps",
    "r_sigma_vz_mps"};

// Access to results.json members with errors naming the key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const Json& Member(const Json& object, const std::string& key, const std::string& path) const {
    if (!object.is_object()) throw Error(object, path, "not an object");
    const Json* value = object.Find(key);
    if (value == nullptr) throw Error(object, Join(path, key), "missing");
    return *value;
  }
  const Json& Object(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = Member(object, key, path);
    if (!value.is_object()) throw Error(value, Join(path, key), "not an object");
    return value;
  }
  const Json& Array(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = Member(object, key, path);
    if (!value.is_array()) throw Error(value, Join(path, key), "not an array");
    return value;
  }
  std::string String(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = Member(object, key, path);
    if (!value.is_string()) throw Error(value, Join(path, key), "not a string");
    return value.string();
  }
  double Number(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = Member(object, key, path);
    if (!value.is_number() || !std::isfinite(value.number())) {
      throw Error(value, Join(path, key), "not a finite number");
    }
    return value.number();
  }
  InputError Error(const Json& at, const std::string& path, const std::string& what) const {
    return InputError(file_, at.line(), path, what);
  }
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? JsonKeyForMessage(key) : path + "." + JsonKeyForMessage(key);
  }

 private:
  std::string file_;
};

// Values of `column` of `source` at the times `t_s` (exact match to 1 microsecond).
std::vector<double> AlignByTime(const EstimateTable& source, const std::string& column,
                                const std::vector<double>& t_s) {
  std::vector<double> out(t_s.size(), kNaN);
  const std::vector<double>& source_t = source.Column("t_s");
  const std::vector<double>& values = source.Column(column);
  if (values.empty()) return out;
  std::map<long long, size_t> index;
  for (size_t i = 0; i < source_t.size(); ++i) index[std::llround(source_t[i] * 1e6)] = i;
  for (size_t i = 0; i < t_s.size(); ++i) {
    const auto it = index.find(std::llround(t_s[i] * 1e6));
    if (it != index.end()) out[i] = values[it->second];
  }
  return out;
}

bool HasTruth(const EstimateTable& table) {
  return table.Has("true_x_m") && table.Has("true_y_m") && table.Has("true_z_m");
}

}  // namespace

JsonKeep ResultsFiguresKeep() {
  const JsonKeep all = JsonKeep::All();
  const JsonKeep flight = JsonKeep::Members(
      {{"name", all},
       {"split", all},
       {"methods", JsonKeep::Each(JsonKeep::Members({{"estimate_csv", all}}))}});
  return JsonKeep::Members({{"kind", all},
                            {"methods", all},
                            {"summary", all},
                            {"flights", JsonKeep::Each(flight)},
                            {"regimes", all}});
}

const std::vector<double>& EstimateTable::Column(const std::string& name) const {
  static const std::vector<double> kEmpty;
  const auto it = columns.find(name);
  return it == columns.end() ? kEmpty : it->second;
}

double EstimateCsvValue(std::string_view field, const std::string& path, int line,
                        const std::string& name) {
  if (field.empty()) {
    if (name == "t_s") throw InputError(path, line, name, "empty");
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::string why;
  const std::optional<double> parsed = ParseFiniteDouble(field, &why);
  if (!parsed) throw InputError(path, line, name, why);
  return *parsed;
}

EstimateTable ReadEstimateCsv(const std::string& path) {
  std::unique_ptr<CsvTable> csv = CsvTable::Open(path);
  EstimateTable table;
  table.path = path;
  std::vector<std::pair<std::string, int>> wanted;
  for (const char* name : kRequiredColumns) {
    const int column = csv->Column(name);
    if (column < 0) throw InputError(path, csv->header_line(), name, "missing column");
    wanted.emplace_back(name, column);
  }
  for (const char* name : kOptionalColumns) {
    const int column = csv->Column(name);
    if (column >= 0) wanted.emplace_back(name, column);
  }
  for (const auto& [name, column] : wanted) table.columns[name];
  CsvRecord record;
  while (csv->Next(&record)) {
    for (const auto& [name, column] : wanted) {
      const std::string_view field = static_cast<size_t>(column) < record.fields.size()
                                         ? TrimSpaces(record.fields[static_cast<size_t>(column)])
                                         : std::string_view();
      table.columns[name].push_back(EstimateCsvValue(field, path, record.line, name));
    }
    ++table.rows;
  }
  if (table.rows == 0) throw InputError(path, 0, "", "no data rows");
  return table;
}

namespace {

// results.json's "methods": a non-empty array of strings.
std::vector<std::string> ReadMethodNames(const Reader& reader, const Json& results) {
  const Json& methods_json = reader.Array(results, "methods", "");
  std::vector<std::string> methods;
  for (size_t i = 0; i < methods_json.items().size(); ++i) {
    const Json& item = methods_json.items()[i];
    if (!item.is_string()) throw reader.Error(item, "methods[" + std::to_string(i) + "]", "not a string");
    methods.push_back(item.string());
  }
  if (methods.empty()) throw reader.Error(methods_json, "methods", "empty");
  return methods;
}

// The first flight with split "test" (the one drawn), its key path and the number of test
// flights (the bars' mean is over them).
struct TestFlight {
  const Json* flight = nullptr;
  std::string path;
  int count = 0;
};

TestFlight FirstTestFlight(const Reader& reader, const Json& results) {
  const Json& flights = reader.Array(results, "flights", "");
  TestFlight test;
  for (size_t i = 0; i < flights.items().size(); ++i) {
    const std::string path = "flights[" + std::to_string(i) + "]";
    const Json& flight = flights.items()[i];
    if (reader.String(flight, "split", path) != "test") continue;
    ++test.count;
    if (test.flight == nullptr) {
      test.flight = &flight;
      test.path = path;
    }
  }
  if (test.flight == nullptr) throw reader.Error(flights, "flights", "no flight with split \"test\"");
  return test;
}

// Summary RMSE per method, in method order, for the bars.
std::vector<MethodRmse> SummaryRmse(const Reader& reader, const Json& results,
                                    const std::vector<std::string>& methods) {
  const Json& summary = reader.Object(results, "summary", "");
  std::vector<MethodRmse> rmse;
  for (const std::string& method : methods) {
    const Json& entry = reader.Object(summary, method, "summary");
    const std::string path = "summary." + method;
    rmse.push_back({method, reader.Number(entry, "rmse_x_m", path),
                    reader.Number(entry, "rmse_y_m", path), reader.Number(entry, "rmse_z_m", path),
                    reader.Number(entry, "rmse_total_m", path)});
  }
  return rmse;
}

// The test flight's estimate tables (flight_methods: its "methods"), in method order; a
// relative estimate_csv is relative to results_dir.
std::vector<EstimateTable> ReadMethodTables(const Reader& reader, const Json& flight_methods,
                                            const std::string& flight_path,
                                            const std::vector<std::string>& methods,
                                            const std::string& results_dir,
                                            const std::string& results_name) {
  std::vector<EstimateTable> tables;
  for (const std::string& method : methods) {
    const std::string path = flight_path + ".methods";
    const Json& entry = reader.Object(flight_methods, method, path);
    const std::string relative = reader.String(entry, "estimate_csv", Reader::Join(path, method));
    const std::filesystem::path csv_path =
        std::filesystem::path(relative).is_absolute()
            ? std::filesystem::path(relative)
            : std::filesystem::path(results_dir) / relative;
    RequireRegularFileNamedIn(csv_path.string(), results_name, entry.Find("estimate_csv")->line(),
                              Reader::Join(Reader::Join(path, method), "estimate_csv"));
    tables.push_back(ReadEstimateCsv(csv_path.string()));
  }
  return tables;
}

// The truth (from `truth`, when there is one) and every method's track; raw is drawn as
// observations.
std::vector<Series> TrajectorySeries(const EstimateTable* truth,
                                     const std::vector<std::string>& methods,
                                     const std::vector<EstimateTable>& tables) {
  std::vector<Series> tracks;
  if (truth != nullptr) {
    tracks.push_back({"truth", SeriesKind::kTruth, truth->Column("t_s"), truth->Column("true_x_m"),
                      truth->Column("true_y_m"), truth->Column("true_z_m")});
  }
  for (size_t m = 0; m < methods.size(); ++m) {
    const EstimateTable& table = tables[m];
    tracks.push_back({methods[m], methods[m] == "raw" ? SeriesKind::kObservation : SeriesKind::kEstimate,
                      table.Column("t_s"), table.Column("x_m"), table.Column("y_m"),
                      table.Column("z_m")});
  }
  return tracks;
}

// Per-step 3D error |p_hat - p_true| (m) of each method: against the table's own truth
// columns, or the truth table's aligned by time (NaN where no time matches).
std::vector<ErrorSeries> ErrorsAgainstTruth(const EstimateTable& truth,
                                            const std::vector<std::string>& methods,
                                            const std::vector<EstimateTable>& tables) {
  std::vector<ErrorSeries> errors;
  for (size_t m = 0; m < methods.size(); ++m) {
    const EstimateTable& table = tables[m];
    const std::vector<double>& t = table.Column("t_s");
    std::vector<double> tx, ty, tz;
    if (HasTruth(table)) {
      tx = table.Column("true_x_m");
      ty = table.Column("true_y_m");
      tz = table.Column("true_z_m");
    } else {
      tx = AlignByTime(truth, "true_x_m", t);
      ty = AlignByTime(truth, "true_y_m", t);
      tz = AlignByTime(truth, "true_z_m", t);
    }
    ErrorSeries e{methods[m], t, std::vector<double>(table.rows, kNaN)};
    const std::vector<double>& x = table.Column("x_m");
    const std::vector<double>& y = table.Column("y_m");
    const std::vector<double>& z = table.Column("z_m");
    for (size_t i = 0; i < table.rows; ++i) {
      e.error_3d_m[i] = std::sqrt((x[i] - tx[i]) * (x[i] - tx[i]) + (y[i] - ty[i]) * (y[i] - ty[i]) +
                                  (z[i] - tz[i]) * (z[i] - tz[i]));
    }
    errors.push_back(std::move(e));
  }
  return errors;
}

bool HasSigmaColumns(const EstimateTable& table) {
  bool has_sigmas = false;
  for (const char* name : kSigmaColumns) has_sigmas = has_sigmas || table.Has(name);
  return has_sigmas;
}

// The sigmas the RNN chose (the rnn table's columns) and the true noise sigmas, from the rnn
// table or the first table that has them, aligned by time.
SigmaHistory RnnSigmaHistory(const EstimateTable& table, const std::vector<EstimateTable>& tables) {
  SigmaHistory history;
  history.t_s = table.Column("t_s");
  const char* axes[3] = {"x", "y", "z"};
  for (size_t a = 0; a < 3; ++a) {
    history.r_sigma_pos_m[a] = table.Column(std::string("r_sigma_") + axes[a] + "_m");
    history.r_sigma_vel_mps[a] = table.Column(std::string("r_sigma_v") + axes[a] + "_mps");
    history.sigma_vw[a] = table.Column(std::string("sigma_vw_") + axes[a]);
    history.sigma_jw[a] = table.Column(std::string("sigma_jw_") + axes[a]);
  }
  auto noise = [&](const std::string& name) {
    if (table.Has(name)) return table.Column(name);
    for (const EstimateTable& other : tables) {
      if (other.Has(name)) return AlignByTime(other, name, history.t_s);
    }
    return std::vector<double>();
  };
  history.noise_sigma_h_m = noise("noise_sigma_h_m");
  history.noise_sigma_v_m = noise("noise_sigma_v_m");
  history.noise_sigma_vel_mps = noise("noise_sigma_vel_mps");
  return history;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> RenderAllFigures(
    const Json& results, const std::string& results_dir, const std::string& results_name) {
  const Reader reader(results_name);
  if (!results.is_object()) throw reader.Error(results, "", "not a JSON object");
  const Json* kind = results.Find("kind");
  if (kind != nullptr && kind->is_string() && kind->string() == "study") {
    return RenderStudyFigures(results, results_name);  // study.json (plots/study_figures.h)
  }
  // Everything is read and validated before anything is drawn.
  const std::vector<std::string> methods = ReadMethodNames(reader, results);
  const TestFlight test = FirstTestFlight(reader, results);
  const std::string flight_name = reader.String(*test.flight, "name", test.path);
  const Json& flight_methods = reader.Object(*test.flight, "methods", test.path);
  const std::vector<MethodRmse> rmse = SummaryRmse(reader, results, methods);
  const std::vector<EstimateTable> tables =
      ReadMethodTables(reader, flight_methods, test.path, methods, results_dir, results_name);
  const EstimateTable* truth = nullptr;
  for (const EstimateTable& table : tables) {
    if (truth == nullptr && HasTruth(table)) truth = &table;
  }

  const std::vector<Series> tracks = TrajectorySeries(truth, methods, tables);
  const std::string flight_title = flight_name + " (test flight)";
  std::vector<std::pair<std::string, std::string>> pngs;
  pngs.emplace_back("trajectory_top.png",
                    TrajectoryTopFigure(tracks, flight_title + ": trajectories, top view").EncodePng());
  pngs.emplace_back("trajectory_3d.png",
                    Trajectory3dFigure(tracks, flight_title + ": trajectories, oblique 3D view")
                        .EncodePng());
  if (truth != nullptr) {
    pngs.emplace_back("error_3d.png",
                      Error3dFigure(ErrorsAgainstTruth(*truth, methods, tables),
                                    flight_title + ": 3D position error per time step")
                          .EncodePng());
  }
  const std::string bars_title =
      "RMSE per axis, mean over " + std::to_string(test.count) + " test flight" +
      (test.count == 1 ? "" : "s");
  pngs.emplace_back("rmse_bars.png", RmseBarsFigure(rmse, bars_title).EncodePng());

  const auto rnn = std::find(methods.begin(), methods.end(), "rnn");
  if (rnn != methods.end()) {
    const EstimateTable& table = tables[static_cast<size_t>(rnn - methods.begin())];
    if (HasSigmaColumns(table)) {
      pngs.emplace_back("rnn_sigmas.png",
                        RnnSigmasFigure(RnnSigmaHistory(table, tables),
                                        flight_title +
                                            ": noise sigmas chosen by the RNN vs the true noise")
                            .EncodePng());
    }
  }
  return pngs;
}

std::vector<std::string> WriteAllFigures(const Json& results, const std::string& results_dir,
                                         const std::string& out_dir,
                                         const std::string& results_name) {
  const std::vector<std::pair<std::string, std::string>> pngs =
      RenderAllFigures(results, results_dir, results_name);
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> written;
  for (const auto& [name, bytes] : pngs) {
    const std::string path = (std::filesystem::path(out_dir) / name).string();
    WriteFileAtomically(path, bytes);
    written.push_back(path);
  }
  return written;
}

}  // namespace plots
}  // namespace adsbtrack
