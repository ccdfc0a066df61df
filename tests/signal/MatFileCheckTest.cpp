// The .mat check before matio reads: each regression input of tests/fuzz (the corrupt,
// truncated and oversized files) is refused naming the file and, where there is one, the variable;
// the seeds and handexo's own files pass.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "MatFileCheck.h"
#include "TestSupport.h"
#include "handexo/signal/Recording.h"

using namespace handexo;
using namespace handexo::signal;
namespace fs = std::filesystem;

namespace {
fs::path fuzzFile(const std::string& folder, const std::string& name) {
    return fs::path(HANDEXO_SOURCE_DIR) / "tests" / "fuzz" / folder / "mat_file" / name;
}
std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
std::string refusal(const std::string& name) {
    const fs::path p = fuzzFile("regressions", name);
    return test::inputErrorOf([&] { checkMatFile(bytesOf(p), p.string(), readLimits()); });
}
}  // namespace

TEST(MatFileCheck, TheSeedsAndHandexosOwnFilesPass) {
    for (const char* name : {"device_plain.mat", "device_compressed.mat"}) {
        const fs::path p = fuzzFile("corpus", name);
        EXPECT_NO_THROW(checkMatFile(bytesOf(p), p.string(), readLimits())) << name;
        const Recording r = readRecording(p.string());
        EXPECT_EQ(r.table.rowCount(), 64u) << name;
        EXPECT_EQ(r.table.column("force_x")[10], 0.1) << name;
    }
}

TEST(MatFileCheck, ATruncatedOrCorruptFileIsRefusedNamingTheVariable) {
    const std::string plain = refusal("truncated_plain.mat");
    EXPECT_NE(plain.find("truncated_plain.mat: error: "), std::string::npos) << plain;
    EXPECT_NE(
        plain.find("variable 'force_z' at byte 2440 declares 568 bytes, but the file has only "
                   "468 more (a truncated file)"),
        std::string::npos)
        << plain;
    EXPECT_NE(refusal("truncated_compressed.mat")
                  .find("variable 'force_z': its compressed data ends before its end"),
              std::string::npos)
        << refusal("truncated_compressed.mat");
    EXPECT_NE(refusal("corrupt_compressed.mat").find("its compressed data is corrupt (zlib: "),
              std::string::npos)
        << refusal("corrupt_compressed.mat");
}

TEST(MatFileCheck, DeclaredSizesBeyondTheBytesOrTheLimitsAreRefusedBeforeAllocating) {
    EXPECT_NE(refusal("declares_134M_elements.mat")
                  .find("variable 'time': declares 1.34218e+08 elements, more than the limit of "
                        "10000000 (HANDEXO_MAX_ROWS)"),
              std::string::npos)
        << refusal("declares_134M_elements.mat");
    EXPECT_NE(refusal("declares_2g_rows.mat").find("variable 'time': declares 2.14748e+09"),
              std::string::npos);
    EXPECT_NE(refusal("dims_overflow.mat").find("variable 'time': declares 9.90352e+27"),
              std::string::npos)
        << refusal("dims_overflow.mat");
    EXPECT_NE(refusal("cell_billion.mat").find("variable 'c': declares 1e+09 elements"),
              std::string::npos)
        << refusal("cell_billion.mat");
    EXPECT_NE(refusal("struct_fields.mat")
                  .find("variable 's': declares 1000 fields of 1000000 elements in"),
              std::string::npos)
        << refusal("struct_fields.mat");
    EXPECT_NE(refusal("element_past_end.mat")
                  .find("declares 1073741824 bytes, but the file has only 64 more"),
              std::string::npos)
        << refusal("element_past_end.mat");
}

TEST(MatFileCheck, OtherFormatsAreRefusedSayingWhatTheyAre) {
    EXPECT_NE(refusal("v73_header.mat").find("a MATLAB v7.3 (HDF5) .mat file; save it with -v7"),
              std::string::npos);
    EXPECT_NE(refusal("v4.mat").find("v4 files are not read"), std::string::npos);
    EXPECT_NE(refusal("empty.mat").find("not a MATLAB level-5 .mat file"), std::string::npos);
    // a header and nothing else is a file without variables, for the reader to say so
    const fs::path header = fuzzFile("regressions", "header_only.mat");
    EXPECT_NE(test::inputErrorOf([&] {
                  readRecording(header.string());
              }).find("no numeric vector variables"),
              std::string::npos);
}
