// The shipped evaluation material (app/evaluation/) and its readers: the plant families cover
// the ranges issue 9 asks for and are disjoint, the scenario sets hold the trajectory and
// disturbance kinds promised in docs/evaluation.md, and a bad entry is refused with the file,
// the key path and the allowed range.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cmath>
#include <set>
#include <string>

#include "app/Evaluation.h"
#include "app/JsonReader.h"
#include "app/PaperReproduction.h"
#include "app/PlantFamily.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "app/ScenarioRunner.h"

namespace softcpm {
namespace {

const QString kEvaluationDir = QStringLiteral(SOFTCPM_SOURCE_DIR "/app/evaluation");

QString shipped(const QString& name) { return kEvaluationDir + QLatin1Char('/') + name; }

std::string refusal(const QString& path) {
    try {
        loadPlantFamily(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

class FamilyFile : public ::testing::Test {
protected:
    QString write(const QByteArray& text) {
        const QString path = m_dir.filePath(QStringLiteral("family.json"));
        QFile file(path);
        EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text);
        return path;
    }
    QTemporaryDir m_dir;
};

TEST(ShippedFamilies, CoverTheIssueRangesWithThirtyOrMoreDisjointPlants) {
    const PlantFamily tuning = loadPlantFamily(shipped(QStringLiteral("plants-tuning.json")));
    const PlantFamily evaluation =
        loadPlantFamily(shipped(QStringLiteral("plants-evaluation.json")));
    EXPECT_GE(tuning.plants.size() + evaluation.plants.size(), 30u);
    EXPECT_GE(evaluation.plants.size(), 20u);

    std::set<std::string> tuningNames;
    for (const FamilyPlant& p : tuning.plants) {
        tuningNames.insert(p.name);
    }
    double minTau = 1.0, maxTau = 0.0, minDead = 1.0, maxDead = 0.0, minMass = 99.0, maxMass = 0.0;
    for (const PlantFamily* family : {&tuning, &evaluation}) {
        for (const FamilyPlant& plant : family->plants) {
            const PlantParameters& p = plant.parameters;
            SCOPED_TRACE(plant.name);
            EXPECT_GE(p.valveTimeConstantS, 0.010);
            EXPECT_LE(p.valveTimeConstantS, 0.050);
            EXPECT_GE(p.valveDeadTimeS, 0.001);
            EXPECT_LE(p.valveDeadTimeS, 0.008);
            EXPECT_GE(p.linkMassKg, 0.5);
            EXPECT_LE(p.linkMassKg, 4.0);
            EXPECT_LE(p.coulombFrictionNm, 4.0 * 0.3 + 1e-9);
            EXPECT_GE(p.angleAdcBits, 12.0);
            EXPECT_LE(p.angleAdcBits, 16.0);
            EXPECT_GE(p.supplyPressureBar, 4.0);
            EXPECT_LE(p.supplyPressureBar, 6.0);
            minTau = std::min(minTau, p.valveTimeConstantS);
            maxTau = std::max(maxTau, p.valveTimeConstantS);
            minDead = std::min(minDead, p.valveDeadTimeS);
            maxDead = std::max(maxDead, p.valveDeadTimeS);
            minMass = std::min(minMass, p.linkMassKg);
            maxMass = std::max(maxMass, p.linkMassKg);
        }
    }
    // The ranges are covered, not just respected.
    EXPECT_LT(minTau, 0.013);
    EXPECT_GT(maxTau, 0.047);
    EXPECT_LT(minDead, 0.0015);
    EXPECT_GT(maxDead, 0.0075);
    EXPECT_LT(minMass, 0.7);
    EXPECT_GT(maxMass, 3.8);
    for (const FamilyPlant& p : evaluation.plants) {
        EXPECT_EQ(tuningNames.count(p.name), 0u) << p.name << " is in both families";
        for (const FamilyPlant& t : tuning.plants) {
            EXPECT_FALSE(p.parameters.linkMassKg == t.parameters.linkMassKg &&
                         p.parameters.valveTimeConstantS == t.parameters.valveTimeConstantS)
                << p.name << " repeats " << t.name;
        }
    }
}

TEST(ShippedScenarios, EverySetLoadsOnEveryPlantWithTheFourDisturbanceKinds) {
    int trajectories = 0;
    const std::pair<const char*, const char*> sets[] = {
        {"scenarios-tuning", "plants-tuning.json"},
        {"scenarios-evaluation", "plants-evaluation.json"}};
    for (const auto& [dirName, familyName] : sets) {
        const PlantFamily family = loadPlantFamily(shipped(QString::fromLatin1(familyName)));
        const QDir dir(shipped(QString::fromLatin1(dirName)));
        const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files);
        ASSERT_GE(files.size(), 3) << dirName;
        std::set<DisturbanceKind> kinds;
        std::set<TrajectoryKind> shapes;
        for (const QString& file : files) {
            for (const FamilyPlant& plant : family.plants) {
                const Scenario s = loadScenarioOnPlant(dir.filePath(file), plant.parameters,
                                                       ControllerSection::Optional);
                kinds.insert(s.disturbance.kind);
                shapes.insert(s.trajectoryKind);
                EXPECT_EQ(s.plant.linkMassKg, plant.parameters.linkMassKg);
                EXPECT_GT(s.metricsStartS, 0.0) << file.toStdString();
            }
            ++trajectories;
        }
        EXPECT_EQ(kinds.size(), 4u) << dirName << ": steps, sine, random and paper";
        EXPECT_EQ(shapes.size(), 2u) << dirName << ": sines and CPM profiles";
    }
    EXPECT_GE(trajectories, 5);
}

TEST_F(FamilyFile, OutOfRangeParameterNamesFileKeyAndRange) {
    const QString path = write(
        R"({"plants": [{"name": "a", "parameters": {}},
                       {"name": "b", "parameters": {"link_mass_kg": 25}}]})");
    const std::string message = refusal(path);
    EXPECT_NE(message.find(path.toStdString()), std::string::npos) << message;
    EXPECT_NE(message.find("plants[1].parameters.link_mass_kg"), std::string::npos) << message;
    EXPECT_NE(message.find("between 0 and 20"), std::string::npos) << message;
}

TEST_F(FamilyFile, UnknownKeysDuplicateNamesAndEmptyListsAreRefused) {
    EXPECT_NE(refusal(write(R"({"plants": [{"name": "a", "parameters": {"valve_lag": 1}}]})"))
                  .find("plants[0].parameters.valve_lag"),
              std::string::npos);
    EXPECT_NE(refusal(write(R"({"plants": [{"name": "a", "parameters": {}, "mass": 1}]})"))
                  .find("plants[0].mass"),
              std::string::npos);
    EXPECT_NE(refusal(write(R"({"plants": [{"name": "a", "parameters": {}},
                                            {"name": "a", "parameters": {}}]})"))
                  .find("used twice"),
              std::string::npos);
    EXPECT_NE(refusal(write(R"({"plants": []})")).find("1 to 1000 plants"), std::string::npos);
    EXPECT_NE(refusal(write(R"({"plants": [{"parameters": {}}]})")).find("plants[0].name"),
              std::string::npos);
    EXPECT_NE(refusal(write(R"({"plants": [{"name": "a"}]})")).find("plants[0].parameters"),
              std::string::npos);
}

