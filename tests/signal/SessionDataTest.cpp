// Reading and checking a session's files: units, channels, and each kind of bad file.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "handexo/signal/SessionData.h"

using namespace handexo;
using namespace handexo::signal;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
    return test::writeTempFile("handexo_signal_test", name, text);
}

// `rows` rows at `rate` Hz: time, motor_position, force_x, force_y, force_z
std::string device(int rows, double rate, const std::string& position = "100") {
    std::ostringstream out;
    out << "time,motor_position,force_x,force_y,force_z\n";
    for (int i = 0; i < rows; ++i) out << i / rate << "," << position << ",0.1,0.2,0.3\n";
    return out.str();
}

SessionSettings settingsFor(const std::string& deviceFile, const std::string& emgFile = "") {
    SessionSettings s = sessionSettings(defaultSessionSpec());
    s.session.device = deviceFile;
    s.session.emg = emgFile;
    return s;
}

}  // namespace

TEST(SessionData, ReadsTheDefaultColumnsAndConvertsTicks) {
    const std::string p = writeFile("d_ok.csv", device(40, 155, "1024"));
    SessionSettings s = settingsFor(p);
    s.session.position_unit = "ticks";
    const DeviceData d = readDeviceData(s);
    ASSERT_EQ(d.time.size(), 40u);
    EXPECT_NEAR(d.position[0], M_PI / 2, 1e-15);  // 1024 of 4096 ticks
    EXPECT_EQ(d.force[2][5], 0.3);
    s.session.position_unit = "deg";
    EXPECT_NEAR(readDeviceData(s).position[0], 1024 * M_PI / 180, 1e-12);
}

TEST(SessionData, EmgChannelsByNameOrMapping) {
    std::ostringstream e;
    e << "time,ch1,ch2,FDS\n";
    for (int i = 0; i < 100; ++i) e << i / 2000.0 << "," << i << "," << -i << ",0\n";
    const std::string p = writeFile("e_ok.csv", e.str());
    SessionSettings s = settingsFor("", p);
    EmgData all = readEmgData(s);
    EXPECT_EQ(all.channels, (std::vector<std::string>{"ch1", "ch2", "FDS"}));
    s.session.emg_channels = "FDI=ch1 EDC=ch2";
    EmgData mapped = readEmgData(s);
    EXPECT_EQ(mapped.channels, (std::vector<std::string>{"FDI", "EDC"}));
    EXPECT_EQ(mapped.values[1][3], -3);
    s.session.emg = "";
    EXPECT_TRUE(readEmgData(s).empty());
    // the EMG clock is held to 1 %
    s.session.emg = p;
    s.session.emg_rate = 2050;
    EXPECT_EQ(test::inputErrorOf([&] { readEmgData(s); }),
              p + ": error: samples at 2000 Hz on average; expected 2050 Hz within 1 % (Session "
                  "emg_rate, emg_rate_tolerance)");
}

TEST(SessionData, BadFilesSayWhereAndWhatWasExpected) {
    // non-monotonic time at line 5
    std::string text = device(40, 155);
    const std::string good = writeFile("d_good.csv", text);
    std::istringstream lines(text);
    std::string l, out;
    int n = 0;
    while (std::getline(lines, l)) {
        ++n;
        out += (n == 5 ? "0.01," + l.substr(l.find(',') + 1) : l) + "\n";
    }
    const std::string back = writeFile("d_back.csv", out);
    EXPECT_EQ(test::inputErrorOf([&] { readDeviceData(settingsFor(back)); }),
              back +
                  ":5: error: column 'time' goes from 0.0129032 to 0.01 s; expected strictly "
                  "increasing time");

    // NaN force at line 3
    std::string nan = text;
    nan.replace(nan.find("0.3\n", nan.find('\n', nan.find('\n') + 1)), 3, "nan");
    const std::string nanFile = writeFile("d_nan.csv", nan);
    EXPECT_EQ(test::inputErrorOf([&] { readDeviceData(settingsFor(nanFile)); }),
              nanFile + ":3: error: column 'force_z' is nan; expected a finite number");

    // recorded at 60 Hz, not 155
    const std::string slow = writeFile("d_slow.csv", device(40, 60));
    EXPECT_EQ(test::inputErrorOf([&] { readDeviceData(settingsFor(slow)); }),
              slow +
                  ": error: samples at 60 Hz on average; expected 155 Hz within 20 % (Session "
                  "device_rate, rate_tolerance)");

    // a missing column, and a mapping that fixes it
    const std::string renamed =
        writeFile("d_renamed.csv", std::string("time,motor_position,force_x,force_y,Fz\n") +
                                       text.substr(text.find('\n') + 1));
    EXPECT_EQ(test::inputErrorOf([&] { readDeviceData(settingsFor(renamed)); }),
              renamed +
                  ":1: error: no column 'force_z' (expected for force z (Session "
                  "force_z_column); the file has: time, motor_position, force_x, force_y, "
                  "Fz); did you mean 'force_x'?");
    SessionSettings mapped = settingsFor(renamed);
    mapped.session.force_z_column = "Fz";
    EXPECT_NO_THROW(readDeviceData(mapped));

    // too short; no device file at all
    const std::string shortFile = writeFile("d_short.csv", device(5, 155));
    EXPECT_NE(test::inputErrorOf([&] {
                  readDeviceData(settingsFor(shortFile));
              }).find("has 5 samples; expected at least 16"),
              std::string::npos);
    EXPECT_NE(test::inputErrorOf([&] { readDeviceData(settingsFor("")); }).find("no device file"),
              std::string::npos);
    EXPECT_NO_THROW(readDeviceData(settingsFor(good)));
}

TEST(SessionData, ChannelListParsing) {
    const auto pairs = emgChannelColumns(" FDI  EI=emg2 ");
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0], (std::pair<std::string, std::string>{"FDI", "FDI"}));
    EXPECT_EQ(pairs[1], (std::pair<std::string, std::string>{"EI", "emg2"}));
}
