// softcpm-hil: the simulated joint served over Modbus TCP on 127.0.0.1, for hardware-in-the-loop
// tests of the control station (docs/modbus-hil.md).
#include <pthread.h>
#include <sched.h>
#include <signal.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>

#include "app/HilServer.h"
#include "app/JsonReader.h"
#include "app/Scenario.h"

#ifndef SOFTCPM_VERSION
#define SOFTCPM_VERSION "unknown"
#endif

namespace {

const char* const kUsage =
    "usage: softcpm-hil --port N [options]\n"
    "Serves the simulated joint over Modbus TCP on 127.0.0.1 only, in real time at 1 kHz,\n"
    "until SIGINT or SIGTERM. Register map: docs/modbus-hil.md.\n"
    "  --port N                 TCP port, 0..65535 (0: any free port; the line\n"
    "                           'softcpm-hil listening on 127.0.0.1:PORT' names it)\n"
    "  --plant PLANT.json       plant parameters (as for softcpm-cli run --plant)\n"
    "  --seed S                 noise and disturbance seed, 0..18446744073709551615 (default 1)\n"
    "  --disturbance KIND       none | paper (default none)\n"
    "  --delay-ms D             fault injection: delay every reply by D ms, 0..60000\n"
    "  --freeze-after-s T       fault injection: input registers stop changing after T s of\n"
    "                           simulated time, 0..1000000\n"
    "  --exception-after-s T    fault injection: from T s of simulated time on, reads of the\n"
    "                           input registers get Modbus exception 04, 0..1000000\n"
    "  --fault-bit-after-s T    fault injection: from T s of simulated time on, the status\n"
    "                           word reports a fault (bit 1), 0..1000000\n"
    "  --drop-connection-after-s T  fault injection: after T s of simulated time, close the\n"
    "                           client's connection once, 0..1000000\n"
    "  --realtime-priority P    run the plant and the server at SCHED_FIFO priority P, 1..99,\n"
    "                           where permitted, else at normal priority (stderr says which)\n"
    "  --help                   this text\n"
    "  --version                the version\n"
    "exit codes: 0 stopped by a signal, 1 could not serve (e.g. port in use), 2 bad arguments\n";

std::atomic<softcpm::HilServer*> g_server{nullptr};
int g_realtimePriority = 0;  ///< --realtime-priority; 0: normal scheduling

/// SCHED_FIFO for this thread, inherited by the threads it starts later (the plant loop), or
/// normal priority where that is not permitted (no CAP_SYS_NICE, no rtprio limit): a test
/// server on a loaded machine keeps its 1 kHz when it may, and still runs when it may not.
void applyRealtimePriority() {
    if (g_realtimePriority <= 0) {
        return;
    }
    sched_param param{};
    param.sched_priority = g_realtimePriority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
        std::fprintf(stderr, "softcpm-hil: real-time priority: SCHED_FIFO %d\n",
                     g_realtimePriority);
    } else {
        std::fprintf(stderr,
                     "softcpm-hil: real-time priority: SCHED_FIFO %d refused (%s), "
                     "normal priority\n",
                     g_realtimePriority, std::strerror(rc));
    }
}

extern "C" void onStopSignal(int) {
    softcpm::HilServer* server = g_server.load();
    if (server != nullptr) {
        server->requestStop();
    }
}

/// A refused argument: the message names the option and what it accepts.
struct ArgumentError {
    std::string message;
};

[[noreturn]] void refuse(const std::string& option, const std::string& what) {
    throw ArgumentError{option + ": " + what};
}

long long parseInteger(const std::string& option, const char* text, long long minValue,
                       long long maxValue) {
    const std::string range = std::to_string(minValue) + ".." + std::to_string(maxValue);
    errno = 0;
    char* end = nullptr;
    const long long value = std::strtoll(text, &end, 10);
    if (*text == '\0' || *end != '\0' || errno == ERANGE || value < minValue || value > maxValue) {
        refuse(option, std::string("'") + text + "' is not an integer in " + range);
    }
    return value;
}

double parseNumber(const std::string& option, const char* text, double minValue, double maxValue) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (*text == '\0' || *end != '\0' || !std::isfinite(value) || value < minValue ||
        value > maxValue) {
        char range[64];
        std::snprintf(range, sizeof range, "%g..%g", minValue, maxValue);
        refuse(option, std::string("'") + text + "' is not a number in " + range);
    }
    return value;
}

std::uint64_t parseSeed(const std::string& option, const char* text) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    if (*text == '\0' || *text == '-' || *text == '+' || *end != '\0' || errno == ERANGE) {
        refuse(option, std::string("'") + text + "' is not an integer in 0..18446744073709551615");
    }
    return value;
}

