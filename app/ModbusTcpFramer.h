#pragma once
/// @file ModbusTcpFramer.h
/// Cuts a Modbus TCP byte stream into request frames (MBAP header + PDU) for softcpm-hil,
/// without trusting the sender: a declared length that is too long keeps the stream in step
/// (the excess is read and dropped, the frame is marked truncated), and nothing ever allocates.
/// See docs/modbus-hil.md, "How softcpm-hil answers".

#include <array>
#include <cstddef>
#include <cstdint>

namespace softcpm {

/// Sizes of the Modbus TCP application data unit (Modbus Messaging on TCP/IP, 4.1).
namespace modbustcp {
inline constexpr int kMbapLength = 7;      ///< tid, protocol id, length, unit
inline constexpr int kMaxPduLength = 253;  ///< function code + data
inline constexpr int kMaxAduLength = kMbapLength + kMaxPduLength;  ///< 260
}  // namespace modbustcp

/// One frame as received. Plain data.
struct ModbusTcpFrame {
    std::uint16_t transactionId = 0;
    std::uint16_t protocolId = 0;
    /// The MBAP length field: bytes after it (unit id + PDU), as the sender declared it.
    std::uint16_t declaredLength = 0;
    std::uint8_t unitId = 0;
    /// The first min(declaredLength - 1, kMaxPduLength) bytes of the PDU.
    std::array<std::uint8_t, modbustcp::kMaxPduLength> pdu{};
    int pduLength = 0;       ///< bytes stored in pdu
    bool truncated = false;  ///< the declared PDU was longer than kMaxPduLength
};

class ModbusTcpFramer {
public:
    /// Takes bytes from @p data until one frame is complete or the bytes run out; returns how
    /// many it took. After a return, frameReady() says whether frame() holds a whole frame;
    /// call again with the rest. The connection's thread.
    std::size_t consume(const std::uint8_t* data, std::size_t size) noexcept;

    /// A whole frame is in frame(). The connection's thread.
    bool frameReady() const noexcept { return m_ready; }
    /// The frame, valid while frameReady(). The connection's thread.
    const ModbusTcpFrame& frame() const noexcept { return m_frame; }
    /// Starts the next frame. The connection's thread.
    void next() noexcept;
    /// Bytes of an unfinished frame are buffered (a connection closing now loses them).
    bool midFrame() const noexcept { return m_received > 0 && !m_ready; }

private:
    static constexpr int kHeaderBeforeUnit = 6;  ///< tid, protocol id, length
    ModbusTcpFrame m_frame;
    std::array<std::uint8_t, kHeaderBeforeUnit> m_header{};
    int m_received = 0;  ///< bytes of this frame taken so far, header included
    bool m_ready = false;
};

}  // namespace softcpm
