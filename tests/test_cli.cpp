// softcpm-cli end to end: good runs write what the docs promise; bad input exits 2, names the
// file, the key and the allowed range, and writes nothing.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
    int exitCode;
    std::string output;  // stdout and stderr
};

Result runProgram(const std::string& program, const std::string& args) {
    const std::string command = program + " " + args + " 2>&1";
    Result result{-1, {}};
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return result;
    }
    std::array<char, 4096> buffer{};
    while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
        result.output += buffer.data();
    }
    const int status = pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

Result runCli(const std::string& args) { return runProgram(SOFTCPM_CLI_PATH, args); }

std::string readFile(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("softcpm-cli-test-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = m_dir / name;
        std::ofstream(p) << text;
        return p;
    }
    /// Runs a scenario that must be refused; checks exit 2, no output dir, and message parts.
    void expectRefused(const std::string& scenario, std::initializer_list<std::string> parts,
                       const std::string& extraArgs = "") {
        const fs::path file = write("scenario.json", scenario);
        const fs::path out = m_dir / "out";
        const Result r =
            runCli("run " + file.string() + " " + extraArgs + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 2) << r.output;
        EXPECT_FALSE(fs::exists(out)) << "output written despite bad input";
        for (const auto& part : parts) {
            EXPECT_NE(r.output.find(part), std::string::npos)
                << "message lacks '" << part << "': " << r.output;
        }
    }

    fs::path m_dir;
};

const char* const kValid = R"({
  "controller": {"type": "ASTFC", "parameters": {"slope_per_s": 30}},
  "trajectory": {"type": "sine", "amplitude_deg": 20, "frequency_hz": 0.5},
  "duration_s": 6,
  "disturbance": {"type": "steps", "steps": [{"time_s": 2, "torque_nm": 1.0}]},
  "seed": 3
})";

}  // namespace

// help2man builds the man pages from --help and --version (cmake/Packaging.cmake).
TEST(CliPrograms, HelpAndVersionOfBothProgramsExit0WithTheProjectVersion) {
    for (const std::string program : {SOFTCPM_CLI_PATH, SOFTCPM_HIL_PATH}) {
        const std::string name = fs::path(program).filename().string();
        const Result version = runProgram(program, "--version");
        EXPECT_EQ(version.exitCode, 0) << version.output;
        EXPECT_EQ(version.output, name + " " + SOFTCPM_EXPECTED_VERSION + "\n");
        const Result help = runProgram(program, "--help");
        EXPECT_EQ(help.exitCode, 0) << help.output;
        EXPECT_NE(help.output.find("usage: " + name), std::string::npos) << help.output;
        EXPECT_NE(help.output.find("--version"), std::string::npos) << help.output;
    }
}

// The GUI's --help names the default records file without creating its folder (help2man runs
// it at build time, a user to read it: neither should leave a folder behind).
TEST(CliPrograms, GuiHelpCreatesNoFolder) {
    const fs::path home =
        fs::temp_directory_path() / ("softcpm-gui-help-" + std::to_string(::getpid()));
    fs::remove_all(home);
    fs::create_directories(home);
    const Result help =
        runProgram("env QT_QPA_PLATFORM=offscreen HOME=" + home.string() +
                       " XDG_DATA_HOME=" + (home / "data").string() +
                       " XDG_CONFIG_HOME=" + (home / "config").string() + " " + SOFTCPM_GUI_PATH,
                   "--help");
    EXPECT_EQ(help.exitCode, 0) << help.output;
    // The help wraps long words: compare without the line breaks and indentation.
    std::string compact = help.output;
    std::erase_if(compact, [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
    EXPECT_NE(compact.find((home / "data" / "SoftCPM" / "SoftCPM" / "softcpm.sqlite").string()),
              std::string::npos)
        << help.output;
    EXPECT_FALSE(fs::exists(home / "data")) << "--help created the records folder";
    fs::remove_all(home);
}

TEST_F(Cli, RunWritesSamplesAndMetrics) {
    const fs::path file = write("scenario.json", kValid);
    const fs::path out = m_dir / "out";
    const Result r = runCli("run " + file.string() + " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string csv = readFile(out / "samples.csv");
    EXPECT_EQ(
        csv.rfind("time_s,reference_deg,angle_deg,error_deg,pressure_a_bar,pressure_b_bar,", 0),
        0u);
    EXPECT_NE(csv.find("s_deg_per_s,f_hat_deg_per_s2"), std::string::npos);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6001);  // header + 6 s at 1 kHz
    const std::string metrics = readFile(out / "metrics.json");
    for (const char* key : {"\"peak_to_peak_error_pct\"", "\"phase_lag_deg\"", "\"rms_error_deg\"",
                            "\"max_abs_error_deg\"", "\"cycles\"", "\"cycle\": 2"}) {
        EXPECT_NE(metrics.find(key), std::string::npos) << key;
    }
}

TEST_F(Cli, CpmScenarioRunsForItsOwnDuration) {
    const fs::path file = write("cpm.json", R"({
      "controller": {"type": "PID"},
      "trajectory": {"type": "cpm", "lower_deg": -10, "upper_deg": 20, "speed_deg_per_s": 15,
                     "pause_lower_s": 0.5, "pause_upper_s": 0.5, "cycles": 2}
    })");
    const Result r = runCli("run " + file.string() + " --out " + (m_dir / "out").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(m_dir / "out" / "metrics.json"));
}

TEST_F(Cli, MalformedJsonNamesTheLineAndColumn) {
    expectRefused("{\n  \"controller\": {\"type\": \"ASTFC\"},\n  \"duration_s\": 5,,\n}",
                  {"scenario.json:3:", "malformed JSON"});
}

TEST_F(Cli, UnknownKeyIsRefusedWithTheAllowedOnes) {
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5, "sead": 3})",
                  {"'sead'", "not a known key", "seed"});
}

