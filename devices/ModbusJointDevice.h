#pragma once
/// @file ModbusJointDevice.h
/// The joint behind a Modbus TCP server that speaks the map of ModbusRegisterMap.h: the
/// softcpm-hil simulator or a real remote-I/O module (docs/modbus-hil.md). One "read input
/// registers" request per read(), one "write multiple registers" request per write(), each
/// bounded by a short response timeout so that a slow or dead server costs the 1 kHz loop at
/// most one timeout and shows up as a failed read or write, never as a hang.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "devices/JointDevice.h"
#include "devices/ModbusRegisterMap.h"

// libmodbus's context, declared here so that users of this header need not see libmodbus.
typedef struct _modbus modbus_t;

namespace softcpm {

/// Where the server is and how strictly it is watched. Plain data.
struct ModbusJointConfig {
    std::string host = "127.0.0.1";  ///< IPv4 or IPv6 address of the server (no name lookup)
    int port = 502;                  ///< 1..65535; 502 is the Modbus TCP standard port
    int unitId = 255;                ///< MBAP unit identifier (255: "not a gateway" in TCP)
    /// A reply slower than this is a timeout. At 1 kHz one transaction must fit in a period;
    /// 5 ms tolerates a few late replies without letting a dead server stall the loop.
    double responseTimeoutS = 0.005;
    /// For connecting and for the transactions of activate() and deactivate(), which run off
    /// the loop and must not fail merely because a real module answers its first request late.
    double setupTimeoutS = 1.0;
    /// read() fails with "values frozen" when the server's sample counter stays the same over
    /// this many consecutive reads after the one that last saw it change. 0 disables. At 1 kHz
    /// against a 1 kHz server two reads within one server period see the same counter now and
    /// then, so this must be well above 1; 50 reads = 50 ms.
    int frozenTicks = 50;
    /// Written to the server with every write(): the server vents both valves when no valve
    /// command arrives within it. 0 disables the server's watchdog (not recommended).
    int watchdogTimeoutMs = modbusmap::kDefaultWatchdogTimeoutMs;
    /// p0: deactivate() writes it to both valves (equalised muscles keep the joint stiff, like
    /// SimulatedJointDevice's safe state).
    double safePressureBar = 2.94;
    /// true: the final write of deactivate() also disables the server's watchdog, so the server
    /// keeps p0/p0 after the client has gone. false: the watchdog stays armed and vents both
    /// valves one timeout after the client has gone.
    bool holdSafePressureAfterDeactivate = true;
    /// After a lost connection, each following read()/write() first tries to connect again,
    /// at most this many calls in a row (0: never); a success resets the count. Two attempts
    /// fit in the supervisor's three failed reads, so a server that drops the connection is
    /// back before the session faults, and a server that is gone costs two short attempts.
    int reconnectAttempts = 2;
    /// One reconnect attempt (a TCP connect) may take this long. A call that reconnects takes
    /// up to reconnectTimeoutS + responseTimeoutS, which must stay inside the supervisor's
    /// device timeout (10 ms by default): 3 ms + 5 ms.
    double reconnectTimeoutS = 0.003;
};

/// Counters since construction; a snapshot of relaxed atomics, so any thread may take one.
struct ModbusJointStats {
    std::uint64_t reads = 0;              ///< successful read() calls
    std::uint64_t writes = 0;             ///< successful write() calls
    std::uint64_t readErrors = 0;         ///< failed read() calls, every cause
    std::uint64_t writeErrors = 0;        ///< failed write() calls, every cause
    std::uint64_t timeouts = 0;           ///< of those: no reply within the response timeout
    std::uint64_t connectionErrors = 0;   ///< of those: connection reset, closed or broken
    std::uint64_t badReplies = 0;         ///< of those: mismatched or malformed replies
    std::uint64_t frozenReads = 0;        ///< of those: sample counter did not move
    std::uint64_t serverFaults = 0;       ///< of those: server not ready or reporting a fault
    std::uint64_t ventedReads = 0;        ///< successful reads with the server's vented bit set
    std::uint64_t reconnects = 0;         ///< lost connections connected again by read()/write()
    std::uint16_t lastSampleCounter = 0;  ///< the server's sample counter at the last reply
    std::uint32_t unchangedReads = 0;     ///< consecutive replies with that same counter
    std::uint32_t serverTimeMs = 0;       ///< the server's clock at the last reply
    std::uint16_t serverStatus = 0;       ///< the status word at the last reply
};

class ModbusJointDevice final : public JointDevice {
public:
    explicit ModbusJointDevice(ModbusJointConfig config);
    ~ModbusJointDevice() override;
    ModbusJointDevice(const ModbusJointDevice&) = delete;
    ModbusJointDevice& operator=(const ModbusJointDevice&) = delete;

    /// "MODBUS host:port" ("MODBUS [::1]:1502" for IPv6). Any thread.
    std::string name() const override;
    /// True once activate() has found a server that flags itself as a simulator (softcpm-hil);
    /// a real module never sets that bit, so hardware is never shown as a simulation. Any thread.
    bool isSimulation() const noexcept override {
        return m_serverIsSimulation.load(std::memory_order_relaxed);
    }

