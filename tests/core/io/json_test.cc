// core/io/json: the document model on nlohmann-json. What users rely on: errors naming the
// file, the line and the key path; numbers that round-trip; byte-stable output (every
// committed JSON file is rewritten byte for byte).
#include "core/io/json.h"

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "core/util/errors.h"
#include "tests/support/temp_dir_test.h"

namespace adsbtrack {
namespace {

std::string ParseError(const std::string& text) {
  try {
    Json::Parse(text, "doc.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(parsed)";
}

TEST(Json, ValuesKeepTheirLinesAndTheObjectItsOrder) {
  const Json doc = Json::Parse("{\n  \"b\": 1,\n  \"a\": [\n    2,\n    {\"c\": null}\n  ]\n}\n",
                               "doc.json");
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc.line(), 1);
  ASSERT_EQ(doc.members().size(), 2u);
  EXPECT_EQ(doc.members()[0].first, "b");
  EXPECT_EQ(doc.members()[1].first, "a");
  EXPECT_EQ(doc.Find("b")->line(), 2);
  const Json& a = *doc.Find("a");
  EXPECT_EQ(a.line(), 3);
  EXPECT_EQ(a.items()[0].line(), 4);
  EXPECT_EQ(a.items()[1].line(), 5);
  EXPECT_TRUE(a.items()[1].Find("c")->is_null());
}

TEST(Json, SyntaxErrorsNameTheFileTheLineAndTheKeyPath) {
  const std::string message = ParseError("{\n  \"summary\": {\n    \"raw\": [1, 2,\n    ]\n  }\n}");
  EXPECT_EQ(message.rfind("doc.json:4: summary.raw[2]: invalid JSON: ", 0), 0u) << message;
  EXPECT_EQ(ParseError("{\"a\": 1}\n\n  x").rfind("doc.json:3: invalid JSON: ", 0), 0u);
  EXPECT_EQ(ParseError("").rfind("doc.json:1: invalid JSON: ", 0), 0u);
  EXPECT_NE(ParseError("[1, 2").find("unexpected end of input"), std::string::npos);
  EXPECT_EQ(ParseError("[1, 2").find("json.exception"), std::string::npos);
  EXPECT_EQ(ParseError("[1, 2").find("column"), std::string::npos);
}

// nlohmann's lexer reads a NUL as the end of the input: "{...}\0garbage" would parse.
TEST(Json, ANulByteIsRefusedWhereverItIs) {
  using std::string_literals::operator""s;
  EXPECT_EQ(ParseError("{\"a\": 1}\0garbage{{{"s), "doc.json:1: a NUL byte");
  EXPECT_EQ(ParseError("{\"a\":\n \"x\0y\"}"s), "doc.json:2: a NUL byte");
  EXPECT_EQ(ParseError("\0"s), "doc.json:1: a NUL byte");
}

TEST(Json, DuplicateKeysAreRefusedWhereTheyAppear) {
  const std::string message = ParseError("{\n \"a\": {\"x\": 1,\n   \"x\": 2}}");
  EXPECT_EQ(message, "doc.json:3: a.x: invalid JSON: duplicate key \"x\"");
}

TEST(Json, NumbersOutOfRangeOrNotJsonAreRefused) {
  EXPECT_EQ(ParseError("[1e309]"), "doc.json:1: [0]: invalid JSON: number overflow parsing '1e309'");
  EXPECT_NE(ParseError("[" + std::string(310, '9') + "]").find("number overflow"),
            std::string::npos);
  for (const char* bad : {"[+5]", "[.5]", "[01]", "[1.]", "[NaN]", "[0x10]"}) {
    const std::string message = ParseError(bad);
    EXPECT_EQ(message.rfind("doc.json:1: [", 0), 0u) << bad << ": " << message;
    EXPECT_NE(message.find("]: invalid JSON: "), std::string::npos) << bad << ": " << message;
  }
}

TEST(Json, NestingIsBounded) {
  EXPECT_NO_THROW(Json::Parse(std::string(64, '[') + std::string(64, ']'), "doc.json"));
  EXPECT_NE(ParseError(std::string(65, '[') + std::string(65, ']')).find("nesting deeper than 64"),
            std::string::npos);
  // A deep attack is refused early, not recursed into.
  EXPECT_NE(ParseError(std::string(1000000, '[')).find("nesting"), std::string::npos);
}

TEST(Json, ManyKeysParseInLinearTime) {
  std::string text = "{";
  for (int i = 0; i < 200000; ++i) text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":1";
  text += "}";
  EXPECT_EQ(Json::Parse(text, "doc.json").size(), 200000u);
}

TEST(Json, StringsAreValidatedAndDecoded) {
  const Json doc = Json::Parse(R"(["\u00e9\ud83d\ude00", "tab\there", "\u0000"])", "doc.json");
  EXPECT_EQ(doc.items()[0].string(), "\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_EQ(doc.items()[1].string(), "tab\there");
  EXPECT_EQ(doc.items()[2].string(), std::string(1, '\0'));
  EXPECT_NE(ParseError("[\"a\nb\"]").find("control character"), std::string::npos);
  EXPECT_NE(ParseError("[\"\xff\"]").find("ill-formed UTF-8"), std::string::npos);
  EXPECT_NE(ParseError(R"(["\ud83d"])").find("surrogate"), std::string::npos);
}

TEST(Json, DoublesRoundTripThroughTheirText) {
  std::mt19937_64 random(7);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = random();
    double value;
    std::memcpy(&value, &bits, sizeof(value));
    if (!std::isfinite(value)) continue;
    const Json doc = Json::Parse("[" + JsonNumber(value) + "]", "doc.json");
    EXPECT_EQ(doc.items()[0].number(), value) << JsonNumber(value);
  }
  EXPECT_EQ(JsonNumber(3.0), "3");
  EXPECT_EQ(JsonNumber(-0.0), "-0");
  EXPECT_EQ(JsonNumber(0.1), "0.1");
  EXPECT_EQ(JsonNumber(3e-4), "0.0003");
  EXPECT_EQ(JsonNumber(1e-7), "1e-07");
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::infinity()), "null");
}

TEST(Json, WritesTheProjectLayout) {
  Json doc = Json::Object();
  doc["name"] = "a \"quoted\"\\ path\n";
  doc["values"] = Json::ArrayOf(std::vector<double>{1.0, 0.25, -2.5e-9});
  Json nested = Json::Object();
  nested["ok"] = true;
  nested["none"] = Json();
  doc["list"].Append(nested);
  doc["empty"] = Json::Array();
  doc["bad_utf8"] = std::string("caf\xe9");
  EXPECT_EQ(doc.Dump(),
            "{\n"
            "  \"name\": \"a \\\"quoted\\\"\\\\ path\\n\",\n"
            "  \"values\": [1, 0.25, -2.5e-09],\n"
            "  \"list\": [\n"
            "    {\n"
            "      \"ok\": true,\n"
            "      \"none\": null\n"
            "    }\n"
            "  ],\n"
            "  \"empty\": [],\n"
            "  \"bad_utf8\": \"caf\xef\xbf\xbd\"\n"
            "}\n");
  // What is written reads back as the same document.
  EXPECT_EQ(Json::Parse(doc.Dump(), "doc.json").Dump(), doc.Dump());
}

// Bytes allocated on the heap now (glibc).
size_t HeapBytes() { return mallinfo2().uordblks; }

// "[0,0,...,0]" with `count` zeros.
std::string Zeros(size_t count) {
  std::string text(2 * count + 1, ',');
  text.front() = '[';
  for (size_t i = 0; i < count; ++i) text[2 * i + 1] = '0';
  text.back() = ']';
  return text;
}

TEST(Json, CopiesAreDeepAndMovesLeaveNull) {
  Json a = Json::Parse(R"({"x": [1, "two", {"y": null}]})", "doc.json");
  Json b = a;
  b["x"].Append(Json(4));
  b["z"] = "zed";
  EXPECT_EQ(a.Dump(0), "{\n\"x\": [\n1,\n\"two\",\n{\n\"y\": null\n}\n]\n}\n");
  EXPECT_EQ(b.Find("x")->size(), 4u);
  Json c = std::move(b);
  EXPECT_TRUE(b.is_null());  // NOLINT(bugprone-use-after-move): moved-from is null
  EXPECT_EQ(c.Find("z")->string(), "zed");
  const Json& same = c;
  c = same;  // self-assignment keeps the value
  EXPECT_EQ(c.Find("z")->string(), "zed");
  c = Json(2.5);
  EXPECT_EQ(c.number(), 2.5);
  EXPECT_EQ(c.string(), "");
  EXPECT_TRUE(c.items().empty());
}

TEST(Json, MemoryIsSixteenBytesAKeptValueAndNoneForADroppedOne) {
  const std::string kept_text = Zeros(1000000);
  const size_t before = HeapBytes();
  const Json kept = Json::Parse(kept_text, "doc.json");
  const size_t kept_bytes = HeapBytes() - before;
  EXPECT_EQ(kept.size(), 1000000u);
  EXPECT_LE(kept_bytes, 1000000u * sizeof(Json) + 4096) << kept_bytes;

  const std::string params = R"({"sigma_vw": [1, 1, 1], "comment": )" + Zeros(5000000) + "}";
  const size_t before_dropped = HeapBytes();
  const Json dropped = Json::Parse(params, "p.json", JsonKeep::AllBut({"comment"}));
  EXPECT_LE(HeapBytes() - before_dropped, 4096u);
  EXPECT_EQ(dropped.Find("comment"), nullptr);
  EXPECT_EQ(dropped.Find("sigma_vw")->size(), 3u);
}

TEST(Json, DroppedMembersAreCheckedButNotBuilt) {
  const JsonKeep keep = JsonKeep::AllBut({"comment"});
  const Json doc = Json::Parse(
      "{\"a\": 1,\n \"comment\": {\"b\": [1, 2], \"c\": \"x\"},\n \"d\": [2]}", "doc.json", keep);
  ASSERT_EQ(doc.members().size(), 2u);
  EXPECT_EQ(doc.members()[1].first, "d");
  EXPECT_EQ(doc.Find("d")->line(), 3);
  // Bad JSON inside a dropped member is still an error, naming where it is.
  try {
    Json::Parse("{\"comment\": {\"b\": [1,\n 2,]}}", "doc.json", keep);
    FAIL() << "parsed";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("doc.json:2: comment.b[2]: invalid JSON: ", 0), 0u)
        << error.what();
  }
  // A dropped member is still a key of its object: twice is refused.
  EXPECT_THROW(Json::Parse(R"({"comment": 1, "comment": 2})", "doc.json", keep), InputError);
}

