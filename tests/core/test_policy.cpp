// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "CoreTestSupport.h"
#include "SamePath.h"
#include "io/PolicyFile.h"
#include "io/Sha256.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string& kScb = testing::kScbPath;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("oceanrl_test_policy_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::shared_ptr<const FlowField> scbField() { return testing::scbSurface(); }

RunSettings smallRun() { return testing::shortRun(60, 400); }

using testing::expectSamePath;

TEST(OptimalityGap, GreedyStepsOverOptimalStepsAndZeroWhenNotApplicable) {
  EXPECT_EQ(optimalityGap(100, true, 100), 1.0);
  EXPECT_EQ(optimalityGap(150, true, 100), 1.5);
  EXPECT_EQ(optimalityGap(7, true, 6), 7.0 / 6.0);
  EXPECT_EQ(optimalityGap(150, false, 100), 0.0) << "the path misses the goal";
  EXPECT_EQ(optimalityGap(150, true, 0), 0.0) << "no plan";
  EXPECT_EQ(optimalityGap(150, true, -1), 0.0) << "the planner cannot reach the goal";
}

TEST(Sha256, KnownDigests) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Two blocks, and a message whose padding spills into a second block.
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(PolicyFile, RoundTripKeepsWeightsAndGreedyPathBitForBit) {
  const fs::path dir = tempDir("roundtrip");
  Trainer trainer(scbField(), smallRun());
  trainer.run();
  const RolloutResult original = trainer.greedyRollout();
  writePolicyFile(dir / "policy.nc", trainer, "test");

  const PolicyData p = readPolicyFile((dir / "policy.nc").string());
  EXPECT_EQ(p.weights, trainer.learner().weights());
  EXPECT_EQ(p.tilings, trainer.tileCoder().numTilings());
  EXPECT_EQ(p.settings.learner.episodes, 60);
  EXPECT_EQ(p.episodesTrained, 60);
  EXPECT_EQ(p.sourceFile, "caroms_scb_san_pedro_bay_surface_20220101.nc");
  EXPECT_EQ(p.sourceSha256, sha256OfFile(kScb));
  EXPECT_EQ(p.sourceSha256.size(), 64u);

  // Replayed from the file, and through a fresh Trainer seeded with the stored weights.
  expectSamePath(greedyRolloutOfPolicy(p, scbField(), p.settings), original);
  Trainer fresh(scbField(), p.settings);
  requireSameShape(p, fresh.tileCoder(), kNumActions, "policy.nc");
  fresh.learner().setWeights(p.weights);
  expectSamePath(fresh.greedyRollout(), original);
  fs::remove_all(dir);
}

TEST(PolicyFile, ShapeMismatchIsNamed) {
  const fs::path dir = tempDir("shape");
  Trainer trainer(scbField(), smallRun());
  writePolicyFile(dir / "p.nc", trainer, "test");
  const PolicyData p = readPolicyFile((dir / "p.nc").string());
  RunSettings other = smallRun();
  other.learner.tiles = 10;
  Trainer different(scbField(), other);
  try {
    requireSameShape(p, different.tileCoder(), kNumActions, "p.nc");
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("p.nc: the policy's tile coder (8 tilings of 8x8)"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

std::string readFailure(const fs::path& file) {
  try {
    readPolicyFile(file.string());
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(PolicyFile, DamagedFilesAreRefusedWithTheirName) {
  const fs::path dir = tempDir("damaged");
  Trainer trainer(scbField(), smallRun());
  writePolicyFile(dir / "good.nc", trainer, "test");

  {  // truncated
    std::ifstream in(dir / "good.nc", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "truncated.nc", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const std::string truncated = readFailure(dir / "truncated.nc");
  EXPECT_NE(truncated.find("truncated.nc"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("truncated or damaged"), std::string::npos) << truncated;

  std::ofstream(dir / "text.nc") << "this is not a policy\n";
  const std::string text = readFailure(dir / "text.nc");
  EXPECT_NE(text.find("text.nc: not a NetCDF file"), std::string::npos) << text;

  // Another version, made with the netCDF tools (ncdump | edit | ncgen).
  const std::string cdl = (dir / "v.cdl").string(), other = (dir / "v99.nc").string();
  const std::string cmd =
      "ncdump " + (dir / "good.nc").string() +
      " | sed 's/oceanrl_policy_version = 1 ;/oceanrl_policy_version = 99 ;/' > " + cdl +
      " && ncgen -4 -o " + other + " " + cdl;
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "ncdump/ncgen not available";
  const std::string version = readFailure(other);
  EXPECT_NE(version.find("v99.nc: policy file version 99, but this oceanrl reads version 1"),
            std::string::npos)
      << version;

  // A current file is NetCDF, but not a policy.
  const std::string notPolicy = readFailure(kScb);
  EXPECT_NE(notPolicy.find("not an oceanrl policy file"), std::string::npos) << notPolicy;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oceanrl
