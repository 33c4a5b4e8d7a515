// Splits a multi-aircraft stream of decoded messages into segments: one per aircraft
// (icao24) and per continuous segment.
//
// Rules, applied per aircraft in the order messages are added (file order), after the
// address's positions are split between it and a twin (core/io/address_twins.h: a position
// no aircraft could reach from the address's track, twice, starts a second aircraft
// ICAO24#2 with its own segments; counted in address_twins):
//   0. a message without a callsign takes the aircraft's latest one; a message with one
//      makes it the aircraft's latest (AdsbMessage::callsign: the latest known at t_s);
//   1. the aircraft's clock (core/io/aircraft_clock_guard.h, with the gap of rule 2): t_s
//      equal to the aircraft's previous kept message: dropped, counted in duplicates; t_s
//      earlier by at most the gap: dropped, counted in out_of_order; more than the gap
//      ahead or behind: held until the aircraft's next message confirms it (kept; behind:
//      a step back of the clock, the open segment is closed and a new one begins, counted
//      in clock_restarts) or refutes it (dropped, counted in clock_outliers). Kept
//      messages are therefore strictly increasing in time within a segment.
//   2. t_s - t_prev > the aircraft's gap (strictly): the open segment is closed and a new one
//      begins. The gap is max(max_gap_s, kGapIntervals x the median of the aircraft's last
//      kIntervalWindow intervals within segments; core/track/track_gap.h), so an aircraft
//      heard every 29 s is not cut at every message.
//   3. A closed segment with fewer than min_segment_messages messages is dropped and
//      counted (short_segments, messages_in_short_segments).
// The feed clock (core/io/feed_clock.h, step max_gap_s) takes every message's time in the
// order added, as `track`'s takes every record's, when that order is the arrival order
// (FeedOrder::kArrival: a receiver's stream, SBS-1 and raw Mode S): its steps back, each a
// re-anchoring of the feed's "now" (a receiver restart, a local clock at a DST change), are
// counted in clock_steps. A recording whose rows are not in arrival order (OpenSky state
// vectors, exported per aircraft or by time; a table) has no feed clock: clock_steps stays 0,
// since an aircraft listed after one that ended later would be a step back. The aircraft themselves are re-anchored by rule 1 (clock_restarts).
// Segments come out sorted by icao24, then by start time. Every Flight has
// velocity_form = kGroundSpeedTrackVrate, icao24 set and source = the file name.
//
// Where the messages are held:
//   - in memory (no spill): every segment's messages until Finish, which returns them as
//     Flights (the loaded readers);
//   - with a SegmentSpill (the streaming `filter`, core/pipeline/feed_stream.h): only the open
//     buffers of the aircraft in view. A buffer goes to the spill when it reaches
//     kSpillMessages, when its segment closes, and when its aircraft leaves view: the feed
//     clock (the latest kept t_s) passes its last message by more than its gap. Leaving
//     view does not close the segment: a late message of the aircraft (a feed out of
//     order across aircraft) still follows rules 1 and 2, so the segments are the
//     in-memory ones, message for message. Per aircraft heard, a record of its last time
//     and open segment stays (about 100 bytes); per segment, an index entry.
// Cost: O(1) expected per message (hash map of aircraft), O(S log S) for S segments.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/track/flight.h"
#include "core/io/address_twins.h"
#include "core/io/aircraft_clock_guard.h"
#include "core/io/feed_clock.h"
#include "core/io/feed_report.h"
#include "core/io/position_velocity_merger.h"
#include "core/track/track_gap.h"

namespace adsbtrack {

using FeedMessages = decltype(Flight::messages);

// Receives the messages of segment `segment` (ids 0, 1, .. in order of creation) in time
// order, a run at a time; a segment may come in several runs.
class SegmentSpill {
 public:
  virtual ~SegmentSpill() = default;
  virtual void Append(size_t segment, const AdsbMessage* messages, size_t count) = 0;
};

// A kept segment: its aircraft, first time, id (SegmentSpill::Append's) and length.
struct FeedSegment {
  std::string icao24;
  double first_t_s = kNaN;
  size_t id = 0;
  size_t messages = 0;
};

struct SegmenterStats {
  size_t peak_buffered_messages = 0;  // the most messages held in open buffers at once
  size_t peak_aircraft_in_view = 0;   // the most aircraft with a buffer at once
};

class FeedSegmenter {
 public:
  // Messages of an aircraft in view held before they go to the spill.
  static constexpr size_t kSpillMessages = 256;

