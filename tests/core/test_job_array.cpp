// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <sched.h>

#include <cstdlib>
#include <stdexcept>

#include "experiments/JobArray.h"

namespace oceanrl {
namespace {

using V = std::vector<int>;

TEST(JobArray, OnlyTakesOnePointRangesAndLists) {
  EXPECT_EQ(parseIndexList("3", 10), V{3});
  EXPECT_EQ(parseIndexList("0-9", 10), (V{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(parseIndexList("1,4,7-9", 10), (V{1, 4, 7, 8, 9}));
  EXPECT_EQ(parseIndexList(" 2 , 0 - 1 ", 10), (V{0, 1, 2}));
  EXPECT_EQ(parseIndexList("5,3,4-5,3", 10), (V{3, 4, 5}));  // sorted, without repeats
  EXPECT_EQ(parseIndexList("4-4", 5), V{4});
}

TEST(JobArray, OnlyRefusesMalformedAndOutOfRangeText) {
  for (const char* bad : {"", ",", "1,", ",1", "a", "1-", "-1", "3-1", "1-2-3", "1.5", "10", "0-10",
                          "+1", "1 2", "99999999999"}) {
    try {
      parseIndexList(bad, 10);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(std::string("--only ") + bad + ":", 0), 0u) << what;
      EXPECT_NE(what.find("0 to 9"), std::string::npos) << what;
    }
  }
}

// The affinity set of this process, capped by SLURM_CPUS_PER_TASK.
TEST(JobArray, CpusFollowAffinityAndSlurm) {
  const char* saved = std::getenv("SLURM_CPUS_PER_TASK");
  const std::string keep = saved ? saved : "";
  ::unsetenv("SLURM_CPUS_PER_TASK");
  cpu_set_t set;
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  const int affinity = CPU_COUNT(&set);
  EXPECT_EQ(availableCpus(), affinity);
  ::setenv("SLURM_CPUS_PER_TASK", "1", 1);
  EXPECT_EQ(availableCpus(), 1);
  ::setenv("SLURM_CPUS_PER_TASK", "100000", 1);  // cannot give more than the affinity set
  EXPECT_EQ(availableCpus(), affinity);
  for (const char* junk : {"", "0", "-2", "four"}) {
    ::setenv("SLURM_CPUS_PER_TASK", junk, 1);
    EXPECT_EQ(availableCpus(), affinity) << junk;
  }
  // One CPU of affinity: one thread, whatever Slurm says.
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  ::setenv("SLURM_CPUS_PER_TASK", "4", 1);
  EXPECT_EQ(availableCpus(), 1);
  ASSERT_EQ(sched_setaffinity(0, sizeof set, &set), 0);
  if (saved)
    ::setenv("SLURM_CPUS_PER_TASK", keep.c_str(), 1);
  else
    ::unsetenv("SLURM_CPUS_PER_TASK");
}

}  // namespace
}  // namespace oceanrl