TEST_F(Cli, WrongTypeIsRefused) {
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": "twenty", "frequency_hz": 0.5}, "duration_s": 5})",
                  {"'trajectory.amplitude_deg'", "must be a number", "between 0 and 40 deg"});
}

TEST_F(Cli, OutOfRangeValueNamesTheRange) {
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 5}, "duration_s": 5})",
                  {"'trajectory.frequency_hz'", "between 0.01 and 2 Hz", "got 5"});
}

TEST_F(Cli, MachineRangeIsEnforcedAcrossFields) {
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 30, "offset_deg": 20, "frequency_hz": 0.5}, "duration_s": 5})",
                  {"trajectory", "40"});
}

TEST_F(Cli, UnknownControllerAndParameterAreRefused) {
    expectRefused(R"({"controller": {"type": "LQR"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5})",
                  {"'controller.type'", "ASTFC, FSMC, PID"});
    expectRefused(R"({"controller": {"type": "FSMC", "parameters": {"sigma": 3}},
      "trajectory": {"type": "sine", "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5})",
                  {"'controller.parameters.sigma'", "not a FSMC parameter", "slope_per_s"});
    expectRefused(R"({"controller": {"type": "ASTFC", "parameters": {"fa_harmonics": 99}},
      "trajectory": {"type": "sine", "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5})",
                  {"'controller.parameters.fa_harmonics'", "between 0 and 20"});
}

TEST_F(Cli, PlantOverridesAreCheckedByName) {
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5, "plant": {"link_mass_kg": 500}})",
                  {"'plant.link_mass_kg'", "between"});
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5, "plant": {"mass": 2}})",
                  {"'plant.mass'", "plant-params"});
}

TEST_F(Cli, PlantValuesThatCannotWorkTogetherAreRefusedNotAborted) {
    // Each inside its documented range, together a joint that cannot even hold its link: a
    // message and exit 2, no abort, no output folder.
    expectRefused(R"({"controller": {"type": "ASTFC"}, "trajectory": {"type": "sine",
      "amplitude_deg": 20, "frequency_hz": 0.5}, "duration_s": 5,
      "plant": {"supply_pressure_bar": 0.5, "link_mass_kg": 20}})",
                  {"scenario.json", "cannot run with these plant"});
}

