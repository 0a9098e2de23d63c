// Unit tests of the device file: strict reading, and the atomic write-back of a calibration.
// Needs softcpm_app (register with LIBS softcpm_app).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <string>

#include "app/DeviceConfigFile.h"
#include "app/JsonReader.h"

using namespace softcpm;

namespace {

class DeviceConfigFileTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }

    QString path(const QString& name = QStringLiteral("rig.json")) const {
        return m_dir.filePath(name);
    }

    QString write(const QByteArray& text, const QString& name = QStringLiteral("rig.json")) {
        QFile f(path(name));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return path(name);
    }

    /// The InputError message of loading @p text ("" if it loads).
    std::string loadError(const QByteArray& text) {
        const QString file = write(text);
        try {
            loadDeviceConfig(file);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    }

    static QByteArray withKeys(const QByteArray& keys) {
        return "{\"type\": \"comedi\"" + (keys.isEmpty() ? QByteArray() : ", " + keys) + "}";
    }

    QTemporaryDir m_dir;
};

#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

ComediDeviceConfig unusualConfig() {
    ComediDeviceConfig c;
    c.deviceFile = "/dev/comedi1";
    c.analogInputSubdevice = 2;
    c.analogOutputSubdevice = 3;
    c.digitalInputSubdevice = 7;
    c.angleChannel = 5;
    c.pressureAChannel = 6;
    c.pressureBChannel = 7;
    c.valveAChannel = 1;
    c.valveBChannel = 0;
    c.stopButtonChannel = 12;
    c.inputRange = 2;
    c.outputRange = 1;
    c.aref = ComediAref::Differential;
    c.stopButtonActiveHigh = true;
    c.safePressureBar = 2.5;
    c.inputSettleNs = 3000;
    // Values with long binary expansions: the file must carry every bit.
    c.calibration.angle = {34.123456789012345, -170.00000000000003};
    c.calibration.pressureA = {1.0 / 3.0, 0.1 + 0.2};
    c.calibration.pressureB = {-0.9876543210987654, 1e-7};
    c.calibration.valveA = {0.6000000000000001, -0.05};
    c.calibration.valveB = {2.0 / 3.0, 0.0};
    return c;
}

}  // namespace

TEST_F(DeviceConfigFileTest, ModbusFileSetsTimeoutsUnitAndReconnectPolicy) {
    const QString file = write(R"({"type": "modbus", "description": "remote I/O on rig 2",
        "response_timeout_ms": 4, "setup_timeout_ms": 2000, "unit_id": 17,
        "reconnect_attempts": 1, "reconnect_timeout_ms": 2.5, "watchdog_timeout_ms": 80,
        "frozen_reads": 40})");
    const ModbusJointConfig c = loadModbusDeviceConfig(file);
    EXPECT_DOUBLE_EQ(c.responseTimeoutS, 0.004);
    EXPECT_DOUBLE_EQ(c.setupTimeoutS, 2.0);
    EXPECT_EQ(c.unitId, 17);
    EXPECT_EQ(c.reconnectAttempts, 1);
    EXPECT_DOUBLE_EQ(c.reconnectTimeoutS, 0.0025);
    EXPECT_EQ(c.watchdogTimeoutMs, 80);
    EXPECT_EQ(c.frozenTicks, 40);
    // Only the type: the documented defaults.
    const ModbusJointConfig d = loadModbusDeviceConfig(write(R"({"type": "modbus"})"));
    EXPECT_DOUBLE_EQ(d.responseTimeoutS, 0.005);
    EXPECT_EQ(d.unitId, 255);
    EXPECT_EQ(d.reconnectAttempts, 2);
    EXPECT_DOUBLE_EQ(d.reconnectTimeoutS, 0.003);
}