    /// Validates the config (port, host, timeouts, ranges) and creates the libmodbus context.
    /// Off the loop.
    bool configure(std::string* error) override;
    /// Connects, reads the input block once to check the map version and the ready/fault bits,
    /// and sets the server's watchdog timeout. Writes no valve command: the server keeps its
    /// outputs until the first write(). Off the loop; not concurrently with read()/write().
    bool activate(std::string* error) override;
    /// One read of the whole input block. False (reading unchanged) on a timeout, a lost
    /// connection, a bad reply, a server that is not ready or reports a fault, or frozen
    /// values; lastError() says which. Never allocates. Control thread.
    bool read(JointReading& reading) noexcept override;
    /// One write of both valve commands, the write counter and the watchdog timeout. A NaN
    /// command keeps that valve's previous command. False on any error. Never allocates.
    /// Control thread.
    bool write(const JointCommand& command) noexcept override;
    /// If connected, writes safePressureBar to both valves (see
    /// holdSafePressureAfterDeactivate), then closes the connection and frees the context.
    /// activate() may follow again. Off the loop; not concurrently with read()/write().
    void deactivate() noexcept override;

    /// The most recent error, e.g. "MODBUS 127.0.0.1:1502: read: no reply within 5 ms
    /// (timeout)"; empty if none yet. Kept until the next error. Off the loop (allocates);
    /// safe while the control thread runs.
    std::string lastError() const;
    /// The last error as a cause: DeviceModbusException (code: the exception code),
    /// DeviceReplyTimeout (number: the timeout in ms), DeviceConnectionLost (code: errno) or
    /// DeviceFaultBit (code: the status word), with the operation ("read", "write") as text.
    /// Other errors (bad reply, frozen values, not ready) return None with the problem in
    /// words in @p detail. Control thread (any thread may call it); no allocation.
    FaultKind lastFailure(FaultDetail& detail) const noexcept override;
    /// Counters and the last server state. Any thread.
    ModbusJointStats stats() const noexcept;
    const ModbusJointConfig& config() const noexcept { return m_config; }

private:
    /// Why the last call failed; packed with the operation and errno into one atomic word so
    /// that the control thread records an error without allocating or locking.
    enum class ErrorKind : std::uint8_t {
        None,
        Setup,      ///< configure()/activate(): the text is in m_setupError
        NotActive,  ///< read()/write() before activate() or after deactivate()
        Timeout,
        ConnectionLost,
        BadReply,
        ServerException,  ///< the server answered with a Modbus exception
        ServerNotReady,
        ServerFault,
        Frozen,
        Io,  ///< any other errno
    };
    enum class Operation : std::uint8_t { None, Read, Write, Deactivate };

    void recordError(Operation op, ErrorKind kind, int errnum) noexcept;
    /// After a lost connection: one bounded connect attempt (reconnectTimeoutS), if attempts
    /// are left. False (error recorded) when the connection is still lost. Control thread.
    bool reconnectIfLost(Operation op) noexcept;
    /// Classifies errno after a failed libmodbus call, counts it and records it.
    void recordModbusError(Operation op, int errnum) noexcept;
    void recordSetupError(const std::string& message, std::string* error);
    void freeContext() noexcept;
    bool createContext(std::string* error);
    std::string endpoint() const;

    ModbusJointConfig m_config;
    bool m_configured = false;
    modbus_t* m_ctx = nullptr;
    bool m_connected = false;
    bool m_needsFlush = false;      ///< a reply may still be on its way: drop it before the next
    bool m_connectionLost = false;  ///< the last call lost the connection
    int m_reconnectsInARow = 0;     ///< failed reconnect attempts since the loss

    // Control-thread state: preallocated so read()/write() never allocate.
    modbusmap::InputRegisters m_inputs{};
    modbusmap::HoldingRegisters m_holding{};
    std::uint16_t m_writeCounter = 0;
    std::uint16_t m_lastCounter = 0;
    std::uint32_t m_unchangedReads = 0;

    std::atomic<bool> m_serverIsSimulation{false};
    std::atomic<std::uint64_t> m_lastError{0};
    mutable std::mutex m_setupErrorMutex;  ///< off the loop only
    std::string m_setupError;

    struct Counters {
        std::atomic<std::uint64_t> reads{0}, writes{0}, readErrors{0}, writeErrors{0};
        std::atomic<std::uint64_t> timeouts{0}, connectionErrors{0}, badReplies{0};
        std::atomic<std::uint64_t> frozenReads{0}, serverFaults{0}, ventedReads{0}, reconnects{0};
        std::atomic<std::uint16_t> lastSampleCounter{0};
        std::atomic<std::uint32_t> unchangedReads{0};
        std::atomic<std::uint32_t> serverTimeMs{0};
        std::atomic<std::uint16_t> serverStatus{0};
    } m_counters;
};

}  // namespace softcpm
