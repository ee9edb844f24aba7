// SPDX-License-Identifier: GPL-3.0-or-later
// A seed gives the same training on every processor. The training loop is also compiled for
// AVX2 and AVX-512 and the widest version the processor has runs (core/rl/Trainer.cpp); the
// numbers below are those of the baseline x86-64 code (a build with
// -DOCEANRL_VECTOR_CLONES=OFF, and the sanitizer builds, which have no other versions). A
// version that rounds anything differently, a fused multiply-add for one, fails here.
//
// An intended change of the arithmetic changes the numbers: take the new ones from the
// failure message of a build with -DOCEANRL_VECTOR_CLONES=OFF.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "CoreTestSupport.h"
#include "rl/Trainer.h"

namespace oceanrl {
namespace {

using testing::scbSurface;

// Steps, the sum of the returns and an FNV-1a hash of the bits of every weight.
struct Fingerprint {
  std::int64_t steps = 0;
  double returns = 0.0;
  std::uint64_t weights = 0;
};

std::string describe(const Fingerprint& f) {
  char text[128];
  std::snprintf(text, sizeof text, "{%lld, %a, 0x%016llx}", static_cast<long long>(f.steps),
                f.returns, static_cast<unsigned long long>(f.weights));
  return text;
}

Fingerprint train(std::shared_ptr<const FlowField> field, const RunSettings& s) {
  Trainer trainer(std::move(field), s);
  Fingerprint f;
  trainer.run([&](const EpisodeStats& e) { f.returns += e.ret; });
  f.steps = trainer.totalSteps();
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const double w : trainer.learner().weights()) {
    h ^= std::bit_cast<std::uint64_t>(w);
    h *= 0x100000001b3ULL;
  }
  f.weights = h;
  return f;
}

void expectFingerprint(const RunSettings& s, const Fingerprint& expected) {
  const Fingerprint got = train(scbSurface(), s);
  EXPECT_EQ(got.steps, expected.steps);
  EXPECT_EQ(got.returns, expected.returns);
  EXPECT_EQ(got.weights, expected.weights) << "this build trains to " << describe(got)
                                           << ", the baseline code to " << describe(expected);
}

// The baseline code's numbers were taken with the model's land as the only obstacle (no real
// coast, no clearance); that set is FlowField::segmentIsClear itself, bit for bit.
void modelLandOnly(RunSettings* s) {
  s->environment.coast = "none";
  s->environment.clearanceMetres = 0.0;
}

TEST(Reproducibility, PaperSettingsTrainTheSameOnEveryProcessor) {
  RunSettings s = testing::shortRun(300, 3000);
  modelLandOnly(&s);
  s.learner.seed = 11;
  expectFingerprint(s, {208695, 0x1.4ecb3333332fbp+12, 0x8378aa51042e2528ULL});
}

// The settings of a near time-optimal run (fine tiles over the mission, optimism, annealing),
// written out so that retuning the `best` preset does not change these numbers.
TEST(Reproducibility, NearOptimalSettingsTrainTheSameOnEveryProcessor) {
  RunSettings s = testing::shortRun(3000, 3000);
  modelLandOnly(&s);
  LearnerSettings& l = s.learner;
  l.tiles = 70;
  l.tileRegion = TileRegion::Mission;
  l.gamma = 0.99;
  l.lambda = 0.9;
  l.initialValue = 100.0;
  l.epsilon = 0.1;
  l.epsilonFinal = 0.0;
  l.alpha = 0.4;
  l.alphaFinal = 0.02;
  l.seed = 5;
  expectFingerprint(s, {4436090, -0x1.0a8aa00000005p+18, 0x725a2bced6b8a67eULL});
}

TEST(Reproducibility, TimeVaryingCurrentsTrainTheSameOnEveryProcessor) {
  RunSettings s = testing::shortRun(200, 3000);
  modelLandOnly(&s);
  s.data.timeVarying = true;
  s.learner.tileTime = true;
  s.learner.randomStartHour = true;
  s.learner.seed = 3;
  expectFingerprint(s, {428455, -0x1.198d666666668p+15, 0x9970e73f431721e8ULL});
}

}  // namespace
}  // namespace oceanrl
