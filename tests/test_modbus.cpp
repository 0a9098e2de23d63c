// ModbusJointDevice against the real softcpm-hil binary on 127.0.0.1: plausible values, the
// joint following the commands, 1 kHz read/write pairs, the server's watchdog, and every fault
// the device must turn into a failed read()/write() or activate() with a reason: a killed
// server, late replies, frozen values, nothing listening. Plus softcpm-hil's argument checks.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// The allocation counter replaces the global operator new of this executable; included rather
// than listed in tests/CMakeLists.txt so that this test stays one source file.
#include "AllocationCounter.h"
#include "app/ModbusRequestHandler.h"
#include "app/ModbusTcpFramer.h"
#include "devices/ModbusJointDevice.h"
#include "devices/ModbusRegisterMap.h"

extern char** environ;

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace softcpm {
namespace {

constexpr auto kStartupTimeout = 10s;
constexpr auto kPeriod = 1ms;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::string readWholeFile(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path tempPath(const std::string& what) {
    static std::atomic<int> serial{0};
    return fs::temp_directory_path() / ("softcpm-test-modbus-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(serial++) + "-" + what);
}

/// softcpm-hil as a child process: stdout on a pipe (for the "listening" line), stderr in a
/// file (a pipe nobody drains could block the server's log writes).
class HilProcess {
public:
    HilProcess() = default;
    HilProcess(const HilProcess&) = delete;
    HilProcess& operator=(const HilProcess&) = delete;
    ~HilProcess() { stop(); }

    /// Spawns softcpm-hil with @p args. False (with the reason in @p error) if it cannot.
    bool spawn(const std::vector<std::string>& args, std::string* error) {
        m_stderrPath = tempPath("stderr.txt");
        int out[2];
        if (pipe2(out, O_CLOEXEC) != 0) {
            *error = "pipe failed";
            return false;
        }
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, out[1], 1);
        posix_spawn_file_actions_addopen(&actions, 2, m_stderrPath.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        std::vector<std::string> all{SOFTCPM_HIL_PATH};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        const int rc =
            posix_spawn(&m_pid, SOFTCPM_HIL_PATH, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        if (rc != 0) {
            ::close(out[0]);
            m_pid = -1;
            *error = std::string("posix_spawn ") + SOFTCPM_HIL_PATH + ": " + std::strerror(rc);
            return false;
        }
        m_stdout = out[0];
        return true;
    }

    /// Spawns softcpm-hil on a free loopback port (--port 0: the server binds port 0 and names
    /// the port it got, so no other process can take it between choosing and binding) and
    /// waits for its "listening" line.
    ::testing::AssertionResult start(const std::vector<std::string>& extraArgs = {}) {
        // Real-time priority where permitted (docs/modbus-hil.md): a server preempted by a
        // build beside the tests misses its 1 kHz; its stderr says which it got (test log).
        std::vector<std::string> args{"--port", "0", "--realtime-priority", "20"};
        args.insert(args.end(), extraArgs.begin(), extraArgs.end());
        std::string error;
        if (!spawn(args, &error)) {
            return ::testing::AssertionFailure() << error;
        }
        const std::string prefix = "softcpm-hil listening on 127.0.0.1:";
        const auto deadline = Clock::now() + kStartupTimeout;
        std::string line;
        while (Clock::now() < deadline) {
            pollfd p{m_stdout, POLLIN, 0};
            if (::poll(&p, 1, 100) <= 0) {
                continue;
            }
            char c = 0;
            const ssize_t n = ::read(m_stdout, &c, 1);
            if (n <= 0) {
                return ::testing::AssertionFailure()
                       << "softcpm-hil exited before listening; stderr:\n"
                       << stderrText();
            }
            if (c != '\n') {
                line += c;
                continue;
            }
            if (line.rfind(prefix, 0) == 0) {
                m_port = std::stoi(line.substr(prefix.size()));
                m_listeningAt = Clock::now();
                std::fprintf(stderr, "%s", stderrText().c_str());  // the priority it runs at
                return ::testing::AssertionSuccess();
            }
            line.clear();
        }
        return ::testing::AssertionFailure() << "no 'listening' line within 10 s; stderr:\n"
                                             << stderrText();
    }

    int port() const { return m_port; }
    pid_t pid() const { return m_pid; }
    Clock::time_point listeningAt() const { return m_listeningAt; }
    std::string stderrText() const { return readWholeFile(m_stderrPath); }

    void signal(int sig) {
        if (m_pid > 0) {
            ::kill(m_pid, sig);
        }
    }

    /// Exit code, 128 + signal when killed, or -1 if still running after @p timeout.
    int waitExit(std::chrono::milliseconds timeout) {
        if (m_pid <= 0) {
            return m_exitCode;
        }
        const auto deadline = Clock::now() + timeout;
        for (;;) {
            int status = 0;
            const pid_t r = ::waitpid(m_pid, &status, WNOHANG);
            if (r == m_pid) {
                m_pid = -1;
                m_exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                return m_exitCode;
            }
            if (Clock::now() >= deadline) {
                return -1;
            }
            std::this_thread::sleep_for(5ms);
        }
    }

    /// SIGTERM, then SIGKILL if it does not stop within 3 s. Returns the exit code.
    int stop() {
        if (m_pid > 0) {
            signal(SIGTERM);
            if (waitExit(3000ms) == -1) {
                signal(SIGKILL);
                waitExit(3000ms);
            }
        }
        if (m_stdout >= 0) {
            ::close(m_stdout);
            m_stdout = -1;
        }
        return m_exitCode;
    }

    void removeFiles() {
        std::error_code ignored;
        fs::remove(m_stderrPath, ignored);
    }

private:
    pid_t m_pid = -1;
    int m_stdout = -1;
    int m_port = 0;
    int m_exitCode = -1;
    fs::path m_stderrPath;
    Clock::time_point m_listeningAt;
};

/// Runs softcpm-hil to completion (bounded) and returns its exit code, stdout and stderr.
struct RunResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

RunResult runHil(const std::vector<std::string>& args) {
    RunResult result;
    HilProcess p;
    std::string error;
    if (!p.spawn(args, &error)) {
        result.err = error;
        return result;
    }
    result.exitCode = p.waitExit(10000ms);
    result.err = p.stderrText();
    p.stop();
    p.removeFiles();
    return result;
}

/// Calls @p step(i) every millisecond on absolute deadlines, as the control engine does, until
/// it returns false or @p ticks have passed. Returns the number of calls.
template <class Step>
int paced(int ticks, Step&& step) {
    auto next = Clock::now();
    for (int i = 0; i < ticks; ++i) {
        next += kPeriod;
        std::this_thread::sleep_until(next);
        if (!step(i)) {
            return i + 1;
        }
    }
    return ticks;
}

/// Transaction errors tolerated in runs without injected faults: the 5 ms timeout is tight for a
/// loaded two-core test machine, and one late reply costs two failed calls (the timeout, then
/// the next call receiving the late reply). The 1 kHz test reports the real rate.
int tolerated(int transactions) { return std::max(2, transactions / 100); }

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

class ModbusHil : public ::testing::Test {
protected:
    void TearDown() override {
        m_hil.stop();
        if (HasFailure()) {
            std::fprintf(stderr, "--- softcpm-hil stderr ---\n%s--------------------------\n",
                         m_hil.stderrText().c_str());
        }
        m_hil.removeFiles();
    }

    ModbusJointConfig clientConfig() const {
        ModbusJointConfig c;
        c.host = "127.0.0.1";
        c.port = m_hil.port();
        // A stalled server (this VM stops a process for 100 ms now and then, SCHED_FIFO or
        // not) would fail 50 ms of reads as "values frozen" in tests about something else;
        // the freeze check has its own test with the default 50 reads.
        c.frozenTicks = 5000;
        return c;
    }

    /// Configures and activates @p device; fails the test with the reason otherwise.
    static ::testing::AssertionResult bringUp(ModbusJointDevice& device) {
        std::string error;
        if (!device.configure(&error)) {
            return ::testing::AssertionFailure() << "configure: " << error;
        }
        if (!device.activate(&error)) {
            return ::testing::AssertionFailure() << "activate: " << error;
        }
        return ::testing::AssertionSuccess();
    }

    HilProcess m_hil;
};

// --- the register map itself ---------------------------------------------------------------

TEST(ModbusRegisterMap, RoundTripsEveryInputAndHoldingField) {
    using namespace modbusmap;
    InputValues in;
    in.angleDeg = -37.5;
    in.pressureABar = 4.321;
    in.pressureBBar = 0.0;
    in.patientStop = true;
    in.sampleCounter = 65535;
    in.status = kStatusReady | kStatusSimulated;
    in.serverTimeMs = 0x12345678u;
    in.writeCounterEcho = 77;
    in.appliedValveABar = 5.88;
    in.appliedValveBBar = 1.0;
    in.trueAngleDeg = 12.3456;
    in.disturbanceNm = -2.5;
    InputRegisters r{};
    encodeInputs(in, r);
    const InputValues out = decodeInputs(r);
    EXPECT_NEAR(out.angleDeg, -37.5, 0.0005);
    EXPECT_NEAR(out.pressureABar, 4.321, kPressureBarPerCount / 2);
    EXPECT_EQ(out.pressureBBar, 0.0);
    EXPECT_TRUE(out.patientStop);
    EXPECT_EQ(out.sampleCounter, 65535);
    EXPECT_EQ(out.status, kStatusReady | kStatusSimulated);
    EXPECT_EQ(out.serverTimeMs, 0x12345678u);
    EXPECT_EQ(out.mapVersion, kMapVersion);
    EXPECT_EQ(out.writeCounterEcho, 77);
    EXPECT_NEAR(out.appliedValveABar, 5.88, kPressureBarPerCount / 2);
    EXPECT_NEAR(out.trueAngleDeg, 12.3456, 0.0005);
    EXPECT_NEAR(out.disturbanceNm, -2.5, 0.0005);

    // Hardware has no ground truth: NaN travels as the "no value" code and comes back NaN.
    in.trueAngleDeg = std::numeric_limits<double>::quiet_NaN();
    in.disturbanceNm = std::numeric_limits<double>::quiet_NaN();
    encodeInputs(in, r);
    EXPECT_TRUE(std::isnan(decodeInputs(r).trueAngleDeg));
    EXPECT_TRUE(std::isnan(decodeInputs(r).disturbanceNm));

    HoldingValues h;
    h.valveABar = 2.94;
    h.valveBBar = std::numeric_limits<double>::quiet_NaN();  // keep the previous command
    h.writeCounter = 9;
    h.watchdogTimeoutMs = 250;
    HoldingRegisters hr{};
    encodeHolding(h, hr);
    EXPECT_EQ(hr[kHoldValveA], 14700);
    EXPECT_EQ(hr[kHoldValveB], kNoPressure);
    const HoldingValues back = decodeHolding(hr);
    EXPECT_NEAR(back.valveABar, 2.94, 1e-12);
    EXPECT_TRUE(std::isnan(back.valveBBar));
    EXPECT_EQ(back.writeCounter, 9);
    EXPECT_EQ(back.watchdogTimeoutMs, 250);

    // Out of range saturates instead of wrapping.
    EXPECT_EQ(pressureToRegister(-0.3), 0);
    EXPECT_EQ(pressureToRegister(1e9), kMaxPressureCode);
    EXPECT_EQ(angleToCounts(1e12), std::numeric_limits<std::int32_t>::max());
    EXPECT_EQ(torqueToCounts(-1e6), std::numeric_limits<std::int16_t>::min() + 1);
}

// --- configure() and the lifecycle without a server -----------------------------------------

// --- softcpm-hil's framing and answers, without sockets ---------------------------------------

std::vector<std::uint8_t> requestAdu(std::uint16_t tid, std::vector<std::uint8_t> pdu,
                                     std::uint16_t protocol = 0) {
    const auto length = static_cast<std::uint16_t>(pdu.size() + 1);
    std::vector<std::uint8_t> adu{static_cast<std::uint8_t>(tid >> 8),
                                  static_cast<std::uint8_t>(tid),
                                  static_cast<std::uint8_t>(protocol >> 8),
                                  static_cast<std::uint8_t>(protocol),
                                  static_cast<std::uint8_t>(length >> 8),
                                  static_cast<std::uint8_t>(length),
                                  0x11};
    for (const std::uint8_t byte : pdu) {
        adu.push_back(byte);  // (insert() trips a false -Warray-bounds in GCC 12)
    }
    return adu;
}

/// The reply's PDU (after the 7-byte MBAP header) to @p pdu, against a fresh image.
std::vector<std::uint8_t> answerPdu(std::vector<std::uint8_t> pdu, ModbusAnswer* out = nullptr) {
    ModbusTcpFramer framer;
    const std::vector<std::uint8_t> adu = requestAdu(7, std::move(pdu));
    EXPECT_EQ(framer.consume(adu.data(), adu.size()), adu.size());
    EXPECT_TRUE(framer.frameReady());
    ModbusRegisterImage image;
    image.inputs[9] = 0xABCD;
    std::array<std::uint8_t, modbustcp::kMaxAduLength> reply{};
    const ModbusAnswer answer = answerModbusRequest(framer.frame(), image, reply);
    if (out != nullptr) {
        *out = answer;
    }
    if (answer.replyLength < modbustcp::kMbapLength) {
        return {};
    }
    EXPECT_EQ(reply[0], 0);
    EXPECT_EQ(reply[1], 7);     // transaction id echoed
    EXPECT_EQ(reply[6], 0x11);  // unit id echoed
    EXPECT_EQ((reply[4] << 8 | reply[5]), answer.replyLength - 6);
    return {reply.begin() + modbustcp::kMbapLength, reply.begin() + answer.replyLength};
}

using Bytes = std::vector<std::uint8_t>;

TEST(HilModbusAnswers, FollowTheSpecificationsExceptionCodes) {
    EXPECT_EQ(answerPdu({0x04, 0, 9, 0, 1}), (Bytes{0x04, 2, 0xAB, 0xCD}));
    for (const std::uint8_t unsupported : {0x01, 0x02, 0x05, 0x0F, 0x16, 0x2B, 0x41}) {
        EXPECT_EQ(answerPdu({unsupported, 0, 0, 0, 1}),
                  (Bytes{static_cast<std::uint8_t>(unsupported | 0x80), 0x01}))
            << int(unsupported);
    }
    // Codes >= 0x80 keep the high bit: never wrapped into a normal function code.
    EXPECT_EQ(answerPdu({0x81, 0, 0}), (Bytes{0x81, 0x01}));
    EXPECT_EQ(answerPdu({0x04, 0, 0, 0, 0}), (Bytes{0x84, 0x03}));           // count 0
    EXPECT_EQ(answerPdu({0x04, 0, 0, 0, 126}), (Bytes{0x84, 0x03}));         // count 126
    EXPECT_EQ(answerPdu({0x04, 0, 15, 0, 2}), (Bytes{0x84, 0x02}));          // beyond the map
    EXPECT_EQ(answerPdu({0x03, 0, 0, 0}), (Bytes{0x83, 0x03}));              // short PDU
    EXPECT_EQ(answerPdu({0x10, 0, 0, 0, 2, 2, 0, 1}), (Bytes{0x90, 0x03}));  // byte count
    EXPECT_EQ(answerPdu({0x06, 0, 4, 0, 1}), (Bytes{0x86, 0x02}));
    ModbusAnswer answer;
    EXPECT_EQ(answerPdu({0x10, 0, 1, 0, 2, 4, 0, 5, 0, 6}, &answer), (Bytes{0x10, 0, 1, 0, 2}));
    EXPECT_EQ(answer.writeAddress, 1);
    EXPECT_EQ(answer.writeCount, 2);
    EXPECT_EQ(answer.exception, 0);
}

TEST(HilModbusAnswers, FramesSurviveSplitsOverlongLengthsAndForeignProtocols) {
    // Byte by byte, two frames in a row: the same frames as in one piece.
    Bytes stream = requestAdu(1, {0x04, 0, 0, 0, 16});
    const Bytes second = requestAdu(2, {0x03, 0, 0, 0, 4}, 5);
    stream.insert(stream.end(), second.begin(), second.end());
    ModbusTcpFramer framer;
    std::vector<ModbusTcpFrame> frames;
    for (const std::uint8_t byte : stream) {
        EXPECT_EQ(framer.consume(&byte, 1), 1u);
        if (framer.frameReady()) {
            frames.push_back(framer.frame());
            framer.next();
        }
    }
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].transactionId, 1);
    EXPECT_EQ(frames[0].pduLength, 5);
    EXPECT_EQ(frames[1].protocolId, 5);
    ModbusRegisterImage image;
    std::array<std::uint8_t, modbustcp::kMaxAduLength> reply{};
    const ModbusAnswer foreign = answerModbusRequest(frames[1], image, reply);
    EXPECT_EQ(foreign.replyLength, 0);
    ASSERT_NE(foreign.dropped, nullptr);

    // An FC16 of 301 declared bytes: truncated, the stream stays in step, exception 03.
    Bytes overlong = requestAdu(3, Bytes(300, 0));
    overlong[7] = 0x10;
    const Bytes after = requestAdu(4, {0x04, 0, 0, 0, 1});
    overlong.insert(overlong.end(), after.begin(), after.end());
    std::size_t used = framer.consume(overlong.data(), overlong.size());
    ASSERT_TRUE(framer.frameReady());
    EXPECT_TRUE(framer.frame().truncated);
    EXPECT_EQ(framer.frame().pduLength, modbustcp::kMaxPduLength);
    EXPECT_EQ(answerModbusRequest(framer.frame(), image, reply).exception, 0x03);
    framer.next();
    used += framer.consume(overlong.data() + used, overlong.size() - used);
    EXPECT_EQ(used, overlong.size());
    ASSERT_TRUE(framer.frameReady());
    EXPECT_EQ(framer.frame().transactionId, 4);
}

TEST(ModbusJointDevice, ConfigureRefusesBadSettingsNamingThem) {
    struct Case {
        void (*edit)(ModbusJointConfig&);
        const char* expected;
    };
    const Case cases[] = {
        {[](ModbusJointConfig& c) { c.port = 0; }, "port 0 is outside 1..65535"},
        {[](ModbusJointConfig& c) { c.port = 70000; }, "port 70000 is outside 1..65535"},
        {[](ModbusJointConfig& c) { c.host.clear(); }, "host is empty"},
        {[](ModbusJointConfig& c) { c.host = "localhost"; }, "not an IPv4 or IPv6 address"},
        {[](ModbusJointConfig& c) { c.responseTimeoutS = 0.0; }, "response timeout"},
        {[](ModbusJointConfig& c) { c.frozenTicks = -1; }, "frozen ticks"},
        {[](ModbusJointConfig& c) { c.watchdogTimeoutMs = 70000; }, "watchdog timeout"},
        {[](ModbusJointConfig& c) { c.safePressureBar = -1.0; }, "safe pressure"},
    };
    for (const Case& k : cases) {
        ModbusJointConfig config;
        k.edit(config);
        ModbusJointDevice device(config);
        std::string error;
        EXPECT_FALSE(device.configure(&error)) << k.expected;
        EXPECT_TRUE(contains(error, k.expected)) << error;
        EXPECT_EQ(device.lastError(), error);
    }
}

TEST(ModbusJointDevice, ReadAndWriteBeforeActivateFail) {
    ModbusJointDevice device(ModbusJointConfig{});
    std::string error;
    ASSERT_TRUE(device.configure(&error)) << error;
    JointReading reading;
    EXPECT_FALSE(device.read(reading));
    EXPECT_TRUE(contains(device.lastError(), "read: not connected")) << device.lastError();
    EXPECT_FALSE(device.write(JointCommand{2.94, 2.94}));
    EXPECT_TRUE(contains(device.lastError(), "write: not connected")) << device.lastError();
    EXPECT_FALSE(device.isSimulation());
    EXPECT_EQ(device.name(), "MODBUS 127.0.0.1:502");
}

TEST(ModbusJointDevice, ConnectionRefusedNamesHostAndPort) {
    // A socket bound but not listening: connecting to it is refused, and no other process can
    // start listening on that port while the test holds it.
    const int holder = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(holder, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t length = sizeof addr;
    ASSERT_EQ(::getsockname(holder, reinterpret_cast<sockaddr*>(&addr), &length), 0);
    const int port = ntohs(addr.sin_port);

    ModbusJointConfig config;
    config.port = port;
    ModbusJointDevice device(config);
    std::string error;
    ASSERT_TRUE(device.configure(&error)) << error;
    const auto t0 = Clock::now();
    EXPECT_FALSE(device.activate(&error));
    const double ms = msSince(t0);
    ::close(holder);
    const std::string endpoint = "127.0.0.1:" + std::to_string(port);
    EXPECT_TRUE(contains(error, endpoint)) << error;
    EXPECT_TRUE(contains(error, "refused")) << error;
    EXPECT_EQ(device.lastError(), error);
    EXPECT_LT(ms, 1000.0);
    std::printf("[ refused  ] %s (after %.2f ms)\n", error.c_str(), ms);
    // Nothing to read from.
    JointReading reading;
    EXPECT_FALSE(device.read(reading));
}

TEST(ModbusJointDevice, AnIpv6AddressIsConnectedToAndNamedInBrackets) {
    // As above on ::1: the device takes an IPv6 literal (DeviceSpec's modbus://[::1]:PORT)
    // and really tries it; the refusal names the address the way the spec writes it.
    const int holder = ::socket(AF_INET6, SOCK_STREAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(holder, 0);
    sockaddr_in6 addr{};
    addr.sin6_family = AF_INET6;
    addr.sin6_addr = in6addr_loopback;
    addr.sin6_port = 0;
    ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t length = sizeof addr;
    ASSERT_EQ(::getsockname(holder, reinterpret_cast<sockaddr*>(&addr), &length), 0);
    const int port = ntohs(addr.sin6_port);

    ModbusJointConfig config;
    config.host = "::1";
    config.port = port;
    ModbusJointDevice device(config);
    EXPECT_EQ(device.name(), "MODBUS [::1]:" + std::to_string(port));
    std::string error;
    ASSERT_TRUE(device.configure(&error)) << error;
    EXPECT_FALSE(device.activate(&error));
    ::close(holder);
    EXPECT_TRUE(contains(error, "[::1]:" + std::to_string(port))) << error;
    EXPECT_TRUE(contains(error, "refused")) << error;
}

// --- against softcpm-hil --------------------------------------------------------------------

TEST_F(ModbusHil, ReadsPlausibleValuesAndTheJointFollowsTheCommands) {
    ASSERT_TRUE(m_hil.start());
    ModbusJointDevice device(clientConfig());
    ASSERT_TRUE(bringUp(device));
    EXPECT_TRUE(device.isSimulation());
    EXPECT_EQ(device.name(), "MODBUS 127.0.0.1:" + std::to_string(m_hil.port()));

    // At rest at 0 deg, the valves holding it against gravity around p0.
    JointReading reading;
    ASSERT_TRUE(device.read(reading)) << device.lastError();
    EXPECT_NEAR(reading.angleDeg, 0.0, 1.0);
    EXPECT_NEAR(reading.pressureABar, 2.94, 1.5);
    EXPECT_NEAR(reading.pressureBBar, 2.94, 1.5);
    EXPECT_FALSE(reading.patientStop);
    EXPECT_NEAR(reading.trueAngleDeg, reading.angleDeg, 0.1);  // the simulator's ground truth
    EXPECT_NEAR(reading.disturbanceNm, 0.0, 1e-9);

    // p0/p0: both pressures settle at 2.94 bar within 0.5 s.
    int errors = 0;
    paced(500, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{2.94, 2.94}) ? 0 : 1;
        return true;
    });
    EXPECT_LE(errors, tolerated(1000)) << device.lastError();
    EXPECT_NEAR(reading.pressureABar, 2.94, 0.05);
    EXPECT_NEAR(reading.pressureBBar, 2.94, 0.05);

    // Raise p_a, lower p_b: the angle rises by 5 deg within 1 s.
    const double startDeg = reading.angleDeg;
    const auto t0 = Clock::now();
    bool rose = false;
    paced(1000, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{4.0, 1.9}) ? 0 : 1;
        rose = reading.angleDeg > startDeg + 5.0;
        return !rose;
    });
    const double riseMs = msSince(t0);
    EXPECT_TRUE(rose) << "angle " << reading.angleDeg << " deg, started at " << startDeg;

    // And the other way round: the angle falls by 5 deg within 1 s.
    const double highDeg = reading.angleDeg;
    const auto t1 = Clock::now();
    bool fell = false;
    paced(1000, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{1.9, 4.0}) ? 0 : 1;
        fell = reading.angleDeg < highDeg - 5.0;
        return !fell;
    });
    const double fallMs = msSince(t1);
    EXPECT_TRUE(fell) << "angle " << reading.angleDeg << " deg, was " << highDeg;
    EXPECT_LE(errors, tolerated(5000)) << device.lastError();
    std::printf("[ motion   ] start %.2f deg; +5 deg after %.0f ms; -5 deg after %.0f ms\n",
                startDeg, riseMs, fallMs);

    device.deactivate();
    EXPECT_EQ(m_hil.stop(), 0) << "softcpm-hil must exit 0 on SIGTERM";
}