// --- the shipped default ASTFC on deliberately hard tuning plants --------------------------

/// Every tuning scenario on one tuning plant with @p parameters (empty: the defaults), started
/// bumpless as the evaluation does; the largest true error of each run from t = 0.
std::vector<double> worstErrorsOnTuningPlant(
    const std::string& plantName, const std::vector<std::pair<std::string, double>>& parameters) {
    const PlantFamily family = loadPlantFamily(shipped(QStringLiteral("plants-tuning.json")));
    const QDir dir(shipped(QStringLiteral("scenarios-tuning")));
    std::vector<double> worst;
    for (const FamilyPlant& plant : family.plants) {
        if (plant.name != plantName) {
            continue;
        }
        for (const QString& file :
             dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
            Scenario scenario = loadScenarioOnPlant(dir.filePath(file), plant.parameters,
                                                    ControllerSection::Optional);
            scenario.controllerKind = "ASTFC";
            scenario.controllerParameters = parameters;
            scenario.bumplessStart = true;
            const CaseFigures f = evaluateRun(scenario, runScenario(scenario));
            worst.push_back(f.diverged ? std::max(f.maxAbsTrueErrorDeg, 1e9 * f.hardStop)
                                       : f.maxAbsTrueErrorDeg);
        }
    }
    return worst;
}

