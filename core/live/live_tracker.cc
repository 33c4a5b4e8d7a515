#include "core/live/live_tracker.h"

#include <algorithm>
#include <list>
#include <memory>
#include <optional>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include "core/io/address_twins.h"
#include "core/io/aircraft_clock_guard.h"
#include "core/io/modes/accuracy.h"
#include "core/noise/adaptive_noise.h"
#include "core/util/errors.h"
#include "core/track/imm_track_stepper.h"
#include "core/io/csv_table.h"
#include "core/rnn/network.h"
#include "core/noise/online_track_noise.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/track_scaling.h"
#include "core/track/track_builder.h"

namespace adsbtrack {

// Every aircraft in view with its grid, provider and stepper. One virtual call per
// message (Track); the filter step inside is the inlined stepper.
class AircraftTable {
 public:
  virtual ~AircraftTable() = default;
  // One merged position of `icao24`, heard at `heard_s` (the feed clock's elapsed time):
  // appends its estimate to `out` or counts the reject (core/io/aircraft_clock_guard.h may
  // hold it until the aircraft's next message). `broadcast`: the aircraft's categories in
  // force (read by a BroadcastNoise provider).
  virtual void Track(std::string_view icao24, const AdsbMessage& message,
                     const BroadcastSigmas& broadcast, double heard_s, LiveCounts* counts,
                     std::string* out) = 0;
  // Drops every aircraft last heard before `before_s` (a held message counted as a clock
  // outlier); returns how many.
  virtual size_t DropSilent(double before_s, LiveCounts* counts) = 0;
  // The end of the input: every held message judged without its confirmation.
  virtual void Finish(LiveCounts* counts, std::string* out) = 0;
  virtual size_t size() const = 0;
  virtual size_t held() const = 0;  // messages held by the aircraft's clock guards
};

namespace {

// The raw method's stand-in provider: the stepper is not run, the observation is the row.
struct RawObservation {};

template <class Provider>
struct IsBroadcastNoise : std::false_type {};
template <class Base>
struct IsBroadcastNoise<BroadcastNoise<Base>> : std::true_type {};

// The providers whose velocity check screens messages before the step (OnlineTrackNoise).
template <class Provider>
struct ScreensVelocities : std::false_type {};
template <>
struct ScreensVelocities<OnlineTrackNoise> : std::true_type {};
template <>
struct ScreensVelocities<BroadcastNoise<OnlineTrackNoise>> : std::true_type {};

template <class Provider, class MakeProvider>
class AircraftTableOf : public AircraftTable {
 public:
  AircraftTableOf(const ImmSettings& settings, const RunOptions& run,
                  const EstimateLineWriter* writer, size_t max_aircraft,
                  MakeProvider make_provider)
      : settings_(settings), run_(run), writer_(writer), max_aircraft_(max_aircraft),
        make_provider_(std::move(make_provider)) {}

  void Track(std::string_view icao24, const AdsbMessage& message,
             const BroadcastSigmas& broadcast, double heard_s, LiveCounts* counts,
             std::string* out) override {
    key_.assign(icao24.data(), icao24.size());
    auto it = FindOrAdd(message, counts);
    const AddressTwins::Route route = it->second.twins.Next(message, run_.gap_s);
    if (route.twin) {
      counts->address_twins += route.confirmed;
      key_ += kTwinSuffix;
      it = FindOrAdd(message, counts);
    }
    Aircraft& aircraft = it->second;
    aircraft.heard_s = heard_s;
    const bool was_held = aircraft.clock.held();
    bool failed = false;
    aircraft.clock.Offer(message, run_.gap_s, [&](const AdsbMessage& m, ClockVerdict verdict) {
      if (failed) {
        ++counts->filter_failures;
      } else {
        failed = !Take(key_, &aircraft, m, verdict, broadcast, counts, out);
      }
    });
    held_ += static_cast<size_t>(aircraft.clock.held()) - static_cast<size_t>(was_held);
    if (failed) Forget(it, counts);
  }

