// core/track/callsign.h: the text rule of a callsign.
#include "core/track/callsign.h"

#include <gtest/gtest.h>

namespace adsbtrack {
namespace {

TEST(Callsign, TrimsThePaddingAndKeepsLettersDigitsAndDashes) {
  Callsign callsign;
  ASSERT_TRUE(ParseCallsign("TRA051  ", &callsign));
  EXPECT_EQ(callsign.view(), "TRA051");
  ASSERT_TRUE(ParseCallsign(" D-KVLT", &callsign));
  EXPECT_EQ(callsign.view(), "D-KVLT");
  ASSERT_TRUE(ParseCallsign("ABCDEFGH", &callsign));
  EXPECT_EQ(callsign.view(), "ABCDEFGH");  // eight: the whole array, no terminator
  ASSERT_TRUE(ParseCallsign("   ", &callsign));
  EXPECT_TRUE(callsign.empty());
}

TEST(Callsign, RefusesWhatCouldBreakAnOutputAndLeavesItsArgument) {
  Callsign callsign;
  ASSERT_TRUE(ParseCallsign("KLM1", &callsign));
  for (const char* bad : {"ABCDEFGHI", "A,B", "A\"B", "A B", "A<B", "A\nB", "\xc3\xa9"}) {
    EXPECT_FALSE(ParseCallsign(bad, &callsign)) << bad;
    EXPECT_EQ(callsign.view(), "KLM1");
  }
}

}  // namespace
}  // namespace adsbtrack