TEST(Json, KeepRulesNestThroughObjectsAndArrays) {
  const JsonKeep keep = JsonKeep::Members(
      {{"methods", JsonKeep::All()},
       {"flights", JsonKeep::Each(JsonKeep::Members(
                       {{"name", JsonKeep::All()},
                        {"methods", JsonKeep::Each(JsonKeep::Members(
                                        {{"estimate_csv", JsonKeep::All()}}))}}))}});
  const Json doc = Json::Parse(R"({"methods": ["raw", "kf6d"], "seed": 7,
    "flights": [{"name": "f1", "split": "test", "methods": {"raw": {"estimate_csv": "a.csv",
      "error_3d_m": [1, 2, 3]}, "kf6d": {"estimate_csv": "b.csv", "metrics": {}}}}]})",
                               "results.json", keep);
  EXPECT_EQ(doc.Dump(0),
            "{\n\"methods\": [\"raw\", \"kf6d\"],\n\"flights\": [\n{\n\"name\": \"f1\",\n"
            "\"methods\": {\n\"raw\": {\n\"estimate_csv\": \"a.csv\"\n},\n\"kf6d\": {\n"
            "\"estimate_csv\": \"b.csv\"\n}\n}\n}\n]\n}\n");
  EXPECT_EQ(doc.Find("flights")->items()[0].line(), 2);
}