  size_t DropSilent(double before_s, LiveCounts* counts) override {
    size_t dropped = 0;
    for (auto it = aircraft_.begin(); it != aircraft_.end();) {
      if (it->second.heard_s < before_s) {
        Forget(it++, counts);
        ++dropped;
      } else {
        ++it;
      }
    }
    return dropped;
  }

  void Finish(LiveCounts* counts, std::string* out) override {
    for (auto& entry : aircraft_) {
      // Named, not a structured binding: a lambda may not capture one before C++20.
      const auto& icao24 = entry.first;
      auto& aircraft = entry.second;
      if (!aircraft.clock.held()) continue;
      --held_;
      bool failed = false;
      aircraft.clock.Release([&](const AdsbMessage& m, ClockVerdict verdict) {
        failed = !Take(icao24, &aircraft, m, verdict, BroadcastSigmas(), counts, out);
      });
      (void)failed;  // the input has ended: the track is not used again
    }
  }

  size_t size() const override { return aircraft_.size(); }
  size_t held() const override { return held_; }

 private:
  // The stepper stands in for nothing with the raw method (an empty type would do, but
  // one layout keeps the table simple).
  using Stepper = std::conditional_t<std::is_same_v<Provider, RawObservation>, RawObservation,
                                     ImmTrackStepper<Provider>>;
  struct Aircraft {
    Aircraft(const GaussKrugerGrid& grid_in, Provider provider_in,
             const ImmSettings& settings, const RunOptions& run)
        : grid(grid_in), provider(std::in_place, std::move(provider_in)) {
      Restart(settings, run);
    }
    // A fresh stepper (the provider is the caller's).
    void Restart(const ImmSettings& settings, const RunOptions& run) {
      if constexpr (std::is_same_v<Provider, RawObservation>) {
        stepper.emplace();
      } else {
        stepper.emplace(settings, run);
      }
    }
    GaussKrugerGrid grid;
    std::optional<Provider> provider;  // optional: emplaced afresh at a clock restart
    std::optional<Stepper> stepper;
    AircraftClockGuard clock;
    AddressTwins twins;      // of the address (unused in a twin's own entry)
    double last_t_s = kNaN;  // the last estimate's time
    double heard_s = kNaN;   // the feed clock's elapsed time when last heard
    int segment = -1;        // the estimate CSV's segment: restarts since first seen
    std::list<const std::string*>::iterator recency;  // its place in recency_
  };
  using Map = std::unordered_map<std::string, Aircraft>;

  // The entry of key_, made when new (evicting the least recently heard beyond the cap,
  // its grid at `message`); it becomes the most recently heard.
  typename std::unordered_map<std::string, Aircraft>::iterator FindOrAdd(
      const AdsbMessage& message, LiveCounts* counts) {
    auto it = aircraft_.find(key_);
    if (it == aircraft_.end()) {
      if (max_aircraft_ > 0 && aircraft_.size() >= max_aircraft_) {
        const auto oldest = aircraft_.find(*recency_.front());
        if (oldest != aircraft_.end()) {
          ++counts->aircraft_evicted;
          Forget(oldest, counts);
        }
      }
      const GaussKrugerGrid grid(message.lon_deg, {message.lat_deg, message.lon_deg, 0.0});
      it = aircraft_.try_emplace(key_, grid, make_provider_(), settings_, run_).first;
      it->second.recency = recency_.insert(recency_.end(), &it->first);
      ++counts->aircraft_started;
    } else {
      recency_.splice(recency_.end(), recency_, it->second.recency);
    }
    return it;
  }

  void Forget(typename Map::iterator it, LiveCounts* counts) {
    if (it->second.clock.held()) {
      --held_;
      ++counts->clock_outliers;  // never confirmed by a next message
    }
    recency_.erase(it->second.recency);
    aircraft_.erase(it);
  }