  // `report` must outlive the segmenter; its source names the flights. `spill` (may be
  // null: everything in memory) must outlive it too.
  // Whether the messages come in the order a receiver heard them (the feed clock above).
  enum class Order { kArrival, kNotArrival };
  // Whether an address's positions are split between it and a twin (the rule above), or
  // were split already: messages offered under "ICAO24#2" are then that twin's, and no
  // address gets a twin of its own (crossval segments the kept fixes of the aircraft its
  // read found again, bench/harness/crossval.cc).
  enum class Twins { kSplit, kAlreadySplit };

  FeedSegmenter(const FeedReadOptions& options, FeedReport* report,
                SegmentSpill* spill = nullptr, Order order = Order::kArrival,
                Twins twins = Twins::kSplit);

  // Offers one message of aircraft `icao24` (t_s finite).
  void Add(std::string_view icao24, const AdsbMessage& message);

  // Closes every open segment (the spill gets the last buffers), fills the report's
  // segment counts, messages_used and aircraft, and returns the kept segments sorted by
  // icao24, then start time. Call once.
  std::vector<FeedSegment> FinishSegments();
  // Without a spill: FinishSegments, then the segments as Flights. Call once.
  std::vector<Flight> Finish();

  const SegmenterStats& stats() const { return stats_; }

 private:
  struct Aircraft {
    std::string icao24;
    double last_t_s = kNaN;
    Callsign callsign;         // the latest heard
    bool has_segment = false;  // an open segment, possibly with an empty buffer
    size_t segment = 0;        // its index in segments_
    bool in_view = false;      // listed in in_view_
    FeedMessages open;         // the open segment's messages not yet spilled
    IntervalMedian intervals;  // of its last intervals within segments
    AircraftClockGuard clock;  // rule 1
    AddressTwins twins;        // of the address (unused in a twin's own entry)
  };
  // The gap that closes `aircraft`'s segment (rule 2).
  double GapS(const Aircraft& aircraft) const {
    return GapFromIntervalS(options_.max_gap_s, aircraft.intervals.Median());
  }
  struct Segment {
    const Aircraft* aircraft = nullptr;
    double first_t_s = kNaN;
    size_t messages = 0;
    bool kept = false;           // closed with at least min_segment_messages
    FeedMessages held;           // without a spill: every message
  };
  Aircraft& Find(std::string_view key);
  void Take(Aircraft* aircraft, const AdsbMessage& message, ClockVerdict verdict);
  void Close(Aircraft* aircraft);
  void Flush(Aircraft* aircraft);
  void LeaveView(double clock_t_s);

  const FeedReadOptions& options_;
  FeedReport* report_;
  SegmentSpill* spill_;
  std::unordered_map<std::string, Aircraft> aircraft_;
  Aircraft* last_ = nullptr;  // consecutive rows usually share the aircraft
  std::string key_;           // reused lookup key
  std::string twin_key_;      // reused: ICAO24 + kTwinSuffix
  std::vector<Segment> segments_;
  std::vector<Aircraft*> in_view_;  // with a spill: aircraft whose buffer is in use
  double clock_t_s_ = kNaN;         // the latest kept t_s
  FeedClock feed_clock_;            // every message's time, for clock_steps only
  bool arrival_order_ = true;       // Order::kArrival: the feed clock runs
  bool split_twins_ = true;         // Twins::kSplit
  size_t adds_since_scan_ = 0;
  size_t buffered_ = 0;             // messages in open buffers
  SegmenterStats stats_;
};

// Every merged message (core/io/position_velocity_merger.h) to the segmenter, which cuts the
// flights: the sink of the SBS-1, Mode S and table readers.
class SegmenterSink : public SbsMessageSink {
 public:
  explicit SegmenterSink(FeedSegmenter* segmenter) : segmenter_(segmenter) {}
  void Message(std::string_view icao24, const AdsbMessage& message) override {
    segmenter_->Add(icao24, message);
  }

 private:
  FeedSegmenter* segmenter_;
};

}  // namespace adsbtrack
