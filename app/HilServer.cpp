#include "app/HilServer.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>

namespace softcpm {

namespace {

using namespace modbusmap;

constexpr std::uint8_t kReadInputRegisters = 0x04;
using Clock = std::chrono::steady_clock;

std::int64_t nowNs() noexcept {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
}

void log(const char* format, ...) __attribute__((format(printf, 1, 2)));
void log(const char* format, ...) {
    std::fputs("softcpm-hil: ", stderr);
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
    std::fputc('\n', stderr);
}

std::string peerName(int socket) {
    sockaddr_in addr{};
    socklen_t length = sizeof addr;
    if (getpeername(socket, reinterpret_cast<sockaddr*>(&addr), &length) != 0) {
        return "?";
    }
    char text[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
    return std::string(text) + ":" + std::to_string(ntohs(addr.sin_port));
}

}  // namespace

// --- seqlock ---------------------------------------------------------------------------------

void HilServer::InputSnapshot::store(const InputRegisters& registers) noexcept {
    // Odd sequence = write in progress. The release fence orders the odd store before the data.
    const std::uint32_t s = m_sequence.load(std::memory_order_relaxed);
    m_sequence.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (int i = 0; i < kInputRegisterCount; ++i) {
        m_words[i].store(registers[i], std::memory_order_relaxed);
    }
    m_sequence.store(s + 2, std::memory_order_release);
}

void HilServer::InputSnapshot::load(InputRegisters& registers) const noexcept {
    for (;;) {
        const std::uint32_t before = m_sequence.load(std::memory_order_acquire);
        if ((before & 1u) != 0) {
            std::this_thread::yield();
            continue;
        }
        for (int i = 0; i < kInputRegisterCount; ++i) {
            registers[i] = m_words[i].load(std::memory_order_relaxed);
        }
        std::atomic_thread_fence(std::memory_order_acquire);
        if (m_sequence.load(std::memory_order_relaxed) == before) {
            return;
        }
    }
}

// --- lifecycle -------------------------------------------------------------------------------

HilServer::HilServer(HilServerConfig config)
    : m_config(std::move(config)), m_device(m_config.joint) {}

HilServer::~HilServer() { shutdown(); }

bool HilServer::start(std::string* error) {
    const auto fail = [&](const std::string& message) {
        if (error != nullptr) {
            *error = message;
        }
        shutdown();
        return false;
    };
    if (m_config.port < 0 || m_config.port > 65535) {
        return fail("port " + std::to_string(m_config.port) + " is outside 0..65535");
    }
    if (m_config.replyDelayMs < 0 || m_config.replyDelayMs > 60000) {
        return fail("reply delay " + std::to_string(m_config.replyDelayMs) +
                    " ms is outside 0..60000 ms");
    }
    for (const auto& [time, what] : {std::pair{m_config.freezeAfterS, "freeze"},
                                     std::pair{m_config.exceptionAfterS, "exception"},
                                     std::pair{m_config.faultBitAfterS, "fault bit"},
                                     std::pair{m_config.dropConnectionAfterS, "drop"}}) {
        if (time && !(*time >= 0.0 && std::isfinite(*time))) {
            return fail(std::string(what) + " time must be a finite number of seconds >= 0");
        }
    }
    std::string why;
    if (!m_device.configure(&why) || !m_device.activate(&why)) {
        return fail("cannot start the simulated joint: " + why);
    }

    if (pipe2(m_wakePipe, O_CLOEXEC | O_NONBLOCK) != 0) {
        return fail(std::string("pipe: ") + std::strerror(errno));
    }
    // Loopback only: the simulator must never be reachable from another machine, where it
    // could be mistaken for the real joint.
    const auto socketFailure = [&](const char* what) {
        return fail("cannot listen on 127.0.0.1:" + std::to_string(m_config.port) + ": " + what +
                    ": " + std::strerror(errno));
    };
    m_listenSocket = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (m_listenSocket < 0) {
        return socketFailure("socket");
    }
    const int on = 1;
    setsockopt(m_listenSocket, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(m_config.port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(m_listenSocket, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
        return socketFailure("bind");
    }
    // A normal backlog: clients that connect while another is served queue up and are then
    // accepted (and refused with a clear close) instead of timing out in SYN retries.
    if (::listen(m_listenSocket, SOMAXCONN) != 0) {
        return socketFailure("listen");
    }
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    if (getsockname(m_listenSocket, reinterpret_cast<sockaddr*>(&bound), &length) != 0 ||
        bound.sin_family != AF_INET || ntohl(bound.sin_addr.s_addr) != INADDR_LOOPBACK) {
        return fail("the listening socket is not bound to 127.0.0.1; refusing to serve");
    }
    m_boundPort = ntohs(bound.sin_port);

    // Holding registers read back what is in force before any client writes: the initial
    // holding commands and the default watchdog.
    const PlantState& initial = m_device.plant()->state();
    m_image.holding[kHoldValveA] = pressureToRegister(initial.commandABar);
    m_image.holding[kHoldValveB] = pressureToRegister(initial.commandBBar);
    m_image.holding[kHoldWatchdogTimeoutMs] = kDefaultWatchdogTimeoutMs;

    // The first image is published before anyone can connect, so the first read sees "ready".
    JointReading reading;
    m_device.read(reading);
    publish(reading, 0, false);
    m_plantThread = std::thread([this] { plantLoop(); });
    m_started = true;
    return true;
}

void HilServer::requestStop() noexcept {
    m_stop.store(true, std::memory_order_release);
    if (m_wakePipe[1] >= 0) {
        const char byte = 1;
        [[maybe_unused]] const ssize_t n = ::write(m_wakePipe[1], &byte, 1);
    }
}

void HilServer::shutdown() noexcept {
    m_stop.store(true, std::memory_order_release);
    if (m_plantThread.joinable()) {
        m_plantThread.join();
    }
    if (m_clientSocket >= 0) {
        ::close(m_clientSocket);
        m_clientSocket = -1;
    }
    m_started = false;
    if (m_listenSocket >= 0) {
        ::close(m_listenSocket);
        m_listenSocket = -1;
    }
    for (int& fd : m_wakePipe) {
        if (fd >= 0) {
            ::close(fd);
            fd = -1;
        }
    }
    m_device.deactivate();
}

HilServerStats HilServer::stats() const noexcept {
    HilServerStats s;
    s.steps = m_counters.steps.load(std::memory_order_relaxed);
    s.requests = m_counters.requests.load(std::memory_order_relaxed);
    s.clientsAccepted = m_counters.accepted.load(std::memory_order_relaxed);
    s.clientsRejected = m_counters.rejected.load(std::memory_order_relaxed);
    s.watchdogTrips = m_counters.watchdogTrips.load(std::memory_order_relaxed);
    s.resyncs = m_counters.resyncs.load(std::memory_order_relaxed);
    s.exceptions = m_counters.exceptions.load(std::memory_order_relaxed);
    s.framesDropped = m_counters.dropped.load(std::memory_order_relaxed);
    return s;
}

// --- plant thread ----------------------------------------------------------------------------

void HilServer::plantLoop() noexcept {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(m_config.joint.samplePeriodS));
    constexpr auto kResyncAfter = std::chrono::milliseconds(100);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double freezeAt =
        m_config.freezeAfterS ? *m_config.freezeAfterS : std::numeric_limits<double>::infinity();
    JointReading reading;
    std::uint64_t step = 0;
    bool vented = false;
    auto next = Clock::now();
    while (!m_stop.load(std::memory_order_acquire)) {
        // Absolute deadlines: the plant keeps real time however long one step took.
        next += period;
        std::this_thread::sleep_until(next);
        const auto now = Clock::now();
        if (now - next > kResyncAfter) {
            // Suspended or starved: skip ahead instead of racing through the backlog.
            next = now;
            m_counters.resyncs.fetch_add(1, std::memory_order_relaxed);
        }

        // NaN keeps the plant's current command: until the first valve write, the valves hold
        // the joint at rest where activate() put it.
        JointCommand command{nan, nan};
        if (m_commanded.load(std::memory_order_acquire)) {
            const std::uint32_t packed = m_valveCommands.load(std::memory_order_relaxed);
            command.pressureABar = registerToPressure(static_cast<std::uint16_t>(packed));
            command.pressureBBar = registerToPressure(static_cast<std::uint16_t>(packed >> 16));
            const std::int64_t deadlineNs = m_ventDeadlineNs.load(std::memory_order_relaxed);
            const std::int64_t tNs =
                std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch())
                    .count();
            const bool expired = tNs > deadlineNs;
            if (expired) {
                // The client has gone quiet: vent both muscles (0 bar gauge), as a real
                // remote-I/O module's output watchdog would set its fail-safe values.
                command = JointCommand{0.0, 0.0};
                if (!vented) {
                    m_counters.watchdogTrips.fetch_add(1, std::memory_order_relaxed);
                }
            }
            vented = expired;
        }
        m_device.write(command);  // advances the plant by one period
        m_device.read(reading);
        ++step;
        m_counters.steps.store(step, std::memory_order_relaxed);
        if (m_device.plant()->state().timeS < freezeAt) {
            publish(reading, step, vented);
        }
    }
}

void HilServer::publish(const JointReading& reading, std::uint64_t step, bool vented) noexcept {
    const PlantState& state = m_device.plant()->state();
    InputValues v;
    v.angleDeg = reading.angleDeg;
    v.pressureABar = reading.pressureABar;
    v.pressureBBar = reading.pressureBBar;
    v.patientStop = reading.patientStop;
    v.sampleCounter = static_cast<std::uint16_t>(step);
    const bool finite = std::isfinite(reading.angleDeg) && std::isfinite(reading.pressureABar) &&
                        std::isfinite(reading.pressureBBar);
    const bool injectedFault = m_config.faultBitAfterS && state.timeS >= *m_config.faultBitAfterS;
    v.status = static_cast<std::uint16_t>(
        kStatusSimulated | (finite ? kStatusReady : kStatusFault) |
        (injectedFault ? kStatusFault : 0) | (vented ? kStatusVented : 0));
    v.serverTimeMs = static_cast<std::uint32_t>(std::llround(state.timeS * 1000.0));
    v.appliedValveABar = state.commandABar;
    v.appliedValveBBar = state.commandBBar;
    v.trueAngleDeg = reading.trueAngleDeg;
    v.disturbanceNm = reading.disturbanceNm;
    InputRegisters registers{};
    encodeInputs(v, registers);
    m_inputs.store(registers);
}

// --- Modbus thread ---------------------------------------------------------------------------

bool HilServer::serve(std::string* error) {
    if (!m_started) {
        if (error != nullptr) {
            *error = "serve() before a successful start()";
        }
        return false;
    }
    bool ok = true;
    while (!m_stop.load(std::memory_order_acquire)) {
        fd_set readable;
        FD_ZERO(&readable);
        FD_SET(m_listenSocket, &readable);
        FD_SET(m_wakePipe[0], &readable);
        int highest = std::max(m_listenSocket, m_wakePipe[0]);
        if (m_clientSocket >= 0) {
            FD_SET(m_clientSocket, &readable);
            highest = std::max(highest, m_clientSocket);
        }
        // The timeout only paces the log of watchdog trips; requests wake select at once.
        timeval timeout{0, 100000};
        const int rc = select(highest + 1, &readable, nullptr, nullptr, &timeout);
        if (rc < 0) {
            if (errno == EINTR) {
                continue;
            }
            if (error != nullptr) {
                *error = std::string("select: ") + std::strerror(errno);
            }
            ok = false;
            break;
        }
        const std::uint64_t trips = m_counters.watchdogTrips.load(std::memory_order_relaxed);
        if (trips != m_loggedTrips) {
            m_loggedTrips = trips;
            log("watchdog: no valve write for %u ms, both valves vented (trip %llu)",
                static_cast<unsigned>(m_watchdogTimeoutMs.load(std::memory_order_relaxed)),
                static_cast<unsigned long long>(trips));
        }
        if (rc == 0) {
            continue;
        }
        if (FD_ISSET(m_wakePipe[0], &readable)) {
            break;
        }
        if (m_clientSocket >= 0 && FD_ISSET(m_clientSocket, &readable)) {
            receiveRequests();
        }
        if (FD_ISSET(m_listenSocket, &readable)) {
            acceptClient();
        }
    }
    if (m_clientSocket >= 0) {
        closeClient("server stopping");
    }
    return ok;
}

void HilServer::acceptClient() {
    if (m_clientSocket >= 0) {
        // One client at a time: a second control station must not share the joint. Accept
        // and close at once so that it sees a clear failure instead of silent timeouts.
        const int s = accept4(m_listenSocket, nullptr, nullptr, SOCK_CLOEXEC);
        if (s >= 0) {
            log("refused a second client %s: %s is connected", peerName(s).c_str(),
                peerName(m_clientSocket).c_str());
            ::close(s);
            m_counters.rejected.fetch_add(1, std::memory_order_relaxed);
        }
        return;
    }
    const int s = accept4(m_listenSocket, nullptr, nullptr, SOCK_CLOEXEC);
    if (s < 0) {
        log("accept: %s", std::strerror(errno));
        return;
    }
    // Replies are small single segments: do not let Nagle hold one back.
    const int on = 1;
    setsockopt(s, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
    m_clientSocket = s;
    m_counters.accepted.fetch_add(1, std::memory_order_relaxed);
    log("client %s connected", peerName(s).c_str());
}

void HilServer::closeClient(const char* why) {
    log("client %s disconnected (%s)", peerName(m_clientSocket).c_str(), why);
    ::close(m_clientSocket);
    m_clientSocket = -1;
    m_framer.next();  // a partial frame of the old client must not prefix the next one's
}

void HilServer::receiveRequests() {
    std::array<std::uint8_t, 4096> received;
    const ssize_t n = ::recv(m_clientSocket, received.data(), received.size(), MSG_DONTWAIT);
    if (n == 0) {
        closeClient(m_framer.midFrame() ? "closed by the client in the middle of a frame"
                                        : "closed by the client");
        return;
    }
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
            return;
        }
        closeClient(errno == ECONNRESET ? "closed by the client" : std::strerror(errno));
        return;
    }
    // Several requests may arrive in one segment (a pipelining client): each gets its reply,
    // in order.
    std::size_t used = 0;
    while (used < static_cast<std::size_t>(n)) {
        used += m_framer.consume(received.data() + used, static_cast<std::size_t>(n) - used);
        if (!m_framer.frameReady()) {
            break;
        }
        if (!answerFrame()) {
            return;
        }
        m_framer.next();
    }
}

bool HilServer::answerFrame() {
    if (m_config.replyDelayMs > 0) {
        // Waiting on the wake-up pipe rather than sleeping keeps SIGTERM prompt even with a
        // long delay and a backlog of requests.
        pollfd wake{m_wakePipe[0], POLLIN, 0};
        const int woken = ::poll(&wake, 1, m_config.replyDelayMs);
        if (woken != 0 || m_stop.load(std::memory_order_acquire)) {
            return false;  // stopping (the pipe, or EINTR from the signal): serve() sees it next
        }
    }
    // The freshest complete plant step, taken after the delay as a slow module would.
    m_inputs.load(m_image.inputs);
    m_image.inputs[kInWriteCounterEcho] = m_image.holding[kHoldWriteCounter];
    const ModbusTcpFrame& frame = m_framer.frame();
    const double serverTimeS =
        joinWords(m_image.inputs[kInServerTimeHigh], m_image.inputs[kInServerTimeLow]) * 1e-3;
    if (m_config.dropConnectionAfterS && !m_connectionDropped &&
        serverTimeS >= *m_config.dropConnectionAfterS) {
        m_connectionDropped = true;
        closeClient("fault injection: connection dropped");
        return false;
    }
    const bool failReads = m_config.exceptionAfterS && serverTimeS >= *m_config.exceptionAfterS &&
                           frame.protocolId == 0 && frame.pduLength >= 1 &&
                           frame.pdu[0] == kReadInputRegisters;
    const ModbusAnswer answer =
        failReads ? modbusExceptionReply(frame, modbusexception::kServerDeviceFailure, m_reply)
                  : answerModbusRequest(frame, m_image, m_reply);
    if (answer.dropped != nullptr) {
        m_counters.dropped.fetch_add(1, std::memory_order_relaxed);
        log("dropped a frame from %s: %s", peerName(m_clientSocket).c_str(), answer.dropped);
        return true;
    }
    if (answer.exception != 0) {
        m_counters.exceptions.fetch_add(1, std::memory_order_relaxed);
    }
    std::size_t sent = 0;
    while (sent < static_cast<std::size_t>(answer.replyLength)) {
        const ssize_t n = ::send(m_clientSocket, m_reply.data() + sent,
                                 static_cast<std::size_t>(answer.replyLength) - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            closeClient(n < 0 ? std::strerror(errno) : "send returned 0");
            return false;
        }
        sent += static_cast<std::size_t>(n);
    }
    m_counters.requests.fetch_add(1, std::memory_order_relaxed);
    noteWrite(answer.writeAddress, answer.writeCount);
    return true;
}

void HilServer::noteWrite(int address, int count) noexcept {
    if (count == 0) {
        return;
    }
    const auto covers = [&](int reg) { return reg >= address && reg < address + count; };
    const std::uint16_t* holding = m_image.holding.data();
    if (covers(kHoldWatchdogTimeoutMs)) {
        m_watchdogTimeoutMs.store(holding[kHoldWatchdogTimeoutMs], std::memory_order_relaxed);
    }
    if (covers(kHoldValveA) || covers(kHoldValveB)) {
        // Only a valve write moves the watchdog's deadline, with the timeout in force now:
        // setting the timeout alone (as activate() does) neither arms it before the control
        // loop runs nor cancels a deadline a vanished client left behind.
        const std::uint16_t timeoutMs = holding[kHoldWatchdogTimeoutMs];
        m_valveCommands.store(
            std::uint32_t{holding[kHoldValveA]} | (std::uint32_t{holding[kHoldValveB]} << 16),
            std::memory_order_relaxed);
        m_ventDeadlineNs.store(timeoutMs == 0 ? INT64_MAX : nowNs() + timeoutMs * 1000000LL,
                               std::memory_order_relaxed);
        m_commanded.store(true, std::memory_order_release);
    }
}

}  // namespace softcpm
