#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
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

TEST(AtomicFile, UnwritableDirectoryThrowsNamingTheFileAndTheReason) {
    try {
        AtomicFile("/nonexistent/dir/file");
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write '/nonexistent/dir/file' (its temporary file "
                  "'/nonexistent/dir/file.tmp." +
                      std::to_string(::getpid()) + "'): No such file or directory");
        EXPECT_EQ(e.error(), ENOENT);
    }
}

TEST(AtomicFile, AWriteThatFailsSaysWhyAndLeavesNothingBehind) {
    // the process may write files of at most 1000 bytes: a larger write fails with EFBIG, as a
    // full disk fails with ENOSPC (SIGXFSZ ignored so that the write returns the error)
    const fs::path dir = freshDir();
    const fs::path target = dir / "timeseries.csv";
    writeFileAtomically(target, "old");
    struct rlimit saved {};
    getrlimit(RLIMIT_FSIZE, &saved);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 1000;
    setrlimit(RLIMIT_FSIZE, &small);
    std::string message;
    int error = 0;
    try {
        writeFileAtomically(target, std::string(200000, 'x'));
    } catch (const IoError& e) {
        message = e.what();
        error = e.error();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_EQ(error, EFBIG);
    EXPECT_EQ(message, "cannot write '" + target.string() + "': File too large");
    EXPECT_EQ(contents(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}
