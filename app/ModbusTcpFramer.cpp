#include "app/ModbusTcpFramer.h"

namespace softcpm {

std::size_t ModbusTcpFramer::consume(const std::uint8_t* data, std::size_t size) noexcept {
    std::size_t taken = 0;
    while (taken < size && !m_ready) {
        const std::uint8_t byte = data[taken++];
        if (m_received < kHeaderBeforeUnit) {
            m_header[m_received++] = byte;
            if (m_received == kHeaderBeforeUnit) {
                m_frame.transactionId = static_cast<std::uint16_t>(m_header[0] << 8 | m_header[1]);
                m_frame.protocolId = static_cast<std::uint16_t>(m_header[2] << 8 | m_header[3]);
                m_frame.declaredLength = static_cast<std::uint16_t>(m_header[4] << 8 | m_header[5]);
                // A zero length ends the frame here (no unit id, no PDU).
                m_ready = m_frame.declaredLength == 0;
            }
            continue;
        }
        // Position within the declared (unit id + PDU) part.
        const int position = m_received - kHeaderBeforeUnit;
        ++m_received;
        if (position == 0) {
            m_frame.unitId = byte;
        } else if (position - 1 < modbustcp::kMaxPduLength) {
            m_frame.pdu[position - 1] = byte;
            m_frame.pduLength = position;
        } else {
            m_frame.truncated = true;  // beyond any valid PDU: counted, not stored
        }
        m_ready = position + 1 == m_frame.declaredLength;
    }
    return taken;
}

void ModbusTcpFramer::next() noexcept {
    m_frame = ModbusTcpFrame{};
    m_received = 0;
    m_ready = false;
}

}  // namespace softcpm