class RobustDefaults : public ::testing::TestWithParam<const char*> {};

// The plants where the reference-plant gains diverged (T02) or that are the family's slowest
// valve (T09, 48 ms), longest dead times (T12 7.2 ms, T15 6.9 ms) and heaviest slow-valve limb
// (T05). T06 (0.68 kg limb, 8 ms dead time) is excluded: no gain set found on the tuning
// family keeps it within 3 deg (docs/controller.md).
TEST_P(RobustDefaults, DefaultAstfcStaysWithinThreeDegreesFromTheStart) {
    const std::vector<double> worst = worstErrorsOnTuningPlant(GetParam(), {});
    ASSERT_EQ(worst.size(), 4u);
    for (std::size_t i = 0; i < worst.size(); ++i) {
        EXPECT_LE(worst[i], kDivergedErrorDeg) << GetParam() << ", tuning scenario " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(HardTuningPlants, RobustDefaults,
                         ::testing::Values("T02", "T05", "T09", "T12", "T15"));

TEST(RobustDefaults, TheReferencePlantGainsDivergeWhereTheDefaultsDoNot) {
    // What the test above guards against: the former defaults (tuned on the reference plant,
    // ~3 deg of phase margin) leave 3 deg on T02 in every tuning scenario.
    const std::vector<double> worst = worstErrorsOnTuningPlant("T02", referencePlantAstfcGains());
    ASSERT_EQ(worst.size(), 4u);
    for (double w : worst) {
        EXPECT_GT(w, kDivergedErrorDeg);
    }
}

// --- softcpm-cli evaluate -------------------------------------------------------------------

struct CliResult {
    int exitCode = -1;
    QString output;
};

CliResult runCli(const QStringList& args) {
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(QStringLiteral(SOFTCPM_CLI_PATH), args);
    process.waitForFinished(300000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromLocal8Bit(process.readAll())};
}

const char* const kTinyFamily = R"({"description": "two plants",
  "plants": [{"name": "light", "parameters": {"link_mass_kg": 1.0, "valve_dead_time_s": 0.004}},
             {"name": "heavy-12bit", "parameters": {"link_mass_kg": 3.0, "angle_adc_bits": 12,
                                                     "muscle_inner_radius_m": 0.0065}}]})";
const char* const kTinyPlantFile = R"({"link_mass_kg": 3.0, "angle_adc_bits": 12,
                                       "muscle_inner_radius_m": 0.0065})";
const char* const kShortSine = R"({"controller": {"type": "ASTFC"},
  "trajectory": {"type": "sine", "amplitude_deg": 15, "frequency_hz": 0.5, "ramp_in_s": 1},
  "duration_s": 8, "disturbance": {"type": "sine", "amplitude_nm": 0.5, "frequency_hz": 0.2},
  "seed": 5, "metrics_start_s": 4})";
const char* const kShortCpm = R"({
  "trajectory": {"type": "cpm", "lower_deg": -10, "upper_deg": 20, "speed_deg_per_s": 15,
                 "pause_lower_s": 0.5, "pause_upper_s": 0.5, "cycles": 2},
  "disturbance": {"type": "random", "sigma_nm": 0.2}, "seed": 6, "metrics_start_s": 3})";

