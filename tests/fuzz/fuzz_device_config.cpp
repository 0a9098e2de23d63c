// libFuzzer harness: a device file (--device-config) read as a Comedi card's and as a Modbus
// device's, as `session` and `identify` read it. Expected: a config or InputError.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "app/DeviceConfigFile.h"
#include "app/JsonReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QString path = softcpm::fuzz::writeScratchFile(data, size, "device.json");
    try {
        const auto config = softcpm::loadDeviceConfig(path);
        (void)softcpm::deviceConfigToJson(config);
    } catch (const softcpm::InputError&) {
    }
    try {
        (void)softcpm::loadModbusDeviceConfig(path);
    } catch (const softcpm::InputError&) {
    }
    try {
        (void)softcpm::missingCalibration(softcpm::readJsonObjectFile(path));
    } catch (const softcpm::InputError&) {
    }
    return 0;
}