TEST_F(ModbusHil, ThousandReadWritePairsAt1kHz) {
    ASSERT_TRUE(m_hil.start());
    ModbusJointDevice device(clientConfig());
    ASSERT_TRUE(bringUp(device));

    constexpr int kPairs = 1000;
    std::vector<double> pairUs;
    pairUs.reserve(kPairs);
    int errors = 0;
    std::size_t allocations = 0;
    JointReading reading;
    const auto t0 = Clock::now();
    {
        testing::AllocationScope scope;
        paced(kPairs, [&](int i) {
            const auto start = Clock::now();
            const double dp = 0.3 * std::sin(2.0 * M_PI * i / 1000.0);
            errors += device.read(reading) ? 0 : 1;
            errors += device.write(JointCommand{2.94 + dp, 2.94 - dp}) ? 0 : 1;
            pairUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start)
                                 .count());  // reserved: no allocation
            return true;
        });
        allocations = scope.count();
    }
    const double totalMs = msSince(t0);
    std::sort(pairUs.begin(), pairUs.end());
    const ModbusJointStats s = device.stats();
    std::printf(
        "[ 1 kHz    ] %d pairs in %.0f ms: %d errors (%llu timeouts), pair time median %.0f us, "
        "p99 %.0f us, max %.0f us; %zu allocations\n",
        kPairs, totalMs, errors, static_cast<unsigned long long>(s.timeouts),
        pairUs[pairUs.size() / 2], pairUs[pairUs.size() * 99 / 100], pairUs.back(), allocations);
    RecordProperty("errors", errors);
    EXPECT_LT(errors, 2 * kPairs / 100) << device.lastError();  // < 1 % of 2000 transactions
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(s.reads + s.readErrors, static_cast<std::uint64_t>(kPairs));
    EXPECT_EQ(s.writes + s.writeErrors, static_cast<std::uint64_t>(kPairs));
    EXPECT_EQ(s.frozenReads, 0u);
    EXPECT_LT(totalMs, 2000.0);
}

