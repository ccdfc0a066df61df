// Recordings from CSV, .sto and .mat, with the line of each row for messages.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "handexo/signal/Recording.h"

using namespace handexo;
using namespace handexo::signal;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
    return test::writeTempFile("handexo_signal_test", name, text);
}

}  // namespace

TEST(Recording, CsvRowsRememberTheirLines) {
    const std::string p = writeFile("r.csv", "time,x\n0,1\n\n0.1,2\n0.2,3\n");
    const Recording r = readRecording(p);
    EXPECT_EQ(r.table.rowCount(), 3u);
    EXPECT_EQ(r.headerLine, 1);
    EXPECT_EQ(r.rowLines, (std::vector<int>{2, 4, 5}));
    EXPECT_EQ(r.where(1).line, 4);
    EXPECT_EQ(r.rowName(2), "line 5");
}

TEST(Recording, StoHeaderIsCounted) {
    const std::string p = writeFile(
        "r.sto",
        "session\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tx\n0\t1\n"
        "0.1\t2\n");
    const Recording r = readRecording(p);
    EXPECT_EQ(r.headerLine, 7);
    EXPECT_EQ(r.rowLines, (std::vector<int>{8, 9}));
}

TEST(Recording, MatRoundTripAndStructs) {
    Table t({"time", "motor_position", "force z"});
    t.appendRow({0, 1.5, -0.25});
    t.appendRow({0.01, 1.75, 0.125});
    const std::string p =
        (std::filesystem::temp_directory_path() / "handexo_signal_test" / "r.mat").string();
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    writeMat(t, p);
    const Recording r = readRecording(p);
    EXPECT_TRUE(r.mat);
    EXPECT_EQ(r.table.columns(), (std::vector<std::string>{"time", "motor_position", "force_z"}));
    EXPECT_EQ(r.table.column("force_z"), (std::vector<double>{-0.25, 0.125}));
    EXPECT_EQ(r.rowName(1), "element 2");
    EXPECT_EQ(r.where(1).line, 0);
}

TEST(Recording, MissingColumnNamesTheHeaderAndTheChoices) {
    const std::string p = writeFile("m.csv", "time,motor_positon,Fz\n0,1,2\n");
    const Recording r = readRecording(p);
    EXPECT_EQ(test::inputErrorOf([&] { r.require("motor_position", "the motor position"); }),
              p + ":1: error: no column 'motor_position' (expected for the motor position; the "
                  "file has: time, motor_positon, Fz); did you mean 'motor_positon'?");
    EXPECT_NE(test::inputErrorOf([] {
                  readRecording("/nonexistent/x.mat");
              }).find("recording file '/nonexistent/x.mat' cannot be opened"),
              std::string::npos);
    const std::string notMat = writeFile("bad.mat", "not a mat file");
    EXPECT_NE(
        test::inputErrorOf([&] { readRecording(notMat); }).find("not a MATLAB level-5 .mat file"),
        std::string::npos);
}
