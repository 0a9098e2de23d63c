// Strict JSON on every input file (issue 13, item 4): the parser refuses duplicate keys,
// non-JSON numbers and everything else RFC 8259 does not allow, with the file, line and key;
// every file kind goes through it (scenario, session scenario, plant, device config, gains,
// identified model, plant family, evaluation scenario set); documented keys are type-checked;
// messages never echo more than kMaxEchoedChars of a key or value. Needs softcpm_app and the
// softcpm-cli path (SOFTCPM_CLI_PATH) and the source tree (SOFTCPM_SOURCE_DIR).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <array>
#include <cstdio>
#include <string>

#include "app/DeviceConfigFile.h"
#include "app/Evaluation.h"
#include "app/GainsFile.h"
#include "app/IdentifiedModelFile.h"
#include "app/JsonReader.h"
#include "app/PlantFamily.h"
#include "app/Scenario.h"
#include "app/SessionCommandLine.h"
#include "app/StrictJsonParser.h"

using namespace softcpm;

namespace {

#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

/// The InputError message of parsing @p text as "f.json" ("" when it parses).
std::string parseError(const QByteArray& text) {
    try {
        StrictJsonParser(text, QStringLiteral("f.json")).parse();
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

QJsonValue parsed(const QByteArray& text) {
    return StrictJsonParser(text, QStringLiteral("f.json")).parse();
}

QByteArray readSource(const char* relative) {
    QFile f(QDir(QStringLiteral(SOFTCPM_SOURCE_DIR)).filePath(QString::fromLatin1(relative)));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << relative;
    return f.readAll();
}

/// @p json with its first "KEY": replaced by @p replacement (a key and value of the same
/// object, e.g. "\"duration_s\": 5, \"duration_s\":").
QByteArray replacedKey(QByteArray json, const QByteArray& key, const QByteArray& replacement) {
    const qsizetype at = json.indexOf("\"" + key + "\":");
    EXPECT_GE(at, 0) << key.constData();
    return json.replace(at, key.size() + 3, replacement);
}

class JsonInput : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }

    QString write(const QString& name, const QByteArray& text) {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return path;
    }

    template <typename Load>
    std::string loadError(const QString& name, const QByteArray& text, Load load) {
        const QString path = write(name, text);
        try {
            load(path);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    }

    QTemporaryDir m_dir;
};

// --- the parser -------------------------------------------------------------------------

TEST(StrictJsonParser, ReadsValidJson) {
    const QJsonObject o =
        parsed(R"({"a": -0, "b": 0.5, "c": 1e-3, "d": 1E+2, "e": 123, "f": [true, false, null],
                   "g": {"h": "x\"\\\/\b\f\n\r\tA\u00e9\ud83d\ude00"}, "i": [], "j": {}})")
            .toObject();
    EXPECT_EQ(o.value("a").toDouble(), 0.0);
    EXPECT_EQ(o.value("b").toDouble(), 0.5);
    EXPECT_EQ(o.value("c").toDouble(), 1e-3);
    EXPECT_EQ(o.value("d").toDouble(), 100.0);
    EXPECT_EQ(o.value("e").toDouble(), 123.0);
    EXPECT_EQ(o.value("f").toArray(), QJsonArray({true, false, QJsonValue::Null}));
    EXPECT_EQ(o.value("g").toObject().value("h").toString(),
              QString::fromUtf8("x\"\\/\b\f\n\r\tA\u00e9\U0001F600"));
    EXPECT_TRUE(o.value("i").toArray().isEmpty());
    EXPECT_TRUE(o.value("j").toObject().isEmpty());
    // Raw UTF-8 and a byte order mark.
    EXPECT_EQ(
        parsed("\xEF\xBB\xBF{\"n\": \"Gr\xC3\xBC\xC3\x9F\"}").toObject().value("n").toString(),
        QString::fromUtf8("Gr\u00fc\u00df"));
}

TEST(StrictJsonParser, RefusesDuplicateKeysWithLineAndPath) {
    const std::string top = parseError("{\n  \"duration_s\": 5,\n  \"duration_s\": 86400\n}");
    EXPECT_CONTAINS(top, "f.json:3:3: malformed JSON at 'duration_s': the key appears twice");
    EXPECT_CONTAINS(top, "first at line 2");
    const std::string nested = parseError(
        "{\"disturbance\": {\"steps\": [{\"time_s\": 1},\n {\"time_s\": 2, \"time_s\": 3}]}}");
    EXPECT_CONTAINS(nested, "f.json:2:");
    EXPECT_CONTAINS(nested, "'disturbance.steps[1].time_s'");
    // The same key in two different objects is fine.
    EXPECT_EQ(parseError(R"({"a": {"x": 1}, "b": {"x": 2}})"), "");
}

TEST(StrictJsonParser, RefusesNumbersOutsideJson) {
    const struct {
        const char* number;
        const char* why;
    } cases[] = {
        {".5", "digit is needed before the decimal point"},
        {"-.5", "digit is needed before the decimal point"},
        {"1.", "digit is needed after the decimal point"},
        {"+1", "no '+' sign"},
        {"01", "no leading zeros"},
        {"-007", "no leading zeros"},
        {"0x1F", "hexadecimal"},
        {"1e", "exponent needs digits"},
        {"1e+", "exponent needs digits"},
        {"-", "a digit was expected"},
        {"1e400", "in magnitude for a double"},
        {"-1e400", "in magnitude for a double"},
        {"1.5.2", "unexpected '.'"},
        {"12abc", "unexpected 'a'"},
    };
    for (const auto& c : cases) {
        const std::string error =
            parseError(QByteArray("{\n \"seed\": ") + c.number + QByteArray("\n}"));
        EXPECT_CONTAINS(error, "f.json:2:10: malformed JSON at 'seed': '" + std::string(c.number) +
                                   "' is not a JSON number");
        EXPECT_CONTAINS(error, c.why);
    }
    EXPECT_CONTAINS(parseError(R"({"x": NaN})"), "NaN is not a JSON number");
    EXPECT_CONTAINS(parseError(R"({"x": Infinity})"), "Infinity is not a JSON number");
    EXPECT_CONTAINS(parseError(R"({"x": -Infinity})"), "is not a JSON number");
}

TEST(StrictJsonParser, RefusesEverythingElseJsonDoesNotAllow) {
    const struct {
        const char* text;
        const char* part;
    } cases[] = {
        {"", "empty file"},
        {"{\"a\": 1,}", "comma before '}'"},
        {"[1, 2,]", "comma before ']'"},
        {"{\"a\": 1} x", "after the end"},
        {"{\"a\": 1}{}", "after the end"},
        {"{a: 1}", "key in double quotes"},
        {"{'a': 1}", "key in double quotes"},
        {"{\"a\": 'b'}", "double quotes"},
        {"{\"a\": 1 // note\n}", "',' or '}'"},
        {"{\"a\" 1}", "':' was expected"},
        {"{\"a\": True}", "'True' is not a JSON value"},
        {"{\"a\": nul}", "'nul' is not a JSON value"},
        {"{\"a\": \"x\ty\"}", "control character"},
        {"{\"a\": \"\\x41\"}", "unknown escape"},
        {"{\"a\": \"\\u12\"}", "four hex digits"},
        {"{\"a\": \"\\ud800\"}", "high surrogate"},
        {"{\"a\": \"\\udc00\"}", "lone low surrogate"},
        {"{\"a\": \"\xC0\xAF\"}", "invalid UTF-8"},
        {"{\"a\": \"\xED\xA0\x80\"}", "invalid UTF-8"},
        {"{\"a\": \"\xFF\"}", "invalid UTF-8"},
        {"{\"a\": \"never closed}", "never closed"},
        {"{\"a\": [1, 2}", "',' or ']'"},
        {"{\"a\":", "ends where a value was expected"},
    };
    for (const auto& c : cases) {
        const std::string error = parseError(c.text);
        EXPECT_CONTAINS(error, "f.json:1:");
        EXPECT_CONTAINS(error, c.part);
    }
    const QByteArray deep = QByteArray(StrictJsonParser::kMaxDepth + 1, '[') +
                            QByteArray(StrictJsonParser::kMaxDepth + 1, ']');
    EXPECT_CONTAINS(parseError(deep), "nested deeper than");
    const QByteArray deepest =
        QByteArray(StrictJsonParser::kMaxDepth, '[') + QByteArray(StrictJsonParser::kMaxDepth, ']');
    EXPECT_EQ(parseError(deepest), "");
    // A hostile depth is refused, not a stack overflow.
    EXPECT_CONTAINS(parseError(QByteArray(1000000, '[')), "nested deeper than");
}

TEST(StrictJsonParser, CutsLongKeysAndValuesInMessages) {
    const QByteArray longKey(1 << 20, 'k');
    const std::string duplicate = parseError("{\"" + longKey + "\": 1, \"" + longKey + "\": 2}");
    EXPECT_CONTAINS(duplicate, "appears twice");
    EXPECT_CONTAINS(duplicate, std::string(kMaxEchoedChars, 'k') + "...'");
    EXPECT_LT(duplicate.size(), 300u);
    const std::string number = parseError("{\"x\": 1" + QByteArray(1 << 20, '1') + "x}");
    EXPECT_CONTAINS(number, "...' is not a JSON number");
    EXPECT_LT(number.size(), 300u);
    const std::string word = parseError("{\"x\": " + QByteArray(1 << 20, 'w') + "}");
    EXPECT_CONTAINS(word, "...' is not a JSON value");
    EXPECT_LT(word.size(), 300u);
}

// --- every file kind --------------------------------------------------------------------

TEST_F(JsonInput, ScenarioRefusesDuplicatesNumbersLongKeysAndTypes) {
    const QByteArray scenario = readSource("app/scenarios/paper-disturbance-astfc.json");
    const auto load = [](const QString& p) { loadScenario(p); };
    EXPECT_EQ(loadError("ok.json", scenario, load), "");
    EXPECT_CONTAINS(
        loadError("dup.json",
                  replacedKey(scenario, "duration_s", "\"duration_s\": 5, \"duration_s\":"), load),
        "dup.json:5:");
    EXPECT_CONTAINS(
        loadError("dup.json",
                  replacedKey(scenario, "duration_s", "\"duration_s\": 5, \"duration_s\":"), load),
        "at 'duration_s': the key appears twice");
    EXPECT_CONTAINS(
        loadError("half.json", replacedKey(scenario, "seed", "\"seed\": .5, \"x\":"), load),
        "half.json:7:11: malformed JSON at 'seed': '.5' is not a JSON number");
    const std::string description = loadError(
        "d.json", replacedKey(scenario, "description", "\"description\": 3, \"x\":"), load);
    EXPECT_CONTAINS(description, "d.json: 'description' must be a string");
    const std::string longDescription =
        loadError("d.json",
                  replacedKey(scenario, "description",
                              "\"description\": \"" + QByteArray(kMaxDescriptionChars + 1, 'd') +
                                  "\", \"x\":"),
                  load);
    EXPECT_CONTAINS(longDescription, "'description' must be a string of at most 2000 characters");
    EXPECT_LT(longDescription.size(), 300u);
    const QByteArray longKey(1 << 20, 'z');
    const std::string unknown = loadError(
        "long.json", replacedKey(scenario, "seed", "\"" + longKey + "\": 1, \"seed\":"), load);
    EXPECT_CONTAINS(unknown, "is not a known key here");
    EXPECT_CONTAINS(unknown, std::string(kMaxEchoedChars, 'z') + "...'");
    EXPECT_LT(unknown.size(), 1000u);
    // A nested object's key, too.
    const std::string nested = loadError(
        "nested.json", replacedKey(scenario, "type", "\"" + longKey + "\": 1, \"type\":"), load);
    EXPECT_CONTAINS(nested, "'controller." + std::string(kMaxEchoedChars, 'z') + "...'");
    EXPECT_LT(nested.size(), 1000u);
}

TEST_F(JsonInput, PlantFileRefusesDuplicatesAndNumbers) {
    const QString scenario =
        write("s.json", readSource("app/scenarios/paper-disturbance-astfc.json"));
    const auto load = [&](const QString& plant) { loadScenario(scenario, plant); };
    EXPECT_EQ(loadError("p.json", R"({"link_mass_kg": 2.6})", load), "");
    EXPECT_CONTAINS(loadError("p.json", "{\"link_mass_kg\": 2.6,\n \"link_mass_kg\": 99}", load),
                    "p.json:2:2: malformed JSON at 'link_mass_kg': the key appears twice");
    EXPECT_CONTAINS(loadError("p.json", R"({"link_mass_kg": 2.})", load),
                    "at 'link_mass_kg': '2.' is not a JSON number");
    EXPECT_CONTAINS(loadError("p.json", R"({"link_mass_kg": "2.6"})", load),
                    "'link_mass_kg' must be a number");
}

TEST_F(JsonInput, SessionScenarioRefusesDuplicatesAndTypes) {
    const QByteArray scenario = readSource("app/scenarios/session-knee-cpm.json");
    const auto load = [](const QString& p) { loadSessionScenario(p); };
    EXPECT_EQ(loadError("ok.json", scenario, load), "");
    EXPECT_CONTAINS(
        loadError("dup.json", replacedKey(scenario, "cycles", "\"cycles\": 3, \"cycles\":"), load),
        "at 'session.cycles': the key appears twice");
    EXPECT_CONTAINS(
        loadError("d.json", replacedKey(scenario, "description", "\"description\": [], \"x\":"),
                  load),
        "'description' must be a string");
    EXPECT_CONTAINS(
        loadError("n.json", replacedKey(scenario, "seed", "\"seed\": +7, \"x\":"), load),
        "at 'seed': '+7' is not a JSON number");
}

TEST_F(JsonInput, DeviceConfigsRefuseDuplicatesAndTypes) {
    const auto comedi = [](const QString& p) { loadDeviceConfig(p); };
    const auto modbus = [](const QString& p) { loadModbusDeviceConfig(p); };
    EXPECT_CONTAINS(
        loadError("rig.json", R"({"type": "comedi", "angle_channel": 1, "angle_channel": 2})",
                  comedi),
        "at 'angle_channel': the key appears twice");
    EXPECT_CONTAINS(loadError("rig.json", R"({"type": "comedi", "safe_pressure_bar": .5})", comedi),
                    "at 'safe_pressure_bar': '.5' is not a JSON number");
    EXPECT_CONTAINS(loadError("rig.json", R"({"type": "comedi", "description": 3})", comedi),
                    "'description' must be a string");
    EXPECT_CONTAINS(
        loadError("m.json", R"({"type": "modbus", "unit_id": 1, "unit_id": 2})", modbus),
        "at 'unit_id': the key appears twice");
    EXPECT_CONTAINS(loadError("m.json", R"({"type": "modbus", "description": true})", modbus),
                    "'description' must be a string");
}

TEST_F(JsonInput, SavingACalibrationKeepsTheNoteOfAStrictFileOnly) {
    const QString rig = write("rig.json", R"({"type": "comedi", "description": "rig 3"})");
    ASSERT_TRUE(saveDeviceConfig(rig, loadDeviceConfig(rig), nullptr));
    EXPECT_EQ(readJsonObjectFile(rig).value("description").toString(), "rig 3");
}

TEST_F(JsonInput, GainsFilesRefuseDuplicatesNumbersAndTypes) {
    const QByteArray tuned = R"({"format": "softcpm-gains", "version": 1,
        "controllers": {"PID": {"parameters": {"kp_bar_per_deg": 0.05}}}})";
    const auto loadTuned = [](const QString& p) { loadGainsFor(p, "PID"); };
    EXPECT_EQ(loadError("gains.json", tuned, loadTuned), "");
    EXPECT_CONTAINS(
        loadError("gains.json", replacedKey(tuned, "version", "\"version\": 1, \"version\":"),
                  loadTuned),
        "at 'version': the key appears twice");
    EXPECT_CONTAINS(
        loadError("gains.json",
                  replacedKey(tuned, "kp_bar_per_deg", "\"kp_bar_per_deg\": .05, \"x\":"),
                  loadTuned),
        "at 'controllers.PID.parameters.kp_bar_per_deg': '.05' is not a JSON number");

    const QByteArray set = R"({"description": "softer PID",
        "PID": {"parameters": {"kp_bar_per_deg": 0.05}, "description": "x"}})";
    const auto loadSet = [](const QString& p) { loadGainsFile(p); };
    EXPECT_EQ(loadError("set.json", set, loadSet), "");
    EXPECT_CONTAINS(loadError("set.json", QByteArray(set).replace("\"x\"", "1"), loadSet),
                    "'PID.description' must be a string");
    EXPECT_CONTAINS(
        loadError("set.json", QByteArray(set).replace("\"softer PID\"", "null"), loadSet),
        "'description' must be a string");
    EXPECT_CONTAINS(loadError("set.json", "{\"PID\": {}, \"PID\": {}}", loadSet),
                    "at 'PID': the key appears twice");
}