TEST_F(Cli, EveryPlantParameterAtEitherEndOfItsRangeRunsOrIsRefusedNeverAborts) {
    // Issue 12: values inside their documented ranges aborted run (SIGABRT). Each parameter at
    // its min and its max, and all of them at once, must give exit 0, or exit 2 with a reason.
    const Result params = runCli("plant-params");
    ASSERT_EQ(params.exitCode, 0) << params.output;
    // plant-params prints each parameter's keys sorted: ..., "max", "min", "name", ...
    const std::regex entry(
        R"re("max": ([-0-9.e+]+),\s*"min": ([-0-9.e+]+),\s*"name": "([a-z0-9_]+)")re");
    std::vector<std::pair<std::string, std::string>> values;  // name, value
    std::string allMax = "{";
    std::string allMin = "{";
    for (auto it = std::sregex_iterator(params.output.begin(), params.output.end(), entry);
         it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[3];
        values.emplace_back(name, (*it)[1]);
        values.emplace_back(name, (*it)[2]);
        allMax += std::string(allMax.size() > 1 ? "," : "") + "\"" + name + "\": " + (*it)[1].str();
        allMin += std::string(allMin.size() > 1 ? "," : "") + "\"" + name + "\": " + (*it)[2].str();
    }
    ASSERT_GE(values.size(), 40u) << params.output;
    const fs::path scenario = write("scenario.json", R"({"controller": {"type": "ASTFC"},
      "trajectory": {"type": "sine", "amplitude_deg": 30, "frequency_hz": 0.2},
      "duration_s": 0.3, "disturbance": {"type": "paper"}, "seed": 1})");
    const auto check = [&](const std::string& plant, const std::string& what) {
        const fs::path plantFile = write("plant.json", plant);
        const fs::path out = m_dir / "out";
        fs::remove_all(out);
        const Result r = runCli("run " + scenario.string() + " --plant " + plantFile.string() +
                                " --out " + out.string());
        EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 2) << what << ": " << r.output;
        if (r.exitCode == 2) {
            EXPECT_NE(r.output.find("cannot run with these plant"), std::string::npos)
                << what << ": " << r.output;
            EXPECT_FALSE(fs::exists(out)) << what;
        }
    };
    for (const auto& [name, value] : values) {
        check("{\"" + name + "\": " + value + "}", name + " = " + value);
    }
    check(allMax + "}", "every parameter at its max");
    check(allMin + "}", "every parameter at its min");
}

TEST_F(Cli, BadPlantFileIsRefusedAndNamed) {
    const fs::path plant = write("plant.json", R"({"valve_time_constant_s": -1})");
    expectRefused(kValid, {"plant.json", "'valve_time_constant_s'", "between"},
                  "--plant " + plant.string());
}

TEST_F(Cli, GoodPlantFileChangesTheRun) {
    const fs::path file = write("scenario.json", kValid);
    const fs::path plant = write("plant.json", R"({"link_mass_kg": 2.6})");
    const Result a = runCli("run " + file.string() + " --out " + (m_dir / "a").string());
    const Result b = runCli("run " + file.string() + " --plant " + plant.string() + " --out " +
                            (m_dir / "b").string());
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_NE(readFile(m_dir / "a" / "samples.csv"), readFile(m_dir / "b" / "samples.csv"));
}

TEST_F(Cli, MissingFilesAndArgumentsAreRefused) {
    const Result missing =
        runCli("run " + (m_dir / "nope.json").string() + " --out " + (m_dir / "out").string());
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.output.find("nope.json: file not found"), std::string::npos)
        << missing.output;
    EXPECT_FALSE(fs::exists(m_dir / "out"));
    EXPECT_EQ(runCli("run").exitCode, 2);
    EXPECT_EQ(runCli("frobnicate").exitCode, 2);
    const fs::path file = write("scenario.json", kValid);
    const Result noOut = runCli("run " + file.string());
    EXPECT_EQ(noOut.exitCode, 2);
    EXPECT_NE(noOut.output.find("usage"), std::string::npos);
}

TEST_F(Cli, PlantParamsListsEveryParameterWithUnitDefaultAndRange) {
    const Result r = runCli("plant-params");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* key :
         {"\"name\": \"link_mass_kg\"", "\"unit\": \"kg\"", "\"default\"", "\"min\"", "\"max\"",
          "\"source\"", "\"valve_time_constant_s\"", "nominal_control_gain_deg_per_s2_per_bar"}) {
        EXPECT_NE(r.output.find(key), std::string::npos) << key;
    }
}