TEST_F(DeviceConfigFileTest, ModbusFileRefusesBadValuesNamingFileKeyAndRange) {
    struct Case {
        const char* keys;
        const char* expected;
    };
    const Case cases[] = {
        {R"("unit_id": 256)", "'unit_id' must be a whole number between 0 and 255"},
        {R"("response_timeout_ms": 0)", "'response_timeout_ms' must be between 0.1 and 1000 ms"},
        {R"("reconnect_attempts": 11)",
         "'reconnect_attempts' must be a whole number between 0 and 10"},
        {R"("reconnect_timeout_ms": 0.1)",
         "'reconnect_timeout_ms' must be between 0.5 and 1000 ms"},
        {R"("watchdog_timeout_ms": -1)",
         "'watchdog_timeout_ms' must be a whole number between 0 and 65535"},
        {R"("responce_timeout_ms": 5)", "responce_timeout_ms"},
    };
    for (const Case& k : cases) {
        const QString file = write("{\"type\": \"modbus\", " + QByteArray(k.keys) + "}");
        std::string error;
        try {
            loadModbusDeviceConfig(file);
        } catch (const InputError& e) {
            error = e.what();
        }
        EXPECT_CONTAINS(error, path().toStdString() + ": ");
        EXPECT_CONTAINS(error, k.expected);
    }
    // A Comedi file is not a Modbus file.
    std::string error;
    try {
        loadModbusDeviceConfig(write(R"({"type": "comedi"})"));
    } catch (const InputError& e) {
        error = e.what();
    }
    EXPECT_CONTAINS(error, "type");
    EXPECT_CONTAINS(error, "modbus");
}

TEST_F(DeviceConfigFileTest, SaveThenLoadGivesTheSameConfig) {
    for (const ComediDeviceConfig& c : {ComediDeviceConfig{}, unusualConfig()}) {
        QString error;
        ASSERT_TRUE(saveDeviceConfig(path(), c, &error)) << error.toStdString();
        const ComediDeviceConfig loaded = loadDeviceConfig(path());
        EXPECT_EQ(loaded, c);
    }
    EXPECT_EQ(loadDeviceConfig(path()).calibration.pressureA.gain, 1.0 / 3.0) << "every bit";
}

TEST_F(DeviceConfigFileTest, SavedFileNamesEveryKey) {
    QString error;
    ASSERT_TRUE(saveDeviceConfig(path(), ComediDeviceConfig{}, &error)) << error.toStdString();
    QFile f(path());
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    for (const char* key :
         {"type", "device", "analog_input_subdevice", "analog_output_subdevice",
          "digital_input_subdevice", "angle_channel", "pressure_a_channel", "pressure_b_channel",
          "valve_a_channel", "valve_b_channel", "stop_button_channel", "input_range",
          "output_range", "aref", "stop_button_active_level", "safe_pressure_bar",
          "input_settle_ns", "calibration"}) {
        EXPECT_TRUE(o.contains(QString::fromLatin1(key))) << key;
    }
    EXPECT_EQ(o.value("type").toString(), "comedi");
    EXPECT_EQ(o.value("device").toString(), "/dev/comedi0");
    EXPECT_EQ(o.value("aref").toString(), "ground");
    EXPECT_EQ(o.value("stop_button_active_level").toString(), "low");
    EXPECT_EQ(o.value("calibration").toObject().value("angle").toObject().value("gain").toDouble(),
              34.0);
}

TEST_F(DeviceConfigFileTest, SaveKeepsTheDescriptionAndLeavesNoTemporaryFile) {
    write(withKeys("\"description\": \"rig 2, lab B\""));
    QString error;
    ASSERT_TRUE(saveDeviceConfig(path(), unusualConfig(), &error)) << error.toStdString();
    QFile f(path());
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(QJsonDocument::fromJson(f.readAll()).object().value("description").toString(),
              "rig 2, lab B");
    EXPECT_EQ(QDir(m_dir.path()).entryList(QDir::Files), QStringList{"rig.json"});
}

TEST_F(DeviceConfigFileTest, SaveRefusesAConfigThatWouldNotLoad) {
    write(withKeys(""));
    ComediDeviceConfig c;
    c.valveBChannel = c.valveAChannel;
    QString error;
    EXPECT_FALSE(saveDeviceConfig(path(), c, &error));
    EXPECT_CONTAINS(error.toStdString(), "not saved");
    EXPECT_CONTAINS(error.toStdString(),
                    "valve_b_channel 0 is the same channel as valve_a_channel");
    QFile f(path());
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), withKeys("")) << "the old file is untouched";
}

TEST_F(DeviceConfigFileTest, SaveReportsAnUnwritablePath) {
    QString error;
    const QString bad = m_dir.filePath(QStringLiteral("no/such/dir/rig.json"));
    EXPECT_FALSE(saveDeviceConfig(bad, ComediDeviceConfig{}, &error));
    EXPECT_CONTAINS(error.toStdString(), bad.toStdString() + ": cannot be written");
}

TEST_F(DeviceConfigFileTest, MinimalFileGivesTheDefaults) {
    write(withKeys(""));
    EXPECT_EQ(loadDeviceConfig(path()), ComediDeviceConfig{});
}