TEST_F(JsonInput, IdentifiedModelRefusesDuplicatesAndTypes) {
    IdentifiedModel model;
    model.valveTimeConstantS = {0.03, 0.001};
    model.valveDeadTimeS = {0.005, 0.001};
    model.controlGain = {300.0, 10.0};
    model.staticMap.anglesDeg = {-10.0, 10.0};
    model.staticMap.upBar = {0.1, 0.2};
    model.staticMap.downBar = {-0.1, -0.2};
    model.staticMap.frictionBar = {0.05, 0.01};
    QJsonObject json = identifiedModelToJson(model, IdentificationProvenance{});
    const QByteArray text = QJsonDocument(json).toJson();
    const auto load = [](const QString& p) { loadIdentifiedModel(p); };
    ASSERT_EQ(loadError("model.json", text, load), "");
    EXPECT_CONTAINS(loadError("model.json",
                              replacedKey(text, "sample_period_s",
                                          "\"sample_period_s\": 0.001, \"sample_period_s\":"),
                              load),
                    "at 'sample_period_s': the key appears twice");
    QJsonObject staticMap = json.value("static_map").toObject();
    staticMap.insert("angles_deg", QJsonArray({-10.0, "ten"}));
    json.insert("static_map", staticMap);
    EXPECT_CONTAINS(loadError("model.json", QJsonDocument(json).toJson(), load),
                    "'static_map.angles_deg[1]' must be a number");
    // In a device file, the model must be an object.
    EXPECT_CONTAINS(loadError("rig.json", R"({"type": "comedi", "identified_model": 1})", load),
                    "'identified_model' must be the object");
}