class Evaluate : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        QDir(m_dir.path()).mkdir(QStringLiteral("scenarios"));
        m_family = write(QStringLiteral("family.json"), kTinyFamily);
        m_scenarios = m_dir.filePath(QStringLiteral("scenarios"));
        write(QStringLiteral("scenarios/a-sine.json"), kShortSine);
        write(QStringLiteral("scenarios/b-cpm.json"), kShortCpm);
    }
    QString write(const QString& name, const QByteArray& text) {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text);
        return path;
    }
    QString out(const QString& name) const { return m_dir.filePath(name); }
    CliResult evaluate(const QStringList& extra, const QString& outDir) {
        return runCli(QStringList{QStringLiteral("evaluate"), QStringLiteral("--plants"), m_family,
                                  QStringLiteral("--scenarios"), m_scenarios,
                                  QStringLiteral("--out"), outDir} +
                      extra);
    }
    void expectRefused(const QStringList& args, std::initializer_list<const char*> parts) {
        const QString outDir = out(QStringLiteral("refused"));
        const CliResult r = runCli(QStringList{QStringLiteral("evaluate")} + args +
                                   QStringList{QStringLiteral("--out"), outDir});
        EXPECT_EQ(r.exitCode, 2) << r.output.toStdString();
        EXPECT_FALSE(QFileInfo::exists(outDir)) << "written despite bad input";
        for (const char* part : parts) {
            EXPECT_TRUE(r.output.contains(QString::fromUtf8(part)))
                << "lacks '" << part << "': " << r.output.toStdString();
        }
    }
    static QJsonObject readJson(const QString& path) {
        QFile file(path);
        EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
        return QJsonDocument::fromJson(file.readAll()).object();
    }

    QTemporaryDir m_dir;
    QString m_family;
    QString m_scenarios;
};

TEST_F(Evaluate, EveryCaseHoldsWhatADirectRunGives) {
    const CliResult r = evaluate(
        {QStringLiteral("--controllers"), QStringLiteral("PID,ASTFC,ASTFC:fa_gain_per_s=0")},
        out(QStringLiteral("eval")));
    ASSERT_EQ(r.exitCode, 0) << r.output.toStdString();
    const QJsonObject json = readJson(out(QStringLiteral("eval/evaluation.json")));
    const QJsonArray cases = json[QStringLiteral("cases")].toArray();
    ASSERT_EQ(cases.size(), 2 * 2 * 3);
    EXPECT_EQ(json[QStringLiteral("summary")].toArray().size(), 3);

    // Case 1*6 + 0*3 + 1: plant "heavy-12bit", scenario "a-sine", controller "ASTFC".
    const QJsonObject c = cases[7].toObject();
    EXPECT_EQ(c[QStringLiteral("plant")].toString(), QStringLiteral("heavy-12bit"));
    EXPECT_EQ(c[QStringLiteral("scenario")].toString(), QStringLiteral("a-sine"));
    EXPECT_EQ(c[QStringLiteral("controller")].toString(), QStringLiteral("ASTFC"));
    Scenario scenario = loadScenario(m_dir.filePath(QStringLiteral("scenarios/a-sine.json")),
                                     write(QStringLiteral("plant.json"), kTinyPlantFile));
    scenario.bumplessStart = true;  // every evaluated case starts as a session does
    const RunResult direct = runScenario(scenario);
    const QJsonObject after = c[QStringLiteral("after_learning")].toObject();
    EXPECT_EQ(after[QStringLiteral("rms_error_deg")].toDouble(), direct.metrics.whole.rmsErrorDeg);
    EXPECT_EQ(after[QStringLiteral("peak_to_peak_error_pct")].toDouble(),
              direct.metrics.whole.peakToPeakErrorPct);
    EXPECT_EQ(after[QStringLiteral("phase_lag_deg")].toDouble(), direct.metrics.whole.phaseLagDeg);
    EXPECT_EQ(after[QStringLiteral("max_abs_error_deg")].toDouble(),
              direct.metrics.whole.maxAbsErrorDeg);
    const CaseFigures figures = evaluateRun(scenario, direct);
    EXPECT_EQ(c[QStringLiteral("command_ripple_bar")].toDouble(), figures.commandRippleBar);
    EXPECT_EQ(
        c[QStringLiteral("from_start")].toObject()[QStringLiteral("rms_error_deg")].toDouble(),
        figures.fromStart.rmsErrorDeg);
    EXPECT_GT(figures.fromStart.rmsErrorDeg, 0.0);
    EXPECT_FALSE(c[QStringLiteral("diverged")].toBool());

    // The ablation is a different controller: its figures differ from the full ASTFC's.
    const QJsonObject ablated = cases[8].toObject();
    EXPECT_EQ(ablated[QStringLiteral("controller")].toString(),
              QStringLiteral("ASTFC:fa_gain_per_s=0"));
    EXPECT_NE(ablated[QStringLiteral("after_learning")]
                  .toObject()[QStringLiteral("rms_error_deg")]
                  .toDouble(),
              after[QStringLiteral("rms_error_deg")].toDouble());

    QFile md(out(QStringLiteral("eval/evaluation.md")));
    ASSERT_TRUE(md.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(md.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("| heavy-12bit | b-cpm | PID |")));
    EXPECT_TRUE(text.contains(QStringLiteral("softcpm-cli evaluate --plants")));
}

