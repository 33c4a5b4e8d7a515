// The parameters JSON's gross_field_gate key: written by ImmParametersToJson, read back, off
// when absent (the paper's filter), on in the truth-free default, and a non-boolean named.
#include <gtest/gtest.h>

#include <string>

#include "core/io/json.h"
#include "core/io/params_json.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

TEST(ParamsJson, TheGrossFieldGateIsWrittenReadAndOffWhenAbsent) {
  EXPECT_FALSE(ImmParameters().settings.gross_field_gate);
  EXPECT_TRUE(TrackDefaultParameters().settings.gross_field_gate);
  for (const bool on : {false, true}) {
    ImmParameters p;
    p.settings.gross_field_gate = on;
    const Json json = ImmParametersToJson(p);
    ASSERT_NE(json.Find("gross_field_gate"), nullptr);
    EXPECT_EQ(ParseImmParameters(json, "p.json").settings.gross_field_gate, on);
  }
  const Json absent = Json::Parse(R"({"gate_nis": 1000})", "absent.json");
  EXPECT_FALSE(ParseImmParameters(absent, "absent.json").settings.gross_field_gate);
  const Json wrong = Json::Parse("{\n  \"gross_field_gate\": 1\n}", "wrong.json");
  try {
    ParseImmParameters(wrong, "wrong.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wrong.json"), std::string::npos) << what;
    EXPECT_NE(what.find("gross_field_gate"), std::string::npos) << what;
    EXPECT_NE(what.find("true or false"), std::string::npos) << what;
  }
}

// The gate refines the NIS gate's rejections: with the NIS gate off (gate_nis <= 0) there is
// nothing for it to refine, and the document is refused where it asks for it.
TEST(ParamsJson, TheGrossFieldGateNeedsTheNisGate) {
  const Json both = Json::Parse("{\n  \"gate_nis\": 0,\n  \"gross_field_gate\": true\n}", "g.json");
  try {
    ParseImmParameters(both, "g.json");
    FAIL() << "gross_field_gate without a NIS gate was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "g.json:3: gross_field_gate: needs gate_nis > 0 (the gate it refines)");
  }
  const Json off = Json::Parse(R"({"gate_nis": 0, "gross_field_gate": false})", "off.json");
  EXPECT_NO_THROW(ParseImmParameters(off, "off.json"));
  const Json on = Json::Parse(R"({"gate_nis": 50, "gross_field_gate": true})", "on.json");
  EXPECT_TRUE(ParseImmParameters(on, "on.json").settings.gross_field_gate);
}

}  // namespace
}  // namespace adsbtrack