TEST_F(JsonInput, PlantFamilyAndScenarioSetRefuseDuplicates) {
    const QByteArray family = R"({"description": "two",
        "plants": [{"name": "a", "parameters": {}}, {"name": "b", "parameters": {}}]})";
    const auto loadFamily = [](const QString& p) { loadPlantFamily(p); };
    EXPECT_EQ(loadError("family.json", family, loadFamily), "");
    EXPECT_CONTAINS(
        loadError("family.json",
                  QByteArray(family).replace("\"name\": \"b\"", "\"name\": \"b\", \"name\": \"c\""),
                  loadFamily),
        "at 'plants[1].name': the key appears twice");

    const QString familyPath = write("family.json", family);
    QDir(m_dir.path()).mkdir("set");
    const QByteArray scenario = readSource("app/scenarios/paper-disturbance-astfc.json");
    write("set/a.json", scenario);
    write("set/b.json",
          replacedKey(scenario, "metrics_start_s", "\"metrics_start_s\": 1e400, \"x\":"));
    try {
        loadEvaluationPlan(familyPath, m_dir.filePath("set"), {parseControllerSetup("PID")});
        ADD_FAILURE() << "the scenario set was accepted";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.what(), "b.json:8:22: malformed JSON at 'metrics_start_s'");
        EXPECT_CONTAINS(e.what(), "'1e400' is not a JSON number");
    }
}

