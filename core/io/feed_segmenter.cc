#include "core/io/feed_segmenter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace adsbtrack {
namespace {

// Adds between two scans for aircraft that left view: the scan costs O(aircraft in view),
// so per message it is O(aircraft in view / kScanEvery).
constexpr size_t kScanEvery = 512;

}  // namespace

FeedSegmenter::FeedSegmenter(const FeedReadOptions& options, FeedReport* report,
                             SegmentSpill* spill, Order order, Twins twins)
    : options_(options),
      report_(report),
      spill_(spill),
      feed_clock_(options.max_gap_s),
      arrival_order_(order == Order::kArrival),
      split_twins_(twins == Twins::kSplit) {}

FeedSegmenter::Aircraft& FeedSegmenter::Find(std::string_view key) {
  if (last_ == nullptr || last_->icao24 != key) {
    key_.assign(key.data(), key.size());
    auto [it, inserted] = aircraft_.try_emplace(key_);
    if (inserted) it->second.icao24 = key_;
    last_ = &it->second;  // node-based map: the address survives rehashing
  }
  return *last_;
}

void FeedSegmenter::Add(std::string_view icao24, const AdsbMessage& offered) {
  if (arrival_order_) {
    feed_clock_.Offer(offered.t_s);
    report_->clock_steps = static_cast<int>(feed_clock_.steps_back());
  }
  Aircraft* found = &Find(icao24);
  const AddressTwins::Route route =
      split_twins_ ? found->twins.Next(offered, GapS(*found)) : AddressTwins::Route{};
  if (route.twin) {
    report_->address_twins += route.confirmed;
    twin_key_.assign(icao24.data(), icao24.size());
    twin_key_ += kTwinSuffix;
    found = &Find(twin_key_);
  }
  Aircraft& aircraft = *found;
  AdsbMessage message = offered;
  if (message.callsign.empty()) {
    message.callsign = aircraft.callsign;
  } else {
    aircraft.callsign = message.callsign;
  }
  aircraft.clock.Offer(message, GapS(aircraft),
                       [&](const AdsbMessage& m, ClockVerdict verdict) {
                         Take(&aircraft, m, verdict);
                       });
}

void FeedSegmenter::Take(Aircraft* aircraft_in, const AdsbMessage& message,
                         ClockVerdict verdict) {
  Aircraft& aircraft = *aircraft_in;
  switch (verdict) {
    case ClockVerdict::kDuplicate:
      ++report_->duplicates;
      return;
    case ClockVerdict::kOutOfOrder:
      ++report_->out_of_order;
      return;
    case ClockVerdict::kOutlier:
      ++report_->clock_outliers;
      return;
    case ClockVerdict::kRestart:
      ++report_->clock_restarts;
      Close(&aircraft);
      break;
    case ClockVerdict::kContinue:
      if (!std::isnan(aircraft.last_t_s)) {
        const double interval_s = message.t_s - aircraft.last_t_s;
        if (interval_s > GapS(aircraft)) {
          Close(&aircraft);
        } else {
          aircraft.intervals.Add(interval_s);
        }
      }
      break;
  }
  if (!aircraft.has_segment) {
    aircraft.has_segment = true;
    aircraft.segment = segments_.size();
    Segment segment;
    segment.aircraft = &aircraft;
    segment.first_t_s = message.t_s;
    segments_.push_back(std::move(segment));
  }
  aircraft.open.push_back(message);
  aircraft.last_t_s = message.t_s;
  ++segments_[aircraft.segment].messages;
  if (spill_ == nullptr) return;
  ++buffered_;
  if (!aircraft.in_view) {
    aircraft.in_view = true;
    in_view_.push_back(&aircraft);
    stats_.peak_aircraft_in_view = std::max(stats_.peak_aircraft_in_view, in_view_.size());
  }
  stats_.peak_buffered_messages = std::max(stats_.peak_buffered_messages, buffered_);
  if (aircraft.open.size() >= kSpillMessages) Flush(&aircraft);
  if (!(clock_t_s_ >= message.t_s)) clock_t_s_ = message.t_s;
  if (++adds_since_scan_ >= kScanEvery) {
    adds_since_scan_ = 0;
    LeaveView(clock_t_s_);
  }
}

void FeedSegmenter::Flush(Aircraft* aircraft) {
  if (spill_ == nullptr || aircraft->open.empty()) return;
  spill_->Append(aircraft->segment, aircraft->open.data(), aircraft->open.size());
  buffered_ -= aircraft->open.size();
  aircraft->open.clear();
}

void FeedSegmenter::LeaveView(double clock_t_s) {
  for (size_t i = 0; i < in_view_.size();) {
    Aircraft* aircraft = in_view_[i];
    if (clock_t_s - aircraft->last_t_s > GapS(*aircraft)) {
      Flush(aircraft);
      aircraft->open = FeedMessages();  // its capacity too
      aircraft->in_view = false;
      in_view_[i] = in_view_.back();
      in_view_.pop_back();
    } else {
      ++i;
    }
  }
}

void FeedSegmenter::Close(Aircraft* aircraft) {
  if (!aircraft->has_segment) return;
  aircraft->has_segment = false;
  Segment& segment = segments_[aircraft->segment];
  if (static_cast<int>(segment.messages) < options_.min_segment_messages) {
    ++report_->short_segments;
    report_->messages_in_short_segments += static_cast<int>(segment.messages);
    buffered_ -= spill_ != nullptr ? aircraft->open.size() : 0;
    aircraft->open.clear();  // a spilled run of it stays unread in the spill
    return;
  }
  segment.kept = true;
  if (spill_ != nullptr) {
    Flush(aircraft);
  } else {
    segment.held = std::move(aircraft->open);
    aircraft->open = {};
  }
}

std::vector<FeedSegment> FeedSegmenter::FinishSegments() {
  for (auto& entry : aircraft_) {
    Aircraft* aircraft = &entry.second;
    aircraft->clock.Release([&](const AdsbMessage& m, ClockVerdict verdict) {
      Take(aircraft, m, verdict);
    });
  }
  for (auto& entry : aircraft_) Close(&entry.second);
  in_view_.clear();
  std::vector<FeedSegment> kept;
  for (size_t id = 0; id < segments_.size(); ++id) {
    const Segment& segment = segments_[id];
    if (segment.kept) {
      kept.push_back({segment.aircraft->icao24, segment.first_t_s, id, segment.messages});
    }
  }
  // An aircraft's segments start at distinct times: the order is total.
  std::sort(kept.begin(), kept.end(), [](const FeedSegment& a, const FeedSegment& b) {
    if (a.icao24 != b.icao24) return a.icao24 < b.icao24;
    return a.first_t_s < b.first_t_s;
  });
  report_->segments = static_cast<int>(kept.size());
  report_->messages_used = 0;
  report_->aircraft = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    report_->messages_used += static_cast<int>(kept[i].messages);
    if (i == 0 || kept[i].icao24 != kept[i - 1].icao24) ++report_->aircraft;
  }
  last_ = nullptr;
  return kept;
}

std::vector<Flight> FeedSegmenter::Finish() {
  if (spill_ != nullptr) throw std::logic_error("FeedSegmenter::Finish: the messages were spilled");
  std::vector<Flight> flights;
  for (const FeedSegment& kept : FinishSegments()) {
    Flight flight;
    flight.source = report_->source;
    flight.icao24 = kept.icao24;
    flight.velocity_form = VelocityForm::kGroundSpeedTrackVrate;
    flight.messages = std::move(segments_[kept.id].held);
    flights.push_back(std::move(flight));
  }
  segments_.clear();
  return flights;
}

}  // namespace adsbtrack