TEST_F(Cli, ReproducePaperWritesTablesMetricsAndPlots) {
    const fs::path out = m_dir / "paper";
    const Result r = runCli("reproduce-paper --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string md = readFile(out / "results.md");
    EXPECT_NE(md.find("paper Table 3"), std::string::npos);
    EXPECT_NE(md.find("| ASTFC |"), std::string::npos);
    const std::string metrics = readFile(out / "metrics.json");
    for (const char* key :
         {"\"experiments\"", "\"disturbance\": true", "\"disturbance\": false", "\"ASTFC\"",
          "\"FSMC\"", "\"PID\"", "\"peak_to_peak_error_pct\"", "\"phase_lag_deg\""}) {
        EXPECT_NE(metrics.find(key), std::string::npos) << key;
    }
    for (const char* png :
         {"no_disturbance_tracking.png", "disturbance_tracking.png", "disturbance_error.png"}) {
        const fs::path plot = out / "plots" / png;
        ASSERT_TRUE(fs::exists(plot)) << png;
        EXPECT_GT(fs::file_size(plot), 10000u) << png;
        EXPECT_EQ(readFile(plot).substr(1, 3), "PNG");
        EXPECT_NE(md.find(std::string("plots/") + png), std::string::npos) << png;
    }
}

// --- softcpm-cli session ------------------------------------------------------------------

namespace {

// The HIL session's limits, measured 2026-12-17 under load (load average 6-10): the longest
// tick with its Modbus round trip was 10.2-10.9 ms in two runs against device_timeout_s 50 ms,
// 285-339 overruns in 16 s in all; but 2 of 10 runs of the test still ended in device_timeout
// (one with the HIL's watchdog reporting no valve write for 100 ms twice: the client stalled
// > 100 ms despite SCHED_FIFO). The fault tests keep these limits; the whole-session test below
// uses a loaded PC's settings (docs/engine.md).
const char* const kSession = R"({
  "controller": {"type": "ASTFC"},
  "session": {"lower_deg": -15, "upper_deg": 15, "speed_deg_per_s": 15, "pause_lower_s": 0.3,
              "pause_upper_s": 0.3, "cycles": 1},
  "prescription": {"lower_deg": -25, "upper_deg": 25, "max_speed_deg_per_s": 30},
  "supervisor": {"max_consecutive_overruns": 500, "device_timeout_s": 0.05,
                 "max_consecutive_read_errors": 10}
})";

/// softcpm-hil on a free loopback port, killed when the object goes.
class HilProcess {
public:
    explicit HilProcess(const std::vector<std::string>& extraArgs = {}) {
        int out[2];
        if (pipe(out) != 0) {
            return;
        }
        m_pid = fork();
        if (m_pid == 0) {
            dup2(out[1], STDOUT_FILENO);
            close(out[0]);
            // Real-time priority where permitted; its stderr (the test log) says which it got.
            std::vector<std::string> args = {SOFTCPM_HIL_PATH, "--port", "0", "--realtime-priority",
                                             "20"};
            args.insert(args.end(), extraArgs.begin(), extraArgs.end());
            std::vector<char*> argv;
            for (auto& a : args) {
                argv.push_back(a.data());
            }
            argv.push_back(nullptr);
            execv(argv[0], argv.data());
            _exit(127);
        }
        close(out[1]);
        FILE* stream = fdopen(out[0], "r");
        char line[256] = {0};
        if (stream != nullptr && fgets(line, sizeof line, stream) != nullptr) {
            const std::string text(line);
            const auto colon = text.rfind(':');
            if (text.find("listening") != std::string::npos && colon != std::string::npos) {
                m_port = std::stoi(text.substr(colon + 1));
            }
        }
        m_stream = stream;
    }
    ~HilProcess() { kill(SIGKILL); }
    int port() const { return m_port; }
    void kill(int signal) {
        if (m_pid > 0) {
            ::kill(m_pid, signal);
            waitpid(m_pid, nullptr, 0);
            m_pid = -1;
        }
        if (m_stream != nullptr) {
            fclose(m_stream);
            m_stream = nullptr;
        }
    }
    pid_t pid() const { return m_pid; }

private:
    pid_t m_pid = -1;
    int m_port = -1;
    FILE* m_stream = nullptr;
};

}  // namespace