TEST(Json, KeptValuesAreBounded) {
  const std::string text = Zeros(kMaxJsonValues);  // with the array itself, one too many
  EXPECT_NE(ParseError(text).find("more than 16777216 values to keep"), std::string::npos);
  EXPECT_NO_THROW(Json::Parse("{\"x\": " + text + "}", "doc.json", JsonKeep::AllBut({"x"})));
}

class JsonFile : public testing::TempDirTest {};

TEST_F(JsonFile, TextLargerThanTheBoundIsRefusedBeforeItIsRead) {
  const std::string path = Path("big.json");
  std::ofstream(path) << "[";
  ASSERT_EQ(truncate(path.c_str(), static_cast<off_t>(kMaxJsonBytes) + 1), 0);  // sparse
  try {
    Json::ParseFile(path);
    FAIL() << "parsed";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": larger than 256 MiB, the largest JSON input "
                                                "read (core/io/json.h)");
  }
  EXPECT_THROW(ReadJsonText(path), InputError);
}

TEST_F(JsonFile, IsReadAsAStreamWithItsLines) {
  const std::string path = Write("doc.json", "{\n  \"a\": [1,\n  2]\n}\n");
  const Json doc = Json::ParseFile(path);
  EXPECT_EQ(doc.Find("a")->items()[1].line(), 3);
  ASSERT_EQ(mkfifo(Path("fifo").c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(Path("fifo")) << "[1, 2, 3]"; });
  EXPECT_EQ(Json::ParseFile(Path("fifo")).size(), 3u);
  writer.join();
}

