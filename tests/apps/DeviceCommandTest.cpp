// handexo device over handexo emulate, as two processes on pseudo-terminals: the recorded session
// processed by handexo process and compared by handexo compare with handexo run of the same
// sampled study (the passive case and the paper's admittance case at 155 Hz); the exit codes and
// messages of a fault stop and of what stops a run before it starts.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "CliTestSupport.h"

using namespace handexo::test;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

extern char** environ;

namespace {

// a handexo command running in the background, its output in files of `dir`
class Background {
public:
    Background(const std::vector<std::string>& args, const fs::path& dir, const std::string& name)
        : m_out(dir / (name + ".out")), m_err(dir / (name + ".err")) {
        std::vector<std::string> argv{HANDEXO_EXE};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<char*> cargv;
        for (auto& a : argv) cargv.push_back(a.data());
        cargv.push_back(nullptr);
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_addopen(&files, 1, m_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        posix_spawn_file_actions_addopen(&files, 2, m_err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        if (posix_spawn(&m_pid, HANDEXO_EXE, &files, nullptr, cargv.data(), environ) != 0)
            m_pid = -1;
        posix_spawn_file_actions_destroy(&files);
    }
    ~Background() {
        if (m_pid > 0 && !m_waited) {
            ::kill(m_pid, SIGKILL);
            wait();
        }
    }
    void signal(int s) { ::kill(m_pid, s); }
    /// The exit code (-1 for a signal).
    int wait() {
        int status = 0;
        ::waitpid(m_pid, &status, 0);
        m_waited = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string err() const { return readText(m_err); }

private:
    fs::path m_out, m_err;
    pid_t m_pid = -1;
    bool m_waited = false;
};

// the study edits of the end-to-end runs: a 1 s cycle three times over 3 s, so that the session
// holds one whole cycle between two detected full extensions (at 1 and 2 s)
std::vector<std::string> threeCycles(const std::vector<std::string>& more) {
    std::vector<std::string> e{"mcp_motion.period=1", "mcp_motion.cycles=3", "study.duration=3"};
    e.insert(e.end(), more.begin(), more.end());
    return e;
}

std::string setArgs(const std::vector<std::string>& edits) {
    std::string s;
    for (const auto& e : edits) s += " --set " + e;
    return s;
}

std::vector<std::string> emulateArgs(const std::string& study,
                                     const std::vector<std::string>& edits, const fs::path& dir,
                                     const std::vector<std::string>& more = {}) {
    std::vector<std::string> a{"emulate",       modelFile(study),
                               "--servo-link",  (dir / "servo").string(),
                               "--sensor-link", (dir / "sensor").string()};
    for (const auto& e : edits) a.insert(a.end(), {"--set", e});
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

// waits until the emulator's links are there
bool linksAppear(const fs::path& dir) {
    for (int k = 0; k < 300; ++k) {
        if (fs::is_symlink(dir / "servo") && fs::is_symlink(dir / "sensor")) return true;
        std::this_thread::sleep_for(20ms);
    }
    return false;
}

// tolerant of a loaded machine whose vCPUs the host preempts now and then (the defaults are a
// real device's: 3 silent periods, 2 missed replies)
const std::string kTolerant = " --sensor-silent-periods 30 --servo-miss-limit 20";

struct Outcome {
    nlohmann::json run, compare;
};

// emulate + device, then process the session, run the study and compare the cycle they share
Outcome deviceAgainstSimulation(const std::string& study, const std::vector<std::string>& edits,
                                const fs::path& dir) {
    Background emulator(emulateArgs(study, edits, dir), dir, "emulate");
    EXPECT_TRUE(linksAppear(dir)) << emulator.err();
    const CommandResult device = runHandexo("device " + modelFile(study) + setArgs(edits) +
                                                " --servo servo --sensor sensor" +
                                                " --duration 3 --out session --quiet" + kTolerant,
                                            dir);
    EXPECT_EQ(device.code, 0) << device.err;
    emulator.signal(SIGTERM);
    EXPECT_EQ(emulator.wait(), 0) << emulator.err();
    EXPECT_FALSE(fs::exists(dir / "servo"));  // the links are removed on exit
    std::cout << "[ report ] emulator: " << emulator.err().substr(emulator.err().rfind('{'));
    const CommandResult process =
        runHandexo("process session/session.xml --out processed --quiet", dir);
    EXPECT_EQ(process.code, 0) << process.err;
    const CommandResult run =
        runHandexo("run " + modelFile(study) + setArgs(edits) + " --out sim --quiet", dir);
    EXPECT_EQ(run.code, 0) << run.err;
    // the session's one cycle lies between the full extensions at 1 and 2 s: the same cycle of
    // the simulated run (compare averages every cycle of the file it is given, the first from
    // rest among them)
    {
        std::ifstream in(dir / "sim" / "timeseries.csv");
        std::ofstream out(dir / "sim_cycle.csv");
        std::string line;
        std::getline(in, line);
        out << line << '\n';
        while (std::getline(in, line)) {
            const double t = std::stod(line.substr(0, line.find(',')));
            if (t >= 1 - 1e-9 && t <= 2 + 1e-9) out << line << '\n';
        }
    }
    const CommandResult compare =
        runHandexo("compare --sim sim_cycle.csv --session processed --out compared", dir);
    EXPECT_EQ(compare.code, 0) << compare.err;
    std::cout << compare.out;
    Outcome o;
    o.run = nlohmann::json::parse(readText(dir / "session" / "device_run.json"));
    o.compare = nlohmann::json::parse(readText(dir / "compared" / "compare.json"));
    const auto& t = o.run["timing"];
    std::cout << "[ report ] device loop: " << t["achieved_rate_Hz"] << " Hz, jitter p99 "
              << t["jitter_p99_ms"] << " ms, max " << t["jitter_max_ms"] << " ms, servo read p99 "
              << t["servo_read_p99_ms"] << " ms, overruns " << t["overruns"] << "\n";
    return o;
}

// The tolerance. The device and the simulation run one law on one model; they differ in (1) the
// loop's real-time sampling: the device samples at its wake-ups (jitter, ~0.1-1 ms here, tens of
// ms when the host preempts this VM), the simulation at exactly k / 155 s; (2) the command's
// latency: it reaches the emulated servo after the period's reads (~0.3-4 ms), and the emulator
// applies it at its next 1 ms frame, where the simulated command acts at the sample's instant;
// (3) the device's quantisation: 0.088 deg encoder counts, 2.69 mA current steps (4.8 mN m),
// 0.01 N force counts, 0.024 rad/s velocity steps; (4) the emulator's integration, restarted
// where a command changes. One run here agrees to about 1 % in peak ring force and 0.05 deg in
// peak motor angle; 5 % of the peak force (and 0.05 N) and 0.5 deg leave room for a loaded
// machine.
void expectAgreement(const nlohmann::json& compare) {
    const auto& force = compare["signals"]["force_z"];
    const double simForce = force["simulated_peak"], measForce = force["measured_peak"];
    EXPECT_NEAR(measForce, simForce, 0.05 * std::abs(simForce) + 0.05);
    const double simTrough = force["simulated_trough"], measTrough = force["measured_trough"];
    EXPECT_NEAR(measTrough, simTrough, 0.05 * std::abs(simTrough) + 0.05);
    const auto& angle = compare["signals"]["motor_angle"];
    EXPECT_NEAR(double(angle["measured_peak"]), double(angle["simulated_peak"]), 0.5);
    std::cout << "[ report ] peak ring force z: device " << measForce << " N, simulation "
              << simForce << " N; peak motor angle: device " << angle["measured_peak"]
              << " deg, simulation " << angle["simulated_peak"] << " deg\n";
}

}  // namespace

// Whether the device loop kept its 155 Hz: a loop that overran its periods (a loaded machine:
// ctest -j beside builds took it to 147 Hz with 10 overruns) sampled the law at other instants
// than the simulation, and an admittance law's peak force then differs by 20 %; the agreement is
// only a check of the loop where it ran as a device would
std::string missedItsRate(const nlohmann::json& run) {
    const auto& t = run["timing"];
    const int overruns = t["overruns"];
    if (overruns == 0) return "";
    return "the device loop overran " + std::to_string(overruns) + " periods (" +
           std::to_string(double(t["achieved_rate_Hz"])) +
           " Hz): the machine is too loaded to compare it with the simulation";
}

TEST(DeviceCommand, PassiveOnTheEmulatorAgreesWithTheSimulation) {
    const fs::path dir = testScratch("device_command");
    const Outcome o = deviceAgainstSimulation("studies/paper_passive.xml",
                                              threeCycles({"controller.sample_rate=155"}), dir);
    EXPECT_EQ(o.run["stop"]["reason"], "completed");
    EXPECT_EQ(o.run["law"]["controller"], "PassiveController");
    if (const std::string why = missedItsRate(o.run); !why.empty()) GTEST_SKIP() << why;
    expectAgreement(o.compare);
}

TEST(DeviceCommand, TheAdmittanceLawOnTheEmulatorAgreesWithTheSimulation) {
    // the paper's admittance study at 155 Hz: m = 0.01 kg, c = 0.01 N s/m, kp = 0.5, kd = 0
    const fs::path dir = testScratch("device_command");
    const Outcome o = deviceAgainstSimulation(
        "studies/paper_admittance.xml",
        threeCycles({"controller.sample_rate=155", "controller.kp=0.5", "controller.m=0.01"}), dir);
    EXPECT_EQ(o.run["stop"]["reason"], "completed");
    EXPECT_EQ(o.run["law"]["parameters"]["kp"], 0.5);
    EXPECT_EQ(o.run["law"]["parameters"]["m"], 0.01);
    if (const std::string why = missedItsRate(o.run); !why.empty()) GTEST_SKIP() << why;
    expectAgreement(o.compare);
}

TEST(DeviceCommand, SigintIsAFaultStopWithExitThreeAndTheSessionSoFar) {
    const fs::path dir = testScratch("device_command");
    const auto edits = threeCycles({"controller.sample_rate=155"});
    Background emulator(emulateArgs("studies/paper_passive.xml", edits, dir), dir, "emulate");
    ASSERT_TRUE(linksAppear(dir)) << emulator.err();
    std::vector<std::string> args{"device",     modelFile("studies/paper_passive.xml"),
                                  "--servo",    (dir / "servo").string(),
                                  "--sensor",   (dir / "sensor").string(),
                                  "--duration", "3",
                                  "--out",      (dir / "session").string(),
                                  "--quiet",    "--sensor-silent-periods",
                                  "30",         "--servo-miss-limit",
                                  "20"};
    for (const auto& e : edits) args.insert(args.end(), {"--set", e});
    Background device(args, dir, "device");
    std::this_thread::sleep_for(2700ms);  // past the full extension at 2 s: one whole cycle
    device.signal(SIGINT);
    EXPECT_EQ(device.wait(), 3);
    EXPECT_NE(device.err().find("device stopped (interrupted): SIGINT; torque disabled"),
              std::string::npos)
        << device.err();
    emulator.signal(SIGTERM);
    emulator.wait();
    const auto run = nlohmann::json::parse(readText(dir / "session" / "device_run.json"));
    EXPECT_EQ(run["stop"]["reason"], "interrupted");
    EXPECT_EQ(run["stop"]["torque"], "disabled");
    // the session so far (about 2 s, ending before the duration), processed as any other
    const CommandResult process = runHandexo("process session/session.xml --out processed", dir);
    EXPECT_EQ(process.code, 0) << process.err;
    EXPECT_NE(process.err.find("cycles kept 1"), std::string::npos) << process.err;
    const double stoppedAt = run["stop"]["at_s"];
    EXPECT_GT(stoppedAt, 2);
    EXPECT_LT(stoppedAt, 3);
}

TEST(DeviceCommand, PositionModeCommandsTheLawsDesiredAngleAsTheGoal) {
    // the paper's other option: the servo's own position loop (the emulator's PD) follows
    // theta_d; the simulated study models the torque law, so this checks the path, not the physics
    const fs::path dir = testScratch("device_command");
    const auto edits = threeCycles({"controller.sample_rate=155", "controller.kp=0.5"});
    Background emulator(emulateArgs("studies/paper_admittance.xml", edits, dir), dir, "emulate");
    ASSERT_TRUE(linksAppear(dir)) << emulator.err();
    const CommandResult r =
        runHandexo("device " + modelFile("studies/paper_admittance.xml") + setArgs(edits) +
                       " --servo servo --sensor sensor --duration 1.5 --out "
                       "session --mode position --quiet" +
                       kTolerant,
                   dir);
    EXPECT_EQ(r.code, 0) << r.err;
    emulator.signal(SIGTERM);
    emulator.wait();
    std::ifstream in(dir / "session" / "device.csv");
    std::string line;
    std::getline(in, line);
    double lowest = 1, highest = -1;
    int rows = 0;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
        EXPECT_EQ(v[8], v[7]);  // goal_angle = desired_angle inside the soft range
        lowest = std::min(lowest, v[1]);
        highest = std::max(highest, v[1]);
        ++rows;
    }
    EXPECT_GT(rows, 200);
    EXPECT_GT(highest - lowest, 10 * M_PI / 180);  // the servo moved the exoskeleton
}

TEST(DeviceCommand, ADryRunRecordsWithTheTorqueNeverOn) {
    const fs::path dir = testScratch("device_command");
    const auto edits = threeCycles({"controller.sample_rate=155"});
    Background emulator(emulateArgs("studies/paper_admittance.xml", edits, dir), dir, "emulate");
    ASSERT_TRUE(linksAppear(dir)) << emulator.err();
    const CommandResult r =
        runHandexo("device " + modelFile("studies/paper_admittance.xml") + setArgs(edits) +
                       " --servo servo --sensor sensor --duration 0.5 --out "
                       "session --dry-run --quiet" +
                       kTolerant,
                   dir);
    EXPECT_EQ(r.code, 0) << r.err;
    emulator.signal(SIGTERM);
    emulator.wait();
    const auto run = nlohmann::json::parse(readText(dir / "session" / "device_run.json"));
    EXPECT_EQ(run["stop"]["torque"], "never enabled");
    EXPECT_NE(emulator.err().find("\"servo_torque_disables\":1"), std::string::npos)
        << emulator.err();  // the one write of the set-up: torque off
}

TEST(DeviceCommand, AWrongServoIdOrModelIsExitTwoWithWhatToCheck) {
    const fs::path dir = testScratch("device_command");
    const auto edits = threeCycles({"controller.sample_rate=155"});
    Background emulator(
        emulateArgs("studies/paper_passive.xml", edits, dir, {"--servo-model", "XL430-W250"}), dir,
        "emulate");
    ASSERT_TRUE(linksAppear(dir)) << emulator.err();
    const std::string device = "device " + modelFile("studies/paper_passive.xml") + setArgs(edits) +
                               " --servo servo --sensor sensor --duration 1 " +
                               "--out session --quiet";
    const CommandResult id = runHandexo(device + " --servo-id 7", dir);
    EXPECT_EQ(id.code, 2);
    EXPECT_NE(id.err.find("no servo answers at ID 7"), std::string::npos) << id.err;
    EXPECT_NE(id.err.find("--servo-id, --baud"), std::string::npos) << id.err;
    const CommandResult model = runHandexo(device, dir);
    EXPECT_EQ(model.code, 2);
    EXPECT_NE(model.err.find("is not a XM430-W350"), std::string::npos) << model.err;
    EXPECT_NE(model.err.find("model number 1060"), std::string::npos) << model.err;
    emulator.signal(SIGTERM);
    emulator.wait();
}

TEST(DeviceCommand, AMissingDeviceOrAContinuousControllerIsExitTwo) {
    const fs::path dir = testScratch("device_command");
    const CommandResult missing = runHandexo(
        "device " + modelFile("studies/paper_passive.xml") +
            " --set controller.sample_rate=155 --servo /dev/ttyUSB97 --sensor /dev/ttyACM97 "
            "--duration 1 --out session",
        dir);
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("no such device: is the USB adapter plugged in?"), std::string::npos)
        << missing.err;
    const CommandResult continuous =
        runHandexo("device " + modelFile("studies/paper_admittance.xml") +
                       " --servo /dev/ttyUSB97 --sensor /dev/ttyACM97 --duration 1 --out session",
                   dir);
    EXPECT_EQ(continuous.code, 2);
    EXPECT_NE(continuous.err.find("runs continuously (sample_rate 0)"), std::string::npos)
        << continuous.err;
    std::ofstream(dir / "plain.txt") << "not a port";
    const CommandResult plain =
        runHandexo("device " + modelFile("studies/paper_passive.xml") +
                       " --set controller.sample_rate=155 --servo plain.txt --sensor /dev/ttyACM97 "
                       "--duration 1 --out session",
                   dir);
    EXPECT_EQ(plain.code, 2);
    EXPECT_NE(plain.err.find("is not a serial port"), std::string::npos) << plain.err;
    const CommandResult duration = runHandexo(
        "device " + modelFile("studies/paper_passive.xml") +
            " --set controller.sample_rate=155 --servo a --sensor b --duration -1 --out session",
        dir);
    EXPECT_EQ(duration.code, 2);
    EXPECT_NE(duration.err.find("--duration must be > 0 s"), std::string::npos) << duration.err;
}
