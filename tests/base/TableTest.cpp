#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/CoreTestUtil.h"
#include "handexo/base/InputFile.h"
#include "handexo/base/Table.h"

using namespace handexo;
namespace fs = std::filesystem;

namespace {
Table sample() {
    Table t({"time", "mcp_flexion", "ring_force_z"});
    for (int i = 0; i < 5; ++i) t.appendRow({i * 1e-3, 0.1 * i, -1.0 / (i + 3)});
    return t;
}
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "handexo_table_test";
    fs::create_directories(dir);
    return dir / name;
}
}  // namespace

TEST(Table, CsvAndStoHoldTheSameColumns) {
    const Table t = sample();
    writeCsv(t, scratch("t.csv"));
    writeSto(t, scratch("t.sto"));
    for (const char* name : {"t.csv", "t.sto"}) {
        const Table back = readTable(scratch(name));
        EXPECT_EQ(back.columns(), t.columns()) << name;
        ASSERT_EQ(back.rowCount(), t.rowCount()) << name;
        for (std::size_t r = 0; r < t.rowCount(); ++r)
            for (std::size_t c = 0; c < t.columnCount(); ++c)
                EXPECT_NEAR(back.at(r, c), t.at(r, c), 1e-14 * std::abs(t.at(r, c)));
    }
}

TEST(Table, StoHeaderFollowsOpenSim) {
    const std::string sto = toSto(sample());
    EXPECT_EQ(sto.rfind("handexo\nversion=1\nnRows=5\nnColumns=3\ninDegrees=no\nendheader\n"
                        "time\tmcp_flexion\tring_force_z\n",
                        0),
              0u)
        << sto;
}

TEST(Table, StoFromTheCsvTextIsTheStoItself) {
    // (a run writes both: the .sto reuses the CSV's formatted numbers)
    Table t = sample();
    t.appendRow({std::nan(""), HUGE_VAL, -0.0});
    EXPECT_EQ(toSto(t, toCsv(t)), toSto(t));
    // a column name with a comma: the CSV line is ambiguous, so the numbers are formatted again
    Table comma({"a,b", "c"});
    comma.appendRow({1.5, 2});
    EXPECT_EQ(toSto(comma, toCsv(comma)), toSto(comma));
    EXPECT_NE(toSto(comma).find("a,b\tc\n"), std::string::npos);
}

TEST(Table, ReadErrorsNameFileAndLine) {
    EXPECT_EQ(test::inputErrorOf([] { parseTable("a,b\n1,2\n3\n", "x.csv"); }),
              "x.csv:3: error: expected 2 values, got 1");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("a,b\n1,2\n3,oops\n", "x.csv"); }),
              "x.csv:3: error: column 'b': 'oops' is not a number");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("name\nversion=1\n", "x.sto"); }),
              "x.sto:2: error: no 'endheader' line in the .sto header");
    EXPECT_EQ(test::inputErrorOf([] { readTable("/nonexistent/t.csv"); }),
              "/nonexistent/t.csv: error: table file '/nonexistent/t.csv' cannot be opened: No "
              "such file or directory");
    EXPECT_NE(test::inputErrorOf([] {
                  parseTable("n\nnRows=3\nendheader\nt\tx\n0\t1\n", "x.sto");
              }).find("header says nRows=3 but 1 rows follow"),
              std::string::npos);
}

TEST(Table, ColumnsByName) {
    const Table t = sample();
    EXPECT_EQ(t.find("mcp_flexion"), 1);
    EXPECT_EQ(t.find("nope"), -1);
    EXPECT_DOUBLE_EQ(t.column("mcp_flexion")[2], 0.2);
    EXPECT_THROW(t.column("nope"), std::out_of_range);
    Table u({"a"});
    EXPECT_THROW(u.appendRow({1, 2}), std::invalid_argument);
}

