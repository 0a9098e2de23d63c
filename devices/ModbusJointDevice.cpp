#include "devices/ModbusJointDevice.h"

#include <arpa/inet.h>
#include <modbus/modbus.h>

#include <cerrno>
#include <cmath>
#include <cstdio>

namespace softcpm {

namespace {

using namespace modbusmap;

bool isIpv4(const std::string& host) {
    in_addr address{};
    return inet_pton(AF_INET, host.c_str(), &address) == 1;
}

bool isIpv6(const std::string& host) {
    in6_addr address{};
    return inet_pton(AF_INET6, host.c_str(), &address) == 1;
}

/// libmodbus takes timeouts as seconds + microseconds.
void setTimeout(modbus_t* ctx, double seconds) {
    const auto us = static_cast<long long>(std::llround(seconds * 1e6));
    modbus_set_response_timeout(ctx, static_cast<std::uint32_t>(us / 1000000),
                                static_cast<std::uint32_t>(us % 1000000));
}

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

bool isModbusException(int errnum) noexcept { return errnum >= EMBXILFUN && errnum <= EMBXGTAR; }

bool isBadReply(int errnum) noexcept {
    return errnum == EMBBADCRC || errnum == EMBBADDATA || errnum == EMBBADEXC ||
           errnum == EMBUNKEXC || errnum == EMBMDATA || errnum == EMBBADSLAVE;
}

bool isConnectionLoss(int errnum) noexcept {
    return errnum == ECONNRESET || errnum == EPIPE || errnum == ENOTCONN || errnum == EBADF ||
           errnum == ECONNABORTED || errnum == ECONNREFUSED || errnum == ESHUTDOWN;
}

}  // namespace

ModbusJointDevice::ModbusJointDevice(ModbusJointConfig config) : m_config(std::move(config)) {}

ModbusJointDevice::~ModbusJointDevice() {
    deactivate();
    freeContext();
}

std::string ModbusJointDevice::name() const { return "MODBUS " + endpoint(); }

std::string ModbusJointDevice::endpoint() const {
    const std::string port = std::to_string(m_config.port);
    return isIpv6(m_config.host) ? "[" + m_config.host + "]:" + port : m_config.host + ":" + port;
}

bool ModbusJointDevice::configure(std::string* error) {
    const ModbusJointConfig& c = m_config;
    std::string problem;
    if (c.host.empty()) {
        problem = "host is empty (give the server's IPv4 address, e.g. 127.0.0.1)";
    } else if (!isIpv4(c.host) && !isIpv6(c.host)) {
        problem = "host '" + c.host + "' is not an IPv4 or IPv6 address (e.g. 192.168.0.10, ::1)";
    } else if (c.port < 1 || c.port > 65535) {
        problem = "port " + std::to_string(c.port) + " is outside 1..65535";
    } else if (c.unitId < 0 || c.unitId > 255) {
        problem = "unit id " + std::to_string(c.unitId) + " is outside 0..255";
    } else if (!(c.responseTimeoutS >= 0.0001 && c.responseTimeoutS <= 10.0)) {
        problem =
            "response timeout " + formatNumber(c.responseTimeoutS) + " s is outside 0.0001..10 s";
    } else if (!(c.setupTimeoutS >= 0.001 && c.setupTimeoutS <= 60.0)) {
        problem = "setup timeout " + formatNumber(c.setupTimeoutS) + " s is outside 0.001..60 s";
    } else if (c.frozenTicks < 0 || c.frozenTicks > 1000000) {
        problem =
            "frozen ticks " + std::to_string(c.frozenTicks) + " is outside 0..1000000 (0 disables)";
    } else if (c.watchdogTimeoutMs < 0 || c.watchdogTimeoutMs > 65535) {
        problem = "watchdog timeout " + std::to_string(c.watchdogTimeoutMs) +
                  " ms is outside 0..65535 ms (0 disables)";
    } else if (c.reconnectAttempts < 0 || c.reconnectAttempts > 10) {
        problem = "reconnect attempts " + std::to_string(c.reconnectAttempts) +
                  " is outside 0..10 (0 never reconnects)";
    } else if (!(c.reconnectTimeoutS >= 0.0005 && c.reconnectTimeoutS <= 1.0)) {
        problem =
            "reconnect timeout " + formatNumber(c.reconnectTimeoutS) + " s is outside 0.0005..1 s";
    } else if (!(c.safePressureBar >= 0.0 && c.safePressureBar <= kMaxPressureBar)) {
        problem = "safe pressure " + formatNumber(c.safePressureBar) + " bar is outside 0.." +
                  formatNumber(kMaxPressureBar) + " bar";
    }
    if (!problem.empty()) {
        recordSetupError("configure: " + problem, error);
        return false;
    }
    freeContext();
    if (!createContext(error)) {
        return false;
    }
    m_configured = true;
    return true;
}

bool ModbusJointDevice::createContext(std::string* error) {
    // libmodbus's IPv4 context for an IPv4 address (no name lookup); its protocol-independent
    // one only for an IPv6 address, which getaddrinfo takes as a literal without a lookup.
    m_ctx = isIpv6(m_config.host)
                ? modbus_new_tcp_pi(m_config.host.c_str(), std::to_string(m_config.port).c_str())
                : modbus_new_tcp(m_config.host.c_str(), m_config.port);
    if (m_ctx == nullptr) {
        recordSetupError(
            std::string("configure: cannot create a Modbus TCP context: ") + modbus_strerror(errno),
            error);
        return false;
    }
    modbus_set_slave(m_ctx, m_config.unitId);
    // No separate byte timeout: the response timeout bounds the whole reply, so the worst
    // case of one transaction is known.
    modbus_set_byte_timeout(m_ctx, 0, 0);
    // No automatic reconnection or flush-and-sleep: a lost connection during a session is a
    // fault for the supervisor, and a hidden sleep would stall the loop.
    modbus_set_error_recovery(m_ctx, MODBUS_ERROR_RECOVERY_NONE);
    setTimeout(m_ctx, m_config.responseTimeoutS);
    return true;
}

void ModbusJointDevice::freeContext() noexcept {
    if (m_ctx != nullptr) {
        if (m_connected) {
            modbus_close(m_ctx);
        }
        modbus_free(m_ctx);
        m_ctx = nullptr;
    }
    m_connected = false;
}

bool ModbusJointDevice::activate(std::string* error) {
    if (!m_configured) {
        recordSetupError("activate: configure() has not succeeded", error);
        return false;
    }
    if (m_connected) {
        recordSetupError("activate: already active", error);
        return false;
    }
    if (m_ctx == nullptr && !createContext(error)) {
        return false;
    }
    // The setup transactions may take longer than a control period (a real module's first
    // answer, ARP on a fresh link); the short timeout applies from the first read() on.
    setTimeout(m_ctx, m_config.setupTimeoutS);
    if (modbus_connect(m_ctx) == -1) {
        const int e = errno;
        recordSetupError("activate: cannot connect to Modbus TCP server " + endpoint() + ": " +
                             modbus_strerror(e) +
                             (e == ECONNREFUSED ? " (is softcpm-hil or the module running "
                                                  "and listening on that port?)"
                                                : ""),
                         error);
        freeContext();
        return false;
    }
    m_connected = true;

    const auto fail = [&](const std::string& why) {
        recordSetupError("activate: " + why, error);
        freeContext();
        return false;
    };
    if (modbus_read_input_registers(m_ctx, 0, kInputRegisterCount, m_inputs.data()) !=
        kInputRegisterCount) {
        return fail(std::string("no valid reply to the first read of ") +
                    std::to_string(kInputRegisterCount) +
                    " input registers: " + modbus_strerror(errno));
    }
    const InputValues in = decodeInputs(m_inputs);
    if (in.mapVersion != kMapVersion) {
        return fail("register map version " + std::to_string(in.mapVersion) + ", expected " +
                    std::to_string(kMapVersion) + " (see docs/modbus-hil.md)");
    }
    if ((in.status & kStatusFault) != 0) {
        return fail("the server reports a fault (status word " + std::to_string(in.status) + ")");
    }
    if ((in.status & kStatusReady) == 0) {
        return fail("the server is not ready (status word " + std::to_string(in.status) + ")");
    }
    if (modbus_write_register(m_ctx, kHoldWatchdogTimeoutMs, m_config.watchdogTimeoutMs) != 1) {
        return fail(std::string("cannot set the watchdog timeout: ") + modbus_strerror(errno));
    }
    setTimeout(m_ctx, m_config.responseTimeoutS);

    m_lastCounter = in.sampleCounter;
    m_unchangedReads = 0;
    m_needsFlush = false;
    m_connectionLost = false;
    m_reconnectsInARow = 0;
    m_writeCounter = in.writeCounterEcho;
    m_serverIsSimulation.store((in.status & kStatusSimulated) != 0, std::memory_order_relaxed);
    m_counters.lastSampleCounter.store(in.sampleCounter, std::memory_order_relaxed);
    m_counters.serverTimeMs.store(in.serverTimeMs, std::memory_order_relaxed);
    m_counters.serverStatus.store(in.status, std::memory_order_relaxed);
    return true;
}

bool ModbusJointDevice::read(JointReading& reading) noexcept {
    if (!m_connected) {
        recordError(Operation::Read, ErrorKind::NotActive, 0);
        m_counters.readErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if (!reconnectIfLost(Operation::Read)) {
        m_counters.readErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if (m_needsFlush) {
        // Drop a late reply to an earlier request, if it has arrived; libmodbus would reject
        // it anyway (wrong transaction id), but then this read would fail too.
        modbus_flush(m_ctx);
        m_needsFlush = false;
    }
    const int rc = modbus_read_input_registers(m_ctx, 0, kInputRegisterCount, m_inputs.data());
    if (rc != kInputRegisterCount) {
        recordModbusError(Operation::Read, rc == -1 ? errno : EMBBADDATA);
        m_counters.readErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    const InputValues in = decodeInputs(m_inputs);
    m_counters.serverTimeMs.store(in.serverTimeMs, std::memory_order_relaxed);
    m_counters.serverStatus.store(in.status, std::memory_order_relaxed);
    m_counters.lastSampleCounter.store(in.sampleCounter, std::memory_order_relaxed);

    if (in.sampleCounter == m_lastCounter) {
        ++m_unchangedReads;
    } else {
        m_lastCounter = in.sampleCounter;
        m_unchangedReads = 0;
    }
    m_counters.unchangedReads.store(m_unchangedReads, std::memory_order_relaxed);

    ErrorKind failure = ErrorKind::None;
    if ((in.status & kStatusFault) != 0) {
        failure = ErrorKind::ServerFault;
    } else if ((in.status & kStatusReady) == 0) {
        failure = ErrorKind::ServerNotReady;
    }
    if (failure != ErrorKind::None) {
        recordError(Operation::Read, failure, in.status);
        m_counters.serverFaults.fetch_add(1, std::memory_order_relaxed);
        m_counters.readErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if (m_config.frozenTicks > 0 &&
        m_unchangedReads >= static_cast<std::uint32_t>(m_config.frozenTicks)) {
        recordError(Operation::Read, ErrorKind::Frozen, 0);
        m_counters.frozenReads.fetch_add(1, std::memory_order_relaxed);
        m_counters.readErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if ((in.status & kStatusVented) != 0) {
        // Not a read failure: the pressures show the venting, and the supervisor's pressure
        // and tracking checks act on them. Counted so that a session report can say so.
        m_counters.ventedReads.fetch_add(1, std::memory_order_relaxed);
    }

    reading.angleDeg = in.angleDeg;
    reading.pressureABar = in.pressureABar;
    reading.pressureBBar = in.pressureBBar;
    reading.patientStop = in.patientStop;
    reading.trueAngleDeg = in.trueAngleDeg;
    reading.disturbanceNm = in.disturbanceNm;
    m_counters.reads.fetch_add(1, std::memory_order_relaxed);
    return true;
}

bool ModbusJointDevice::write(const JointCommand& command) noexcept {
    if (!m_connected) {
        recordError(Operation::Write, ErrorKind::NotActive, 0);
        m_counters.writeErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if (!reconnectIfLost(Operation::Write)) {
        m_counters.writeErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    if (m_needsFlush) {
        modbus_flush(m_ctx);
        m_needsFlush = false;
    }
    HoldingValues out;
    out.valveABar = command.pressureABar;
    out.valveBBar = command.pressureBBar;
    out.writeCounter = ++m_writeCounter;
    out.watchdogTimeoutMs = static_cast<std::uint16_t>(m_config.watchdogTimeoutMs);
    encodeHolding(out, m_holding);
    const int rc = modbus_write_registers(m_ctx, 0, kHoldingRegisterCount, m_holding.data());
    if (rc != kHoldingRegisterCount) {
        recordModbusError(Operation::Write, rc == -1 ? errno : EMBBADDATA);
        m_counters.writeErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    m_counters.writes.fetch_add(1, std::memory_order_relaxed);
    return true;
}

void ModbusJointDevice::deactivate() noexcept {
    if (m_connected && m_ctx != nullptr) {
        setTimeout(m_ctx, m_config.setupTimeoutS);
        modbus_flush(m_ctx);
        HoldingValues out;
        out.valveABar = m_config.safePressureBar;
        out.valveBBar = m_config.safePressureBar;
        out.writeCounter = ++m_writeCounter;
        out.watchdogTimeoutMs = m_config.holdSafePressureAfterDeactivate
                                    ? 0
                                    : static_cast<std::uint16_t>(m_config.watchdogTimeoutMs);
        encodeHolding(out, m_holding);
        // A second attempt only when the first got somebody else's (late) reply: the server
        // is answering, just behind. A timeout or a lost connection is not retried.
        for (int attempt = 0; attempt < 2; ++attempt) {
            if (modbus_write_registers(m_ctx, 0, kHoldingRegisterCount, m_holding.data()) ==
                kHoldingRegisterCount) {
                break;
            }
            const int e = errno;
            recordModbusError(Operation::Deactivate, e);
            if (!isBadReply(e)) {
                break;
            }
            modbus_flush(m_ctx);
        }
    }
    freeContext();
}

void ModbusJointDevice::recordError(Operation op, ErrorKind kind, int errnum) noexcept {
    const std::uint64_t packed =
        static_cast<std::uint64_t>(kind) | (static_cast<std::uint64_t>(op) << 8) |
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(errnum)) << 32);
    m_lastError.store(packed, std::memory_order_release);
}

void ModbusJointDevice::recordModbusError(Operation op, int errnum) noexcept {
    ErrorKind kind = ErrorKind::Io;
    if (errnum == ETIMEDOUT) {
        kind = ErrorKind::Timeout;
        m_counters.timeouts.fetch_add(1, std::memory_order_relaxed);
    } else if (isConnectionLoss(errnum)) {
        kind = ErrorKind::ConnectionLost;
        m_counters.connectionErrors.fetch_add(1, std::memory_order_relaxed);
    } else if (isBadReply(errnum)) {
        kind = ErrorKind::BadReply;
        m_counters.badReplies.fetch_add(1, std::memory_order_relaxed);
    } else if (isModbusException(errnum)) {
        kind = ErrorKind::ServerException;
    }
    // After a timeout or a bad reply the real answer may still arrive; drop it next time.
    m_needsFlush = kind == ErrorKind::Timeout || kind == ErrorKind::BadReply;
    if (kind == ErrorKind::ConnectionLost && op != Operation::Deactivate) {
        m_connectionLost = true;
    }
    recordError(op, kind, errnum);
}

bool ModbusJointDevice::reconnectIfLost(Operation op) noexcept {
    if (!m_connectionLost) {
        return true;
    }
    if (m_reconnectsInARow >= m_config.reconnectAttempts) {
        recordError(op, ErrorKind::ConnectionLost, ENOTCONN);
        m_counters.connectionErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    ++m_reconnectsInARow;
    // A fresh socket: libmodbus's connect waits at most the response timeout in force.
    modbus_close(m_ctx);
    setTimeout(m_ctx, m_config.reconnectTimeoutS);
    const int rc = modbus_connect(m_ctx);
    const int e = errno;
    setTimeout(m_ctx, m_config.responseTimeoutS);
    if (rc == -1) {
        recordError(op, ErrorKind::ConnectionLost, e);
        m_counters.connectionErrors.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    m_connectionLost = false;
    m_reconnectsInARow = 0;
    m_needsFlush = false;
    m_counters.reconnects.fetch_add(1, std::memory_order_relaxed);
    return true;
}

void ModbusJointDevice::recordSetupError(const std::string& message, std::string* error) {
    {
        std::lock_guard<std::mutex> lock(m_setupErrorMutex);
        m_setupError = name() + ": " + message;
        if (error != nullptr) {
            *error = m_setupError;
        }
    }
    recordError(Operation::None, ErrorKind::Setup, 0);
}

std::string ModbusJointDevice::lastError() const {
    const std::uint64_t packed = m_lastError.load(std::memory_order_acquire);
    const auto kind = static_cast<ErrorKind>(packed & 0xFF);
    const auto op = static_cast<Operation>((packed >> 8) & 0xFF);
    const auto errnum = static_cast<int>(static_cast<std::uint32_t>(packed >> 32));
    if (kind == ErrorKind::None) {
        return {};
    }
    if (kind == ErrorKind::Setup) {
        std::lock_guard<std::mutex> lock(m_setupErrorMutex);
        return m_setupError;
    }
    std::string text = name() + ": ";
    switch (op) {
        case Operation::Read:
            text += "read: ";
            break;
        case Operation::Write:
            text += "write: ";
            break;
        case Operation::Deactivate:
            text += "deactivate: ";
            break;
        case Operation::None:
            break;
    }
    switch (kind) {
        case ErrorKind::NotActive:
            text += "not connected (activate() has not succeeded, or deactivate() was called)";
            break;
        case ErrorKind::Timeout:
            text += "no reply within " + formatNumber(m_config.responseTimeoutS * 1000.0) +
                    " ms (timeout)";
            break;
        case ErrorKind::ConnectionLost:
            text += std::string("connection lost (") + modbus_strerror(errnum) + ")";
            break;
        case ErrorKind::BadReply:
            text += std::string("bad or out-of-order reply (") + modbus_strerror(errnum) +
                    "), e.g. a late answer to a request that had timed out";
            break;
        case ErrorKind::ServerException:
            text +=
                std::string("the server answered with an exception: ") + modbus_strerror(errnum);
            break;
        case ErrorKind::ServerNotReady:
            text += "the server is not ready (status word " + std::to_string(errnum) + ")";
            break;
        case ErrorKind::ServerFault:
            text += "the server reports a fault (status word " + std::to_string(errnum) + ")";
            break;
        case ErrorKind::Frozen:
            text += "values frozen: the server's sample counter has not changed for " +
                    std::to_string(m_config.frozenTicks) + " reads";
            break;
        case ErrorKind::Io:
            text += modbus_strerror(errnum);
            break;
        case ErrorKind::None:
        case ErrorKind::Setup:
            break;
    }
    return text;
}

FaultKind ModbusJointDevice::lastFailure(FaultDetail& detail) const noexcept {
    const std::uint64_t packed = m_lastError.load(std::memory_order_acquire);
    const auto kind = static_cast<ErrorKind>(packed & 0xFF);
    const auto op = static_cast<Operation>((packed >> 8) & 0xFF);
    const auto errnum = static_cast<int>(static_cast<std::uint32_t>(packed >> 32));
    const char* operation = op == Operation::Read    ? "read"
                            : op == Operation::Write ? "write"
                                                     : "deactivate";
    detail = FaultDetail{};
    setFaultDetailText(detail, operation);
    switch (kind) {
        case ErrorKind::ServerException:
            detail.code = errnum - MODBUS_ENOBASE;  // EMBXILFUN is MODBUS_ENOBASE + 1, ...
            return FaultKind::DeviceModbusException;
        case ErrorKind::Timeout:
            detail.number = m_config.responseTimeoutS * 1000.0;
            return FaultKind::DeviceReplyTimeout;
        case ErrorKind::ConnectionLost:
            detail.code = errnum;
            return FaultKind::DeviceConnectionLost;
        case ErrorKind::ServerFault:
            detail.code = errnum;  // the status word
            return FaultKind::DeviceFaultBit;
        case ErrorKind::ServerNotReady:
            setFaultDetailText(detail, op == Operation::Read ? "read: the server is not ready"
                                                             : "the server is not ready");
            detail.code = errnum;
            return FaultKind::None;
        case ErrorKind::Frozen:
            setFaultDetailText(detail, "read: values frozen (sample counter unchanged)");
            return FaultKind::None;
        case ErrorKind::BadReply:
            setFaultDetailText(detail, op == Operation::Read ? "read: bad or out-of-order reply"
                                                             : "write: bad or out-of-order reply");
            detail.code = errnum;
            return FaultKind::None;
        case ErrorKind::NotActive:
            setFaultDetailText(detail, "not connected");
            return FaultKind::None;
        case ErrorKind::Io:
            detail.code = errnum;
            return FaultKind::None;
        case ErrorKind::None:
        case ErrorKind::Setup:
            break;
    }
    detail = FaultDetail{};
    return FaultKind::None;
}

ModbusJointStats ModbusJointDevice::stats() const noexcept {
    const auto get = [](const auto& a) { return a.load(std::memory_order_relaxed); };
    ModbusJointStats s;
    s.reads = get(m_counters.reads);
    s.writes = get(m_counters.writes);
    s.readErrors = get(m_counters.readErrors);
    s.writeErrors = get(m_counters.writeErrors);
    s.timeouts = get(m_counters.timeouts);
    s.connectionErrors = get(m_counters.connectionErrors);
    s.badReplies = get(m_counters.badReplies);
    s.frozenReads = get(m_counters.frozenReads);
    s.serverFaults = get(m_counters.serverFaults);
    s.ventedReads = get(m_counters.ventedReads);
    s.reconnects = get(m_counters.reconnects);
    s.lastSampleCounter = get(m_counters.lastSampleCounter);
    s.unchangedReads = get(m_counters.unchangedReads);
    s.serverTimeMs = get(m_counters.serverTimeMs);
    s.serverStatus = get(m_counters.serverStatus);
    return s;
}

}  // namespace softcpm