TEST_F(ModbusHil, ServerKilledMidRunFailsWithConnectionLost) {
    ASSERT_TRUE(m_hil.start());
    ModbusJointDevice device(clientConfig());
    ASSERT_TRUE(bringUp(device));
    JointReading reading;
    int errors = 0;
    paced(200, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{2.94, 2.94}) ? 0 : 1;
        return true;
    });
    ASSERT_LE(errors, tolerated(400)) << device.lastError();

    m_hil.signal(SIGKILL);
    ASSERT_EQ(m_hil.waitExit(3000ms), 128 + SIGKILL);
    const auto t0 = Clock::now();
    bool failed = false;
    const int calls = paced(1000, [&](int) {
        failed = !device.read(reading) || !device.write(JointCommand{2.94, 2.94});
        return !failed;
    });
    ASSERT_TRUE(failed);
    const std::string error = device.lastError();
    std::printf("[ killed   ] failed at call %d, %.2f ms after the kill: %s\n", calls, msSince(t0),
                error.c_str());
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(contains(error, "connection lost")) << error;
    EXPECT_GE(device.stats().connectionErrors, 1u);
    // It stays failed, and deactivate() returns promptly.
    EXPECT_FALSE(device.read(reading));
    const auto t1 = Clock::now();
    device.deactivate();
    EXPECT_LT(msSince(t1), 1500.0);
}