TEST_F(DeviceConfigFileTest, ReadsTheDocumentedExample) {
    // The example of docs/comedi.md.
    write(R"({
  "type": "comedi",
  "description": "NI PCI-6221 on rig 1",
  "device": "/dev/comedi0",
  "analog_input_subdevice": 0,
  "analog_output_subdevice": 1,
  "digital_input_subdevice": 2,
  "angle_channel": 0,
  "pressure_a_channel": 1,
  "pressure_b_channel": 2,
  "valve_a_channel": 0,
  "valve_b_channel": 1,
  "stop_button_channel": 0,
  "input_range": 0,
  "output_range": 0,
  "aref": "diff",
  "stop_button_active_level": "low",
  "safe_pressure_bar": 2.94,
  "input_settle_ns": 2000,
  "calibration": {
    "angle": {"points": [{"raw": 3.52, "physical": -30.0}, {"raw": 5.28, "physical": 30.0}]},
    "pressure_a": {"gain": 1.0, "offset": 0.0},
    "pressure_b": {"gain": 1.0, "offset": 0.0},
    "valve_a": {"gain": 0.6, "offset": 0.0},
    "valve_b": {"gain": 0.6, "offset": 0.0}
  }
})");
    const ComediDeviceConfig c = loadDeviceConfig(path());
    EXPECT_EQ(c.digitalInputSubdevice, 2);
    EXPECT_EQ(c.aref, ComediAref::Differential);
    EXPECT_FALSE(c.stopButtonActiveHigh);
    EXPECT_EQ(c.inputSettleNs, 2000);
    EXPECT_NEAR(c.calibration.angle.gain, 60.0 / 1.76, 1e-9);
    EXPECT_NEAR(c.calibration.angle.toPhysical(3.52), -30.0, 1e-9);
    EXPECT_NEAR(c.calibration.angle.toPhysical(5.28), 30.0, 1e-9);
    EXPECT_EQ(c.calibration.valveA, (LinearCalibration{0.6, 0.0}));
}

TEST_F(DeviceConfigFileTest, MalformedJsonNamesTheFileAndPosition) {
    const std::string error = loadError("{\"type\": \"comedi\",\n \"angle_channel\": }");
    EXPECT_CONTAINS(error, path().toStdString() + ":2:");
    EXPECT_CONTAINS(error, "malformed JSON");
}

TEST_F(DeviceConfigFileTest, RefusesUnknownKeysNamingTheFileAndKey) {
    std::string error = loadError(withKeys("\"angle_chanel\": 0"));
    EXPECT_CONTAINS(error, path().toStdString() + ": 'angle_chanel' is not a known key here");
    EXPECT_CONTAINS(error, "angle_channel");
    error =
        loadError(withKeys(R"("calibration": {"angle": {"gain": 1, "offset": 0, "ofset": 1}})"));
    EXPECT_CONTAINS(error, "'calibration.angle.ofset' is not a known key here");
    error = loadError(withKeys(R"("calibration": {"knee": {"gain": 1, "offset": 0}})"));
    EXPECT_CONTAINS(error,
                    "'calibration.knee' is not a known key here (allowed: angle, "
                    "pressure_a, pressure_b, valve_a, valve_b)");
    error = loadError(withKeys(
        R"("calibration": {"angle": {"points": [{"raw": 1, "physical": 0, "volts": 1}, {"raw": 2, "physical": 1}]}})"));
    EXPECT_CONTAINS(error, "'calibration.angle.points[0].volts' is not a known key here");
}

TEST_F(DeviceConfigFileTest, RefusesOutOfRangeValuesNamingTheRange) {
    struct Case {
        const char* keys;
        const char* expected;
    };
    const Case cases[] = {
        {R"("angle_channel": 300)", "'angle_channel' must be a whole number between 0 and 255"},
        {R"("angle_channel": 1.5)", "'angle_channel' must be a whole number between 0 and 255"},
        {R"("digital_input_subdevice": -2)",
         "'digital_input_subdevice' must be a whole number between -1 and 31"},
        {R"("input_range": 64)", "'input_range' must be a whole number between 0 and 63"},
        {R"("input_settle_ns": 100000)",
         "'input_settle_ns' must be a whole number between 0 and 50000"},
        {R"("safe_pressure_bar": 12)", "'safe_pressure_bar' must be between 0 and 10 bar (got 12)"},
        {R"("calibration": {"angle": {"gain": 0, "offset": 1}})",
         "'calibration.angle.gain' must not be 0"},
        {R"("calibration": {"pressure_a": {"gain": 1e6, "offset": 1}})",
         "'calibration.pressure_a.gain' must be between -10000 and 10000 bar/V"},
        {R"("calibration": {"angle": {"points": [{"raw": 200, "physical": 0}, {"raw": 2, "physical": 1}]}})",
         "'calibration.angle.points[0].raw' must be between -100 and 100 V"},
        {R"("calibration": {"valve_a": {"points": [{"raw": 1, "physical": 50}, {"raw": 2, "physical": 1}]}})",
         "'calibration.valve_a.points[0].physical' must be between -1 and 20 bar"},
    };
    for (const Case& k : cases) {
        const std::string error = loadError(withKeys(k.keys));
        EXPECT_CONTAINS(error, path().toStdString() + ": ");
        EXPECT_CONTAINS(error, k.expected);
    }
}

