#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "handexo/base/AtomicFile.h"

using namespace handexo;
namespace fs = std::filesystem;

namespace {
// one directory per test: ctest runs tests in parallel processes
fs::path freshDir() {
    const fs::path dir =
        fs::temp_directory_path() /
        ("handexo_atomic_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}
std::string contents(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST(AtomicFile, AnUncommittedWriteLeavesTheOldFileAndNoTemporary) {
    const fs::path dir = freshDir();
    const fs::path target = dir / "summary.json";
    writeFileAtomically(target, "old");
    {
        AtomicFile f(target);
        f.stream() << "half of the new cont";
        // destroyed without commit, as when a run is killed or throws
    }
    EXPECT_EQ(contents(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, CommitReplacesTheTarget) {
    const fs::path target = freshDir() / "t.csv";
    AtomicFile f(target);
    f.stream() << "new";
    EXPECT_FALSE(fs::exists(target));
    f.commit();
    EXPECT_EQ(contents(target), "new");
}

TEST(AtomicFile, UnwritableDirectoryThrows) {
    EXPECT_THROW(AtomicFile("/nonexistent/dir/file"), std::runtime_error);
}