TEST_F(ModbusHil, DelayedRepliesTimeOut) {
    // Replies 200 ms late: the late reply to the read below arrives long after the write's own
    // 5 ms wait is over, however the threads are scheduled (with 20 ms, two runs of the whole
    // suite beside a build saw it arrive during the write's wait, which then failed on a stale
    // reply instead of a timeout).
    ASSERT_TRUE(m_hil.start({"--delay-ms", "200"}));
    ModbusJointDevice device(clientConfig());
    // activate() uses the setup timeout (1 s), so a slow server still comes up...
    ASSERT_TRUE(bringUp(device));
    // ...but in the loop a 200 ms reply is far past the 5 ms timeout.
    JointReading reading;
    const auto t0 = Clock::now();
    EXPECT_FALSE(device.read(reading));
    const double readMs = msSince(t0);
    const std::string error = device.lastError();
    std::printf("[ delayed  ] read() failed after %.2f ms: %s\n", readMs, error.c_str());
    EXPECT_TRUE(contains(error, "timeout")) << error;
    EXPECT_TRUE(contains(error, "5 ms")) << error;
    EXPECT_GE(readMs, 4.5);
    EXPECT_LT(readMs, 50.0);  // bounded by the timeout, not by the server
    const auto t1 = Clock::now();
    EXPECT_FALSE(device.write(JointCommand{2.94, 2.94}));
    EXPECT_LT(msSince(t1), 50.0);
    EXPECT_GE(device.stats().timeouts, 2u);
}

