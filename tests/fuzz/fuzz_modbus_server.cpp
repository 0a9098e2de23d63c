// libFuzzer harness: a byte stream arriving at softcpm-hil, cut into frames by its framer in
// pieces of sender-chosen sizes, each frame answered against a register image. Checked beyond
// the sanitizers: the framer always makes progress and takes no more than it is given, and no
// reply is longer than a Modbus TCP ADU or answers a frame whose protocol id is not Modbus.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "app/ModbusRequestHandler.h"
#include "app/ModbusTcpFramer.h"

namespace {

void require(bool condition) {
    if (!condition) {
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace softcpm;
    if (size == 0) {
        return 0;
    }
    // The first byte sets how the stream arrives: reads of 1 to 32 bytes, cycling.
    const std::size_t piece = 1 + data[0] % 32;
    ++data;
    --size;
    ModbusTcpFramer framer;
    ModbusRegisterImage image;
    std::array<std::uint8_t, modbustcp::kMaxAduLength> reply{};
    std::size_t offset = 0;
    while (offset < size) {
        std::size_t available = std::min(piece, size - offset);
        while (available > 0) {
            const std::size_t taken = framer.consume(data + offset, available);
            require(taken <= available);
            require(taken > 0 || framer.frameReady());
            offset += taken;
            available -= taken;
            if (framer.frameReady()) {
                const ModbusTcpFrame& frame = framer.frame();
                const ModbusAnswer answer = answerModbusRequest(frame, image, reply);
                require(answer.replyLength >= 0 && answer.replyLength <= modbustcp::kMaxAduLength);
                require(frame.protocolId == 0 || answer.replyLength == 0);
                const ModbusAnswer failure =
                    modbusExceptionReply(frame, modbusexception::kServerDeviceFailure, reply);
                require(failure.replyLength >= 0 &&
                        failure.replyLength <= modbustcp::kMaxAduLength);
                framer.next();
            }
        }
    }
    return 0;
}