TEST_F(Evaluate, TheResultDoesNotDependOnTheThreadCount) {
    ASSERT_EQ(
        evaluate({QStringLiteral("--threads"), QStringLiteral("1")}, out(QStringLiteral("one")))
            .exitCode,
        0);
    ASSERT_EQ(
        evaluate({QStringLiteral("--threads"), QStringLiteral("2")}, out(QStringLiteral("two")))
            .exitCode,
        0);
    QFile one(out(QStringLiteral("one/evaluation.json")));
    QFile two(out(QStringLiteral("two/evaluation.json")));
    ASSERT_TRUE(one.open(QIODevice::ReadOnly) && two.open(QIODevice::ReadOnly));
    EXPECT_EQ(one.readAll(), two.readAll());
}

TEST(EvaluationFlags, AJointAtTheStopDivergesAndAnOscillationIsALimitCycle) {
    Scenario scenario;
    scenario.metricsStartS = 0.0;
    RunResult result;
    result.periodS = 1.0;
    for (int k = 0; k < 4000; ++k) {
        ClosedLoopSample s;
        s.timeS = k * 1e-3;
        s.referenceDeg = 10.0 * std::sin(2.0 * M_PI * s.timeS);
        // A 6.5 Hz, 0.15 deg oscillation on perfect tracking.
        s.trueAngleDeg = s.referenceDeg + 0.15 * std::sin(2.0 * M_PI * 6.5 * s.timeS);
        s.angleDeg = s.trueAngleDeg;
        s.errorDeg = s.angleDeg - s.referenceDeg;
        result.run.samples.push_back(s);
    }
    result.metrics = computeRunMetrics(result.run.samples, 1.0, 0.0);
    CaseFigures f = evaluateRun(scenario, result);
    EXPECT_TRUE(f.limitCycle) << f.limitCycleRmsDeg;
    EXPECT_FALSE(f.diverged);
    EXPECT_DOUBLE_EQ(f.convergenceTimeS, 0.0);

    // The same run with a single 0.15 deg transient in the first quarter: no limit cycle.
    for (auto& s : result.run.samples) {
        const double burst = s.timeS < 0.9 ? 0.15 * std::sin(2.0 * M_PI * 6.5 * s.timeS) : 0.0;
        s.trueAngleDeg = s.referenceDeg + burst;
        s.angleDeg = s.trueAngleDeg;
        s.errorDeg = burst;
    }
    f = evaluateRun(scenario, result);
    EXPECT_FALSE(f.limitCycle) << f.limitCycleRmsDeg;

    // An error of 4 deg at 3 s diverges; convergence comes after it.
    result.run.samples[3000].trueAngleDeg += 4.0;
    result.run.samples[3000].errorDeg = 4.0;
    f = evaluateRun(scenario, result);
    EXPECT_TRUE(f.diverged);
    EXPECT_NEAR(f.convergenceTimeS, 3.001, 1e-9);
    result.run.samples[3000].trueAngleDeg = 43.0;  // past the 42 deg stop
    f = evaluateRun(scenario, result);
    EXPECT_TRUE(f.hardStop);
    EXPECT_TRUE(f.diverged);
}

