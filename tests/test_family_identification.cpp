// Identification on every plant of the shipped families (issue 9's target: valve time constant,
// dead time and b within 15 % of the simulator's truth on every plant, a test each). Each plant
// of app/evaluation/plants-tuning.json and plants-evaluation.json is identified through the
// ControlEngine as `softcpm-cli identify --device sim --plant` does, p0 half its supply.
#include <gtest/gtest.h>

#include <QString>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "app/PlantFamily.h"
#include "devices/IdentificationRun.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/PlantParameters.h"

using namespace softcpm;

namespace {

struct FamilyCase {
    std::string family;
    FamilyPlant plant;
};

/// The plant's name in test output, instead of the parameter's bytes.
void PrintTo(const FamilyCase& c, std::ostream* os) { *os << c.family << "/" << c.plant.name; }

std::vector<FamilyCase> familyCases() {
    std::vector<FamilyCase> cases;
    for (const char* family : {"plants-tuning", "plants-evaluation"}) {
        const PlantFamily f = loadPlantFamily(QStringLiteral(SOFTCPM_SOURCE_DIR) +
                                              "/app/evaluation/" + family + ".json");
        for (const FamilyPlant& p : f.plants) {
            cases.push_back({family, p});
        }
    }
    return cases;
}

class IdentifiesShippedPlant : public ::testing::TestWithParam<FamilyCase> {};

TEST_P(IdentifiesShippedPlant, ValveAndGainWithin15PercentOfTheTruth) {
    const PlantParameters& plant = GetParam().plant.parameters;
    const double p0 = 0.5 * plant.supplyPressureBar;
    SimulatedJointConfig sc;
    sc.plant = plant;
    sc.nominalPressureBar = p0;
    SimulatedJointDevice sim(sc);
    std::string error;
    ASSERT_TRUE(sim.configure(&error) && sim.activate(&error)) << error;
    IdentificationRunConfig rc;
    rc.nominalPressureBar = p0;
    rc.supplyPressureBar = plant.supplyPressureBar;
    const IdentificationRunOutcome o = runIdentification(sim, rc);
    ASSERT_EQ(o.status, IdentificationStatus::Identified) << o.message;
    const IdentifiedModel& m = o.result.model;
    const double bTrue = nominalControlGainDegPerS2PerBar(plant, p0);
    std::printf("%s: tau %.4f (true %.4f) dead %.5f (true %.5f) b %.0f (true %.0f), %.1f s\n",
                GetParam().plant.name.c_str(), m.valveTimeConstantS.value, plant.valveTimeConstantS,
                m.valveDeadTimeS.value, plant.valveDeadTimeS, m.controlGain.value, bTrue,
                o.machineTimeS);
    EXPECT_NEAR(m.valveTimeConstantS.value, plant.valveTimeConstantS,
                0.15 * plant.valveTimeConstantS);
    EXPECT_NEAR(m.valveDeadTimeS.value, plant.valveDeadTimeS, 0.15 * plant.valveDeadTimeS);
    EXPECT_NEAR(m.controlGain.value, bTrue, 0.15 * bTrue);
    EXPECT_LE(o.machineTimeS, 60.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, IdentifiesShippedPlant, ::testing::ValuesIn(familyCases()),
                         [](const ::testing::TestParamInfo<FamilyCase>& info) {
                             return info.param.plant.name;
                         });

}  // namespace