TEST_F(Cli, SessionOnTheSimulatorRunsThroughEveryStateAndWritesItsFiles) {
    // In lock-step the supervisor still times each read with the wall clock; preempted reads
    // took 12-56 ms here under load (docs/engine.md), so 1 s instead of the HIL's 50 ms.
    std::string scenario = kSession;
    scenario.replace(scenario.find("\"device_timeout_s\": 0.05"), 24, "\"device_timeout_s\": 1");
    const fs::path file = write("session.json", scenario);
    const fs::path out = m_dir / "out";
    const Result r =
        runCli("session --device sim --scenario " + file.string() + " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string events = readFile(out / "events.csv");
    EXPECT_EQ(events.rfind("time_s,kind,cause,from_state,to_state,value,limit,channel,detail", 0),
              0u);
    for (const char* state : {"idle,checks", "checks,approach", "approach,running",
                              "running,finishing", "finishing,done"}) {
        EXPECT_NE(events.find(state), std::string::npos) << state;
    }
    const std::string timing = readFile(out / "timing.json");
    for (const char* key : {"\"latency_p50_us\"", "\"latency_p99_us\"", "\"latency_max_us\"",
                            "\"overruns\"", "\"samples_lost\"", "\"gui\": 0", "\"logger\": 0"}) {
        EXPECT_NE(timing.find(key), std::string::npos) << key;
    }
    EXPECT_NE(readFile(out / "samples.csv").find(",running,"), std::string::npos);
}

TEST_F(Cli, SessionFaultEndsWithNonZeroExitAndTheCauseInEventsCsv) {
    std::string scenario = kSession;
    scenario.replace(scenario.rfind('}'), 1,
                     R"(, "inject": [{"time_s": 6.0, "fault": "pressure_spike"}]})");
    const fs::path file = write("session.json", scenario);
    const fs::path out = m_dir / "out";
    const Result r =
        runCli("session --device sim --scenario " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("pressure_limit"), std::string::npos) << r.output;
    const std::string events = readFile(out / "events.csv");
    EXPECT_NE(events.find(",fault,pressure_limit,"), std::string::npos) << events;
    EXPECT_NE(events.find(",safe_stop,"), std::string::npos) << events;
}

TEST_F(Cli, ASteadyPushPausesTheSessionAndTheCapEndsItInWords) {
    // A patient who pushes the limb down with 5 N*m from 2 s on: reverse-on-load turns the
    // upward strokes around three times, then the session pauses for the therapist. Nobody
    // resumes here, so the run's cap ends it: in words, in order, exit 1.
    const fs::path file = write("session.json", R"({
  "controller": {"type": "ASTFC"},
  "session": {"lower_deg": -15, "upper_deg": 15, "speed_deg_per_s": 15, "pause_lower_s": 0.3,
              "pause_upper_s": 0.3, "cycles": 20, "reverse_on_load_threshold_nm": 3},
  "prescription": {"lower_deg": -25, "upper_deg": 25, "max_speed_deg_per_s": 30},
  "supervisor": {"max_consecutive_overruns": 500, "device_timeout_s": 1},
  "disturbance": {"type": "steps", "steps": [{"time_s": 2, "torque_nm": -5}]},
  "max_duration_s": 60
})");
    const fs::path out = m_dir / "out";
    const Result r =
        runCli("session --device sim --scenario " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("did not end within 60.0 s"), std::string::npos) << r.output;
    const std::string events = readFile(out / "events.csv");
    EXPECT_NE(events.find(",reverse_on_load_limit,"), std::string::npos) << events;
    EXPECT_NE(events.find(",run_cap_reached,"), std::string::npos) << events;
    EXPECT_NE(events.find("running,paused"), std::string::npos) << events;
    EXPECT_NE(events.find("paused,finishing"), std::string::npos) << events;
    EXPECT_NE(events.find("finishing,done"), std::string::npos) << events;
    EXPECT_EQ(events.find(",fault,"), std::string::npos) << events;
    const std::string timing = readFile(out / "timing.json");
    EXPECT_NE(timing.find("\"final_state\": \"done\""), std::string::npos) << timing;
    EXPECT_TRUE(fs::exists(out / "samples.csv"));
    EXPECT_FALSE(fs::exists(out / "samples.csv.partial"));
}

TEST_F(Cli, SessionScenarioOutsideThePrescriptionIsRefused) {
    std::string scenario = kSession;
    scenario.replace(scenario.find("\"upper_deg\": 15"), 15, "\"upper_deg\": 30");
    const fs::path file = write("session.json", scenario);
    const Result r = runCli("session --device sim --scenario " + file.string() + " --out " +
                            (m_dir / "out").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("upper_deg"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "out"));
    const Result device = runCli("session --device serial:/dev/ttyS0 --scenario " + file.string() +
                                 " --out " + (m_dir / "out").string());
    EXPECT_EQ(device.exitCode, 2);
}