TEST_F(Evaluate, BadInputIsRefusedNamingFileKeyAndRangeAndWritesNothing) {
    const QString badFamily =
        write(QStringLiteral("bad-family.json"),
              R"({"plants": [{"name": "x", "parameters": {"valve_time_constant_s": 5}}]})");
    expectRefused(
        {QStringLiteral("--plants"), badFamily, QStringLiteral("--scenarios"), m_scenarios},
        {"bad-family.json", "plants[0].parameters.valve_time_constant_s", "between"});

    // A scenario that fits the reference plant's 5.88 bar supply but not a 4 bar plant.
    QDir(m_dir.path()).mkdir(QStringLiteral("pressure"));
    write(QStringLiteral("pressure/p.json"),
          R"({"trajectory": {"type": "sine", "amplitude_deg": 5, "frequency_hz": 0.5},
              "duration_s": 2, "nominal_pressure_bar": 4.5})");
    const QString lowSupply = write(QStringLiteral("low-supply.json"),
                                    R"({"plants": [{"name": "ref", "parameters": {}},
                       {"name": "four-bar", "parameters": {"supply_pressure_bar": 4}}]})");
    expectRefused({QStringLiteral("--plants"), lowSupply, QStringLiteral("--scenarios"),
                   m_dir.filePath(QStringLiteral("pressure"))},
                  {"p.json", "nominal_pressure_bar", "four-bar"});

    QDir(m_dir.path()).mkdir(QStringLiteral("empty"));
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"),
                   m_dir.filePath(QStringLiteral("empty"))},
                  {"no *.json"});
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
                   QStringLiteral("--controllers"), QStringLiteral("ASTFC,LQR")},
                  {"'LQR' is not a controller"});
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
                   QStringLiteral("--controllers"), QStringLiteral("PID:kp_bar_per_deg=-1")},
                  {"kp_bar_per_deg", "between"});
    const QString badGains =
        write(QStringLiteral("gains.json"), R"({"ASTFC": {"parameters": {"slope_per_s": 0}}})");
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
                   QStringLiteral("--gains"), badGains},
                  {"gains.json", "ASTFC.parameters.slope_per_s", "between"});
    expectRefused({QStringLiteral("--plants"), m_family}, {"usage"});
}

TEST_F(Evaluate, GainsFileAppliesPerControllerType) {
    const QString gains = write(QStringLiteral("gains.json"),
                                R"({"description": "softer PID",
                                    "PID": {"parameters": {"kp_bar_per_deg": 0.02},
                                            "predicted_margins": {"phase_deg": 40}}})");
    ASSERT_EQ(evaluate({QStringLiteral("--controllers"), QStringLiteral("PID")},
                       out(QStringLiteral("plain")))
                  .exitCode,
              0);
    const CliResult r = evaluate(
        {QStringLiteral("--controllers"), QStringLiteral("PID"), QStringLiteral("--gains"), gains},
        out(QStringLiteral("soft")));
    ASSERT_EQ(r.exitCode, 0) << r.output.toStdString();
    auto firstRms = [&](const QString& dir) {
        return readJson(out(dir + QStringLiteral("/evaluation.json")))[QStringLiteral("cases")]
            .toArray()[0]
            .toObject()[QStringLiteral("after_learning")]
            .toObject()[QStringLiteral("rms_error_deg")]
            .toDouble();
    };
    EXPECT_NE(firstRms(QStringLiteral("plain")), firstRms(QStringLiteral("soft")));
}