TEST(Json, KeysInMessagesAreShownWhole) {
  const std::string nul = ParseError("{\"a\\u0000b\": [1,]}");
  EXPECT_EQ(nul, "doc.json:1: \"a\\u0000b\"[1]: invalid JSON: syntax error while parsing value - "
                 "unexpected ']'; expected '[', '{', or a literal")
      << nul;
  EXPECT_EQ(std::strlen(nul.c_str()), nul.size());
  const std::string duplicate = ParseError("{\"\\u0000\": 1, \"\\u0000\": 2}");
  EXPECT_EQ(duplicate, "doc.json:1: \"\\u0000\": invalid JSON: duplicate key \"\\u0000\"");
  EXPECT_EQ(JsonKeyForMessage("rmse_total_m"), "rmse_total_m");
  EXPECT_EQ(JsonKeyForMessage("a.b"), "\"a.b\"");
  EXPECT_EQ(JsonKeyForMessage(""), "\"\"");
}

// Every JSON file the project commits was written by Json::Dump: reading and writing it
// again gives the same bytes (the format is stable across the JSON library).
TEST(Json, CommittedDocumentsAreRewrittenByteForByte) {
  const std::string root = ADSBTRACK_SOURCE_DIR;
  for (const char* relative :
       {"bench/gate/baseline.json", "bench/results/results.json",
        "bench/results-harsh/results.json", "bench/results-loo/results.json",
        "bench/study/paper/study.json", "bench/study/paper/study-config.json",
        "bench/study/regimes/study.json", "bench/study/regimes/study-config.json",
        "data/uav10/dataset.json", "data/uav10-harsh/dataset.json"}) {
    const std::string path = root + "/" + relative;
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(Json::Parse(text.str(), path).Dump(), text.str()) << relative;
  }
}

}  // namespace
}  // namespace adsbtrack