  // One message the aircraft's clock guard let through, with its verdict; false when the
  // filter failed (the caller forgets the aircraft).
  bool Take(const std::string& icao24, Aircraft* aircraft_in, const AdsbMessage& message,
            ClockVerdict verdict, const BroadcastSigmas& broadcast, LiveCounts* counts,
            std::string* out) {
    Aircraft& aircraft = *aircraft_in;
    switch (verdict) {
      case ClockVerdict::kDuplicate:
        ++counts->duplicates;
        return true;
      case ClockVerdict::kOutOfOrder:
        ++counts->out_of_order;
        return true;
      case ClockVerdict::kOutlier:
        ++counts->clock_outliers;
        return true;
      case ClockVerdict::kRestart:
        // The aircraft's clock stepped back: a fresh filter and noise estimate on the new
        // clock, in the same grid.
        ++counts->clock_restarts;
        aircraft.provider.emplace(make_provider_());
        aircraft.Restart(settings_, run_);
        aircraft.last_t_s = kNaN;
        break;
      case ClockVerdict::kContinue:
        break;
    }
    CartesianSample sample;
    try {
      sample = ToCartesianSample(message, aircraft.grid, VelocityForm::kGroundSpeedTrackVrate,
                                 icao24);
    } catch (const InputError&) {
      ++counts->unprojectable;
      return true;
    }
    EstimateRow row;
    Eigen::Matrix<double, kThetaSize, 1> sigmas;
    sigmas.setConstant(kNaN);
    if constexpr (std::is_same_v<Provider, RawObservation>) {
      row.t_s = sample.t_s;
      row.state = sample.obs;
      row.variance.setConstant(kNaN);
      row.mu.setConstant(kNaN);
      // The gap part of the restart rule, as RunRaw marks it.
      row.reinitialised = RestartBetween(std::isnan(aircraft.last_t_s) ? 0 : 1,
                                         aircraft.last_t_s, sample.t_s, 0,
                                         run_) != Restart::kNone;
    } else {
      if constexpr (IsBroadcastNoise<Provider>::value) aircraft.provider->SetBroadcast(broadcast);
      if constexpr (ScreensVelocities<Provider>::value) {
        if (aircraft.provider->Screen(&sample)) ++counts->untrusted_velocities;
      }
      RunEvents events;
      try {
        aircraft.stepper->Step(sample, &*aircraft.provider, &row, &events, &sigmas);
      } catch (const std::runtime_error&) {  // ThrowNonFiniteRestart: unusable parameters
        ++counts->filter_failures;
        return false;
      }
      counts->reinitialisations += events.reinitialisations;
      counts->divergence_resets += events.divergence_resets;
      counts->non_finite_resets += events.non_finite_resets;
      counts->physical_limit_resets += events.physical_limit_resets;
      counts->initiation_restarts += events.initiation_restarts;
      counts->gated_messages += events.gated_messages;
      counts->rejected_components +=
          events.rejected_position_components + events.rejected_velocity_components;
    }
    aircraft.last_t_s = message.t_s;
    if (row.reinitialised) ++aircraft.segment;
    writer_->Append(out, icao24, row, aircraft.grid, sigmas.data(), aircraft.segment,
                    message.callsign);
    ++counts->estimates_out;
    if constexpr (IsBroadcastNoise<Provider>::value) {
      counts->broadcast_position_sigmas += broadcast.position.known();
      counts->broadcast_velocity_sigmas += broadcast.velocity.known();
    }
    return true;
  }