TEST_F(DeviceConfigFileTest, RefusesWrongTypes) {
    EXPECT_CONTAINS(loadError("{}"), "'type' is required: one of comedi");
    EXPECT_CONTAINS(loadError(R"({"type": "modbus"})"), "'type' must be one of comedi");
    EXPECT_CONTAINS(loadError(withKeys(R"("device": 0)")),
                    "'device' must be the path of the comedi device file");
    EXPECT_CONTAINS(loadError(withKeys(R"("device": "comedi0")")),
                    "'device' must be the path of the comedi device file");
    EXPECT_CONTAINS(loadError(withKeys(R"("aref": 1)")),
                    "'aref' must be one of ground, common, diff");
    EXPECT_CONTAINS(loadError(withKeys(R"("stop_button_active_level": true)")),
                    "'stop_button_active_level' must be one of low, high");
    EXPECT_CONTAINS(loadError(withKeys(R"("angle_channel": "0")")),
                    "'angle_channel' must be a whole number");
    EXPECT_CONTAINS(loadError(withKeys(R"("calibration": [])")), "'calibration' must be an object");
    EXPECT_CONTAINS(loadError(withKeys(R"("description": 3)")), "'description' must be a string");
}

TEST_F(DeviceConfigFileTest, RefusesAmbiguousOrBrokenCalibrations) {
    EXPECT_CONTAINS(
        loadError(withKeys(
            R"("calibration": {"angle": {"gain": 1, "offset": 0, "points": [{"raw": 1, "physical": 0}, {"raw": 2, "physical": 1}]}})")),
        "'calibration.angle' needs either \"gain\" (deg/V) and \"offset\" (deg), or two "
        "\"points\"");
    EXPECT_CONTAINS(loadError(withKeys(R"("calibration": {"angle": {}})")),
                    "'calibration.angle' needs either");
    EXPECT_CONTAINS(loadError(withKeys(R"("calibration": {"angle": {"gain": 2}})")),
                    "'calibration.angle.offset' is required");
    EXPECT_CONTAINS(
        loadError(withKeys(R"("calibration": {"angle": {"points": [{"raw": 1, "physical": 0}]}})")),
        "'calibration.angle.points' must hold exactly two points");
    EXPECT_CONTAINS(
        loadError(withKeys(
            R"("calibration": {"pressure_a": {"points": [{"raw": 2, "physical": 0}, {"raw": 2, "physical": 5}]}})")),
        "'calibration.pressure_a.points' the two raw readings are equal");
    EXPECT_CONTAINS(
        loadError(withKeys(
            R"("calibration": {"pressure_b": {"points": [{"raw": 1, "physical": 3}, {"raw": 2, "physical": 3}]}})")),
        "'calibration.pressure_b.points' the two physical values are equal");
    EXPECT_CONTAINS(loadError(withKeys(R"("calibration": {"angle": {"points": [1, 2]}})")),
                    "'calibration.angle.points[0]' must be an object");
}

TEST_F(DeviceConfigFileTest, RefusesInconsistentWiringNamingBothKeys) {
    EXPECT_CONTAINS(
        loadError(withKeys(R"("pressure_a_channel": 0)")),
        path().toStdString() + ": pressure_a_channel 0 is the same channel as angle_channel");
    EXPECT_CONTAINS(loadError(withKeys(R"("analog_output_subdevice": 0)")),
                    "analog_output_subdevice 0 is the same subdevice as analog_input_subdevice");
}

TEST_F(DeviceConfigFileTest, MissingFileIsReported) {
    try {
        loadDeviceConfig(path(QStringLiteral("absent.json")));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.what(), "absent.json: file not found");
    }
}