/// A Modbus server of its own (independent of libmodbus and softcpm-hil) that answers every
/// read of the input block with the request's transaction id as the angle (tid deg) and the
/// sample counter, and answers one chosen read late: a stale reply then arrives while the
/// client waits for a later request.
class LateReplyServer {
public:
    explicit LateReplyServer(int lateRead, std::chrono::milliseconds lateBy)
        : m_lateRead(lateRead), m_lateBy(lateBy) {
        m_listen = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t length = sizeof address;
        if (::bind(m_listen, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
            ::listen(m_listen, 4) == 0 &&
            ::getsockname(m_listen, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
            m_port = ntohs(address.sin_port);
        }
        m_thread = std::thread([this] { serve(); });
    }
    ~LateReplyServer() {
        m_stop = true;
        ::shutdown(m_listen, SHUT_RDWR);
        if (m_client >= 0) {
            ::shutdown(m_client, SHUT_RDWR);
        }
        m_thread.join();
        ::close(m_listen);
    }
    int port() const { return m_port; }
    /// Transaction ids of the FC04 requests, in the order received.
    std::vector<int> readTids() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_readTids;
    }

private:
    bool readExactly(std::uint8_t* data, std::size_t n) {
        std::size_t got = 0;
        while (got < n) {
            const ssize_t r = ::recv(m_client, data + got, n - got, 0);
            if (r <= 0) {
                return false;
            }
            got += static_cast<std::size_t>(r);
        }
        return true;
    }
    void serve() {
        m_client = ::accept4(m_listen, nullptr, nullptr, SOCK_CLOEXEC);
        if (m_client < 0) {
            return;
        }
        const int on = 1;
        setsockopt(m_client, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
        std::uint8_t request[260];
        int reads = 0;
        while (!m_stop && readExactly(request, 7)) {
            const int tid = request[0] << 8 | request[1];
            const int length = request[4] << 8 | request[5];
            if (length < 2 || length > 254 || !readExactly(request + 7, length - 1)) {
                break;
            }
            std::vector<std::uint8_t> reply(request, request + 7);
            if (request[7] == 0x04) {
                {
                    std::lock_guard<std::mutex> lock(m_mutex);
                    m_readTids.push_back(tid);
                }
                if (reads++ == m_lateRead) {
                    std::this_thread::sleep_for(m_lateBy);
                }
                modbusmap::InputValues v;
                v.angleDeg = tid;
                v.sampleCounter = static_cast<std::uint16_t>(tid);
                v.status = modbusmap::kStatusReady;
                modbusmap::InputRegisters registers{};
                modbusmap::encodeInputs(v, registers);
                reply.push_back(0x04);
                reply.push_back(2 * modbusmap::kInputRegisterCount);
                for (const std::uint16_t r : registers) {
                    reply.push_back(static_cast<std::uint8_t>(r >> 8));
                    reply.push_back(static_cast<std::uint8_t>(r));
                }
            } else {
                // FC06/FC16: echo function, address and value or quantity.
                reply.insert(reply.end(), request + 7, request + 12);
            }
            const int pduLength = static_cast<int>(reply.size()) - 7;
            reply[4] = static_cast<std::uint8_t>((pduLength + 1) >> 8);
            reply[5] = static_cast<std::uint8_t>(pduLength + 1);
            if (::send(m_client, reply.data(), reply.size(), MSG_NOSIGNAL) < 0) {
                break;
            }
        }
    }

    int m_lateRead;
    std::chrono::milliseconds m_lateBy;
    int m_listen = -1;
    std::atomic<int> m_client{-1};
    int m_port = 0;
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;
    std::vector<int> m_readTids;
    std::thread m_thread;
};

TEST(ModbusJointDevice, ALateReplyIsNeverTakenAsTheAnswerToALaterRequest) {
    // Read 0 is activate()'s; read 2 (the loop's second) is answered 100 ms late, while the
    // client, with its 5 ms timeout, has moved on to later requests. (100 ms: a loaded machine
    // may deschedule the client for 20 ms, and then even a late reply is in time.)
    LateReplyServer server(2, 100ms);
    ASSERT_GT(server.port(), 0);
    ModbusJointConfig config;
    config.port = server.port();
    config.frozenTicks = 0;
    ModbusJointDevice device(config);
    std::string error;
    ASSERT_TRUE(device.configure(&error)) << error;
    ASSERT_TRUE(device.activate(&error)) << error;
    struct Call {
        bool ok;
        double angleDeg;
    };
    std::vector<Call> calls;
    const auto start = Clock::now();
    for (int i = 0; i < 200; ++i) {
        std::this_thread::sleep_until(start + i * kPeriod);
        JointReading reading;
        reading.angleDeg = -1.0;
        const bool ok = device.read(reading);
        calls.push_back({ok, reading.angleDeg});
    }
    device.deactivate();
    const std::vector<int> tids = server.readTids();
    ASSERT_EQ(tids.size(), calls.size() + 1) << "every read reached the server";
    int failed = 0;
    for (std::size_t i = 0; i < calls.size(); ++i) {
        if (!calls[i].ok) {
            ++failed;
            continue;
        }
        // The i-th loop read is the server's (i + 1)-th: its answer carries that request's id.
        EXPECT_EQ(calls[i].angleDeg, tids[i + 1]) << "read " << i << " took another reply";
    }
    EXPECT_GE(failed, 1) << "the late reply must arrive while later requests wait";
    EXPECT_LE(failed, 150) << "the client is back in step once the stale reply is gone";
    EXPECT_TRUE(calls.back().ok);
    std::printf(
        "[ late     ] %d of %zu reads failed around one reply 100 ms late; every "
        "successful read had its own reply\n",
        failed, calls.size());
}

TEST_F(ModbusHil, ALostConnectionIsReconnectedWithinTheSupervisorsBudget) {
    ASSERT_TRUE(m_hil.start({"--drop-connection-after-s", "0.3"}));
    ModbusJointDevice device(clientConfig());
    ASSERT_TRUE(bringUp(device));
    JointReading reading;
    // Only failures from the lost connection count: on a loaded machine a 5 ms timeout now
    // and then is another matter (ThousandReadWritePairsAt1kHz tolerates those).
    int lostInARow = 0;
    int worstInARow = 0;
    int failed = 0;
    double slowestCallMs = 0.0;
    paced(1000, [&](int) {
        const auto t0 = Clock::now();
        const bool ok = device.read(reading) && device.write(JointCommand{2.94, 2.94});
        slowestCallMs = std::max(slowestCallMs, msSince(t0));
        FaultDetail detail;
        const bool lost = !ok && device.lastFailure(detail) == FaultKind::DeviceConnectionLost;
        failed += ok ? 0 : 1;
        lostInARow = lost ? lostInARow + 1 : 0;
        worstInARow = std::max(worstInARow, lostInARow);
        return true;
    });
    const ModbusJointStats stats = device.stats();
    std::printf(
        "[ reconnect] %llu reconnect(s), %d failed pair(s), at most %d lost in a row, "
        "slowest pair %.2f ms\n",
        static_cast<unsigned long long>(stats.reconnects), failed, worstInARow, slowestCallMs);
    EXPECT_EQ(stats.reconnects, 1u) << device.lastError();
    EXPECT_GE(stats.connectionErrors, 1u);
    EXPECT_GE(worstInARow, 1);
    EXPECT_LT(worstInARow, 3) << "the supervisor faults at 3 failed reads in a row";
    device.deactivate();
}

TEST_F(ModbusHil, WithoutReconnectAttemptsALostConnectionStaysLost) {
    ASSERT_TRUE(m_hil.start({"--drop-connection-after-s", "0.1"}));
    ModbusJointConfig config = clientConfig();
    config.reconnectAttempts = 0;
    ModbusJointDevice device(config);
    ASSERT_TRUE(bringUp(device));
    JointReading reading;
    int okAfterLoss = 0;
    bool lost = false;
    paced(400, [&](int) {
        const bool ok = device.read(reading);
        FaultDetail detail;
        lost = lost || (!ok && device.lastFailure(detail) == FaultKind::DeviceConnectionLost);
        okAfterLoss += lost && ok ? 1 : 0;
        return true;
    });
    EXPECT_TRUE(lost);
    EXPECT_EQ(okAfterLoss, 0);
    EXPECT_EQ(device.stats().reconnects, 0u);
    FaultDetail detail;
    EXPECT_EQ(device.lastFailure(detail), FaultKind::DeviceConnectionLost);
    device.deactivate();
}

TEST_F(ModbusHil, FrozenValuesAreDetectedWithinTheConfiguredTicks) {
    ASSERT_TRUE(m_hil.start({"--freeze-after-s", "0.5"}));
    ModbusJointConfig config = clientConfig();
    config.frozenTicks = 50;  // the default: a 50 ms stall of the server, not of the client
    ModbusJointDevice device(config);
    ASSERT_TRUE(bringUp(device));
    JointReading reading;
    int otherErrors = 0;
    std::string error;
    const int calls = paced(3000, [&](int) {
        if (!device.read(reading)) {
            error = device.lastError();
            if (contains(error, "values frozen")) {
                return false;
            }
            ++otherErrors;  // a late reply on a busy machine; not what this test is about
        }
        otherErrors += device.write(JointCommand{2.94, 2.94}) ? 0 : 1;
        return true;
    });
    const ModbusJointStats s = device.stats();
    const double sinceStartMs = msSince(m_hil.listeningAt());
    std::printf(
        "[ frozen   ] detected after %d calls, %.0f ms after the server started; server "
        "clock frozen at %u ms; %u unchanged reads; %d other errors: %s\n",
        calls, sinceStartMs, s.serverTimeMs, s.unchangedReads, otherErrors, error.c_str());
    ASSERT_TRUE(contains(error, "values frozen")) << "never detected; last error: " << error;
    EXPECT_TRUE(contains(error, "50 reads")) << error;
    EXPECT_EQ(s.unchangedReads, 50u);  // exactly at the configured ticks, not later
    EXPECT_EQ(s.frozenReads, 1u);      // no false alarm before the freeze
    EXPECT_GE(s.serverTimeMs, 490u);
    EXPECT_LE(s.serverTimeMs, 500u);
    EXPECT_LT(sinceStartMs, 1500.0);
    EXPECT_LE(otherErrors, tolerated(2 * calls));
}

TEST_F(ModbusHil, WatchdogVentsBothValvesWhenTheClientStopsWriting) {
    ASSERT_TRUE(m_hil.start());
    ModbusJointDevice device(clientConfig());  // watchdog 100 ms
    ASSERT_TRUE(bringUp(device));
    JointReading reading;
    int errors = 0;
    paced(400, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{2.94, 2.94}) ? 0 : 1;
        return true;
    });
    ASSERT_LE(errors, tolerated(800)) << device.lastError();
    ASSERT_NEAR(reading.pressureABar, 2.94, 0.05);
    ASSERT_NEAR(reading.pressureBBar, 2.94, 0.05);