// --- the command line: exit 2 with the message ---------------------------------------------

struct CliResult {
    int exitCode = -1;
    std::string output;
};

CliResult runCli(const std::string& args) {
    CliResult result;
    FILE* pipe = popen((std::string(SOFTCPM_CLI_PATH) + " " + args + " 2>&1").c_str(), "r");
    if (pipe == nullptr) {
        return result;
    }
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
        result.output.append(buffer.data(), n);
    }
    const int status = pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

TEST_F(JsonInput, CliExitsTwoNamingFileLineAndKeyAndWritesNothing) {
    const QByteArray scenario = readSource("app/scenarios/paper-disturbance-astfc.json");
    const QString dup = write(
        "dup.json", replacedKey(scenario, "duration_s", "\"duration_s\": 5, \"duration_s\":"));
    const QString out = m_dir.filePath("out");
    const CliResult run = runCli("run " + dup.toStdString() + " --out " + out.toStdString());
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_CONTAINS(run.output, dup.toStdString() + ":5:");
    EXPECT_CONTAINS(run.output, "at 'duration_s': the key appears twice");
    EXPECT_FALSE(QFile::exists(out));

    const QByteArray session = readSource("app/scenarios/session-knee-cpm.json");
    const QString longKey =
        write("long.json",
              replacedKey(session, "seed", "\"" + QByteArray(1 << 20, 'q') + "\": 1, \"seed\":"));
    const CliResult s = runCli("session --device sim --scenario " + longKey.toStdString() +
                               " --out " + out.toStdString());
    EXPECT_EQ(s.exitCode, 2) << s.output.substr(0, 2000);
    EXPECT_CONTAINS(s.output, std::string(kMaxEchoedChars, 'q') + "...");
    EXPECT_LT(s.output.size(), 2000u);
    EXPECT_FALSE(QFile::exists(out));
}

}  // namespace
