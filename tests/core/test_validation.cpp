// SPDX-License-Identifier: GPL-3.0-or-later
// Bad settings, configs, study files and policies: each is refused with one message naming
// the setting or file, before anything large is allocated.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <netcdf>

#include "PolicyCraft.h"
#include "SyntheticFields.h"
#include "experiments/Sweep.h"
#include "io/ConfigJson.h"
#include "io/PolicyFile.h"
#include "ocean/OceanReader.h"
#include "rl/SarsaLambda.h"
#include "rl/TileCoder.h"
#include "rl/Trainer.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string settingsMessage(const json& j) {
  try {
    settingsFromJson(j);
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "";
}

std::string sweepMessage(const json& j) {
  try {
    SweepPlan::fromJson(j);
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "";
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

TEST(SettingsValidation, NegativeFinalEpsilonAndAlphaAreRefused) {
  RunSettings s;
  s.learner.epsilonFinal = -0.5;
  s.learner.alphaFinal = -1.0;
  const auto p = s.validate();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "final epsilon must be in [0, 1] (leave it out for no annealing), got -0.5");
  EXPECT_EQ(p[1], "final alpha must be > 0 (leave it out for no annealing), got -1");
  s.learner.epsilonFinal = 0.0;
  s.learner.alphaFinal = 0.01;
  EXPECT_TRUE(s.validate().empty());
}

TEST(SettingsValidation, AbsentFinalValuesMeanNoAnnealingInJson) {
  const RunSettings d;
  EXPECT_FALSE(d.learner.epsilonFinal.has_value());
  const json j = settingsToJson(d);
  EXPECT_TRUE(j["learner"]["epsilon_final"].is_null());
  EXPECT_FALSE(settingsFromJson(j).learner.epsilonFinal.has_value());
  json absent = j;
  absent["learner"].erase("alpha_final");
  EXPECT_FALSE(settingsFromJson(absent).learner.alphaFinal.has_value());
  json given = j;
  given["learner"]["alpha_final"] = 0.02;
  EXPECT_DOUBLE_EQ(*settingsFromJson(given).learner.alphaFinal, 0.02);
  json negative = j;
  negative["learner"]["epsilon_final"] = -0.5;
  EXPECT_FALSE(settingsFromJson(negative).validate().empty());
  // Files written before null said -1 for "none"; they still read so.
  json legacy = j;
  legacy["learner"]["epsilon_final"] = -1.0;
  legacy["learner"]["alpha_final"] = -1.0;
  EXPECT_FALSE(settingsFromJson(legacy).learner.epsilonFinal.has_value());
  EXPECT_TRUE(settingsFromJson(legacy).validate().empty());
}

TEST(SettingsValidation, EverySeedRoundTripsExactlyThroughConfigJson) {
  for (const std::uint64_t seed : {std::uint64_t{0}, (std::uint64_t{1} << 53) + 1,
                                   std::numeric_limits<std::uint64_t>::max()}) {
    RunSettings s;
    s.learner.seed = seed;
    const std::string text = settingsToJson(s).dump();
    EXPECT_EQ(settingsFromJson(json::parse(text)).learner.seed, seed) << text;
    EXPECT_NE(text.find(std::to_string(seed)), std::string::npos) << text;
  }
  EXPECT_NE(settingsMessage(json::parse(R"({"learner": {"seed": -1}})")).find("learner.seed"),
            std::string::npos);
  EXPECT_NE(settingsMessage(json::parse(R"({"learner": {"seed": 1.5}})")).find("learner.seed"),
            std::string::npos);
}

TEST(SettingsValidation, UnknownConfigVersionIsRefused) {
  EXPECT_EQ(settingsMessage(json::parse(R"({"version": 1})")), "");
  EXPECT_NE(settingsMessage(json::parse(R"({"version": 2})")).find("config: version 2"),
            std::string::npos);
  EXPECT_NE(settingsMessage(json::parse(R"({"version": "1"})")).find("version"), std::string::npos);
}

TEST(SettingsValidation, WholeNumbersOutsideIntAreNamedNotWrapped) {
  const std::string m = settingsMessage(json::parse(R"({"learner": {"episodes": 4294967297}})"));
  EXPECT_NE(m.find("learner.episodes 4294967297 is out of range"), std::string::npos) << m;
  EXPECT_NE(settingsMessage(json::parse(R"({"environment": {"max_steps": -9999999999}})"))
                .find("environment.max_steps"),
            std::string::npos);
}

TEST(SettingsValidation, EpisodesStepsAndTilesAreBounded) {
  RunSettings s;
  s.learner.episodes = SettingsLimits::kMaxEpisodes + 1;
  s.environment.maxSteps = SettingsLimits::kMaxSteps + 1;
  s.learner.tiles = SettingsLimits::kMaxTiles + 1;
  const auto p = s.validate();
  EXPECT_TRUE(mentions(p, "episodes must be at most 10000000")) << p.front();
  EXPECT_TRUE(mentions(p, "max steps must be between 1 and 1000000"));
  EXPECT_TRUE(mentions(p, "tiles must be between 1 and 65536"));
}

TEST(SettingsValidation, LearnerBeyondTheMemoryLimitIsRefusedWithItsSize) {
  RunSettings s;
  s.learner.tiles = 60000;
  s.learner.tilings = 8;
  const auto p = s.validate();
  ASSERT_EQ(p.size(), 1u);
  // 8 x 60001^2 features of 224 bytes.
  EXPECT_EQ(p[0],
            "tiles 60000 x 60000 with 8 tilings needs 6.5 TB for the weights; the limit is "
            "2.0 GiB (fewer tiles or tilings)");
  EXPECT_EQ(learnerFeatureCount(s), 8ull * 60001 * 60001);
  // Heading and time multiply: 257^2 x 256 x 257 x 64 is far beyond the limit.
  s.learner.tiles = 256;
  s.learner.tilings = 64;
  s.learner.tileHeading = true;
  s.learner.tileTime = true;
  s.learner.timeTiles = 256;
  EXPECT_TRUE(mentions(s.validate(), "(heading) x 256 (time) with 64 tilings needs"));
  // The best preset's 8 x 70x70 is well inside it.
  RunSettings best;
  best.learner.tiles = 70;
  EXPECT_TRUE(best.validate().empty());
}

TEST(SettingsValidation, NonFiniteAndImpossibleMissionValuesAreNamed) {
  RunSettings s;
  s.mission.goalRadiusMetres = std::nan("");
  s.mission.start = {-118.0, 95.0};
  s.learner.initialValue = std::numeric_limits<double>::infinity();
  const auto p = s.validate();
  EXPECT_TRUE(mentions(p, "goal radius"));
  EXPECT_TRUE(mentions(p, "start -118,95 is not a valid longitude,latitude"));
  EXPECT_TRUE(mentions(p, "initial value must be a finite number"));
}

TEST(TileCoderSizes, FeatureCountIsComputedIn64BitsAndOverflowIsRefused) {
  // 8 tilings of 536870939 x 3 tiles: the int product wraps; the 64-bit count does not.
  const std::vector<TileCoder::Dimension> dims{{0, 1, 536870938, false}, {0, 1, 2, false}};
  EXPECT_EQ(TileCoder::featureCount(8, dims), 8ull * 536870939ull * 3ull);
  EXPECT_THROW(TileCoder(8, dims), std::invalid_argument);
  const std::vector<TileCoder::Dimension> huge(6, {0, 1, 2000000000, false});
  EXPECT_EQ(TileCoder::featureCount(64, huge), std::numeric_limits<std::uint64_t>::max());
  EXPECT_THROW(TileCoder(64, huge), std::invalid_argument);
}

TEST(TileCoderSizes, EmptyReversedOrNonFiniteRangesAreRefused) {
  for (const auto& [lo, hi] :
       std::vector<std::pair<double, double>>{{1, 1},
                                              {2, 1},
                                              {0, std::nan("")},
                                              {0, std::numeric_limits<double>::infinity()},
                                              {0, 1e-320}}) {
    EXPECT_THROW(TileCoder(1, {{lo, hi, 4, false}}), std::invalid_argument) << lo << " " << hi;
  }
}

TEST(SarsaLambdaSizes, WeightCountIsSizeTAndTooManyFeaturesAreRefusedBeforeAllocating) {
  SarsaLambda l(1000, 7, 8, 0.1, 1.0, 0.9);
  EXPECT_EQ(l.numWeights(), std::size_t{7000});
  EXPECT_EQ(l.weights().size(), std::size_t{7000});
  EXPECT_THROW(SarsaLambda(SarsaLambda::kMaxFeatures + 1, 7, 8, 0.1, 1.0, 0.9),
               std::invalid_argument);
}

// A small policy written on a synthetic field, then altered as a crafted file would be.
class CraftedPolicy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oceanrl_test_validation_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    field_ = testing::makeField(21, 21, 500.0, 1, testing::stillWater);
    settings_.mission.start = field_->projection().toLonLat({-3000, 0});
    settings_.mission.goal = field_->projection().toLonLat({3000, 0});
    settings_.learner.episodes = 2;
    settings_.environment.maxSteps = 50;
    Trainer t(field_, settings_);
    t.run();
    path_ = (dir_ / "policy.nc").string();
    writePolicyFile(path_, t, "test", "0");
    testing::makeEditablePolicy(path_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  template <typename T>
  void setCoderAttribute(const std::string& name, const std::vector<T>& values) {
    netCDF::NcFile nc(path_, netCDF::NcFile::write);
    netCDF::NcVar v = nc.getVar("tile_coder");
    if constexpr (std::is_same_v<T, int>)
      v.putAtt(name, netCDF::ncInt, values.size(), values.data());
    else
      v.putAtt(name, netCDF::ncDouble, values.size(), values.data());
  }
  std::string readMessage() {
    try {
      readPolicyFile(path_);
    } catch (const DataError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::shared_ptr<FlowField> field_;
  RunSettings settings_;
  std::string path_;
};

TEST_F(CraftedPolicy, HiEqualToLoOrNotFiniteIsRefusedNamingTheFile) {
  ASSERT_EQ(readMessage(), "");
  setCoderAttribute<double>("hi", {-5000.0, -5000.0});
  setCoderAttribute<double>("lo", {-5000.0, -5000.0});
  std::string m = readMessage();
  EXPECT_NE(m.find(path_), std::string::npos) << m;
  EXPECT_NE(m.find("needs finite lo < hi"), std::string::npos) << m;
  setCoderAttribute<double>("hi", {std::nan(""), 5000.0});
  m = readMessage();
  EXPECT_NE(m.find("needs finite lo < hi"), std::string::npos) << m;
}

TEST_F(CraftedPolicy, TileCountsThatOverflowIntAreRefusedBeforeAllocating) {
  setCoderAttribute<int>("tiles", {536870938, 2});
  std::string m = readMessage();
  EXPECT_NE(m.find("536870938 tiles"), std::string::npos) << m;
  // Within the per-dimension limit but beyond the memory limit.
  setCoderAttribute<int>("tiles", {60000, 60000});
  m = readMessage();
  EXPECT_NE(m.find("for the weights; the limit is 2.0 GiB"), std::string::npos) << m;
  setCoderAttribute<int>("tiles", {0, 8});
  EXPECT_NE(readMessage().find("0 tiles"), std::string::npos);
}

TEST_F(CraftedPolicy, ALongerScalarAttributeDoesNotOverrunTheReader) {
  {
    netCDF::NcFile nc(path_, netCDF::NcFile::write);
    const std::vector<int> many(1000, 7);
    nc.putAtt("episodes_trained", netCDF::ncInt, many.size(), many.data());
  }
  EXPECT_NE(readMessage().find("episodes_trained must be one number"), std::string::npos);
}

TEST_F(CraftedPolicy, PolicyOfAnotherRegionCannotSeedThisOne) {
  const PolicyData policy = readPolicyFile(path_);
  // Same grid shape, 0.5 degrees further east: the tile coder has the same shape, but its
  // tiles stand for other places.
  const auto other = testing::makeField(21, 21, 500.0, 1, testing::stillWater, {}, -117.5, 33.5);
  const TileCoder here = makeTileCoder(*field_, settings_);
  const TileCoder there = makeTileCoder(*other, settings_);
  EXPECT_NO_THROW(requireSameLayout(policy, here, field_->projection(), kNumActions, path_));
  try {
    requireSameLayout(policy, there, other->projection(), kNumActions, path_);
    FAIL() << "a policy of another region was accepted";
  } catch (const SettingsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the policy's tiles cover the region lon -118.0"), std::string::npos) << m;
    EXPECT_NE(m.find("but this field's region is lon -117.5"), std::string::npos) << m;
  }
}

json study() { return {{"name", "s"}, {"base", {{"learner", {{"episodes", 5}}}}}}; }

TEST(SweepValidation, DuplicateSeedsAreRefusedNamingTheSeed) {
  json j = study();
  j["seeds"] = {1, 3, 2, 3};
  EXPECT_EQ(sweepMessage(j),
            "sweep: seed 3 is listed twice; each seed names a run folder, so give each once");
}

TEST(SweepValidation, LargeSeedsAreKeptExactly) {
  const json j = json::parse(R"({"name": "s", "seeds": [18446744073709551615, 9007199254740993]})");
  const SweepPlan plan = SweepPlan::fromJson(j);
  ASSERT_EQ(plan.runs().size(), 2u);
  EXPECT_EQ(plan.runs()[0].seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(plan.runs()[1].settings.learner.seed, 9007199254740993ull);
  EXPECT_EQ(plan.runs()[0].name, "base_seed18446744073709551615");
  EXPECT_NE(sweepMessage(json::parse(R"({"seeds": [-1]})")).find("seeds must be whole numbers"),
            std::string::npos);
}

TEST(SweepValidation, StudiesThatExpandBeyondTheRunLimitAreRefusedBeforeExpanding) {
  json j = study();
  j["seeds"] = 1000000000000ll;
  EXPECT_NE(sweepMessage(j).find("more than the 100000 runs"), std::string::npos)
      << sweepMessage(j);
  j["seeds"] = 1000;
  json values = json::array();
  for (int k = 0; k < 200; ++k) values.push_back(0.001 * (k + 1));
  j["parameters"] = {{{"name", "epsilon"}, {"values", values}}};
  EXPECT_NE(sweepMessage(j).find("expands to 200000 runs"), std::string::npos) << sweepMessage(j);
  j["seeds"] = 2;
  SweepPlan plan = SweepPlan::fromJson(j);
  EXPECT_THROW(plan.overrideSeeds(1000), SettingsError);
  EXPECT_THROW(plan.overrideEpisodes(SettingsLimits::kMaxEpisodes + 1), SettingsError);
}

TEST(SweepValidation, WrongTypesAreNamedNotLibraryErrors) {
  json j = study();
  j["name"] = 5;
  EXPECT_EQ(sweepMessage(j), "sweep: name must be a string");
  j = study();
  j["base"]["version"] = 7;
  EXPECT_NE(sweepMessage(j).find("sweep: base: config: version 7"), std::string::npos);
}

TEST(ConfigFile, FoldersAndBadJsonAreNamedWithoutLibraryText) {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_test_configfile_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  try {
    readJsonFile(dir.string());
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a folder"), std::string::npos) << e.what();
  }
  const fs::path bad = dir / "bad.json";
  { std::ofstream(bad) << "{\n  \"learner\": {\n    \"alpha\": ,\n  }\n}\n"; }
  try {
    readJsonFile(bad.string());
    FAIL();
  } catch (const SettingsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.json is not valid JSON (line 3"), std::string::npos) << m;
    EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oceanrl