    // Reads only, no writes: within 0.5 s the watchdog has vented both muscles.
    const auto t0 = Clock::now();
    double ventedAtMs = -1.0;
    paced(500, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        if (reading.pressureABar < 0.3 && reading.pressureBBar < 0.3) {
            ventedAtMs = msSince(t0);
            return false;
        }
        return true;
    });
    EXPECT_LE(errors, tolerated(800)) << device.lastError();
    EXPECT_GT(ventedAtMs, 90.0) << "vented before the 100 ms timeout";
    EXPECT_GT(ventedAtMs, 0.0) << "p_a " << reading.pressureABar << ", p_b " << reading.pressureBBar
                               << " bar 0.5 s after the last write";
    EXPECT_NE(device.stats().serverStatus & modbusmap::kStatusVented, 0);
    EXPECT_GT(device.stats().ventedReads, 0u);
    std::printf("[ watchdog ] both pressures < 0.3 bar %.0f ms after the last write\n", ventedAtMs);

    // Writing again takes the valves back.
    paced(500, [&](int) {
        errors += device.read(reading) ? 0 : 1;
        errors += device.write(JointCommand{2.94, 2.94}) ? 0 : 1;
        return true;
    });
    EXPECT_LE(errors, tolerated(800) + tolerated(1000)) << device.lastError();
    EXPECT_NEAR(reading.pressureABar, 2.94, 0.1);
    EXPECT_EQ(device.stats().serverStatus & modbusmap::kStatusVented, 0);
    EXPECT_TRUE(contains(m_hil.stderrText(), "watchdog")) << m_hil.stderrText();
}

