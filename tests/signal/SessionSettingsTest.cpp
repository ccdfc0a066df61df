// The session file: paper defaults, overrides, and errors with file:line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "handexo/signal/SessionSettings.h"

using namespace handexo;
using namespace handexo::signal;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
    return test::writeTempFile("handexo_signal_test", name, text);
}

}  // namespace

TEST(SessionSettings, DefaultsAreThePapers) {
    const SessionSettings s = sessionSettings(defaultSessionSpec());
    EXPECT_EQ(s.session.time_column, "time");
    EXPECT_EQ(s.session.position_column, "motor_position");
    EXPECT_EQ(s.session.force_z_column, "force_z");
    EXPECT_EQ(s.session.extension_at, "min");
    EXPECT_EQ(s.session.ticks_per_revolution, 4096);
    EXPECT_EQ(s.processing.rate, 350);
    EXPECT_EQ(s.processing.position_order, 4);
    EXPECT_EQ(s.processing.position_cutoff, 8);
    EXPECT_EQ(s.processing.force_cutoff, 10);
    EXPECT_EQ(s.processing.bias_samples, 1000);
    EXPECT_EQ(s.processing.emg_highpass, 20);
    EXPECT_EQ(s.processing.emg_lowpass, 500);
    EXPECT_EQ(s.processing.rms_window, 30);
    EXPECT_EQ(s.processing.normalise_to, "FDI");
    EXPECT_EQ(s.processing.cycle_points, 101);
}

TEST(SessionSettings, ReadsAFileAndResolvesItsFiles) {
    const std::string path = writeFile(
        "s1/session.xml",
        test::modelXml("<Session name=\"s\" device=\"d.csv\" emg=\"/abs/e.mat\" "
                       "position_unit=\"ticks\" extension_at=\"max\"/>\n"
                       "<Processing name=\"p\" position_cutoff=\"6\" peak_prominence_deg=\"3\"/>"));
    const ModelSpec spec = readSessionSpec(path);
    const SessionSettings s = sessionSettings(spec);
    EXPECT_EQ(s.session.position_unit, "ticks");
    EXPECT_EQ(s.session.extension_at, "max");
    EXPECT_EQ(s.processing.position_cutoff, 6);
    EXPECT_NEAR(s.processing.peak_prominence, 3 * M_PI / 180, 1e-15);
    EXPECT_EQ(s.resolve(s.session.device),
              (std::filesystem::path(path).parent_path() / "d.csv").string());
    EXPECT_EQ(s.resolve(s.session.emg), "/abs/e.mat");
    // --set finds the elements by type whatever their names, or by name
    ModelSpec edited = spec;
    EXPECT_EQ(findSessionElement(edited, "session")->name, "s");
    EXPECT_EQ(findSessionElement(edited, "processing"), findSessionElement(edited, "p"));
    EXPECT_EQ(findSessionElement(edited, "study"), nullptr);
}

TEST(SessionSettings, ErrorsNameFileAndLine) {
    const std::string bad =
        writeFile("s2/session.xml",
                  test::modelXml("<Session name=\"s\" device=\"d.csv\" extension_at=\"middle\"/>\n"
                                 "<Processing name=\"p\" position_cutof=\"6\" rate=\"-1\"/>"));
    const std::string message = test::inputErrorOf([&] { readSessionSpec(bad); });
    EXPECT_NE(message.find(bad + ":2: error: Session 's': extension_at"), std::string::npos)
        << message;
    EXPECT_NE(
        message.find(bad + ":3: error: Processing 'p': unknown attribute 'position_cutof'; did "
                           "you mean 'position_cutoff'?"),
        std::string::npos)
        << message;
    EXPECT_NE(message.find(bad + ":3: error: Processing 'p': rate must be in (0, 100000] Hz"),
              std::string::npos)
        << message;

    const std::string nyquist = writeFile(
        "s3/session.xml", test::modelXml("<Processing name=\"p\" force_cutoff=\"200\"/>"));
    EXPECT_EQ(test::inputErrorOf([&] { sessionSettings(readSessionSpec(nyquist)); }),
              nyquist +
                  ":2: error: Processing 'p': force_cutoff (200 Hz) must be below half "
                  "the rate (175 Hz)");
    ModelSpec slowEmg = defaultSessionSpec();
    setAttribute(sessionRegistry(), *findSessionElement(slowEmg, "session"), "emg_rate", "900");
    EXPECT_EQ(test::inputErrorOf([&] { sessionSettings(slowEmg); }),
              "error: Processing 'processing': emg_lowpass (500 Hz) must be below half the Session "
              "emg_rate (450 Hz)");
    const std::string twice =
        writeFile("s4/session.xml", test::modelXml("<Session name=\"a\"/>\n<Session name=\"b\"/>"));
    EXPECT_NE(test::inputErrorOf([&] { readSessionSpec(twice); }).find(":3: error: Session 'b'"),
              std::string::npos);
}

TEST(SessionSettings, SetEditsCheckTheirValues) {
    ModelSpec spec = defaultSessionSpec();
    setAttribute(sessionRegistry(), *findSessionElement(spec, "processing"), "rms_window", "40");
    EXPECT_EQ(sessionSettings(spec).processing.rms_window, 40);
    EXPECT_THROW(setAttribute(sessionRegistry(), *findSessionElement(spec, "session"),
                              "position_unit", "mm"),
                 InputError);
}