// A whole session at 1 kHz over Modbus TCP, configured as docs/modbus-hil.md tells a clinic
// with a loaded PC to: device timeout 0.5 s, replies within 200 ms, the server's watchdog at
// 1 s. With the 50 ms/5 ms/100 ms of kSession and the defaults, 2 of 10 runs under load here
// ended in device_timeout after a stall of the client or the server longer than 100 ms (this
// VM's vCPUs are descheduled now and then, SCHED_FIFO or not): correct behaviour, but a
// test of the timeouts, which CliModbusFault does. This one tests that the session runs.
TEST_F(Cli, SessionOverModbusAgainstTheHilServerAt1kHz) {
    HilProcess hil;
    ASSERT_GT(hil.port(), 0);
    std::string scenario = kSession;
    const std::string strict = "\"device_timeout_s\": 0.05";
    ASSERT_NE(scenario.find(strict), std::string::npos);
    scenario.replace(scenario.find(strict), strict.size(), "\"device_timeout_s\": 0.5");
    const std::string overruns = "\"max_consecutive_overruns\": 500";
    ASSERT_NE(scenario.find(overruns), std::string::npos);
    scenario.replace(scenario.find(overruns), overruns.size(),
                     "\"max_consecutive_overruns\": 5000");
    const fs::path file = write("session.json", scenario);
    const fs::path config = write("modbus.json", R"({"type": "modbus", "response_timeout_ms": 200,
        "reconnect_attempts": 2, "reconnect_timeout_ms": 50, "watchdog_timeout_ms": 1000})");
    const fs::path out = m_dir / "out";
    const Result r = runCli("session --device modbus://127.0.0.1:" + std::to_string(hil.port()) +
                            " --scenario " + file.string() + " --device-config " + config.string() +
                            " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(readFile(out / "events.csv").find("finishing,done"), std::string::npos);
    const std::string timing = readFile(out / "timing.json");
    EXPECT_NE(timing.find("\"mode\": \"real_time\""), std::string::npos);
    EXPECT_NE(timing.find("\"logger\": 0"), std::string::npos) << timing;
}

/// A Modbus fault the session must end in the safe state for, with the cause recorded.
struct ModbusFault {
    const char* name;
    std::vector<std::string> serverArgs;
    bool killServer;
    const char* expectedCause;
    const char* expectedDetail;  ///< the failure in words, in the events.csv detail column
};

class CliModbusFault : public Cli, public ::testing::WithParamInterface<ModbusFault> {};

