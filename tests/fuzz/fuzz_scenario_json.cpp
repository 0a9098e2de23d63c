// libFuzzer harness: a scenario file as `softcpm-cli run SCENARIO.json` reads it. Expected:
// InputError (exit 2) or a scenario that runs; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzRun.h"
#include "FuzzSupport.h"
#include "app/JsonReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QString path = softcpm::fuzz::writeScratchFile(data, size, "scenario.json");
    softcpm::Scenario scenario;
    try {
        scenario = softcpm::loadScenario(path);
    } catch (const softcpm::InputError&) {
        return 0;
    }
    softcpm::fuzz::runBriefly(scenario);
    return 0;
}
