#include "app/ModbusRequestHandler.h"

namespace softcpm {

namespace {

using namespace modbusmap;
using namespace modbusexception;

constexpr std::uint8_t kReadHoldingRegisters = 0x03;
constexpr std::uint8_t kReadInputRegisters = 0x04;
constexpr std::uint8_t kWriteSingleRegister = 0x06;
constexpr std::uint8_t kWriteMultipleRegisters = 0x10;
constexpr std::uint8_t kReadWriteMultipleRegisters = 0x17;
constexpr std::uint8_t kExceptionFlag = 0x80;

// Quantity limits of the specification (sections 6.3, 6.4, 6.12, 6.17).
constexpr int kMaxReadQuantity = 125;
constexpr int kMaxWriteQuantity = 123;
constexpr int kMaxReadWriteWriteQuantity = 121;

int word(const std::uint8_t* p) noexcept { return (p[0] << 8) | p[1]; }

/// Builds replies into the caller's buffer: MBAP header first, then the PDU.
class ReplyWriter {
public:
    ReplyWriter(const ModbusTcpFrame& frame,
                std::array<std::uint8_t, modbustcp::kMaxAduLength>& reply) noexcept
        : m_frame(frame), m_reply(reply) {}

    ModbusAnswer exception(std::uint8_t code) noexcept {
        // OR, not add: a request code >= 0x80 must not wrap into a normal function code.
        put(static_cast<std::uint8_t>(m_frame.pdu[0] | kExceptionFlag));
        put(code);
        ModbusAnswer answer = finish();
        answer.exception = code;
        return answer;
    }
    void put(std::uint8_t byte) noexcept { m_reply[modbustcp::kMbapLength + m_pdu++] = byte; }
    void putWord(int value) noexcept {
        put(static_cast<std::uint8_t>(value >> 8));
        put(static_cast<std::uint8_t>(value));
    }
    ModbusAnswer finish() noexcept {
        const int length = m_pdu + 1;  // unit id + PDU
        m_reply[0] = static_cast<std::uint8_t>(m_frame.transactionId >> 8);
        m_reply[1] = static_cast<std::uint8_t>(m_frame.transactionId);
        m_reply[2] = 0;
        m_reply[3] = 0;
        m_reply[4] = static_cast<std::uint8_t>(length >> 8);
        m_reply[5] = static_cast<std::uint8_t>(length);
        m_reply[6] = m_frame.unitId;
        ModbusAnswer answer;
        answer.replyLength = modbustcp::kMbapLength + m_pdu;
        return answer;
    }

private:
    const ModbusTcpFrame& m_frame;
    std::array<std::uint8_t, modbustcp::kMaxAduLength>& m_reply;
    int m_pdu = 0;
};

template <std::size_t N>
ModbusAnswer readRegisters(const ModbusTcpFrame& frame, const std::array<std::uint16_t, N>& table,
                           ReplyWriter& out) noexcept {
    if (frame.truncated || frame.pduLength != 5) {
        return out.exception(kIllegalDataValue);
    }
    const int address = word(&frame.pdu[1]);
    const int quantity = word(&frame.pdu[3]);
    if (quantity < 1 || quantity > kMaxReadQuantity) {
        return out.exception(kIllegalDataValue);
    }
    if (address + quantity > static_cast<int>(N)) {
        return out.exception(kIllegalDataAddress);
    }
    out.put(frame.pdu[0]);
    out.put(static_cast<std::uint8_t>(2 * quantity));
    for (int i = 0; i < quantity; ++i) {
        out.putWord(table[address + i]);
    }
    return out.finish();
}

ModbusAnswer writeSingle(const ModbusTcpFrame& frame, ModbusRegisterImage& image,
                         ReplyWriter& out) noexcept {
    if (frame.truncated || frame.pduLength != 5) {
        return out.exception(kIllegalDataValue);
    }
    const int address = word(&frame.pdu[1]);
    if (address >= kHoldingRegisterCount) {
        return out.exception(kIllegalDataAddress);
    }
    image.holding[address] = static_cast<std::uint16_t>(word(&frame.pdu[3]));
    for (int i = 0; i < 5; ++i) {
        out.put(frame.pdu[i]);  // the reply echoes the request
    }
    ModbusAnswer answer = out.finish();
    answer.writeAddress = address;
    answer.writeCount = 1;
    return answer;
}

/// Validates a block write at @p at (address, quantity, byte count, then the values) in the
/// PDU; 0 when it is well formed, else the exception code.
std::uint8_t checkBlockWrite(const ModbusTcpFrame& frame, int at, int maxQuantity) noexcept {
    if (frame.truncated || frame.pduLength < at + 5) {
        return kIllegalDataValue;
    }
    const int quantity = word(&frame.pdu[at + 2]);
    const int byteCount = frame.pdu[at + 4];
    if (quantity < 1 || quantity > maxQuantity || byteCount != 2 * quantity ||
        frame.pduLength != at + 5 + byteCount) {
        return kIllegalDataValue;
    }
    return 0;
}

void storeBlock(const ModbusTcpFrame& frame, int at, ModbusRegisterImage& image) noexcept {
    const int address = word(&frame.pdu[at]);
    const int quantity = word(&frame.pdu[at + 2]);
    for (int i = 0; i < quantity; ++i) {
        image.holding[address + i] = static_cast<std::uint16_t>(word(&frame.pdu[at + 5 + 2 * i]));
    }
}

ModbusAnswer writeMultiple(const ModbusTcpFrame& frame, ModbusRegisterImage& image,
                           ReplyWriter& out) noexcept {
    if (const std::uint8_t code = checkBlockWrite(frame, 1, kMaxWriteQuantity); code != 0) {
        return out.exception(code);
    }
    const int address = word(&frame.pdu[1]);
    const int quantity = word(&frame.pdu[3]);
    if (address + quantity > kHoldingRegisterCount) {
        return out.exception(kIllegalDataAddress);
    }
    storeBlock(frame, 1, image);
    for (int i = 0; i < 5; ++i) {
        out.put(frame.pdu[i]);  // function, address, quantity
    }
    ModbusAnswer answer = out.finish();
    answer.writeAddress = address;
    answer.writeCount = quantity;
    return answer;
}

ModbusAnswer readWriteMultiple(const ModbusTcpFrame& frame, ModbusRegisterImage& image,
                               ReplyWriter& out) noexcept {
    // PDU: function, read address, read quantity, write address, write quantity, byte count.
    if (frame.truncated || frame.pduLength < 10) {
        return out.exception(kIllegalDataValue);
    }
    const int readAddress = word(&frame.pdu[1]);
    const int readQuantity = word(&frame.pdu[3]);
    if (readQuantity < 1 || readQuantity > kMaxReadQuantity) {
        return out.exception(kIllegalDataValue);
    }
    if (const std::uint8_t code = checkBlockWrite(frame, 5, kMaxReadWriteWriteQuantity);
        code != 0) {
        return out.exception(code);
    }
    const int writeAddress = word(&frame.pdu[5]);
    const int writeQuantity = word(&frame.pdu[7]);
    if (readAddress + readQuantity > kHoldingRegisterCount ||
        writeAddress + writeQuantity > kHoldingRegisterCount) {
        return out.exception(kIllegalDataAddress);
    }
    storeBlock(frame, 5, image);  // the write happens before the read (section 6.17)
    out.put(frame.pdu[0]);
    out.put(static_cast<std::uint8_t>(2 * readQuantity));
    for (int i = 0; i < readQuantity; ++i) {
        out.putWord(image.holding[readAddress + i]);
    }
    ModbusAnswer answer = out.finish();
    answer.writeAddress = writeAddress;
    answer.writeCount = writeQuantity;
    return answer;
}

}  // namespace

ModbusAnswer modbusExceptionReply(
    const ModbusTcpFrame& frame, std::uint8_t code,
    std::array<std::uint8_t, modbustcp::kMaxAduLength>& reply) noexcept {
    ReplyWriter out(frame, reply);
    return out.exception(code);
}

ModbusAnswer answerModbusRequest(
    const ModbusTcpFrame& frame, ModbusRegisterImage& image,
    std::array<std::uint8_t, modbustcp::kMaxAduLength>& reply) noexcept {
    if (frame.protocolId != 0) {
        // Not Modbus (Messaging on TCP/IP 4.4.1.2: an invalid MBAP header is not answered).
        ModbusAnswer dropped;
        dropped.dropped = "MBAP protocol id is not 0 (not Modbus)";
        return dropped;
    }
    if (frame.pduLength < 1) {
        ModbusAnswer dropped;
        dropped.dropped = "frame without a function code";
        return dropped;
    }
    ReplyWriter out(frame, reply);
    switch (frame.pdu[0]) {
        case kReadHoldingRegisters:
            return readRegisters(frame, image.holding, out);
        case kReadInputRegisters:
            return readRegisters(frame, image.inputs, out);
        case kWriteSingleRegister:
            return writeSingle(frame, image, out);
        case kWriteMultipleRegisters:
            return writeMultiple(frame, image, out);
        case kReadWriteMultipleRegisters:
            return readWriteMultiple(frame, image, out);
        default:
            return out.exception(kIllegalFunction);
    }
}

}  // namespace softcpm
