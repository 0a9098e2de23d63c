#pragma once
/// @file HilServer.h
/// The hardware-in-the-loop server behind softcpm-hil: the simulated joint
/// (SimulatedJointDevice) advanced in real time at 1 kHz on its own thread, served over Modbus
/// TCP on 127.0.0.1 with the register map of devices/ModbusRegisterMap.h, so that
/// ModbusJointDevice and the whole control station can be tested against "hardware" that
/// answers late, freezes or disappears. See docs/modbus-hil.md.
///
/// Requests are framed by ModbusTcpFramer and answered by answerModbusRequest(), which follow
/// the Modbus specification (exception codes, quantity limits, MBAP protocol id).
///
/// Two threads: the plant thread (absolute deadlines, never blocks on the network) and the
/// Modbus thread, the caller of serve(). They share only atomics: the plant thread publishes
/// the input registers through a seqlock; the Modbus thread passes the valve commands and the
/// watchdog's deadline as atomic words.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "app/ModbusRequestHandler.h"
#include "app/ModbusTcpFramer.h"
#include "devices/ModbusRegisterMap.h"
#include "devices/SimulatedJointDevice.h"

namespace softcpm {

/// Everything softcpm-hil's command line sets. Plain data.
struct HilServerConfig {
    int port = 1502;  ///< 0..65535 on 127.0.0.1; 0 lets the system pick a free port
    /// The simulated joint; it starts at rest at initialAngleDeg with p0 = nominalPressureBar.
    SimulatedJointConfig joint;
    int replyDelayMs = 0;  ///< fault injection: every reply leaves this late (0..60000)
    /// Fault injection: the input registers (and the sample counter) stop changing once the
    /// simulated time reaches this; the plant itself keeps running.
    std::optional<double> freezeAfterS;
    /// Fault injection: from this simulated time on, every read of the input registers (FC04)
    /// is answered with Modbus exception 04 (server device failure).
    std::optional<double> exceptionAfterS;
    /// Fault injection: from this simulated time on, the status word has the fault bit set.
    std::optional<double> faultBitAfterS;
    /// Fault injection: once this simulated time has passed, the server closes the client's
    /// connection at its next request (once); a reconnecting client is served again.
    std::optional<double> dropConnectionAfterS;
};

/// Live counters. Any thread.
struct HilServerStats {
    std::uint64_t steps = 0;     ///< plant periods run
    std::uint64_t requests = 0;  ///< Modbus requests answered
    std::uint64_t clientsAccepted = 0;
    std::uint64_t clientsRejected = 0;  ///< connections refused because a client was active
    std::uint64_t watchdogTrips = 0;    ///< times the watchdog vented both valves
    std::uint64_t resyncs = 0;          ///< plant thread > 100 ms late: it skipped ahead
    std::uint64_t exceptions = 0;       ///< requests answered with a Modbus exception
    std::uint64_t framesDropped = 0;    ///< frames not answered (not Modbus, no function code)
};

class HilServer {
public:
    /// Copies the config. Nothing runs yet. Main thread.
    explicit HilServer(HilServerConfig config);
    /// Stops the plant thread and closes every socket. Main thread.
    ~HilServer();
    HilServer(const HilServer&) = delete;
    HilServer& operator=(const HilServer&) = delete;

    /// Validates the config, builds and activates the simulated joint, listens on
    /// 127.0.0.1:port and starts the plant thread. False with a reason (e.g. the port is in
    /// use). Main thread, once.
    bool start(std::string* error);

    /// The port actually listened on (after start(); the system's pick when port was 0).
    /// Any thread.
    int port() const noexcept { return m_boundPort; }

    /// Answers Modbus requests, one client at a time, until requestStop(). Returns false with
    /// a reason only on an unexpected socket error. The Modbus thread (the caller).
    bool serve(std::string* error);

    /// Makes serve() return and the plant thread stop. Async-signal-safe (atomics and one
    /// write() to a pipe): call it from a SIGINT/SIGTERM handler. Any thread.
    void requestStop() noexcept;

    HilServerStats stats() const noexcept;

private:
    /// Single-writer seqlock over the input block: the plant thread never waits for the
    /// Modbus thread, and a reader always gets registers of one and the same plant step.
    class InputSnapshot {
    public:
        void store(const modbusmap::InputRegisters& registers) noexcept;  ///< plant thread
        void load(modbusmap::InputRegisters& registers) const noexcept;   ///< Modbus thread

    private:
        std::atomic<std::uint32_t> m_sequence{0};
        std::array<std::atomic<std::uint16_t>, modbusmap::kInputRegisterCount> m_words{};
    };

    void plantLoop() noexcept;
    void publish(const JointReading& reading, std::uint64_t step, bool vented) noexcept;
    void acceptClient();
    void receiveRequests();
    /// Answers the framer's complete frame; false when the connection had to be closed.
    bool answerFrame();
    void noteWrite(int address, int count) noexcept;
    void closeClient(const char* why);
    void shutdown() noexcept;

    HilServerConfig m_config;
    SimulatedJointDevice m_device;

    // Modbus side (Modbus thread only).
    ModbusRegisterImage m_image;
    ModbusTcpFramer m_framer;
    std::array<std::uint8_t, modbustcp::kMaxAduLength> m_reply{};
    bool m_started = false;
    bool m_connectionDropped = false;  ///< the injected drop has happened
    int m_listenSocket = -1;
    int m_clientSocket = -1;
    int m_boundPort = 0;
    int m_wakePipe[2] = {-1, -1};
    std::uint64_t m_loggedTrips = 0;

    // Shared between the threads.
    InputSnapshot m_inputs;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_commanded{false};           ///< a valve write has arrived
    std::atomic<std::uint32_t> m_valveCommands{0};  ///< register a | register b << 16
    /// Steady-clock time at which the watchdog vents: the last valve write plus the timeout
    /// in force at that write. INT64_MAX: no deadline (no valve write yet, or timeout 0).
    std::atomic<std::int64_t> m_ventDeadlineNs{INT64_MAX};
    std::atomic<std::uint16_t> m_watchdogTimeoutMs{modbusmap::kDefaultWatchdogTimeoutMs};

    struct Counters {
        std::atomic<std::uint64_t> steps{0}, requests{0}, accepted{0}, rejected{0};
        std::atomic<std::uint64_t> watchdogTrips{0}, resyncs{0}, exceptions{0}, dropped{0};
    } m_counters;

    std::thread m_plantThread;
};

}  // namespace softcpm
