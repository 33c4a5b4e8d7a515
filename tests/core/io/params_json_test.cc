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

}  // namespace
}  // namespace adsbtrack
