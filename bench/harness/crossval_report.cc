#include "bench/harness/crossval_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/util/git_revision.h"

namespace adsbtrack {
namespace {

constexpr double kLevel = 0.95;

// The scored fixes of a file or of the pool: per method its errors, per fix its aircraft
// (an id unique over the set) and its time from the aircraft's first fix.
struct FixSet {
  std::vector<std::vector<double>> error_m;  // [method][fix]
  std::vector<int> aircraft;
  std::vector<double> offset_s;
  std::vector<int> fallbacks;  // [method]
};

void AddScores(const CrossvalScores& scores, int aircraft_offset, FixSet* set) {
  if (set->error_m.empty()) {
    set->error_m.resize(scores.error_m.size());
    set->fallbacks.assign(scores.error_m.size(), 0);
  }
  for (size_t m = 0; m < scores.error_m.size(); ++m) {
    set->error_m[m].insert(set->error_m[m].end(), scores.error_m[m].begin(),
                           scores.error_m[m].end());
    set->fallbacks[m] += scores.fallbacks[m];
  }
  for (int a : scores.fix_aircraft) set->aircraft.push_back(aircraft_offset + a);
  set->offset_s.insert(set->offset_s.end(), scores.fix_offset_s.begin(),
                       scores.fix_offset_s.end());
}

double MedianOf(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double MeanSquare(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? kNaN : sum / static_cast<double>(values.size());
}

// Index of the raw method of `kind` (raw-interp for offline, raw-extrap for online).
size_t ReferenceOf(const std::vector<CrossvalMethod>& methods, CrossvalKind kind) {
  for (size_t m = 0; m < methods.size(); ++m) {
    if (methods[m].raw && methods[m].kind == kind) return m;
  }
  throw std::logic_error("crossval: no raw method of a kind");
}

std::string FormatNumber(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

// The statistics of one set (module comment of crossval_report.h).
Json SetDocument(const FixSet& set, const std::vector<CrossvalMethod>& methods,
                 const CrossvalOptions& options) {
  Json json = Json::Object();
  const std::set<int> aircraft(set.aircraft.begin(), set.aircraft.end());
  std::vector<int> unit;
  std::string resampling = "aircraft";
  if (aircraft.size() >= 2) {
    unit = set.aircraft;
  } else if (options.single_aircraft_block_s > 0.0) {
    resampling = "blocks of " + FormatNumber(options.single_aircraft_block_s, 0) +
                 " s of one aircraft";
    for (double offset_s : set.offset_s) {
      unit.push_back(static_cast<int>(std::floor(offset_s / options.single_aircraft_block_s)));
    }
  } else {
    resampling = "none";  // one unit: D without an interval
    unit.assign(set.aircraft.size(), 0);
  }
  json.Set("scored", Json(static_cast<int>(set.aircraft.size())));
  json.Set("aircraft_scored", Json(static_cast<int>(aircraft.size())));
  json.Set("resampling", Json(resampling));
  json.Set("units", Json(static_cast<int>(std::set<int>(unit.begin(), unit.end()).size())));
  Json per_method = Json::Object();
  for (size_t m = 0; m < methods.size(); ++m) {
    const std::vector<double>& errors = set.error_m[m];
    const double mean_square = MeanSquare(errors);
    Json entry = Json::Object();
    entry.Set("n", Json(static_cast<int>(errors.size())));
    entry.Set("rms_m", Json(std::sqrt(mean_square)));
    entry.Set("median_m", Json(MedianOf(errors)));
    entry.Set("mean_square_m2", Json(mean_square));
    entry.Set("fallbacks", Json(set.fallbacks[m]));
    if (!methods[m].raw) {
      const size_t reference = ReferenceOf(methods, methods[m].kind);
      Json vs_raw = Json::Object();
      vs_raw.Set("reference", Json(methods[reference].name));
      const CrossvalDifference difference = DifferenceOfMeanSquares(
          errors, set.error_m[reference], unit, options.bootstrap_resamples, options.seed);
      const bool interval = difference.has_interval;
      vs_raw.Set("difference_m2", Json(difference.mean_m2));
      vs_raw.Set("lo_m2", interval ? Json(difference.interval.lo) : Json());
      vs_raw.Set("hi_m2", interval ? Json(difference.interval.hi) : Json());
      vs_raw.Set("at_least_as_close_as_raw",
                 interval ? Json(difference.interval.lo <= 0.0) : Json());
      entry.Set("vs_raw", vs_raw);
    }
    per_method.Set(methods[m].name, entry);
  }
  json.Set("methods", per_method);
  return json;
}

// Markdown helpers on the document.
const Json* Member(const Json& json, const std::string& key) {
  return json.is_object() ? json.Find(key) : nullptr;
}

std::string Cell(const Json* value, int decimals) {
  if (value == nullptr || !value->is_number() || !std::isfinite(value->number())) return "n/a";
  return FormatNumber(value->number(), decimals);
}

// The string at `key`, or `fallback` when there is none.
std::string Text(const Json& json, const std::string& key, const std::string& fallback) {
  const Json* value = Member(json, key);
  return value != nullptr && value->is_string() ? value->string() : fallback;
}

std::string Count(const Json& json, const std::string& key) {
  return Cell(Member(json, key), 0);
}

// A difference of mean squares in m^2: one decimal below 100, whole numbers below 10^6,
// three significant digits above.
std::string SquareCell(const Json* value) {
  if (value == nullptr || !value->is_number() || !std::isfinite(value->number())) return "n/a";
  const double x = value->number();
  if (std::fabs(x) >= 1e6) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.3g", x);
    return buffer;
  }
  return FormatNumber(x, std::fabs(x) >= 100.0 ? 0 : 1);
}

std::string FileLabel(const Json& file) {
  const std::string input = Text(file, "input", "");
  return input.empty() ? "pooled" : std::filesystem::path(input).filename().string();
}

}  // namespace

Json CrossvalDocument(const std::vector<CrossvalScores>& files,
                      const std::vector<CrossvalMethod>& methods, const CrossvalOptions& options) {
  Json document = Json::Object();
  document.Set("protocol", Json("crossval"));
  document.Set("hold_out_every", Json(kCrossvalHoldOutEvery));
  // "all": every phase in turn, the scores pooled (CrossvalOptions::all_phases).
  document.Set("hold_out_phase",
               options.all_phases ? Json("all") : Json(options.hold_out_phase));
  document.Set("min_fixes", Json(kCrossvalMinFixes));
  document.Set("max_bracket_s", Json(kCrossvalMaxBracketS));
  document.Set("distance",
               Json("horizontal, on the WGS84 ellipsoid (GeographicLib geodesic) from the "
                    "held-out fix to the prediction mapped back from the aircraft's grid; "
                    "Cartesian input: in its x-y frame"));
  document.Set("gap_s", Json(options.gap_s));
  document.Set("format", Json(options.format));
  document.Set("altitude", Json(AltitudeSourceName(options.altitude)));
  document.Set("noise", Json(NoiseSourceName(options.noise_source)));
  document.Set("strict", Json(options.strict));
  document.Set("params", options.params ? Json(options.params_source) : Json());
  Json bootstrap = Json::Object();
  bootstrap.Set("seed", Json(static_cast<double>(options.seed)));
  bootstrap.Set("resamples", Json(options.bootstrap_resamples));
  bootstrap.Set("level", Json(kLevel));
  bootstrap.Set("single_aircraft_block_s", Json(options.single_aircraft_block_s));
  document.Set("bootstrap", bootstrap);
  document.Set("git_revision", Json(GitRevision(".")));
  Json method_list = Json::Array();
  for (const CrossvalMethod& method : methods) {
    Json entry = Json::Object();
    entry.Set("name", Json(method.name));
    entry.Set("kind", Json(CrossvalKindName(method.kind)));
    entry.Set("reference", Json(methods[ReferenceOf(methods, method.kind)].name));
    entry.Set("definition", Json(method.definition));
    method_list.Append(entry);
  }
  document.Set("methods", method_list);

  static const char* const kCounts[] = {"aircraft",   "aircraft_holding_out",
                                         "fixes",      "held_out",
                                         "unscored_without_neighbour",
                                         "unscored_wide_bracket", "kept_tracks"};
  constexpr size_t kCountCount = sizeof(kCounts) / sizeof(kCounts[0]);
  Json file_list = Json::Array();
  FixSet pooled;
  int aircraft_offset = 0;
  int totals[kCountCount] = {};
  for (const CrossvalScores& scores : files) {
    FixSet set;
    AddScores(scores, 0, &set);
    AddScores(scores, aircraft_offset, &pooled);
    aircraft_offset += scores.aircraft;
    Json file = Json::Object();
    file.Set("input", Json(scores.source));
    file.Set("format", Json(scores.format));
    const int counts[kCountCount] = {scores.aircraft,
                                     scores.aircraft_holding_out,
                                     scores.fixes,
                                     scores.held_out,
                                     scores.unscored_without_neighbour,
                                     scores.unscored_wide_bracket,
                                     scores.kept_tracks};
    for (size_t i = 0; i < kCountCount; ++i) {
      file.Set(kCounts[i], Json(counts[i]));
      totals[i] += counts[i];
    }
    const Json statistics = SetDocument(set, methods, options);
    for (const auto& [key, value] : statistics.members()) file.Set(key, value);
    file_list.Append(file);
  }
  document.Set("files", file_list);
  Json pool = Json::Object();
  for (size_t i = 0; i < kCountCount; ++i) pool.Set(kCounts[i], Json(totals[i]));
  if (!files.empty()) {
    const Json statistics = SetDocument(pooled, methods, options);
    for (const auto& [key, value] : statistics.members()) pool.Set(key, value);
  }
  document.Set("pooled", pool);
  return document;
}

std::string CrossvalMarkdown(const Json& document) {
  std::ostringstream md;
  std::vector<const Json*> sets;
  if (const Json* files = Member(document, "files"); files != nullptr && files->is_array()) {
    for (const Json& file : files->items()) sets.push_back(&file);
  }
  const Json* pooled = Member(document, "pooled");
  if (sets.size() > 1 && pooled != nullptr) sets.push_back(pooled);
  std::vector<std::string> names, kinds, references;
  const Json* method_list = Member(document, "methods");
  if (method_list != nullptr && method_list->is_array()) {
    for (const Json& method : method_list->items()) {
      names.push_back(Text(method, "name", "?"));
      kinds.push_back(Text(method, "kind", "?"));
      references.push_back(Text(method, "reference", "?"));
    }
  }
  const Json* bootstrap = Member(document, "bootstrap");
  const Json empty = Json::Object();
  const Json& boot = bootstrap != nullptr ? *bootstrap : empty;

  md << "# Held-out-fix cross-validation\n\n";
  if (Text(document, "hold_out_phase", "") == "all") {
    md << "Each aircraft with at least " << Count(document, "min_fixes")
       << " fixes has every fix held out once, in " << Count(document, "hold_out_every")
       << " runs (run r holds out the fixes i with i mod " << Count(document, "hold_out_every")
       << " = r, i = 0, 1, .. in time order); the methods run on the others, and the runs' "
       << "scores are pooled. ";
  } else {
    md << "The fixes i with i mod " << Count(document, "hold_out_every") << " = "
       << Count(document, "hold_out_phase") << " (i = 0, 1, .. in time order) of each aircraft "
       << "with at least " << Count(document, "min_fixes")
       << " fixes are held out; the methods run on the others. ";
  }
  md << "A held-out fix is scored when its kept neighbours are at most "
     << Count(document, "max_bracket_s") << " s apart: offline methods interpolate between "
     << "their estimates at the neighbours, online methods move the estimate before it by its "
     << "velocity. Errors: horizontal distance on the WGS84 ellipsoid, m. gap_s "
     << Cell(Member(document, "gap_s"), 0) << ". Bootstrap: seed "
     << Count(boot, "seed") << ", " << Count(boot, "resamples") << " resamples, resampling "
     << "aircraft (one aircraft: blocks of " << Count(boot, "single_aircraft_block_s")
     << " s). Revision " << Text(document, "git_revision", "?") << ".\n\n";

  md << "## RMS / median (m)\n\n| file | scored |";
  for (size_t m = 0; m < names.size(); ++m) md << " " << names[m] << " (" << kinds[m] << ") |";
  md << "\n| --- | ---: |";
  for (size_t m = 0; m < names.size(); ++m) md << " ---: |";
  md << "\n";
  for (const Json* set : sets) {
    md << "| " << FileLabel(*set) << " | " << Count(*set, "scored") << " |";
    const Json* methods = Member(*set, "methods");
    for (const std::string& name : names) {
      const Json* entry = methods != nullptr ? Member(*methods, name) : nullptr;
      const Json& e = entry != nullptr ? *entry : empty;
      md << " " << Cell(Member(e, "rms_m"), 1) << " / " << Cell(Member(e, "median_m"), 1) << " |";
    }
    md << "\n";
  }

  md << "\n## Difference of mean squares against raw of the same kind (m^2, 95 % interval)\n\n"
     << "D = mean(e^2) - mean(e_raw^2) over the scored fixes; \"yes\": the interval reaches 0 "
     << "or below (at least as close as raw).\n\n| file | resampled by (units) |";
  std::vector<size_t> compared;
  for (size_t m = 0; m < names.size(); ++m) {
    if (references[m] == names[m]) continue;
    compared.push_back(m);
    md << " " << names[m] << " vs " << references[m] << " |";
  }
  md << "\n| --- | --- |";
  for (size_t i = 0; i < compared.size(); ++i) md << " ---: |";
  md << "\n";
  for (const Json* set : sets) {
    md << "| " << FileLabel(*set) << " | " << Text(*set, "resampling", "?") << " ("
       << Count(*set, "units") << ") |";
    const Json* methods = Member(*set, "methods");
    for (size_t m : compared) {
      const Json* entry = methods != nullptr ? Member(*methods, names[m]) : nullptr;
      const Json* vs = entry != nullptr ? Member(*entry, "vs_raw") : nullptr;
      const Json& v = vs != nullptr ? *vs : empty;
      const Json* verdict = Member(v, "at_least_as_close_as_raw");
      md << " " << SquareCell(Member(v, "difference_m2"));
      if (verdict != nullptr && verdict->is_bool()) {
        md << " [" << SquareCell(Member(v, "lo_m2")) << ", " << SquareCell(Member(v, "hi_m2"))
           << "] " << (verdict->boolean() ? "yes" : "no");
      } else {
        md << " (no interval)";
      }
      md << " |";
    }
    md << "\n";
  }

  md << "\n## Counts\n\n| file | aircraft | holding out | fixes | held out | scored | "
        "no neighbour | bracket > max | kept tracks | fallbacks to raw |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (const Json* set : sets) {
    md << "| " << FileLabel(*set) << " | " << Count(*set, "aircraft") << " | "
       << Count(*set, "aircraft_holding_out") << " | " << Count(*set, "fixes") << " | "
       << Count(*set, "held_out") << " | " << Count(*set, "scored") << " | "
       << Count(*set, "unscored_without_neighbour") << " | "
       << Count(*set, "unscored_wide_bracket") << " | " << Count(*set, "kept_tracks") << " | ";
    const Json* methods = Member(*set, "methods");
    bool first = true;
    for (const std::string& name : names) {
      const Json* entry = methods != nullptr ? Member(*methods, name) : nullptr;
      const Json* fallbacks = entry != nullptr ? Member(*entry, "fallbacks") : nullptr;
      if (fallbacks == nullptr || !fallbacks->is_number() || fallbacks->number() == 0.0) continue;
      md << (first ? "" : ", ") << name << " " << Cell(fallbacks, 0);
      first = false;
    }
    md << (first ? "none" : "") << " |\n";
  }

  md << "\nMethods:\n\n";
  if (method_list != nullptr && method_list->is_array()) {
    for (const Json& method : method_list->items()) {
      md << "- `" << Text(method, "name", "?") << "` (" << Text(method, "kind", "?")
         << "): " << Text(method, "definition", "") << "\n";
    }
  }
  return md.str();
}

}  // namespace adsbtrack
