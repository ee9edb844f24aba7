// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile JSON: nesting deep enough to overflow a recursive dump, copy or destructor,
// repeated keys and names holding \u0000, in every kind of JSON file the program reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <netcdf>
#include <string>

#include "CoreTestSupport.h"
#include "PolicyCraft.h"
#include "SyntheticFields.h"
#include "experiments/Study.h"
#include "experiments/Sweep.h"
#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "rl/Trainer.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kHostileDepth = 300000;

// `depth` nested arrays ("[[[...]]]") or objects ({"a":{"a":...}}), 600 KB and more.
std::string nested(int depth, bool objects) {
  std::string s;
  s.reserve(static_cast<size_t>(depth) * 6 + 2);
  for (int k = 0; k < depth; ++k) s += objects ? "{\"a\":" : "[";
  s += "1";
  for (int k = 0; k < depth; ++k) s += objects ? "}" : "]";
  return s;
}

// The same value as a setting's value inside a config: {"learner": {"alpha": DEEP}}.
std::string deepConfig(int depth, bool objects) {
  return "{\"learner\": {\"alpha\": " + nested(depth, objects) + "}}";
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(DeepJson, TextNestedBeyondTheLimitIsRefusedBeforeAnyDeepValueIsBuilt) {
  for (const bool objects : {false, true}) {
    const std::string m =
        messageOf([&] { parseJsonText(nested(kHostileDepth, objects), "x.json"); });
    EXPECT_EQ(m, "x.json: JSON nested deeper than 64 levels") << objects;
  }
  // 64 levels are read; 65 are not.
  EXPECT_NO_THROW(parseJsonText(nested(kMaxJsonDepth, false), "x"));
  EXPECT_NO_THROW(parseJsonText(nested(kMaxJsonDepth, true), "x"));
  EXPECT_NE(messageOf([] { parseJsonText(nested(kMaxJsonDepth + 1, false), "x"); }), "");
}

TEST(DeepJson, EveryKindOfFileRefusesDeepNestingNamingTheFile) {
  testing::Scratch dir("deep_json_files");
  for (const bool objects : {false, true}) {
    // A config (train --config, the app's Load settings) and a run's config.json (render --run,
    // the app's run overlay): readJsonFile.
    const fs::path config = dir / "config.json";
    writeFile(config, deepConfig(kHostileDepth, objects));
    std::string m = messageOf([&] { settingsFromJson(readJsonFile(config.string())); });
    EXPECT_EQ(m, config.string() + ": JSON nested deeper than 64 levels");
    // A study file (sweep, the app's last study).
    const fs::path study = dir / "study.json";
    writeFile(study, "{\"name\": \"s\", \"base\": " + deepConfig(kHostileDepth, objects) + "}");
    m = messageOf([&] { SweepPlan::fromJson(readJsonFile(study.string())); });
    EXPECT_EQ(m, study.string() + ": JSON nested deeper than 64 levels");
    // A study folder's sweep.json (merge).
    fs::create_directories(dir / "study");
    writeFile(dir / "study" / "sweep.json", nested(kHostileDepth, objects));
    m = messageOf([&] { Study::open(dir / "study", StudyOptions{}); });
    EXPECT_NE(m.find("sweep.json: JSON nested deeper than 64 levels"), std::string::npos) << m;
    // A run's summary.json (merge reads every run's).
    writeFile(dir / "summary.json", nested(kHostileDepth, objects));
    m = messageOf([&] { readJsonFile((dir / "summary.json").string()); });
    EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos) << m;
  }
}

TEST(DeepJson, AFolderMarkerNestedDeepIsNotOurs) {
  testing::Scratch dir("deep_json_marker");
  const fs::path run = dir / "run";
  fs::create_directories(run);
  writeFile(run / kFolderMarker, nested(kHostileDepth, true));
  // Not a marker oceanrl wrote: the folder is refused, not replaced, and nothing crashes.
  EXPECT_THROW(OutputFolder(run, true), SettingsError);
  EXPECT_TRUE(fs::exists(run / kFolderMarker));
}

// A policy whose config_json attribute is 300,000 levels deep (a classic-format file, where
// an attribute may be that long).
TEST(DeepJson, APolicysConfigJsonNestedDeepIsRefusedNamingTheFile) {
  testing::Scratch dir("deep_json_policy");
  const auto field = testing::makeField(21, 21, 500.0, 1, testing::stillWater);
  RunSettings s;
  s.mission.start = field->projection().toLonLat({-3000, 0});
  s.mission.goal = field->projection().toLonLat({3000, 0});
  s.learner.episodes = 2;
  s.environment.maxSteps = 50;
  Trainer t(field, s);
  t.run();
  const std::string written = (dir / "written.nc").string(), path = (dir / "policy.nc").string();
  writePolicyFile(written, t, "test", "0");
  testing::copyNetcdf(written, path, netCDF::NcFile::classic64);
  ASSERT_NO_THROW(readPolicyFile(path));
  for (const bool objects : {false, true}) {
    {
      netCDF::NcFile nc(path, netCDF::NcFile::write);
      nc.putAtt("config_json", deepConfig(kHostileDepth, objects));
    }
    const std::string m = messageOf([&] { readPolicyFile(path); });
    EXPECT_EQ(m, path + ": policy file's config_json: JSON nested deeper than 64 levels");
  }
}

