#pragma once
/// @file ModbusRequestHandler.h
/// softcpm-hil's answer to one Modbus TCP request, as the Modbus Application Protocol
/// specification V1.1b3 says: exception 01 for a function this map does not serve (coils and
/// discrete inputs among them) and for codes >= 0x80, 03 for a bad quantity, byte count or
/// PDU length, 02 for addresses outside the map; frames whose MBAP protocol id is not 0 (not
/// Modbus) or that carry no function code get no reply. Pure: registers in, reply bytes out,
/// no I/O, no allocation. See docs/modbus-hil.md, "How softcpm-hil answers".

#include <array>
#include <cstdint>

#include "app/ModbusTcpFramer.h"
#include "devices/ModbusRegisterMap.h"

namespace softcpm {

/// The server's register image. Plain data.
struct ModbusRegisterImage {
    modbusmap::HoldingRegisters holding{};
    modbusmap::InputRegisters inputs{};
};

/// Modbus exception codes (Modbus Application Protocol V1.1b3, section 7).
namespace modbusexception {
inline constexpr std::uint8_t kIllegalFunction = 0x01;
inline constexpr std::uint8_t kIllegalDataAddress = 0x02;
inline constexpr std::uint8_t kIllegalDataValue = 0x03;
inline constexpr std::uint8_t kServerDeviceFailure = 0x04;
}  // namespace modbusexception

/// What answering one frame did. Plain data.
struct ModbusAnswer {
    int replyLength = 0;         ///< bytes of reply to send; 0: send nothing
    std::uint8_t exception = 0;  ///< the exception code replied, 0 for a normal reply
    int writeAddress = 0;        ///< first holding register written
    int writeCount = 0;          ///< holding registers written (0: none)
    /// Why no reply is sent (a static string), or nullptr when one is.
    const char* dropped = nullptr;
};

/// Answers @p frame against @p image: writes holding registers when the request does and
/// builds the reply ADU in @p reply. Any thread; no allocation.
/// The exception reply @p code to @p frame (fault injection: a server that fails on purpose).
/// Any thread; no allocation.
ModbusAnswer modbusExceptionReply(
    const ModbusTcpFrame& frame, std::uint8_t code,
    std::array<std::uint8_t, modbustcp::kMaxAduLength>& reply) noexcept;

ModbusAnswer answerModbusRequest(
    const ModbusTcpFrame& frame, ModbusRegisterImage& image,
    std::array<std::uint8_t, modbustcp::kMaxAduLength>& reply) noexcept;

}  // namespace softcpm