/// Parses the command line into @p config. Throws ArgumentError; returns false for --help.
bool parseArguments(int argc, char* argv[], softcpm::HilServerConfig& config) {
    bool havePort = false;
    std::optional<std::string> plantPath;
    for (int i = 1; i < argc; ++i) {
        const std::string option = argv[i];
        if (option == "--help" || option == "-h") {
            return false;
        }
        if (option.rfind("--", 0) != 0 ||
            (option != "--port" && option != "--plant" && option != "--seed" &&
             option != "--disturbance" && option != "--delay-ms" && option != "--freeze-after-s" &&
             option != "--exception-after-s" && option != "--fault-bit-after-s" &&
             option != "--drop-connection-after-s" && option != "--realtime-priority")) {
            refuse(option, "unknown option (see --help)");
        }
        if (i + 1 >= argc) {
            refuse(option, "needs a value (see --help)");
        }
        const char* value = argv[++i];
        if (option == "--port") {
            config.port = static_cast<int>(parseInteger(option, value, 0, 65535));
            havePort = true;
        } else if (option == "--plant") {
            plantPath = value;
        } else if (option == "--seed") {
            config.joint.seed = parseSeed(option, value);
        } else if (option == "--disturbance") {
            const std::string kind = value;
            if (kind == "none") {
                config.joint.disturbance.kind = softcpm::DisturbanceKind::None;
            } else if (kind == "paper") {
                config.joint.disturbance.kind = softcpm::DisturbanceKind::Paper;
            } else {
                refuse(option, "'" + kind + "' is not one of none, paper");
            }
        } else if (option == "--delay-ms") {
            config.replyDelayMs = static_cast<int>(parseInteger(option, value, 0, 60000));
        } else if (option == "--freeze-after-s") {
            config.freezeAfterS = parseNumber(option, value, 0.0, 1.0e6);
        } else if (option == "--exception-after-s") {
            config.exceptionAfterS = parseNumber(option, value, 0.0, 1.0e6);
        } else if (option == "--fault-bit-after-s") {
            config.faultBitAfterS = parseNumber(option, value, 0.0, 1.0e6);
        } else if (option == "--drop-connection-after-s") {
            config.dropConnectionAfterS = parseNumber(option, value, 0.0, 1.0e6);
        } else if (option == "--realtime-priority") {
            g_realtimePriority = static_cast<int>(parseInteger(option, value, 1, 99));
        }
    }
    if (!havePort) {
        throw ArgumentError{"--port is required: a TCP port in 0..65535 (0: any free port)"};
    }
    if (plantPath) {
        try {
            softcpm::applyPlantFile(QString::fromLocal8Bit(plantPath->c_str()), config.joint.plant);
        } catch (const std::exception& e) {
            refuse("--plant", e.what());
        }
    }
    return true;
}

}  // namespace

int main(int argc, char* argv[]) {
    softcpm::HilServerConfig config;
    // The machine starts at rest, horizontal, with the paper's p0.
    config.joint.initialAngleDeg = 0.0;
    config.joint.nominalPressureBar = 2.94;
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        std::printf("softcpm-hil %s\n", SOFTCPM_VERSION);
        return 0;
    }
    try {
        if (!parseArguments(argc, argv, config)) {
            std::fputs(kUsage, stdout);
            return 0;
        }
    } catch (const ArgumentError& e) {
        std::fprintf(stderr, "softcpm-hil: %s\n(softcpm-hil --help lists the options)\n",
                     e.message.c_str());
        return 2;
    }

    applyRealtimePriority();  // before the server starts its plant thread, which inherits it
    softcpm::HilServer server(config);
    std::string error;
    if (!server.start(&error)) {
        std::fprintf(stderr, "softcpm-hil: %s\n", error.c_str());
        return 1;
    }
    g_server = &server;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    // A client that vanishes mid-reply must not kill the server (libmodbus sends with
    // MSG_NOSIGNAL; this covers any other write).
    signal(SIGPIPE, SIG_IGN);

    std::printf("softcpm-hil listening on 127.0.0.1:%d\n", server.port());
    std::fflush(stdout);

    const bool ok = server.serve(&error);
    g_server = nullptr;
    const softcpm::HilServerStats s = server.stats();
    std::fprintf(stderr,
                 "softcpm-hil: stopped after %llu plant steps, %llu requests, %llu clients "
                 "(%llu refused), %llu watchdog trips, %llu resyncs\n",
                 static_cast<unsigned long long>(s.steps),
                 static_cast<unsigned long long>(s.requests),
                 static_cast<unsigned long long>(s.clientsAccepted),
                 static_cast<unsigned long long>(s.clientsRejected),
                 static_cast<unsigned long long>(s.watchdogTrips),
                 static_cast<unsigned long long>(s.resyncs));
    if (!ok) {
        std::fprintf(stderr, "softcpm-hil: %s\n", error.c_str());
        return 1;
    }
    return 0;
}