  ImmSettings settings_;
  RunOptions run_;
  const EstimateLineWriter* writer_;
  size_t max_aircraft_;
  MakeProvider make_provider_;
  Map aircraft_;
  std::list<const std::string*> recency_;  // keys, least recently heard first
  size_t held_ = 0;
  std::string key_;
};

template <class Provider, class MakeProvider>
std::unique_ptr<AircraftTable> MakeTable(const ImmSettings& settings, const RunOptions& run,
                                         const EstimateLineWriter* writer, size_t max_aircraft,
                                         MakeProvider make_provider) {
  return std::make_unique<AircraftTableOf<Provider, MakeProvider>>(
      settings, run, writer, max_aircraft, std::move(make_provider));
}

bool ReportsSigmas(const std::string& method) { return method == "rnn" || method == "adaptive"; }

}  // namespace

void ValidateLiveTrackOptions(const LiveTrackOptions& options) {
  const std::string& m = options.method;
  if (m == "kf6d") {
    throw UsageError("--method=kf6d derives its noise from the whole track: not available live");
  }
  if (m != "raw" && m != "imm" && m != "adaptive" && m != "rnn") {
    throw UsageError("--method must be raw, imm, rnn or adaptive (got '" + m + "')");
  }
  if (m == "rnn" && options.model == nullptr) throw UsageError("--method=rnn needs --model=FILE");
  if (!(options.drop_after_s > 0.0) || !std::isfinite(options.drop_after_s)) {
    throw UsageError("--drop_after_s must be a positive number of seconds");
  }
  if (!(options.run.gap_s > 0.0)) throw UsageError("--gap_s must be positive");
  if (options.max_aircraft < 1) throw UsageError("--max_aircraft must be at least 1");
  if (options.noise_source == NoiseSource::kBroadcast && (m != "imm" || options.params_given)) {
    throw UsageError("--noise=broadcast puts the broadcast categories over the online noise "
                     "estimate: it needs --method=imm without --params");
  }
  ValidateSbsReadOptions(options.sbs);
}

LiveTracker::LiveTracker(const LiveTrackOptions& options, const std::string& name,
                         std::string* out)
    : options_(options), out_(out), writer_(options.format, ReportsSigmas(options.method)),
      clock_(options.run.gap_s) {
  ValidateLiveTrackOptions(options_);
  options_.sbs.feed.strict = false;  // a live feed is never stopped by one bad line
  report_.source = name;
  SbsMessageSink* sink = this;  // private base: converted here, in member scope
  merger_ = std::make_unique<SbsLineMerger>(options_.sbs, &report_, sink);
  modes_router_ =
      std::make_unique<ModesRecordRouter>(options_.sbs.max_velocity_age_s, &report_, sink,
                                          nullptr, options_.sbs.altitude);
  for (PositionVelocityMerger* merger : {&merger_->merger(), &modes_router_->merger()}) {
    merger->set_clock(&clock_);
    merger->set_max_aircraft(options_.max_aircraft);
  }
  const std::string& m = options_.method;
  const ImmParameters& p = options_.params;
  if (m == "raw") {
    table_ = MakeTable<RawObservation>(p.settings, options_.run, &writer_, options_.max_aircraft,
                                       [] { return RawObservation(); });
  } else if (m == "adaptive") {
    table_ = MakeTable<AdaptiveObservationNoise>(
        p.settings, options_.run, &writer_, options_.max_aircraft,
        [p] { return AdaptiveObservationNoise(p.noise, p.settings); });
  } else if (m == "rnn") {
    const rnn::RnnModel& model = *options_.model;
    const rnn::FeatureSet features = rnn::ModelFeatureSet(model, options_.model_source);
    if (rnn::ModelSigmaBase(model, options_.model_source) == rnn::SigmaBase::kTrack) {
      // Its base is a spread over the whole track (core/rnn/track_scaling.h), which a live
      // aircraft does not have yet.
      throw InputError(options_.model_source, 0, "training.sigma_base",
                       "a model centred on the track's noise estimate (\"track\") needs the "
                       "whole track: run it with `filter`, or train one with "
                       "--sigma_base=model for `track`");
    }
    // One float copy of the weights for every aircraft (hidden 128: about 280 KB each).
    std::shared_ptr<const rnn::NetworkWeightsF> weights =
        std::make_shared<const rnn::NetworkWeightsF>(rnn::CastToFloat(model.weights));
    table_ = MakeTable<rnn::RnnNoiseProvider>(
        rnn::TrainedImmSettings(model, options_.model_source), options_.run, &writer_, options_.max_aircraft,
        [&model, features, weights] { return rnn::RnnNoiseProvider(model, features, weights); });
  } else if (options_.noise_source == NoiseSource::kBroadcast) {
    table_ = MakeTable<BroadcastNoise<OnlineTrackNoise>>(
        p.settings, options_.run, &writer_, options_.max_aircraft,
        [p] { return BroadcastNoise<OnlineTrackNoise>(OnlineTrackNoise(p.noise)); });
  } else if (options_.params_given) {
    table_ = MakeTable<ConstantNoise>(p.settings, options_.run, &writer_, options_.max_aircraft,
                                      [p] { return ConstantNoise(p.noise); });
  } else {
    table_ = MakeTable<OnlineTrackNoise>(p.settings, options_.run, &writer_, options_.max_aircraft,
                                         [p] { return OnlineTrackNoise(p.noise); });
  }
}

LiveTracker::~LiveTracker() = default;

std::string LiveTracker::Preamble() const { return writer_.Preamble(); }

void LiveTracker::Line(std::string_view text) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  if (line_number_ < INT_MAX) ++line_number_;
  const std::string_view trimmed = TrimSpaces(text);
  if (trimmed.empty() || trimmed.front() == '#') {
    ++own_.blank_lines;
    return;
  }
  merger_->Line(line_number_, trimmed);
  Sweep();
  // The merger's counts are int: fold them into the 64-bit base long before they overflow.
  if (report_.rows_read >= (1 << 30)) FoldReport();
}