TEST(DuplicateKeys, AKeyGivenTwiceIsRefusedNamingItAndWhere) {
  EXPECT_EQ(messageOf([] {
              parseJsonText(R"({"learner": {"alpha": 0.1, "episodes": 3, "alpha": 0.2}})",
                            "c.json");
            }),
            "c.json: key 'alpha' appears twice in learner");
  EXPECT_EQ(messageOf([] { parseJsonText(R"({"version": 1, "version": 1})", "c.json"); }),
            "c.json: key 'version' appears twice in the top level");
  EXPECT_EQ(messageOf([] {
              parseJsonText(R"({"conditions": [{"label": "a"}, {"label": "b", "label": "c"}]})",
                            "s.json");
            }),
            "s.json: key 'label' appears twice in conditions[]");
  // The same key in two objects is no repetition.
  EXPECT_NO_THROW(
      parseJsonText(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 2}]})", "f"));
}

TEST(DuplicateKeys, ConfigAndStudyFilesWithARepeatedKeyAreRefused) {
  testing::Scratch dir("duplicate_keys");
  const fs::path config = dir / "config.json";
  writeFile(config, "{\"learner\": {\"alpha\": 0.1, \"alpha\": 0.9}}");
  EXPECT_EQ(messageOf([&] { readJsonFile(config.string()); }),
            config.string() + ": key 'alpha' appears twice in learner");
  const fs::path study = dir / "study.json";
  writeFile(study, "{\"name\": \"a\", \"seeds\": 2, \"name\": \"b\"}");
  EXPECT_EQ(messageOf([&] { readJsonFile(study.string()); }),
            study.string() + ": key 'name' appears twice in the top level");
}

TEST(NulCharacter, APathOrNameHoldingNulIsRefusedNotCut) {
  const json config = parseJsonText(R"({"data": {"path": "data/scb.nc\u0000.evil"}})", "c.json");
  EXPECT_EQ(messageOf([&] { settingsFromJson(config); }),
            "config: data.path holds the character \\u0000, which no file or folder name can hold");
  const json grid = parseJsonText(R"({"data": {"grid": "g\u0000.nc"}})", "c.json");
  EXPECT_NE(messageOf([&] { settingsFromJson(grid); }).find("data.grid holds the character"),
            std::string::npos);
  json study = {{"name", std::string("st\0udy", 6)}, {"seeds", 1}};
  EXPECT_NE(messageOf([&] { SweepPlan::fromJson(study); }).find("sweep: name holds the character"),
            std::string::npos);
  study = {{"name", "s"}, {"conditions", json::array({{{"label", std::string("a\0b", 3)}}})}};
  EXPECT_NE(messageOf([&] { SweepPlan::fromJson(study); }).find("label holds the character"),
            std::string::npos);
}

TEST(IntegerWraps, JsonIntegersBeyondIntAreRefusedAsWritten) {
  // data.time_range [4294967296, 4294967300] once ran hours 0 to 4.
  const json range = parseJsonText(R"({"data": {"time_range": [4294967296, 4294967300]}})", "c");
  EXPECT_EQ(messageOf([&] { settingsFromJson(range); }),
            "config: data.time_range [4294967296,4294967300] is out of range (-2147483648 to "
            "2147483647)");
  const json big = parseJsonText(R"({"data": {"time_range": [0, 99999999999]}})", "c");
  EXPECT_NE(messageOf([&] { settingsFromJson(big); }).find("[0,99999999999]"), std::string::npos);
  const json negative = parseJsonText(R"({"data": {"time_index": -4294967296}})", "c");
  EXPECT_NE(messageOf([&] { settingsFromJson(negative); }).find("time_index -4294967296"),
            std::string::npos);
  EXPECT_EQ(intOfJson(json(4294967296ll)), std::nullopt);
  EXPECT_EQ(intOfJson(json(std::uint64_t(18446744073709551615ull))), std::nullopt);
  EXPECT_EQ(intOfJson(json(-5)), -5);
  EXPECT_EQ(intOfJson(json(2.5)), std::nullopt);
}

}  // namespace
}  // namespace oceanrl
