// libFuzzer harness: a plant file as `softcpm-cli run SCENARIO.json --plant PLANT.json` reads
// it, on a fixed valid scenario. Expected: InputError (exit 2) or a plant that runs.
#include <cstddef>
#include <cstdint>

#include "FuzzRun.h"
#include "FuzzSupport.h"
#include "app/JsonReader.h"

namespace {

const char kScenario[] = R"({"controller": {"type": "ASTFC"},
  "trajectory": {"type": "sine", "amplitude_deg": 30, "frequency_hz": 0.2},
  "duration_s": 1, "disturbance": {"type": "paper"}, "seed": 1})";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const QString scenarioPath =
        softcpm::fuzz::writeScratchFile(reinterpret_cast<const std::uint8_t*>(kScenario),
                                        sizeof kScenario - 1, "plant-scenario.json");
    const QString plantPath = softcpm::fuzz::writeScratchFile(data, size, "plant.json");
    softcpm::Scenario scenario;
    try {
        scenario = softcpm::loadScenario(scenarioPath, plantPath);
    } catch (const softcpm::InputError&) {
        return 0;
    }
    softcpm::fuzz::runBriefly(scenario);
    return 0;
}