void LiveTracker::FoldReport() {
  base_.lines_in += report_.rows_read;
  base_.velocity_records += report_.velocity_records;
  base_.ignored_records += report_.ignored_records;
  base_.on_ground += report_.on_ground;
  for (std::size_t i = 0; i < kSkipReasonCount; ++i) base_.skipped[i] += report_.skipped[i].count;
  base_.positions_without_velocity += report_.positions_without_velocity;
  base_.velocity_unavailable += report_.velocity_unavailable;
  const std::string source = report_.source;
  report_ = FeedReport();
  report_.source = source;
}

void LiveTracker::RejectPartialLine() {
  ++own_.lines_in;
  ++own_.partial_lines;
}

void LiveTracker::RejectLongLine() {
  ++own_.lines_in;
  ++own_.long_lines;
}

void LiveTracker::ModesBytes(modes::Framing framing, const std::uint8_t* data, std::size_t size,
                             double arrival_t_s) {
  if (modes_feed_ == nullptr) {
    modes::FeedDecoderOptions feed_options;
    feed_options.framing = framing;
    modes_feed_ = std::make_unique<modes::FeedDecoder>(feed_options);
    modes_feed_->decoder().set_max_aircraft(options_.max_aircraft);  // its CPR entries
    modes_framing_ = framing;
  } else if (framing != modes_framing_) {
    throw std::logic_error("LiveTracker::ModesBytes: the framing changed");
  }
  records_.clear();
  modes_feed_->Feed(data, size, arrival_t_s, &records_);
  RouteRecords();
}

void LiveTracker::ModesCut(double arrival_t_s) {
  if (modes_feed_ == nullptr) return;
  records_.clear();
  modes_feed_->Cut(arrival_t_s, kModesResumeReanchorS, &records_);
  RouteRecords();
}

void LiveTracker::RouteRecords() {
  for (const modes::Record& record : records_) {
    if (modes_record_index_ < INT_MAX) ++modes_record_index_;
    current_broadcast_ = modes::BroadcastSigmasOf(record.accuracy);
    modes_router_->Route(record, modes_record_index_);
    Sweep();
  }
  current_broadcast_ = BroadcastSigmas();
  if (report_.velocity_records + report_.ignored_records + report_.positions_without_velocity >=
      (1 << 30)) {
    FoldReport();
  }
}

