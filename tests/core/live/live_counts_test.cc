// The live tracker's counts: the filter-health part of the status line.
#include "core/live/live_counts.h"

#include <gtest/gtest.h>

namespace adsbtrack {
namespace {

TEST(FilterHealth, NamesEveryNonZeroCountAndNothingElse) {
  LiveCounts counts;
  EXPECT_EQ(FilterHealth(counts), "");
  counts.initiation_restarts = 2;
  EXPECT_EQ(FilterHealth(counts), "; filter: initiation restarts 2");
  counts.reinitialisations = 3;
  counts.divergence_resets = 1;
  counts.non_finite_resets = 4;
  counts.physical_limit_resets = 5;
  counts.gated_messages = 12;
  counts.rejected_components = 7;
  EXPECT_EQ(FilterHealth(counts),
            "; filter: gap restarts 3, divergence resets 1, non-finite resets 4, "
            "physical-limit resets 5, initiation restarts 2, gated 12, components left out 7");
}

}  // namespace
}  // namespace adsbtrack