TEST_F(Evaluate, CommissionIdentifiesAndTunesEachPlant) {
    const CliResult r = evaluate({QStringLiteral("--controllers"), QStringLiteral("ASTFC,PID"),
                                  QStringLiteral("--commission")},
                                 out(QStringLiteral("commissioned")));
    ASSERT_EQ(r.exitCode, 0) << r.output.toStdString();
    const QJsonObject json = readJson(out(QStringLiteral("commissioned/evaluation.json")));
    const QJsonArray plants = json[QStringLiteral("commissioning")].toArray();
    ASSERT_EQ(plants.size(), 2);
    for (const QJsonValue& v : plants) {
        const QJsonObject c = v.toObject();
        EXPECT_TRUE(c[QStringLiteral("identified")].toBool())
            << c[QStringLiteral("message")].toString().toStdString();
        const QJsonObject b = c[QStringLiteral("b_deg_per_s2_per_bar")].toObject();
        const double identified = b[QStringLiteral("identified")].toDouble();
        EXPECT_NEAR(identified, b[QStringLiteral("true")].toDouble(),
                    0.15 * b[QStringLiteral("true")].toDouble());
        const QJsonObject astfc =
            c[QStringLiteral("tuned")].toObject()[QStringLiteral("ASTFC")].toObject();
        EXPECT_GE(astfc[QStringLiteral("phase_margin_deg")].toDouble(), 35.0);
        // The tuned ASTFC runs on the identified b.
        EXPECT_EQ(astfc[QStringLiteral("parameters")]
                      .toObject()[QStringLiteral("nominal_gain_deg_per_s2_per_bar")]
                      .toDouble(),
                  identified);
    }
    // The cases ran the tuned gains: they differ from the defaults' cases.
    ASSERT_EQ(evaluate({QStringLiteral("--controllers"), QStringLiteral("ASTFC,PID")},
                       out(QStringLiteral("defaults")))
                  .exitCode,
              0);
    const QJsonArray tuned = json[QStringLiteral("cases")].toArray();
    const QJsonArray plain =
        readJson(out(QStringLiteral("defaults/evaluation.json")))[QStringLiteral("cases")]
            .toArray();
    ASSERT_EQ(tuned.size(), plain.size());
    for (int i = 0; i < tuned.size(); ++i) {
        EXPECT_NE(tuned[i]
                      .toObject()[QStringLiteral("after_learning")]
                      .toObject()[QStringLiteral("rms_error_deg")]
                      .toDouble(),
                  plain[i]
                      .toObject()[QStringLiteral("after_learning")]
                      .toObject()[QStringLiteral("rms_error_deg")]
                      .toDouble())
            << "case " << i;
    }
    QFile md(out(QStringLiteral("commissioned/evaluation.md")));
    ASSERT_TRUE(md.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(md.readAll())
                    .contains(QStringLiteral("## Commissioning (identification and tuning")));
    // --gains and --commission exclude each other; margins need --commission.
    const QString gains =
        write(QStringLiteral("g.json"), R"({"PID": {"parameters": {"kp_bar_per_deg": 0.02}}})");
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
                   QStringLiteral("--commission"), QStringLiteral("--gains"), gains},
                  {"--gains and --commission exclude each other"});
    expectRefused({QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
                   QStringLiteral("--phase-margin"), QStringLiteral("40")},
                  {"--phase-margin: only with --commission"});
    expectRefused(
        {QStringLiteral("--plants"), m_family, QStringLiteral("--scenarios"), m_scenarios,
         QStringLiteral("--commission"), QStringLiteral("--phase-margin"), QStringLiteral("5")},
        {"--phase-margin: must be a number between 10 and 80"});
}

}  // namespace
}  // namespace softcpm