void LiveTracker::Finish() {
  merger_->Finish();
  modes_router_->merger().Finish();
  table_->Finish(&own_, out_);
}

void LiveTracker::Message(std::string_view icao24, const AdsbMessage& message) {
  table_->Track(icao24, message, current_broadcast_, clock_.elapsed_s(), &own_, out_);
}

void LiveTracker::Sweep() {
  const double elapsed_s = clock_.elapsed_s();
  if (std::isnan(elapsed_s)) return;
  if (std::isnan(last_sweep_s_)) last_sweep_s_ = elapsed_s;
  if (elapsed_s - last_sweep_s_ < 1.0) return;
  last_sweep_s_ = elapsed_s;
  const double before_s = elapsed_s - options_.drop_after_s;
  own_.aircraft_dropped += static_cast<int64_t>(table_->DropSilent(before_s, &own_));
  merger_->DropSilent(before_s);
  // The merge entries by the clock's elapsed time; the GNSS-minus-barometric differences
  // and the decoder's CPR entries by message time.
  const double before_t_s = clock_.now_s() - options_.drop_after_s;
  modes_router_->DropSilent(before_s, before_t_s);
  if (modes_feed_ != nullptr) modes_feed_->decoder().DropSilent(before_t_s);
}

LiveCounts LiveTracker::counts() const {
  LiveCounts c = own_;
  c.lines_in += base_.lines_in + report_.rows_read;
  c.velocity_records = base_.velocity_records + report_.velocity_records;
  c.ignored_records = base_.ignored_records + report_.ignored_records;
  c.on_ground = base_.on_ground + report_.on_ground;
  for (std::size_t i = 0; i < kSkipReasonCount; ++i) {
    c.skipped[i] = base_.skipped[i] + report_.skipped[i].count;
  }
  c.positions_without_velocity =
      base_.positions_without_velocity + report_.positions_without_velocity;
  c.velocity_unavailable = base_.velocity_unavailable + report_.velocity_unavailable;
  c.pending_positions = static_cast<int64_t>(merger_->pending_positions() +
                                             modes_router_->merger().pending_positions() +
                                             table_->held());
  c.clock_steps = clock_.steps_back();
  c.merge_entries_evicted = static_cast<int64_t>(merger_->merger().evicted() +
                                                 modes_router_->merger().evicted());
  AddModesCounts(&c);
  return c;
}

void LiveTracker::AddModesCounts(LiveCounts* c) const {
  if (modes_feed_ == nullptr) return;
  // The decoder's CPR entries are capped as the merge entries are, and counted with them.
  c->merge_entries_evicted += static_cast<int64_t>(modes_feed_->decoder().evicted());
  const modes::OutcomeCounts& outcomes = modes_feed_->decoder().counts();
  for (std::size_t i = 0; i < modes::kOutcomeCount; ++i) {
    if (!modes::IsRecordOutcome(static_cast<modes::Outcome>(i))) {
      c->modes_outcomes[i] += outcomes.count[i];
    }
  }
  if (modes_framing_ == modes::Framing::kAvr) {
    const modes::AvrCounts& avr = modes_feed_->avr_counts();
    c->lines_in += avr.lines;
    c->mode_ac += avr.mode_ac;
    c->malformed_frames += avr.malformed;
  } else {
    const modes::BeastCounts& beast = modes_feed_->beast_counts();
    c->lines_in += beast.frames() + beast.mode_ac + beast.malformed;
    c->mode_ac += beast.mode_ac;
    c->malformed_frames += beast.malformed;
    c->garbage_bytes += beast.garbage_bytes;
  }
}

size_t LiveTracker::aircraft_in_view() const { return table_->size(); }

size_t LiveTracker::merge_entries() const {
  return merger_->aircraft() + modes_router_->merger().aircraft();
}

size_t LiveTracker::modes_decoder_entries() const {
  return modes_feed_ != nullptr ? modes_feed_->decoder().aircraft() : 0;
}

}  // namespace adsbtrack