TEST_F(ModbusHil, DeactivateLeavesP0AndTheNextClientIsServed) {
    ASSERT_TRUE(m_hil.start());
    JointReading reading;
    {
        ModbusJointDevice first(clientConfig());
        ASSERT_TRUE(bringUp(first));
        paced(200, [&](int) {
            first.read(reading);
            first.write(JointCommand{4.0, 1.9});
            return true;
        });
        ASSERT_LE(first.stats().readErrors + first.stats().writeErrors,
                  static_cast<std::uint64_t>(tolerated(400)))
            << first.lastError();
        first.deactivate();  // p0/p0, watchdog off
        // A second activate() on the same object works again.
        ASSERT_TRUE(first.activate(nullptr)) << first.lastError();
        first.deactivate();
    }
    ModbusJointDevice second(clientConfig());
    ASSERT_TRUE(bringUp(second));
    // Reads only: the server holds the p0/p0 of the deactivate() (no watchdog venting).
    paced(400, [&](int) {
        second.read(reading);
        return true;
    });
    EXPECT_LE(second.stats().readErrors, static_cast<std::uint64_t>(tolerated(400)))
        << second.lastError();
    EXPECT_NEAR(reading.pressureABar, 2.94, 0.05);
    EXPECT_NEAR(reading.pressureBBar, 2.94, 0.05);
    EXPECT_EQ(second.stats().serverStatus & modbusmap::kStatusVented, 0);
}

