#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/CoreTestUtil.h"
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

TEST(Table, ReadErrorsNameFileAndLine) {
    EXPECT_EQ(test::inputErrorOf([] { parseTable("a,b\n1,2\n3\n", "x.csv"); }),
              "x.csv:3: error: expected 2 values, got 1");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("a,b\n1,2\n3,oops\n", "x.csv"); }),
              "x.csv:3: error: column 'b': 'oops' is not a number");
    EXPECT_EQ(test::inputErrorOf([] { parseTable("name\nversion=1\n", "x.sto"); }),
              "x.sto:2: error: no 'endheader' line in the .sto header");
    EXPECT_EQ(test::inputErrorOf([] { readTable("/nonexistent/t.csv"); }),
              "/nonexistent/t.csv: error: cannot open table file");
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

TEST(Table, NumbersAreWrittenAsPrintfsPercent15g) {
    // the files promise %.15g; the writer's faster formatting must give the same text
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
        values.push_back(double(x % 100000) / 997.0 - 50);
    }
    Table t({"v"});
    for (double v : values) t.appendRow({v});
    std::istringstream csv(toCsv(t));
    std::string line;
    std::getline(csv, line);  // header
    char expected[40];
    for (double v : values) {
        std::getline(csv, line);
        std::snprintf(expected, sizeof expected, "%.15g", v);
        ASSERT_EQ(line, expected);
    }
}
