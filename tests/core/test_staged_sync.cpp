// SPDX-License-Identifier: GPL-3.0-or-later
// Files in an OutputFolder's staging folder are flushed together at commit
// (syncFolderContents), not one by one as they are written.
#include <gtest/gtest.h>

#include <filesystem>

#include "CoreTestSupport.h"
#include "Errors.h"
#include "io/AtomicFile.h"
#include "io/RunFolder.h"

namespace oceanrl {
namespace {

namespace fs = std::filesystem;
using testing::readText;
using testing::Scratch;

TEST(StagedSync, FilesWrittenInAStagingFolderAreWholeWhenItIsCommitted) {
  Scratch dir("staged_sync");
  {
    OutputFolder out(dir / "run", false);
    writeTextFile(out.file("a.txt"), "first");
    fs::create_directory(out.file("sub"));
    writeTextFile(out.file("sub/b.txt"), "second");
    writeTextFile(out.file("a.txt"), "replaced");
    EXPECT_FALSE(fs::exists(dir / "run"));  // nothing shows before the commit
    out.commit();
  }
  EXPECT_EQ(readText(dir / "run" / "a.txt"), "replaced");
  EXPECT_EQ(readText(dir / "run" / "sub" / "b.txt"), "second");
  for (const auto& e : fs::directory_iterator(dir / "run"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(StagedSync, AFolderThatCannotBeFlushedIsOneMessageNamingIt) {
  Scratch dir("staged_sync_missing");
  try {
    syncFolderContents(dir / "gone");
    FAIL() << "a missing folder was flushed";
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("gone"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oceanrl