TEST(Table, NumbersReadBackBitIdenticalFromCsvAndSto) {
    // every double, the awkward ones and random bit patterns, back bit for bit (15 digits lose
    // the last bits; the writers give the shortest text that reads back exactly, at most 17)
    std::vector<double> values = {0.0,
                                  -0.0,
                                  1.0,
                                  -1.5,
                                  0.1,
                                  1.0 / 3.0,
                                  2.0 / 3.0,
                                  1e-300,
                                  1e300,
                                  123456789012345678.0,
                                  1e15,
                                  1e16,
                                  9.99999999999999e-5,
                                  1e-5,
                                  M_PI,
                                  -M_E * 1e-7,
                                  0.000123456789012345};
    std::uint64_t x = 88172645463325252ull;  // xorshift: reproducible bit patterns
    for (int i = 0; i < 2000; ++i) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        double v;
        std::memcpy(&v, &x, sizeof v);
        if (std::isfinite(v)) values.push_back(v);
        values.push_back(std::nextafter(1.0 / (i + 7), 1.0));
        values.push_back(double(x % 100000) / 997.0 - 50);
    }
    Table t({"v"});
    for (double v : values) t.appendRow({v});
    for (const auto& [name, text] :
         {std::pair<const char*, std::string>{"x.csv", toCsv(t)}, {"x.sto", toSto(t)}}) {
        const Table back = parseTable(text, name);
        ASSERT_EQ(back.rowCount(), values.size()) << name;
        for (std::size_t r = 0; r < values.size(); ++r) {
            std::uint64_t a, b;
            std::memcpy(&a, &values[r], 8);
            std::memcpy(&b, &back.column(0)[r], 8);
            ASSERT_EQ(a, b) << name << " row " << r << ": " << formatNumber(values[r]);
        }
    }
    EXPECT_EQ(formatNumber(0.1), "0.1");  // and no longer than needed
    EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(formatNumber(NAN), "nan");
}

TEST(Table, ReadersRejectBinaryTextAndTakeAUtf8ByteOrderMarkOnPurpose) {
    EXPECT_EQ(test::inputErrorOf(
                  [] { parseTable(std::string("t,f\n0,1\n0.1,\0garbage\n", 21), "x.csv"); }),
              "x.csv:3: error: a NUL byte (at byte 12): a binary or corrupt file, not a text "
              "table");
    const Table bom = parseTable("\xEF\xBB\xBFtime,f\n0,1\n", "x.csv");
    EXPECT_EQ(bom.columns().front(), "time");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("\xFF\xFEt\0,\0", "x.csv"); }),
              "x.csv:1: error: the file is UTF-16 or UTF-32 text (its byte-order mark says so); "
              "expected UTF-8 or ASCII");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("t,f\n0,1e999\n", "x.csv"); }),
              "x.csv:2: error: column 'f': '1e999' is out of range (beyond a finite double)");
    // a header of no column names (found by fuzzing: a vertical tab is a row of no numbers in a
    // table of no columns, which kept no rows and said nothing)
    EXPECT_EQ(test::inputErrorOf([] { parseTable("endheader\n\v\n\v\n", "x.sto"); }),
              "x.sto:2: error: expected a line of column names, got a blank line");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("\n0\n", "x.csv"); }),
              "x.csv:1: error: expected a line of column names, got a blank line");
    // what the writers write for a missing value reads back
    const Table nan = parseTable("t,f\n0,nan\n1,-inf\n", "x.csv");
    EXPECT_TRUE(std::isnan(nan.at(0, 1)));
    EXPECT_TRUE(std::isinf(nan.at(1, 1)));
}

TEST(Table, ReadLimitsAreEnforcedWithTheirNames) {
    const ReadLimits saved = readLimits();
    ReadLimits small = saved;
    small.maxRows = 3;
    small.maxLineBytes = 20;
    small.maxColumns = 2;
    small.maxDataBytes = 64;
    setReadLimits(small);
    const std::string rows = test::inputErrorOf([] { parseTable("t\n1\n2\n3\n4\n", "x.csv"); });
    const std::string line =
        test::inputErrorOf([] { parseTable("t\n" + std::string(30, '1') + "\n", "x.csv"); });
    const std::string columns = test::inputErrorOf([] { parseTable("a,b,c\n", "x.csv"); });
    const fs::path big = scratch("big.csv");
    std::ofstream(big) << "t\n" << std::string(100, '1') << "\n";
    const std::string bytes = test::inputErrorOf([&] { readTable(big.string()); });
    setReadLimits(saved);
    EXPECT_EQ(rows, "x.csv:5: error: more than 3 rows (HANDEXO_MAX_ROWS)");
    EXPECT_EQ(line,
              "x.csv:2: error: a line of 30 bytes, more than the limit of 20 "
              "(HANDEXO_MAX_LINE_BYTES)");
    EXPECT_EQ(columns, "x.csv:1: error: 3 columns, more than the limit of 2 (HANDEXO_MAX_COLUMNS)");
    EXPECT_EQ(bytes, big.string() + ": error: table file '" + big.string() +
                         "' is 103 bytes, more than the limit of 64 (HANDEXO_MAX_DATA_BYTES)");
    EXPECT_EQ(test::inputErrorOf([] { readTable("/dev/zero"); }),
              "/dev/zero: error: table file '/dev/zero' is not a regular file (a device, pipe or "
              "socket)");
}