TEST_F(ModbusHil, ASecondClientIsRefusedWhileOneIsConnected) {
    ASSERT_TRUE(m_hil.start());
    ModbusJointDevice first(clientConfig());
    ASSERT_TRUE(bringUp(first));
    ModbusJointDevice second(clientConfig());
    std::string error;
    ASSERT_TRUE(second.configure(&error)) << error;
    EXPECT_FALSE(second.activate(&error));
    EXPECT_TRUE(contains(error, "first read")) << error;
    JointReading reading;
    EXPECT_TRUE(first.read(reading)) << first.lastError();
    EXPECT_TRUE(contains(m_hil.stderrText(), "refused a second client")) << m_hil.stderrText();
}

TEST_F(ModbusHil, ABusyPortExits1NamingIt) {
    ASSERT_TRUE(m_hil.start());
    const RunResult r = runHil({"--port", std::to_string(m_hil.port())});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "127.0.0.1:" + std::to_string(m_hil.port()))) << r.err;
}

TEST(SoftcpmHil, BadArgumentsExit2NamingTheOption) {
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {{}, "--port is required"},
        {{"--port"}, "--port: needs a value"},
        {{"--port", "70000"}, "--port: '70000' is not an integer in 0..65535"},
        {{"--port", "12ab"}, "--port: '12ab' is not an integer in 0..65535"},
        {{"--port", "0", "--delay-ms", "-1"}, "--delay-ms: '-1' is not an integer in 0..60000"},
        {{"--port", "0", "--freeze-after-s", "soon"}, "--freeze-after-s: 'soon' is not a number"},
        {{"--port", "0", "--disturbance", "sine"},
         "--disturbance: 'sine' is not one of none, paper"},
        {{"--port", "0", "--seed", "-3"}, "--seed: '-3' is not an integer"},
        {{"--port", "0", "--bogus", "1"}, "--bogus: unknown option"},
        {{"--port", "0", "--plant", "/nonexistent/plant.json"}, "--plant: "},
    };
    for (const Case& c : cases) {
        const RunResult r = runHil(c.args);
        std::string joined;
        for (const std::string& a : c.args) {
            joined += a + " ";
        }
        EXPECT_EQ(r.exitCode, 2) << joined << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, c.expected))
            << joined << "\nexpected: " << c.expected << "\ngot: " << r.err;
    }
    // A plant file with a bad value names the key and the range.
    const fs::path plant = tempPath("plant.json");
    std::ofstream(plant) << R"({"link_mass_kg": -1})";
    const RunResult r = runHil({"--port", "0", "--plant", plant.string()});
    fs::remove(plant);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--plant")) << r.err;
    EXPECT_TRUE(contains(r.err, "link_mass_kg")) << r.err;
}

TEST(SoftcpmHil, HelpExits0) {
    HilProcess p;
    std::string error;
    ASSERT_TRUE(p.spawn({"--help"}, &error)) << error;
    EXPECT_EQ(p.waitExit(10000ms), 0);
    p.removeFiles();
}

}  // namespace
}  // namespace softcpm
