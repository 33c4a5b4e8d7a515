#include "core/pipeline/filter_job.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <thread>

#include "core/noise/adaptive_noise.h"
#include "core/util/errors.h"
#include "core/util/two_halves.h"
#include "core/io/estimate_csv.h"
#include "core/isa/imm_dispatch.h"
#include "core/track/kf6d.h"
#include "core/track/track_gap.h"
#include "core/io/metrics_json.h"
#include "core/track/metrics.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/track_scaling.h"
#include "core/track/run_imm_smoother.h"

namespace adsbtrack {
namespace {

Json SigmasJson(const double* values, int count) {
  return Json::ArrayOf(std::vector<double>(values, values + count));
}

}  // namespace

// Returns the instruction set the IMM ran on (isa::RunConstantImm: only the constant-noise
// method has modules; the others run the portable code).
isa::Isa FilterOneTrack(const FilterRequest& request, const CartesianTrack& track,
                        const ImmParameters& params, FilterRun* run, RowProgress* progress) {
  const std::string& method = request.method;
  // The restart gap follows the track's own interval (core/track/track_gap.h).
  RunOptions options = request.run;
  options.gap_s = TrackGapS(track, request.run.gap_s);
  if (method == "raw") {
    RunRaw(track, run, progress, options);
  } else if (method == "kf6d") {  // its R and Q come from the track itself (core/track/kf6d.h)
    RunKf6d(track, request.kf6d_dt, run, progress);
  } else if (method == "kf6d-smoother") {
    RunKf6dSmoother(track, request.kf6d_dt, run, progress);
  } else if (method == "rnn") {  // the model carries its base sigmas and IMM settings
    // A track-centred model's base is params.noise, the track's estimate (EstimatesTrackNoise).
    const rnn::RnnModel& model = *request.model;
    const rnn::FeatureSet features = rnn::ModelFeatureSet(model, request.model_source);
    const rnn::TrackScaling scaling = rnn::ScalingFor(
        model, features, rnn::ModelSigmaBase(model, request.model_source), params.noise);
    rnn::RunRnnFilter(track, model, features, scaling,
                      rnn::TrainedImmSettings(model, request.model_source), options, run,
                      progress);
  } else if (method == "adaptive") {
    AdaptiveObservationNoise provider(params.noise, params.settings);
    if (request.smooth) {
      RunImmSmoother(track, params.settings, options, &provider, run, progress);
    } else {
      RunImm(track, params.settings, options, &provider, run, progress);
    }
  } else if (request.smooth) {  // imm: the portable core records what the smoother needs
    ConstantNoise provider(params.noise);
    RunImmSmoother(track, params.settings, options, &provider, run, progress);
  } else {
    return isa::RunConstantImm(request.isa, track, params.settings, options, params.noise,
                               run, progress);
  }
  return isa::Isa::kPortable;
}

bool EstimatesTrackNoise(const FilterRequest& request) {
  if (request.method == "rnn") {
    return request.model != nullptr &&
           rnn::ModelSigmaBase(*request.model, request.model_source) == rnn::SigmaBase::kTrack;
  }
  return !request.params && request.noise_estimate &&
         (request.method == "imm" || request.method == "adaptive");
}

void ValidateFilterMethod(const std::string& m) {
  if (m != "raw" && m != "imm" && m != "adaptive" && m != "rnn" && m != "kf6d" &&
      m != "kf6d-smoother") {
    throw UsageError("--method must be raw, imm, rnn, adaptive, kf6d or kf6d-smoother (got '" +
                     m + "')");
  }
}

void ValidateFilterRequest(const FilterRequest& request) {
  ValidateFilterMethod(request.method);
  const std::string& m = request.method;
  if (m == "rnn" && request.model == nullptr) throw UsageError("--method=rnn needs --model=FILE");
  if (request.smooth && m != "imm" && m != "adaptive") {
    throw UsageError("--smooth applies to --method=imm or adaptive (got '" + m +
                     "'; kf6d's smoother is --method=kf6d-smoother)");
  }
  if (request.noise_source == NoiseSource::kBroadcast &&
      (m == "rnn" || !EstimatesTrackNoise(request))) {
    throw UsageError("--noise=broadcast puts the broadcast categories over each track's noise "
                     "estimate: it needs --method=imm or adaptive without --params and with "
                     "--noise_estimate");
  }
}

FilterResult FilterTracks(const LoadedTracks& inputs, const FilterRequest& request,
                          std::ostream& out) {
  ValidateFilterRequest(request);
  const size_t n_tracks = inputs.tracks.size();
  FilterResult result;
  result.runs.resize(n_tracks);
  std::vector<RowProgress> progress(n_tracks);
  const std::vector<CartesianTrack>& tracks = inputs.tracks;
  const bool estimate_noise = EstimatesTrackNoise(request);
  // The filter's input per track: the track itself, or, when some of its velocities contradict
  // its positions, its copy without them (EstimateCheckedTrackNoise). The estimate CSV is
  // written from the track as given (it reads no observed velocity).
  if (estimate_noise) {
    result.checked.resize(n_tracks);
    // Each estimate is a likelihood fit of a few hundred passes over its track: the two
    // halves of the tracks on the two cores.
    result.estimates.resize(n_tracks);
    ForTwoHalves(n_tracks, 2, [&](size_t begin, size_t end, int) {
      for (size_t i = begin; i < end; ++i) {
        CartesianTrack checked;
        result.estimates[i] = EstimateCheckedTrackNoise(tracks[i], request.run.gap_s, &checked);
        if (result.estimates[i].contradicted.any()) {
          result.checked[i] = std::make_shared<const CartesianTrack>(std::move(checked));
        }
      }
    });
    if (request.noise_source == NoiseSource::kBroadcast) {
      result.noise_origins.resize(n_tracks);
      std::vector<double> times_s;
      for (size_t i = 0; i < n_tracks; ++i) {
        times_s.clear();
        for (const CartesianSample& sample : tracks[i].samples) times_s.push_back(sample.t_s);
        result.noise_origins[i] = ApplyBroadcastSigmas(
            inputs.broadcast.ForTrack(tracks[i].icao24, times_s), &result.estimates[i]);
      }
    }
  }
  std::vector<EstimateTrack> estimate_tracks;
  for (size_t i = 0; i < n_tracks; ++i) {
    estimate_tracks.push_back({&tracks[i], &result.runs[i],
                               inputs.grids[i] ? &*inputs.grids[i] : nullptr, &progress[i]});
  }
  const ImmParameters params = request.params ? *request.params : TrackDefaultParameters();
  std::exception_ptr filter_error;
  std::thread filter_thread([&] {
    size_t i = 0;
    try {
      for (; i < n_tracks; ++i) {
        ImmParameters track_params = params;
        if (estimate_noise) {
          track_params.noise = request.smooth ? SmootherNoise(result.estimates[i])
                                              : result.estimates[i].noise;
        }
        const CartesianTrack& input = result.Filtered(i, tracks[i]);
        result.isa_used =
            FilterOneTrack(request, input, track_params, &result.runs[i], &progress[i]);
      }
    } catch (...) {
      filter_error = std::current_exception();
      for (; i < n_tracks; ++i) progress[i].Abort();
    }
  });
  try {
    WriteEstimateCsv(out, estimate_tracks, inputs.multi_aircraft);
  } catch (...) {
    filter_thread.join();  // the filter reads inputs and fills runs: never unwind past it
    if (filter_error) std::rethrow_exception(filter_error);
    throw;
  }
  filter_thread.join();
  if (filter_error) std::rethrow_exception(filter_error);
  return result;
}

void AddTrackToSummary(const CartesianTrack& track, const FilterRun& run,
                       ErrorMetricsAccumulator* errors, FilterSummary* summary) {
  const auto& samples = track.samples;
  for (size_t k = 0; k < samples.size() && k < run.rows.size(); ++k) {
    errors->Add(samples[k], run.rows[k]);
  }
  summary->messages += static_cast<long long>(samples.size());
  if (samples.size() == 1) ++summary->single_message_tracks;
  RunEvents& events = summary->events;
  events.reinitialisations += run.events.reinitialisations;
  events.divergence_resets += run.events.divergence_resets;
  events.failed_updates += run.events.failed_updates;
  events.gated_messages += run.events.gated_messages;
  events.gated_model_updates += run.events.gated_model_updates;
  events.rejected_position_components += run.events.rejected_position_components;
  events.rejected_velocity_components += run.events.rejected_velocity_components;
  events.non_finite_resets += run.events.non_finite_resets;
  events.physical_limit_resets += run.events.physical_limit_resets;
  events.initiation_restarts += run.events.initiation_restarts;
}

FilterSummary SummariseFilter(const LoadedTracks& inputs, const FilterResult& result) {
  FilterSummary summary;
  ErrorMetricsAccumulator errors;  // all tracks pooled, in order; health counts summed
  for (size_t i = 0; i < inputs.tracks.size(); ++i) {
    AddTrackToSummary(result.Filtered(i, inputs.tracks[i]), result.runs[i], &errors, &summary);
  }
  summary.errors = errors.Result();
  summary.tracks = static_cast<int>(inputs.tracks.size());
  summary.report = inputs.report;
  summary.estimates = result.estimates;
  summary.noise_origins = result.noise_origins;
  summary.isa_used = result.isa_used;
  return summary;
}

Json FilterMetricsJson(const LoadedTracks& inputs, const FilterResult& result,
                       const FilterRequest& request) {
  return FilterMetricsJson(SummariseFilter(inputs, result), request);
}

namespace {

// What the leave-one-out fit of one axis group chose and why (core/noise/cv_axis_likelihood.h).
Json AxisFitEntry(const CvAxisFit& fit) {
  Json entry = Json::Object();
  entry.Set("position_sigma_m", Json(fit.noise.position_sigma_m));
  entry.Set("velocity_sigma_mps", Json(fit.noise.velocity_sigma_mps));
  entry.Set("acceleration_sigma", Json(fit.noise.acceleration_sigma));
  const double updates = std::max(1, fit.pass.scored_updates);
  entry.Set("log_likelihood_per_update", Json(fit.pass.log_likelihood / updates));
  const double scored = std::max(1, fit.pass.leave_one_out_scored);
  entry.Set("leave_one_out_log_likelihood_per_component",
            Json(fit.pass.leave_one_out_log_likelihood / scored));
  entry.Set("leave_one_out_scored", Json(static_cast<double>(fit.pass.leave_one_out_scored)));
  entry.Set("scored_updates", Json(static_cast<double>(fit.pass.scored_updates)));
  entry.Set("position_outliers", Json(static_cast<double>(fit.pass.position_outliers)));
  entry.Set("velocity_outliers", Json(static_cast<double>(fit.pass.velocity_outliers)));
  Json bounds = Json::Array();
  const char* names[3] = {"position_sigma_m", "velocity_sigma_mps", "acceleration_sigma"};
  for (int c = 0; c < 3; ++c) {
    if (fit.at_bound[c]) bounds.Append(Json(names[c]));
  }
  entry.Set("at_search_bound", bounds);
  return entry;
}

// `origins`: with --noise=broadcast (null: every component the estimate's).
Json EstimateEntry(const TrackNoiseEstimate& estimate, const FilterRequest& request,
                   const NoiseOrigins* origins) {
  Json entry = Json::Object();
  entry.Set("sigma_vw", SigmasJson(estimate.noise.sigma_vw.data(), 3));
  entry.Set("sigma_jw", SigmasJson(estimate.noise.sigma_jw.data(), 3));
  entry.Set("r_sigma", SigmasJson(estimate.noise.r_sigma.data(), 6));
  entry.Set("median_interval_s", Json(estimate.median_interval_s));
  if (request.smooth) {
    // The smoother's own process noise (SmootherNoise, core/noise/track_noise_estimate.h).
    entry.Set("smoother_process_noise_factor", Json(SmootherProcessNoiseFactor(estimate)));
  }
  entry.Set("source", Json(estimate.fitted ? "leave-one-out fit" : "defaults (too few messages)"));
  if (estimate.fitted) {
    entry.Set("horizontal", AxisFitEntry(estimate.horizontal));
    entry.Set("vertical", AxisFitEntry(estimate.vertical));
    entry.Set("contradicted_horizontal_velocities", Json(estimate.contradicted.horizontal));
    entry.Set("contradicted_vertical_rates", Json(estimate.contradicted.vertical));
  }
  if (request.noise_source == NoiseSource::kBroadcast) {
    Json sources = Json::Array();
    for (size_t i = 0; i < 6; ++i) {
      sources.Append(Json(origins != nullptr ? BroadcastSigmaLabel((*origins)[i])
                                             : std::string("estimate")));
    }
    entry.Set("r_sigma_source", sources);
  }
  return entry;
}

const NoiseOrigins* OriginsOf(const FilterSummary& summary, size_t i) {
  return i < summary.noise_origins.size() ? &summary.noise_origins[i] : nullptr;
}

// Whether some track took a component from its aircraft's broadcast.
bool AnyBroadcast(const FilterSummary& summary) {
  for (const NoiseOrigins& origins : summary.noise_origins) {
    for (const BroadcastSigma& origin : origins) {
      if (origin.known()) return true;
    }
  }
  return false;
}

// The metrics document; without `with_estimates`, estimated_noise is an empty array.
Json MetricsDocument(const FilterSummary& summary, const FilterRequest& request,
                     bool with_estimates) {
  const RunEvents& events = summary.events;
  Json json = ErrorMetricsToJson(summary.errors);
  // The sigma columns' coverage (ErrorMetrics::sigma_in_95_fraction): `filter`'s metrics only,
  // so the committed benchmark records keep their keys.
  json.Set("sigma_in_95_fraction_x", Json(summary.errors.sigma_in_95_fraction(0)));
  json.Set("sigma_in_95_fraction_y", Json(summary.errors.sigma_in_95_fraction(1)));
  json.Set("sigma_in_95_fraction_z", Json(summary.errors.sigma_in_95_fraction(2)));
  // The horizontal error along and across the track (ErrorMetrics), likewise.
  json.Set("rmse_along_track_m", Json(summary.errors.rmse_along_track_m));
  json.Set("rmse_cross_track_m", Json(summary.errors.rmse_cross_track_m));
  json.Set("method", Json(request.method));
  // What the parameters were: a file, the documented defaults, or each track's estimate.
  if (request.params) {
    json.Set("parameters", Json(request.params_source.empty() ? std::string("given")
                                                              : request.params_source));
  } else if (EstimatesTrackNoise(request)) {
    json.Set("parameters",
             Json(request.method == "rnn"
                      ? "the network's factors on each track's estimate (core/rnn/track_scaling.h)"
                      : "estimated from each track (core/noise/track_noise_estimate.h)"));
    if (request.noise_source == NoiseSource::kBroadcast) {
      json.Set("noise_source", Json("broadcast"));
      if (!AnyBroadcast(summary)) {
        json.Set("noise_source_note",
                 Json("no track's aircraft broadcast an accuracy category (SBS-1, OpenSky and "
                      "CSV inputs carry none): every sigma is the track's estimate, as with "
                      "--noise=estimate"));
      }
    }
    Json per_track = Json::Array();
    if (with_estimates) {
      for (size_t i = 0; i < summary.estimates.size(); ++i) {
        per_track.Append(EstimateEntry(summary.estimates[i], request, OriginsOf(summary, i)));
      }
    }
    json.Set("estimated_noise", per_track);
    if (summary.noise_estimate_window > 0) {  // only when a track was longer than it
      json.Set("noise_estimate_window", Json(static_cast<double>(summary.noise_estimate_window)));
      json.Set("noise_estimate_note",
               Json("tracks longer than noise_estimate_window messages: estimated from their "
                    "first noise_estimate_window messages (core/pipeline/filter_stream.h)"));
    }
  } else if (request.method == "imm" || request.method == "adaptive") {
    json.Set("parameters", Json("defaults"));
  }
  if (request.method == "kf6d" || request.method == "kf6d-smoother") {
    json.Set("kf6d_dt", Json(Kf6dDtName(request.kf6d_dt)));
  }
  if (request.smooth) {
    json.Set("smoothed", Json(true));
    json.Set("smoother", Json("IMM fixed-interval RTS smoother (Kim 1994), core/estimation/imm_smoother.h"));
  }
  json.Set("isa", Json(isa::IsaName(summary.isa_used)));
  json.Set("tracks", Json(summary.tracks));
  json.Set("messages", Json(static_cast<double>(summary.messages)));
  json.Set("single_message_tracks", Json(summary.single_message_tracks));
  json.Set("rows_read", Json(summary.report.rows_read));
  json.Set("rows_skipped", Json(summary.report.rows_skipped));
  json.Set("skipped_lines", Json::ArrayOf(summary.report.skipped_lines));
  if (summary.report.altitude) {  // feeds: which altitude, and how often it was not there
    json.Set("altitude_source", Json(AltitudeSourceName(*summary.report.altitude)));
    json.Set("altitude_fallbacks", Json(summary.report.altitude_fallbacks));
    json.Set("altitude_unavailable", Json(summary.report.altitude_unavailable));
    json.Set("velocity_unavailable", Json(summary.report.velocity_unavailable));
  }
  json.Set("duplicates_dropped", Json(summary.report.duplicates));
  json.Set("out_of_order_dropped", Json(summary.report.out_of_order));
  if (summary.report.altitude) {  // feeds: the clocks (core/io/aircraft_clock_guard.h)
    json.Set("clock_outliers_dropped", Json(summary.report.clock_outliers));
    json.Set("clock_restarts", Json(summary.report.clock_restarts));
    json.Set("clock_steps", Json(summary.report.clock_steps));
    json.Set("address_twins", Json(summary.report.address_twins));
  }
  json.Set("gap_reinitialisations", Json(events.reinitialisations));
  json.Set("divergence_resets", Json(events.divergence_resets));
  json.Set("gated_messages", Json(events.gated_messages));
  json.Set("gated_model_updates", Json(events.gated_model_updates));
  json.Set("rejected_position_components", Json(events.rejected_position_components));
  json.Set("rejected_velocity_components", Json(events.rejected_velocity_components));
  json.Set("non_finite_resets", Json(events.non_finite_resets));
  json.Set("physical_limit_resets", Json(events.physical_limit_resets));
  json.Set("initiation_restarts", Json(events.initiation_restarts));
  // Velocities left out before filtering for contradicting the positions
  // (core/noise/velocity_consistency.h), summed over the tracks.
  int contradicted_horizontal = 0, contradicted_vertical = 0;
  for (const TrackNoiseEstimate& estimate : summary.estimates) {
    contradicted_horizontal += estimate.contradicted.horizontal;
    contradicted_vertical += estimate.contradicted.vertical;
  }
  json.Set("contradicted_horizontal_velocities", Json(contradicted_horizontal));
  json.Set("contradicted_vertical_rates", Json(contradicted_vertical));
  json.Set("failed_updates", Json(events.failed_updates));
  return json;
}

}  // namespace

Json FilterMetricsJson(const FilterSummary& summary, const FilterRequest& request) {
  return MetricsDocument(summary, request, true);
}

void WriteFilterMetricsJson(std::ostream& out, const FilterSummary& summary,
                            const FilterRequest& request) {
  const std::string text = MetricsDocument(summary, request, false).Dump();
  // The placeholder: a top-level member (two spaces in), unique since a string value
  // cannot hold a raw line end.
  const std::string placeholder = "\n  \"estimated_noise\": []";
  const size_t at = text.find(placeholder);
  if (at == std::string::npos || summary.estimates.empty()) {
    out << text;
    return;
  }
  const size_t value_at = at + placeholder.size() - 2;  // the "[]"
  out.write(text.data(), static_cast<std::streamsize>(value_at));
  out << "[\n";
  std::string entry;
  for (size_t i = 0; i < summary.estimates.size(); ++i) {
    entry.assign(4, ' ');  // the array's items are at depth 2
    EstimateEntry(summary.estimates[i], request, OriginsOf(summary, i)).DumpTo(&entry, 2, 2);
    entry += i + 1 < summary.estimates.size() ? ",\n" : "\n";
    out << entry;
  }
  out << "  ]";
  out.write(text.data() + value_at + 2,
            static_cast<std::streamsize>(text.size() - value_at - 2));
}

}  // namespace adsbtrack
