// Splits a multi-aircraft stream of decoded messages into Flights: one per aircraft
// (icao24) and per continuous segment.
//
// Rules, applied per aircraft in the order messages are added (file order):
//   1. t_s equal to the aircraft's previous kept message: dropped, counted in duplicates;
//      t_s earlier: dropped, counted in out_of_order. Kept messages are therefore
//      strictly increasing in time, across segments too.
//   2. t_s - t_prev > max_gap_s (strictly): the open segment is closed and a new one begins.
//   3. A closed segment with fewer than min_segment_messages messages is dropped and
//      counted (short_segments, messages_in_short_segments).
// Flights come out sorted by icao24, then by start time. Every Flight has
// velocity_form = kGroundSpeedTrackVrate, icao24 set and source = the file name.
// Cost: O(1) expected per message (hash map of open segments), O(S log S) for S segments.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/flight.h"
#include "core/io/feed_report.h"

namespace adsbtrack {

class FeedSegmenter {
 public:
  // `report` must outlive the segmenter; its source names the flights.
  FeedSegmenter(const FeedReadOptions& options, FeedReport* report);

  // Offers one message of aircraft `icao24` (t_s finite).
  void Add(std::string_view icao24, const AdsbMessage& message);

  // Closes every open segment, fills the report's segment counts, messages_used and
  // aircraft, and returns the flights. Call once.
  std::vector<Flight> Finish();

 private:
  struct Aircraft {
    std::string icao24;
    double last_t_s = kNaN;
    decltype(Flight::messages) open;  // the segment being built
  };
  void Close(Aircraft* aircraft);

  const FeedReadOptions& options_;
  FeedReport* report_;
  std::unordered_map<std::string, Aircraft> aircraft_;
  Aircraft* last_ = nullptr;  // consecutive rows usually share the aircraft
  std::string key_;           // reused lookup key
  std::vector<Flight> flights_;
};

}  // namespace adsbtrack