TEST_P(CliModbusFault, EndsInTheSafeStateWithTheCauseRecorded) {
    const ModbusFault mf = GetParam();
    HilProcess hil(mf.serverArgs);
    ASSERT_GT(hil.port(), 0);
    // Only the late-reply case tests a timeout; the others test that their injected failure is
    // named, so they run with a loaded PC's timeouts (docs/modbus-hil.md): with 5 ms replies a
    // stall of this VM ended a run in device_reply_timeout before the injected exception.
    std::string scenario = kSession;
    std::string deviceConfig;
    if (std::string(mf.name) != "replies_delayed") {
        const std::string strict = "\"device_timeout_s\": 0.05";
        scenario.replace(scenario.find(strict), strict.size(), "\"device_timeout_s\": 0.5");
        const fs::path config = write("modbus.json", R"({"type": "modbus",
            "response_timeout_ms": 200, "reconnect_attempts": 2, "reconnect_timeout_ms": 50})");
        deviceConfig = " --device-config " + config.string();
    }
    const fs::path file = write("session.json", scenario);
    const fs::path out = m_dir / "out";
    const std::string command =
        std::string(SOFTCPM_CLI_PATH) +
        " session --device modbus://127.0.0.1:" + std::to_string(hil.port()) + " --scenario " +
        file.string() + deviceConfig + " --out " + out.string() + " > " +
        (m_dir / "log.txt").string() + " 2>&1";
    pid_t cli = fork();
    if (cli == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    if (mf.killServer) {
        usleep(3 * 1000 * 1000);  // mid-session
        hil.kill(SIGKILL);
    }
    int status = 0;
    waitpid(cli, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << readFile(m_dir / "log.txt");
    const std::string events = readFile(out / "events.csv");
    EXPECT_NE(events.find(std::string(",fault,") + mf.expectedCause), std::string::npos)
        << mf.name << ":\n"
        << events << readFile(m_dir / "log.txt");
    EXPECT_NE(events.find("safe_stop"), std::string::npos) << events;
    EXPECT_NE(events.find(mf.expectedDetail), std::string::npos) << mf.name << ":\n" << events;
}

INSTANTIATE_TEST_SUITE_P(
    Faults, CliModbusFault,
    ::testing::Values(
        // Each failure its own cause, with its particulars in words.
        ModbusFault{"server_killed", {}, true, "device_connection_lost", "connection lost on "},
        ModbusFault{"replies_delayed",
                    {"--delay-ms", "20"},
                    false,
                    "device_reply_timeout",
                    "no reply within 5 ms on read"},
        ModbusFault{"exception",
                    {"--exception-after-s", "3"},
                    false,
                    "device_modbus_exception",
                    "Modbus exception 04 (server device failure) on read"},
        ModbusFault{"fault_bit",
                    {"--fault-bit-after-s", "3"},
                    false,
                    "device_fault_bit",
                    "the device reports a fault (status word 0x000B) on read"},
        ModbusFault{"values_frozen",
                    {"--freeze-after-s", "3"},
                    false,
                    "device_read_error",
                    "read: values frozen (sample counter unchanged)"}),
    [](const ::testing::TestParamInfo<ModbusFault>& info) { return std::string(info.param.name); });

TEST_F(Cli, ModbusDeviceConfigIsValidatedBeforeAnythingIsWritten) {
    const fs::path session = write("session.json", kSession);
    const fs::path out = m_dir / "out";
    const auto run = [&](const std::string& configText) {
        const fs::path config = write("modbus.json", configText);
        return runCli("session --device modbus://127.0.0.1:1 --scenario " + session.string() +
                      " --device-config " + config.string() + " --out " + out.string());
    };
    Result r = run(R"({"type": "modbus", "unit_id": 300})");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("modbus.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'unit_id' must be a whole number between 0 and 255"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing written for bad input";
    // A response timeout the scenario's 50 ms device timeout would cut short (48 + 3 ms).
    r = run(R"({"type": "modbus", "response_timeout_ms": 48})");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("device_timeout_s (50 ms)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(51 ms)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, SessionOverModbusWithNothingListeningIsRefusedAndRecorded) {
    int freePort = 0;
    {
        HilProcess probe;  // learn a free port, then free it again
        freePort = probe.port();
    }
    ASSERT_GT(freePort, 0);
    const fs::path file = write("session.json", kSession);
    const fs::path out = m_dir / "out";
    const Result r = runCli("session --device modbus://127.0.0.1:" + std::to_string(freePort) +
                            " --scenario " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("refused"), std::string::npos) << r.output;
    EXPECT_NE(readFile(out / "events.csv").find("device_read_error"), std::string::npos);
}

TEST_F(Cli, SessionOverModbusTakesAnIpv6AddressAndTriesIt) {
    // A socket bound on ::1 but not listening: the spec is accepted (not exit 2) and the
    // connection to that address is refused, recorded as the device failure.
    const int holder = ::socket(AF_INET6, SOCK_STREAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(holder, 0);
    sockaddr_in6 addr{};
    addr.sin6_family = AF_INET6;
    addr.sin6_addr = in6addr_loopback;
    ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t length = sizeof addr;
    ASSERT_EQ(::getsockname(holder, reinterpret_cast<sockaddr*>(&addr), &length), 0);
    const std::string port = std::to_string(ntohs(addr.sin6_port));
    const fs::path file = write("session.json", kSession);
    const fs::path out = m_dir / "out";
    const Result r = runCli("session --device modbus://[::1]:" + port + " --scenario " +
                            file.string() + " --out " + out.string());
    ::close(holder);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("[::1]:" + port), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("refused"), std::string::npos) << r.output;
    EXPECT_NE(readFile(out / "events.csv").find("device_read_error"), std::string::npos);
    // A bracketed address that is not IPv6 is bad input, refused before anything is written.
    const fs::path bad = m_dir / "bad";
    const Result refused = runCli("session --device modbus://[1.2.3.4]:502 --scenario " +
                                  file.string() + " --out " + bad.string());
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
    EXPECT_NE(refused.output.find("--device: Device"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(bad));
}

TEST_F(Cli, SessionOnAMissingComediCardFailsWithTheReasonRecorded) {
    const fs::path file = write("session.json", kSession);
    const fs::path out = m_dir / "out";
    const Result r = runCli("session --device comedi:/dev/comedi97 --scenario " + file.string() +
                            " --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/dev/comedi97"), std::string::npos) << r.output;
    const std::string events = readFile(out / "events.csv");
    EXPECT_NE(events.find("device_read_error"), std::string::npos) << events;
    EXPECT_NE(events.find("comedi97"), std::string::npos) << events;
}

// --- identify (issue 9) ---------------------------------------------------------------------

TEST_F(Cli, IdentifyRefusesWithoutTheNoPatientConfirmation) {
    const fs::path out = m_dir / "model";
    const Result r = runCli("identify --device sim --out " + out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--no-patient-attached"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, IdentifyRefusesAnglesOutsideTheMachineRangeAndAnUncalibratedCard) {
    const fs::path out = m_dir / "model";
    Result r = runCli("identify --device sim --angles -10,0,39 --no-patient-attached --out " +
                      out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("outside the machine range"), std::string::npos) << r.output;
    r = runCli("identify --device comedi:/dev/comedi0 --no-patient-attached --out " + out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("not calibrated"), std::string::npos) << r.output;
    const fs::path partial = write("partial.json", R"({"type": "comedi", "calibration": {
        "angle": {"gain": 34, "offset": -170}}})");
    r = runCli("identify --device comedi:/dev/comedi0 --device-config " + partial.string() +
               " --no-patient-attached --out " + out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("no calibration for pressure_a, pressure_b"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, IdentifyOnASimulatedPlantWritesTheModelAndStoresItInTheDeviceFile) {
    const fs::path plant =
        write("plant.json", R"({"valve_time_constant_s": 0.04, "valve_dead_time_s": 0.005})");
    const fs::path device = write("device.json", R"({"type": "comedi", "description": "rig 3",
        "angle_channel": 4})");
    const fs::path out = m_dir / "model";
    const Result r =
        runCli("identify --device sim --plant " + plant.string() + " --device-config " +
               device.string() + " --no-patient-attached --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string model = readFile(out / "model.json");
    EXPECT_NE(model.find("\"format\": \"softcpm-identified-model\""), std::string::npos);
    for (const char* f : {"valve_fit.csv", "acceleration_fit.csv", "static_map.csv"}) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    // The run as recorded, one row per tick of the plan, every phase named.
    const std::string run = readFile(out / "run.csv");
    EXPECT_EQ(run.rfind("plan_time_s,phase,angle_deg,pressure_a_bar,pressure_b_bar,command_a_bar,"
                        "command_b_bar\n",
                        0),
              0U);
    for (const char* phase : {",settle,", ",excite,", ",move,", ",sweep_down,", ",sweep_up,"}) {
        EXPECT_NE(run.find(phase), std::string::npos) << phase;
    }
    EXPECT_GT(std::count(run.begin(), run.end(), '\n'), 40000);
    const std::string stored = readFile(device);
    EXPECT_NE(stored.find("\"identified_model\""), std::string::npos);
    EXPECT_NE(stored.find("\"description\": \"rig 3\""), std::string::npos);  // other keys kept
    EXPECT_NE(stored.find("\"angle_channel\": 4"), std::string::npos);
    EXPECT_NE(r.output.find("valve time constant 0.04"), std::string::npos) << r.output;
}

TEST_F(Cli, TuneWritesGainsThatRunAndSessionAcceptAndWhatIfReplaysARecordedSession) {
    const fs::path model = m_dir / "model";
    ASSERT_EQ(
        runCli("identify --device sim --no-patient-attached --out " + model.string()).exitCode, 0);
    const fs::path tuned = m_dir / "tuned";
    Result r = runCli("tune --model " + (model / "model.json").string() + " --out " +
                      tuned.string() + " --name rig3");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string gains = readFile(tuned / "gains.json");
    for (const char* key : {"\"ASTFC\"", "\"PID\"", "\"FSMC\"", "\"phase_margin_deg\"",
                            "\"gain_margin_db\"", "\"crossover_hz\"", "\"name\": \"rig3\""}) {
        EXPECT_NE(gains.find(key), std::string::npos) << key;
    }
    EXPECT_TRUE(fs::exists(tuned / "bode.csv"));
    const fs::path scenario = write("session.json", kSession);
    const fs::path session = m_dir / "session";
    r = runCli("session --device sim --scenario " + scenario.string() + " --gains " +
               (tuned / "gains.json").string() + " --out " + session.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fs::path whatif = m_dir / "whatif";
    r = runCli("whatif --samples " + (session / "samples.csv").string() + " --model " +
               (model / "model.json").string() + " --gains " + (tuned / "gains.json").string() +
               " --controller PID --out " + whatif.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("| recorded |"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| what-if: PID"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(whatif / "whatif.csv"));
    // A gain set with a parameter out of range is refused naming it.
    const fs::path bad = write("bad-gains.json", R"({"format": "softcpm-gains", "version": 1,
        "controllers": {"PID": {"parameters": {"kp_bar_per_deg": 500}}}})");
    const fs::path run = write("run.json", R"({"duration_s": 1, "controller": {"type": "PID"},
        "trajectory": {"type": "sine", "amplitude_deg": 5, "frequency_hz": 0.2}})");
    r = runCli("run " + run.string() + " --gains " + bad.string() + " --out " +
               (m_dir / "run").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("kp_bar_per_deg"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "run"));
}
