#include "app/SessionCommandLine.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

#include "app/AppRigFactory.h"
#include "app/DeviceConfigFile.h"
#include "app/GainsFile.h"
#include "app/JsonReader.h"
#include "app/RecordsCommands.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "devices/ControlEngine.h"
#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionMetrics.h"
#include "ui/records/SessionRecorder.h"
#include "ui/session/DeviceSpec.h"
#include "ui/session/SessionRunner.h"

namespace softcpm {

namespace {

constexpr double kPeriodS = 0.001;
constexpr double kGuiDrainPeriodS = 1.0 / 30.0;  // the GUI's refresh rate

const QStringList kFaultNames = {
    "angle_not_finite",  "angle_out_of_range", "angle_stuck",
    "angle_offset",      "pressure_a_leak",    "pressure_a_stuck_valve",
    "pressure_spike",    "read_error",         "write_error",
    "slow_read",         "patient_stop",       "joint_blocked",
    "angle_stuck_noisy", "sensor_slipped",     "none"};
const InjectedFault kFaultValues[] = {InjectedFault::AngleNotFinite,
                                      InjectedFault::AngleOutOfRange,
                                      InjectedFault::AngleStuck,
                                      InjectedFault::AngleOffset,
                                      InjectedFault::PressureALeak,
                                      InjectedFault::PressureAStuckValve,
                                      InjectedFault::PressureSpike,
                                      InjectedFault::ReadError,
                                      InjectedFault::WriteError,
                                      InjectedFault::SlowRead,
                                      InjectedFault::PatientStop,
                                      InjectedFault::JointBlocked,
                                      InjectedFault::AngleStuckNoisy,
                                      InjectedFault::SensorSlipped,
                                      InjectedFault::None};

const QStringList kCommandNames = {"start", "pause",          "resume",
                                   "stop",  "emergency_stop", "acknowledge"};
const SessionCommand kCommandValues[] = {
    SessionCommand::Start, SessionCommand::Pause,         SessionCommand::Resume,
    SessionCommand::Stop,  SessionCommand::EmergencyStop, SessionCommand::Acknowledge};

void readSessionSection(JsonObjectReader& top, CpmSessionConfig& c) {
    JsonObjectReader r(top.object(QStringLiteral("session"), true), top.file(),
                       QStringLiteral("session"));
    const QString deg = QStringLiteral("deg");
    const QString s = QStringLiteral("s");
    c.lowerDeg = r.number(QStringLiteral("lower_deg"), -40, 40, std::nullopt, deg);
    c.upperDeg = r.number(QStringLiteral("upper_deg"), -40, 40, std::nullopt, deg);
    c.speedDegPerS = r.number(QStringLiteral("speed_deg_per_s"), 0.5, 60, std::nullopt, "deg/s");
    c.accelerationDegPerS2 = r.number(QStringLiteral("acceleration_deg_per_s2"), 1, 500,
                                      c.accelerationDegPerS2, "deg/s^2");
    c.pauseLowerS = r.number(QStringLiteral("pause_lower_s"), 0, 600, c.pauseLowerS, s);
    c.pauseUpperS = r.number(QStringLiteral("pause_upper_s"), 0, 600, c.pauseUpperS, s);
    const bool hasCycles = r.has(QStringLiteral("cycles"));
    const bool hasDuration = r.has(QStringLiteral("duration_s"));
    if (hasCycles == hasDuration) {
        r.fail(QStringLiteral("cycles"),
               QStringLiteral("or 'session.duration_s': give exactly one"));
    }
    c.cycles = static_cast<int>(r.integer(QStringLiteral("cycles"), 1, 100000, 0));
    c.durationS = r.number(QStringLiteral("duration_s"), 1.0, 86400, 0.0, s);
    c.warmupCycles = static_cast<int>(r.integer(QStringLiteral("warmup_cycles"), 0, 50, 0));
    c.restAngleDeg = r.number(QStringLiteral("rest_angle_deg"), -40, 40, c.restAngleDeg, deg);
    c.approachSpeedDegPerS = r.number(QStringLiteral("approach_speed_deg_per_s"), 0.5, 30,
                                      c.approachSpeedDegPerS, "deg/s");
    c.nominalPressureBar =
        r.number(QStringLiteral("nominal_pressure_bar"), 0.5, 5.0, c.nominalPressureBar, "bar");
    c.reverseOnLoadEnabled = r.boolean(QStringLiteral("reverse_on_load"), c.reverseOnLoadEnabled);
    c.reverseOnLoadThresholdNm = r.number(QStringLiteral("reverse_on_load_threshold_nm"), 0.1, 30,
                                          c.reverseOnLoadThresholdNm, "N*m");
    c.reverseOnLoadMaxCount =
        static_cast<int>(r.integer(QStringLiteral("reverse_on_load_max_count"), 1,
                                   kMaxReversalsInWindow, c.reverseOnLoadMaxCount));
    c.reverseOnLoadWindowS =
        r.number(QStringLiteral("reverse_on_load_window_s"), 1, 3600, c.reverseOnLoadWindowS, s);
    c.comfortShrinkDeg =
        r.number(QStringLiteral("comfort_shrink_deg"), 0, 30, c.comfortShrinkDeg, deg);
    c.comfortCycles =
        static_cast<int>(r.integer(QStringLiteral("comfort_cycles"), 0, 100, c.comfortCycles));
    c.comfortClimbDegPerCycle = r.number(QStringLiteral("comfort_climb_deg_per_cycle"), 0.1, 30,
                                         c.comfortClimbDegPerCycle, deg);
    const QString reaction =
        r.choice(QStringLiteral("patient_stop_reaction"),
                 {QStringLiteral("stop"), QStringLiteral("reverse")}, QStringLiteral("stop"));
    c.patientStopReaction = reaction == QLatin1String("stop") ? PatientStopReaction::Stop
                                                              : PatientStopReaction::Reverse;
    r.finish();

    JsonObjectReader p(top.object(QStringLiteral("prescription"), true), top.file(),
                       QStringLiteral("prescription"));
    c.prescribedLowerDeg = p.number(QStringLiteral("lower_deg"), -40, 40, std::nullopt, deg);
    c.prescribedUpperDeg = p.number(QStringLiteral("upper_deg"), -40, 40, std::nullopt, deg);
    c.prescribedMaxSpeedDegPerS =
        p.number(QStringLiteral("max_speed_deg_per_s"), 0.5, 60, std::nullopt, "deg/s");
    p.finish();
    const std::string error = CpmSession::describe(c);
    if (!error.empty()) {
        r.fail(QString(), toFileKeys(error));
    }
}

void readSupervisorSection(JsonObjectReader& top, const CpmSessionConfig& c, SupervisorLimits& l) {
    JsonObjectReader r(top.object(QStringLiteral("supervisor")), top.file(),
                       QStringLiteral("supervisor"));
    l.prescribedLowerDeg = c.prescribedLowerDeg;
    l.prescribedUpperDeg = c.prescribedUpperDeg;
    l.machineLimitDeg = c.machineLimitDeg;
    l.maxPressureBar = c.supplyPressureBar + 0.4;
    l.prescribedMarginDeg =
        r.number(QStringLiteral("prescribed_margin_deg"), 0, 20, l.prescribedMarginDeg, "deg");
    l.maxVelocityDegPerS =
        r.number(QStringLiteral("max_velocity_deg_per_s"), 1, 500, l.maxVelocityDegPerS, "deg/s");
    l.maxConsecutiveOverruns = static_cast<int>(
        r.integer(QStringLiteral("max_consecutive_overruns"), 1, 100000, l.maxConsecutiveOverruns));
    l.pressureFollowErrorBar = r.number(QStringLiteral("pressure_follow_error_bar"), 0.05, 6,
                                        l.pressureFollowErrorBar, "bar");
    l.pressureFollowTimeS =
        r.number(QStringLiteral("pressure_follow_time_s"), 0.01, 10, l.pressureFollowTimeS, "s");
    l.deviceTimeoutS = r.number(QStringLiteral("device_timeout_s"), 1e-4, 1, l.deviceTimeoutS, "s");
    // A networked device (Modbus) may lose one reply now and then; three in a row is a fault.
    l.maxConsecutiveWriteErrors =
        static_cast<int>(r.integer(QStringLiteral("max_consecutive_write_errors"), 1, 1000, 3));
    l.maxConsecutiveReadErrors = static_cast<int>(r.integer(
        QStringLiteral("max_consecutive_read_errors"), 1, 1000, l.maxConsecutiveReadErrors));
    l.stuckTimeS = r.number(QStringLiteral("stuck_time_s"), 0.01, 10, l.stuckTimeS, "s");
    l.stuckBandDeg = r.number(QStringLiteral("stuck_band_deg"), 0.001, 5, l.stuckBandDeg, "deg");
    l.stuckMinReferenceSpeedDegPerS =
        r.number(QStringLiteral("stuck_min_reference_speed_deg_per_s"), 0.1, 60,
                 l.stuckMinReferenceSpeedDegPerS, "deg/s");
    l.trackingErrorLimitDeg = r.number(QStringLiteral("tracking_error_limit_deg"), 0.5, 80,
                                       l.trackingErrorLimitDeg, "deg");
    l.trackingErrorTimeS =
        r.number(QStringLiteral("tracking_error_time_s"), 0.01, 30, l.trackingErrorTimeS, "s");
    l.saturatedStillSpeedDegPerS = r.number(QStringLiteral("saturated_still_speed_deg_per_s"), 0.01,
                                            30, l.saturatedStillSpeedDegPerS, "deg/s");
    l.saturatedStillTimeS =
        r.number(QStringLiteral("saturated_still_time_s"), 0.01, 10, l.saturatedStillTimeS, "s");
    r.finish();
    const std::string error = SafetySupervisor::validate(l);
    if (!error.empty()) {
        r.fail(QString(), QString::fromStdString(error));
    }
}

template <class T, std::size_t N>
T lookup(const QStringList& names, const T (&values)[N], const QString& name) {
    return values[static_cast<std::size_t>(names.indexOf(name))];
}

void readScript(JsonObjectReader& top, SessionScenario& s) {
    const QJsonArray commands = top.array(QStringLiteral("commands"));
    for (int i = 0; i < commands.size(); ++i) {
        const QString key = QStringLiteral("commands[%1]").arg(i);
        if (!commands[i].isObject()) {
            top.fail(key, QStringLiteral("must be an object {\"time_s\": ..., \"command\": ...}"));
        }
        JsonObjectReader r(commands[i].toObject(), top.file(), key);
        ScriptedCommand c;
        c.timeS = r.number(QStringLiteral("time_s"), 0, 86400, std::nullopt, "s");
        c.command = lookup(kCommandNames, kCommandValues,
                           r.choice(QStringLiteral("command"), kCommandNames));
        r.finish();
        s.commands.push_back(c);
    }
    const QJsonArray faults = top.array(QStringLiteral("inject"));
    for (int i = 0; i < faults.size(); ++i) {
        const QString key = QStringLiteral("inject[%1]").arg(i);
        if (!faults[i].isObject()) {
            top.fail(key, QStringLiteral("must be an object {\"time_s\": ..., \"fault\": ...}"));
        }
        JsonObjectReader r(faults[i].toObject(), top.file(), key);
        ScriptedFault f;
        f.timeS = r.number(QStringLiteral("time_s"), 0, 86400, std::nullopt, "s");
        const QString faultName = r.choice(QStringLiteral("fault"), kFaultNames);
        f.fault = lookup(kFaultNames, kFaultValues, faultName);
        // Each fault's parameter has its own meaning and range; the others take none.
        const QString parameter = QStringLiteral("parameter");
        switch (f.fault) {
            case InjectedFault::AngleOffset:
                f.parameter = r.number(parameter, -340, 340, 0.0, "deg");
                break;
            case InjectedFault::PressureALeak:
                f.parameter = r.number(parameter, 0, 1, 0.0);
                break;
            case InjectedFault::SlowRead:
                f.parameter = r.number(parameter, 0, kMaxSlowReadS, 0.0, "s");
                break;
            case InjectedFault::SensorSlipped:
                f.parameter = r.number(parameter, 0, 1, 0.0);
                break;
            default:
                if (r.has(parameter)) {
                    r.fail(
                        parameter,
                        QStringLiteral("is not used by fault '%1': leave it out").arg(faultName));
                }
                break;
        }
        r.finish();
        s.faults.push_back(f);
    }
}

/// After the run's cap: an orderly Stop, given the time Finishing needs (back to rest at the
/// approach speed, then the ramp-down) plus a margin; an emergency stop if even that is not
/// enough. @p drain keeps the consumers going.
template <class Drain>
void finishAtCap(ControlEngine& engine, const CpmSession& session, bool realTime, Drain drain) {
    const CpmSessionConfig& c = session.config();
    const double finishS = 2.0 * c.machineLimitDeg / c.approachSpeedDegPerS + c.rampDownS + 10.0;
    auto over = [&] {
        const SessionState s = session.state();
        return s == SessionState::Done || s == SessionState::SafeStop;
    };
    for (const SessionCommand command : {SessionCommand::Stop, SessionCommand::EmergencyStop}) {
        engine.post(command);
        const double until = engine.timeS() + (command == SessionCommand::Stop ? finishS : 1.0);
        while (!over() && engine.timeS() < until) {
            if (realTime) {
                if (!engine.isRunning()) {
                    engine.start(nullptr);
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            } else {
                engine.runTicks(100);
            }
            drain();
        }
        if (over()) {
            break;
        }
    }
    if (realTime) {
        engine.stop();
    }
}

/// What the consumer side saw of one ring.
struct ConsumerCount {
    std::uint64_t received = 0;
    std::uint64_t gaps = 0;  ///< missing sequence numbers
    std::uint64_t nextSequence = 0;
    std::size_t highWater = 0;
    void see(std::uint64_t sequence) {
        if (sequence > nextSequence) {
            gaps += sequence - nextSequence;
        }
        nextSequence = sequence + 1;
        ++received;
    }
};

/// --device-config for Modbus: the file's settings, checked against the supervisor's device
/// timeout, which bounds every read (a reconnect included). Throws InputError naming the file,
/// the keys and the limit.
ModbusJointConfig modbusConfig(const QString& deviceConfigPath, const SupervisorLimits& limits) {
    if (deviceConfigPath.isEmpty()) {
        return {};
    }
    ModbusJointConfig c = loadModbusDeviceConfig(deviceConfigPath);  // throws InputError
    const double budgetMs = limits.deviceTimeoutS * 1000.0;
    const double worstMs =
        (c.responseTimeoutS + (c.reconnectAttempts > 0 ? c.reconnectTimeoutS : 0.0)) * 1000.0;
    if (worstMs >= budgetMs) {
        throw InputError(
            QStringLiteral("%1: 'response_timeout_ms' + 'reconnect_timeout_ms' (%2 ms) must stay "
                           "below the supervisor's device_timeout_s (%3 ms): raise "
                           "supervisor.device_timeout_s in the scenario or shorten the timeouts")
                .arg(deviceConfigPath)
                .arg(worstMs)
                .arg(budgetMs)
                .toStdString());
    }
    return c;
}

/// --device-config: checked here, before anything is written, so that a bad file is bad input
/// (exit 2) naming the file and key. Throws InputError. Modbus: its settings go to @p factory.
void applyDeviceConfig(const DeviceSpec& spec, const QString& deviceConfig,
                       const SupervisorLimits& limits, AppRigFactory& factory) {
    if (deviceConfig.isEmpty()) {
        return;
    }
    if (spec.kind == DeviceSpec::Kind::Modbus) {
        factory.setModbusConfig(modbusConfig(deviceConfig, limits));
    } else if (spec.kind == DeviceSpec::Kind::Comedi) {
        loadDeviceConfig(deviceConfig);  // the factory reads it again when it builds the rig
    }
}

/// Streams samples.csv as the samples are drained, so a long session needs no memory for its
/// samples. It writes samples.csv.partial (owner-only) and renames it over samples.csv when the
/// session is over: a crash leaves a file that says it is incomplete, never a samples.csv that
/// looks whole, and a failed write leaves the previous samples.csv as it was. The layout is
/// the records' export layout (samplesCsvHeader()), so importSamplesCsv() reads both.
class SampleCsvWriter {
public:
    explicit SampleCsvWriter(const QString& path) : m_file(path) {
        m_file.write(QByteArray(samplesCsvHeader()) + '\n');
        m_buffer.reserve(1 << 20);
    }
    void append(const EngineSample& e) {
        appendSamplesCsvRow(m_buffer, toRecordedSample(e));
        if (m_buffer.size() > (1 << 20) - 1024) {
            flush();
        }
    }
    void flush() {
        m_file.write(m_buffer);
        m_buffer.clear();
    }
    /// Flushes, fsyncs and renames; false with a message naming the OS error when anything
    /// failed on the way.
    bool finish(QString* error) {
        flush();
        return m_file.commit(error);
    }

private:
    PrivateFileWriter m_file;
    QByteArray m_buffer;
};

QByteArray eventsCsv(const std::vector<SessionEvent>& events,
                     const std::vector<RecordedEvent>& extra) {
    QByteArray csv = QByteArray(kEventsCsvHeader) + '\n';
    for (const SessionEvent& e : events) {
        appendEventsCsvRow(csv, toRecordedEvent(e));
    }
    for (const RecordedEvent& e : extra) {
        appendEventsCsvRow(csv, e);
    }
    return csv;
}

/// What --db adds to a session: the records, the acting user, the patient.
struct SessionRecords {
    CliRecords records;
    std::optional<Patient> patient;
    std::optional<Prescription> prescription;
    /// The plan's proposal for this session (the current prescription has a plan).
    std::optional<PlanProposal> planProposal;
};

/// --patient: the patient's current prescription replaces the scenario's; the session must
/// fit it (range, speed, and the prescribed time). Throws InputError naming the field.
void applyPrescription(const Prescription& p, const QString& recordNumber, SessionScenario& s) {
    CpmSessionConfig& c = s.session;
    c.prescribedLowerDeg = p.lowerDeg;
    c.prescribedUpperDeg = p.upperDeg;
    c.prescribedMaxSpeedDegPerS = p.maxSpeedDegPerS;
    s.supervisor.prescribedLowerDeg = p.lowerDeg;
    s.supervisor.prescribedUpperDeg = p.upperDeg;
    const QString context = QStringLiteral(
                                "--patient %1: the scenario's session does not fit the patient's "
                                "prescription (%2 .. %3 deg, at most %4 deg/s, %5 min)")
                                .arg(recordNumber)
                                .arg(p.lowerDeg)
                                .arg(p.upperDeg)
                                .arg(p.maxSpeedDegPerS)
                                .arg(p.sessionMinutes);
    const std::string error = CpmSession::describe(c);
    if (!error.empty()) {
        throw InputError((context + ": session." + toFileKeys(error)).toStdString());
    }
    const CpmSession probe(c);
    const double plannedS =
        c.durationS > 0.0 ? c.durationS : c.cycles * probe.nominalCyclePeriodS();
    if (plannedS > p.sessionMinutes * 60.0 + 1e-6) {
        throw InputError(
            (context +
             QStringLiteral(": session.%1 plans %2 min, more than the prescribed %3 min")
                 .arg(c.durationS > 0.0 ? QStringLiteral("duration_s") : QStringLiteral("cycles"))
                 .arg(plannedS / 60.0, 0, 'f', 1)
                 .arg(p.sessionMinutes))
                .toStdString());
    }
}

}  // namespace

SessionScenario loadSessionScenario(const QString& path) {
    SessionScenario s;
    JsonObjectReader top(readJsonObjectFile(path), path, QString());
    readControllerSection(top, s.controllerKind, s.controllerParameters);
    readSessionSection(top, s.session);
    readSupervisorSection(top, s.session, s.supervisor);
    readDisturbanceSection(top, s.disturbance);
    readPlantOverrides(top, top.object(QStringLiteral("plant")), QStringLiteral("plant"), s.plant);
    s.session.supplyPressureBar = s.plant.supplyPressureBar;
    s.seed =
        static_cast<std::uint64_t>(top.integer(QStringLiteral("seed"), 0, 9007199254740991LL, 1));
    readScript(top, s);
    s.maxDurationS = top.number(QStringLiteral("max_duration_s"), 0, 86400, 0.0, "s");
    top.freeText(QStringLiteral("description"), kMaxDescriptionChars);
    top.finish();
    return s;
}

int sessionCommand(const QStringList& args) {
    QString deviceSpec;
    QString scenarioPath;
    QString outDir;
    QString deviceConfig;
    QString cpu;
    QString dbText;
    QString login;
    QString patientRecord;
    QString gainsPath;
    QString planChoice;
    SessionScenario scenario;
    std::optional<AppRigFactory> factory;
    std::optional<SessionRecords> records;
    const char* const usage =
        "usage: softcpm-cli session --device sim|sim-realtime|modbus://HOST:PORT|"
        "comedi:/dev/comediN --scenario S.json [--out DIR] [--db DB --user LOGIN "
        "[--patient RECORD_NUMBER [--plan accept|scenario]]] [--device-config FILE] "
        "[--gains GAINS.json] [--cpu N] (--out, --db or both)";
    try {
        for (int i = 0; i < args.size(); ++i) {
            const QString& a = args[i];
            QString* target = a == QLatin1String("--device")          ? &deviceSpec
                              : a == QLatin1String("--scenario")      ? &scenarioPath
                              : a == QLatin1String("--out")           ? &outDir
                              : a == QLatin1String("--device-config") ? &deviceConfig
                              : a == QLatin1String("--cpu")           ? &cpu
                              : a == QLatin1String("--db")            ? &dbText
                              : a == QLatin1String("--user")          ? &login
                              : a == QLatin1String("--as")            ? &login
                              : a == QLatin1String("--patient")       ? &patientRecord
                              : a == QLatin1String("--gains")         ? &gainsPath
                              : a == QLatin1String("--plan")          ? &planChoice
                                                                      : nullptr;
            if (target == nullptr || i + 1 >= args.size()) {
                throw InputError(("unexpected argument '" + a + "' (" + usage + ")").toStdString());
            }
            *target = args[++i];
        }
        if (deviceSpec.isEmpty() || scenarioPath.isEmpty() ||
            (outDir.isEmpty() && dbText.isEmpty())) {
            throw InputError(usage);
        }
        if (dbText.isEmpty() && (!login.isEmpty() || !patientRecord.isEmpty())) {
            throw InputError(
                "--user and --patient: only with --db (the session is recorded there)");
        }
        if (!planChoice.isEmpty() && patientRecord.isEmpty()) {
            throw InputError("--plan: only with --db and --patient (the patient's plan)");
        }
        if (!planChoice.isEmpty() && planChoice != QLatin1String("accept") &&
            planChoice != QLatin1String("scenario")) {
            throw InputError(("--plan: '" + planChoice +
                              "' must be accept (the plan's proposal) or scenario (the "
                              "scenario's range and speed, recorded as a change)")
                                 .toStdString());
        }
        if (!cpu.isEmpty()) {
            bool ok = false;
            const int n = cpu.toInt(&ok);
            if (!ok || n < 0 || n > 1023) {
                throw InputError("--cpu: must be a CPU number between 0 and 1023");
            }
        }
        scenario = loadSessionScenario(scenarioPath);
        if (!gainsPath.isEmpty()) {
            // The gain set replaces the defaults and the scenario's values of the same names.
            for (auto& p : loadGainsFor(gainsPath, scenario.controllerKind)) {
                scenario.controllerParameters.push_back(std::move(p));
            }
        }
        QString specError;
        const std::optional<DeviceSpec> spec = DeviceSpec::parse(deviceSpec, &specError);
        if (!spec) {
            throw InputError(("--device: " + specError).toStdString());
        }
        factory.emplace(deviceSpec, deviceConfig, AppRigFactory::ConfigFile::AsGiven);
        applyDeviceConfig(*spec, deviceConfig, scenario.supervisor, *factory);
        if (!dbText.isEmpty()) {
            if (!factory->isSimulation() && patientRecord.isEmpty()) {
                throw InputError(("--patient RECORD_NUMBER: required for a session on a real "
                                  "device (" +
                                  deviceSpec + "); only a simulation may run without a patient")
                                     .toStdString());
            }
            records.emplace();
            records->records = openRecordsAs(dbText, login, QStringLiteral("--user"));
            if (!patientRecord.isEmpty()) {
                RecordStore store(*records->records.db);
                records->patient = store.patientByRecordNumber(patientRecord);
                if (!records->patient) {
                    throw InputError(
                        ("--patient " + patientRecord + ": no patient with this record number")
                            .toStdString());
                }
                records->prescription = store.currentPrescription(records->patient->id);
                if (!records->prescription) {
                    throw InputError(
                        ("--patient " + patientRecord + ": has no prescription valid today")
                            .toStdString());
                }
                records->planProposal = store.nextPlanProposal(records->patient->id);
                if (records->planProposal) {
                    const PlanProposal& p = *records->planProposal;
                    if (planChoice != QLatin1String("scenario")) {
                        scenario.session.lowerDeg = p.settings.lowerDeg;
                        scenario.session.upperDeg = p.settings.upperDeg;
                        scenario.session.speedDegPerS = p.settings.speedDegPerS;
                    }
                    std::printf(
                        "plan step %d of %d (%s): proposed %.1f .. %.1f deg, %.1f deg/s; "
                        "%s\n",
                        p.step, p.steps, p.basis.toUtf8().constData(), p.settings.lowerDeg,
                        p.settings.upperDeg, p.settings.speedDegPerS,
                        planChoice == QLatin1String("scenario")
                            ? "the scenario's range and speed are used"
                            : "accepted");
                    std::fflush(stdout);
                } else if (!planChoice.isEmpty()) {
                    throw InputError(("--plan: patient " + patientRecord +
                                      " has no plan for the current prescription")
                                         .toStdString());
                }
                applyPrescription(*records->prescription, patientRecord, scenario);
            }
        }
        if (!outDir.isEmpty()) {
            QString error;
            if (!makePrivateDirectory(outDir, &error)) {
                throw InputError(("--out: " + error).toStdString());
            }
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "softcpm-cli: %s\n", e.what());
        return 2;
    } catch (const RecordsError& e) {
        return reportRecordsError(e);
    }

    const bool writeFiles = !outDir.isEmpty();
    const bool realTime = factory->needsRealTime();
    std::vector<SessionEvent> events;
    std::vector<RecordedEvent> extraEvents;
    const QDir out(outDir);
    std::optional<SampleCsvWriter> samplesCsv;
    if (writeFiles) {
        samplesCsv.emplace(out.filePath(QStringLiteral("samples.csv")));
    }
    QString writeError;
    auto writeOutputs = [&](const QJsonObject& timing) {
        return !writeFiles ||
               (samplesCsv->finish(&writeError) &&
                writeFileAtomically(out.filePath(QStringLiteral("events.csv")),
                                    eventsCsv(events, extraEvents), &writeError) &&
                writeFileAtomically(out.filePath(QStringLiteral("timing.json")),
                                    QJsonDocument(timing).toJson(QJsonDocument::Indented),
                                    &writeError));
    };

    // The one session runner (as the GUI's): rig, device, engine, record, recorder.
    SessionRequest request;
    request.session = scenario.session;
    request.controllerKind = QString::fromStdString(scenario.controllerKind);
    request.gains = scenario.controllerParameters;
    request.seed = scenario.seed;
    request.simulatedPlant = SimulatedPlant{scenario.plant, scenario.disturbance};
    request.supervisor = scenario.supervisor;
    SessionRunnerOptions options;
    options.realTime = realTime;
    options.cpu = cpu.isEmpty() ? -1 : cpu.toInt();
    SessionRunner runner(*factory, options);
    if (!runner.prepare(request)) {
        if (runner.deviceError().empty()) {
            std::fprintf(stderr, "softcpm-cli: %s\n", runner.error().toLocal8Bit().constData());
            return 1;
        }
        const std::string& error = runner.deviceError();
        std::fprintf(stderr, "softcpm-cli: device %s: %s\n", deviceSpec.toLocal8Bit().constData(),
                     error.c_str());
        RecordedEvent failure;
        failure.kind = QString::fromLatin1(eventKindName(EventKind::Fault));
        failure.cause = QString::fromLatin1(faultKindName(FaultKind::DeviceReadError));
        failure.fromState = QString::fromLatin1(sessionStateName(SessionState::Idle));
        failure.toState = QString::fromLatin1(sessionStateName(SessionState::SafeStop));
        failure.value = failure.limit = std::numeric_limits<double>::quiet_NaN();
        failure.detail = QString::fromStdString(error);
        extraEvents.push_back(failure);
        writeOutputs(QJsonObject{{QStringLiteral("error"), QString::fromStdString(error)}});
        return 1;
    }
    ControlEngine& engine = runner.engine();
    const CpmSession& session = runner.session();

    // --db: the session is recorded exactly as the GUI records it. The recorder is the only
    // consumer of the logger and event rings; this loop then follows the GUI rings.
    std::optional<SessionRecordsTarget> target;
    std::optional<RecordStore> store;
    if (records) {
        store.emplace(*records->records.db);
        target = SessionRecordsTarget{
            &*store, records->records.db->location(), records->records.user,
            records->patient ? records->patient->id : 0, records->planProposal};
    }
    if (!runner.start(target)) {
        std::fprintf(stderr, "softcpm-cli: %s\n", runner.error().toLocal8Bit().constData());
        return runner.startRefused() ? 2 : 1;
    }
    if (!runner.warning().isEmpty()) {
        std::fprintf(stderr, "softcpm-cli: warning: %s\n",
                     runner.warning().toLocal8Bit().constData());
    }
    const qint64 sessionId = runner.sessionId();
    const bool recording = runner.recorder() != nullptr;
    if (recording) {
        std::printf("recording as session %lld in %s\n", static_cast<long long>(sessionId),
                    records->records.db->location().displayName().toLocal8Bit().constData());
        std::fflush(stdout);
    }

    const CpmSessionConfig& sc = scenario.session;
    const double plannedS =
        sc.durationS > 0.0 ? sc.durationS : sc.cycles * session.nominalCyclePeriodS();
    const double maxDuration =
        scenario.maxDurationS > 0.0 ? scenario.maxDurationS : plannedS + 120.0;
    ConsumerCount gui;
    ConsumerCount logger;
    std::size_t nextCommand = 0;
    std::size_t nextFault = 0;
    SessionState lastState = SessionState::Idle;
    auto applyScript = [&](double t) {
        while (nextCommand < scenario.commands.size() &&
               scenario.commands[nextCommand].timeS <= t) {
            engine.post(scenario.commands[nextCommand++].command);
        }
        while (nextFault < scenario.faults.size() && scenario.faults[nextFault].timeS <= t) {
            engine.injectFault(scenario.faults[nextFault].fault,
                               scenario.faults[nextFault].parameter);
            ++nextFault;
        }
    };
    EngineSample sample;
    auto drainGui = [&] {
        gui.highWater = std::max(gui.highWater, engine.guiRing().size());
        while (engine.guiRing().tryPop(sample)) {
            gui.see(sample.sequence);
            if (recording) {
                lastState = sample.state;
                if (samplesCsv) {
                    samplesCsv->append(sample);
                }
            }
        }
        if (recording) {
            SessionEvent e;
            while (engine.guiEventRing().tryPop(e)) {
                events.push_back(e);
            }
        }
    };
    // A failed database write puts the session in its safe state (the runner posts the
    // emergency stop and notes the cause in the record when the database still takes it).
    auto checkRecorder = [&] {
        if (runner.watchRecorder()) {
            std::fprintf(stderr, "softcpm-cli: recording failed: %s; emergency stop\n",
                         runner.recordingFailure().toLocal8Bit().constData());
        }
    };
    auto drainLogger = [&] {
        if (recording) {
            runner.drainRecorder();  // lock-step: one batch per 100 ticks = 100 ms
            checkRecorder();
            return;
        }
        logger.highWater = std::max(logger.highWater, engine.loggerRing().size());
        while (engine.loggerRing().tryPop(sample)) {
            logger.see(sample.sequence);
            lastState = sample.state;
            if (samplesCsv) {
                samplesCsv->append(sample);
            }
        }
        SessionEvent e;
        while (engine.eventRing().tryPop(e)) {
            events.push_back(e);
        }
    };
    auto ended = [&] {
        return lastState == SessionState::Done || lastState == SessionState::SafeStop;
    };

    if (!realTime) {
        const auto guiEvery = static_cast<std::uint64_t>(std::llround(kGuiDrainPeriodS / kPeriodS));
        for (std::uint64_t k = 0; engine.timeS() < maxDuration && !ended(); ++k) {
            applyScript(engine.timeS());
            engine.runTicks(1);
            if (k % guiEvery == 0) {
                drainGui();
            }
            if (k % 100 == 0) {
                drainLogger();
            }
        }
    } else {
        auto nextGui = std::chrono::steady_clock::now();
        while (engine.timeS() < maxDuration && !ended() && engine.isRunning()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            applyScript(engine.timeS());
            if (recording || std::chrono::steady_clock::now() >= nextGui) {
                drainGui();
                nextGui += std::chrono::milliseconds(33);
            }
            drainLogger();
        }
        engine.stop();
    }
    drainGui();
    drainLogger();
    // The cap ended it, not the session: say so, then finish in an orderly way (back to rest,
    // pressures down) so that the record ends in a real state, and exit 1.
    QString capMessage;
    if (!ended()) {
        const double capS = engine.timeS();
        capMessage = QStringLiteral(
                         "the session did not end within %1 s (max_duration_s; planned %2 s) "
                         "and was stopped there in state %3")
                         .arg(maxDuration, 0, 'f', 1)
                         .arg(plannedS, 0, 'f', 1)
                         .arg(QString::fromLatin1(sessionStateName(session.state())));
        std::fprintf(stderr, "softcpm-cli: %s\n", capMessage.toLocal8Bit().constData());
        RecordedEvent cap;
        cap.timeS = capS;
        cap.kind = QString::fromLatin1(eventKindName(EventKind::RunCapReached));
        cap.fromState = cap.toState = QString::fromLatin1(sessionStateName(session.state()));
        cap.value = capS;
        cap.limit = maxDuration;
        cap.detail = capMessage;
        extraEvents.push_back(cap);
        finishAtCap(engine, session, realTime, [&] {
            drainGui();
            drainLogger();
        });
        drainGui();
        drainLogger();
    }
    std::vector<SessionNote> notes;
    if (!capMessage.isEmpty()) {
        notes.push_back({extraEvents.back().timeS,
                         QString::fromLatin1(eventKindName(EventKind::RunCapReached)), capMessage});
    }
    const SessionOutcome outcome = runner.finish(notes);
    checkRecorder();  // a failure in the last batch

    const EngineStats st = engine.stats();
    int exitCode = lastState == SessionState::Done && capMessage.isEmpty() ? 0 : 1;
    QString recordSummary;
    if (recording) {
        const RecorderStats& rs = outcome.recorderStats;
        logger.nextSequence = rs.samplesCommitted + rs.sequenceGaps;
        logger.gaps = rs.sequenceGaps;
        logger.highWater = rs.ringHighWater;
        if (!outcome.closeError.isEmpty()) {
            std::fprintf(stderr, "softcpm-cli: closing session %lld: %s\n",
                         static_cast<long long>(sessionId),
                         outcome.closeError.toLocal8Bit().constData());
            exitCode = 1;
        }
        if (runner.recordingHasFailed()) {
            exitCode = 1;
        }
        recordSummary =
            QStringLiteral(
                "recorded as session %1 (%2, %3 samples, %4 batches, ring high-water %5)")
                .arg(sessionId)
                .arg(sessionStatusName(outcome.status))
                .arg(rs.samplesCommitted)
                .arg(rs.batches)
                .arg(rs.ringHighWater);
    }
    const QJsonObject timing{
        {QStringLiteral("mode"),
         realTime ? QStringLiteral("real_time") : QStringLiteral("lock_step")},
        {QStringLiteral("ticks"), static_cast<double>(st.ticks)},
        {QStringLiteral("latency_p50_us"), st.latencyP50Us},
        {QStringLiteral("latency_p99_us"), st.latencyP99Us},
        {QStringLiteral("latency_max_us"), st.latencyMaxUs},
        {QStringLiteral("compute_p50_us"), st.computeP50Us},
        {QStringLiteral("compute_max_us"), st.computeMaxUs},
        {QStringLiteral("overruns"), static_cast<double>(st.overruns)},
        {QStringLiteral("missed_deadlines"), static_cast<double>(st.missedDeadlines)},
        {QStringLiteral("realtime_scheduling"), st.realtimeScheduling},
        {QStringLiteral("ring_capacity"), static_cast<double>(runner.engineConfig().ringCapacity)},
        {QStringLiteral("samples_lost"),
         QJsonObject{
             {QStringLiteral("gui"), static_cast<double>(gui.gaps + st.ticks - gui.nextSequence)},
             {QStringLiteral("logger"),
              static_cast<double>(logger.gaps + st.ticks - logger.nextSequence)}}},
        {QStringLiteral("ring_high_water"),
         QJsonObject{{QStringLiteral("gui"), static_cast<double>(gui.highWater)},
                     {QStringLiteral("logger"), static_cast<double>(logger.highWater)}}},
        {QStringLiteral("final_state"), QString::fromLatin1(sessionStateName(lastState))}};
    if (runner.recordingHasFailed()) {
        RecordedEvent note;
        note.timeS = engine.timeS();
        note.kind = QStringLiteral("recording_failed");
        note.value = note.limit = std::numeric_limits<double>::quiet_NaN();
        note.detail = runner.recordingFailure();
        extraEvents.push_back(note);
    }
    if (!writeOutputs(timing)) {
        std::fprintf(stderr, "softcpm-cli: %s\n", writeError.toLocal8Bit().constData());
        return 1;
    }
    std::printf("session %s after %.3f s (%llu ticks); latency p99 %.0f us, overruns %llu%s%s\n",
                sessionStateName(lastState), static_cast<double>(st.ticks) * kPeriodS,
                static_cast<unsigned long long>(st.ticks), st.latencyP99Us,
                static_cast<unsigned long long>(st.overruns),
                writeFiles ? (" -> " + outDir).toLocal8Bit().constData() : "",
                recording ? ("; " + recordSummary).toLocal8Bit().constData() : "");
    if (lastState == SessionState::SafeStop) {
        for (const SessionEvent& e : events) {
            if (e.kind == EventKind::Fault) {
                std::fprintf(stderr, "softcpm-cli: session stopped by fault %s at %.3f s\n",
                             faultKindName(e.fault), e.timeS);
                break;
            }
        }
        return 1;
    }
    return exitCode;
}

}  // namespace softcpm
