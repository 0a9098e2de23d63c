#include "ui/records/SessionExport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QSqlError>
#include <QSqlQuery>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SampleStorage.h"
#include "ui/records/SessionArchive.h"

namespace softcpm {

const char* const kEventsCsvHeader =
    "time_s,kind,cause,from_state,to_state,value,limit,channel,detail";

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const int kSampleColumns = static_cast<int>(SampleChannelId::Count);

/// Appends a number with a fixed number of decimals (or "nan", "inf", "-inf").
void appendFixed(QByteArray& out, double value, int decimals) {
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    out.append(buffer, result.ptr - buffer);
}

void appendGeneral(QByteArray& out, double value, int digits) {
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
    out.append(buffer, result.ptr - buffer);
}

/// A CSV field: quoted when it holds a separator, quote or line break.
QByteArray csvField(const QString& text) {
    QByteArray bytes = text.toUtf8();
    if (bytes.contains(',') || bytes.contains('"') || bytes.contains('\n') ||
        bytes.contains('\r')) {
        bytes.replace("\"", "\"\"");
        return '"' + bytes + '"';
    }
    return bytes;
}

double realOrNaN(const QVariant& v) { return v.isNull() ? kNaN : v.toDouble(); }

QString isoUtc(const QDateTime& t) {
    return t.isValid() ? t.toUTC().toString(Qt::ISODateWithMs) : QString();
}

[[noreturn]] void throwQueryError(const QString& what, const QSqlQuery& query) {
    throw RecordsError(QStringLiteral("%1: %2").arg(what, query.lastError().text()));
}

SessionRecord requireSession(Database& db, qint64 sessionId) {
    RecordStore store(db);
    std::optional<SessionRecord> session = store.session(sessionId);
    if (!session) {
        throw RecordsError(QStringLiteral("session %1 does not exist in %2")
                               .arg(sessionId)
                               .arg(db.location().displayName()));
    }
    return *session;
}

QJsonObject patientJson(const Patient& p) {
    return QJsonObject{{QStringLiteral("record_number"), p.recordNumber},
                       {QStringLiteral("name"), p.name},
                       {QStringLiteral("date_of_birth"), p.dateOfBirth.toString(Qt::ISODate)},
                       {QStringLiteral("joint"), p.joint},
                       {QStringLiteral("side"), p.side},
                       {QStringLiteral("notes"), p.notes}};
}

QJsonObject prescriptionJson(const Prescription& p) {
    return QJsonObject{{QStringLiteral("lower_deg"), p.lowerDeg},
                       {QStringLiteral("upper_deg"), p.upperDeg},
                       {QStringLiteral("max_speed_deg_per_s"), p.maxSpeedDegPerS},
                       {QStringLiteral("session_minutes"), p.sessionMinutes},
                       {QStringLiteral("valid_from"), p.validFrom.toString(Qt::ISODate)},
                       {QStringLiteral("notes"), p.notes},
                       {QStringLiteral("created_at"), isoUtc(p.createdAt)}};
}

void writeOrThrow(const QString& path, const QByteArray& bytes) {
    QString error;
    if (!writePrivateFile(path, bytes, &error)) throw RecordsError(error);
}

// --- import ---------------------------------------------------------------------------------

const QList<QByteArray>& sampleColumnNames() {
    static const QList<QByteArray> names = samplesCsvHeader().split(',');
    return names;
}

class CsvProblem {
public:
    CsvProblem(const QString& path) : m_path(path) {}
    [[noreturn]] void fail(qint64 line, int column, const QString& why) const {
        const QList<QByteArray>& names = sampleColumnNames();
        const QString name = column >= 1 && column <= names.size()
                                 ? QString::fromLatin1(names[column - 1])
                                 : QStringLiteral("beyond the last column");
        throw InvalidRecord(QStringLiteral("%1: line %2, column %3 (%4): %5")
                                .arg(m_path)
                                .arg(line)
                                .arg(column)
                                .arg(name, why));
    }

private:
    QString m_path;
};

QString quoted(QByteArrayView field) {
    QString text = QString::fromUtf8(field.data(), field.size());
    if (text.size() > 40) {
        text = text.left(40) + QStringLiteral("...");
    }
    return QLatin1Char('\'') + text + QLatin1Char('\'');
}

double parseReal(QByteArrayView field, const CsvProblem& problem, qint64 line, int column) {
    double value = 0.0;
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (field.isEmpty()) {
        problem.fail(line, column, QStringLiteral("empty, expected a number"));
    }
    if (*begin == '+') {
        problem.fail(line, column, QStringLiteral("%1 is not a number").arg(quoted(field)));
    }
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end) {
        problem.fail(line, column, QStringLiteral("%1 is not a number").arg(quoted(field)));
    }
    return value;
}

std::uint64_t parseUnsigned(QByteArrayView field, const CsvProblem& problem, qint64 line,
                            int column, std::uint64_t max) {
    std::uint64_t value = 0;
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (field.isEmpty()) {
        problem.fail(line, column, QStringLiteral("empty, expected a whole number"));
    }
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end || value > max) {
        problem.fail(line, column,
                     QStringLiteral("%1 is not a whole number between 0 and %2")
                         .arg(quoted(field))
                         .arg(max));
    }
    return value;
}

/// Splits at commas into views of @p line (reused vector: no allocation per row).
void splitFields(const QByteArray& line, std::vector<QByteArrayView>& fields) {
    fields.clear();
    qsizetype start = 0;
    for (qsizetype i = 0; i <= line.size(); ++i) {
        if (i == line.size() || line[i] == ',') {
            fields.emplace_back(line.constData() + start, i - start);
            start = i + 1;
        }
    }
}

/// Parses column @p column of a samples.csv row as channel @p c into @p s (checks against
/// the row before, @p previous, where the channel must increase or not go back).
void parseSampleField(const SampleChannel& c, QByteArrayView field, const RecordedSample* previous,
                      RecordedSample& s, const CsvProblem& problem, qint64 line, int column) {
    switch (c.type) {
        case SampleValueType::Sequence: {
            const std::uint64_t value = parseUnsigned(field, problem, line, column,
                                                      std::numeric_limits<std::int64_t>::max());
            if (previous != nullptr && value <= previous->sequence) {
                problem.fail(line, column,
                             QStringLiteral("sequence %1 after %2: the sequence must increase")
                                 .arg(value)
                                 .arg(previous->sequence));
            }
            c.set(s, static_cast<double>(value));
            return;
        }
        case SampleValueType::Time: {
            const double value = parseReal(field, problem, line, column);
            if (!std::isfinite(value) || value < 0.0) {
                problem.fail(line, column,
                             QStringLiteral("%1 must be a finite time >= 0 s").arg(quoted(field)));
            }
            if (previous != nullptr && value < c.get(*previous)) {
                problem.fail(line, column,
                             QStringLiteral("time %1 s goes back from %2 s")
                                 .arg(value)
                                 .arg(c.get(*previous)));
            }
            c.set(s, value);
            return;
        }
        case SampleValueType::State: {
            const int state = sessionStateNumber(QString::fromLatin1(field.data(), field.size()));
            if (state < 0) {
                problem.fail(
                    line, column,
                    QStringLiteral("%1 is not a session state (%2)")
                        .arg(quoted(field), sessionStateTexts().join(QStringLiteral(", "))));
            }
            c.set(s, state);
            return;
        }
        case SampleValueType::Real:
            c.set(s, parseReal(field, problem, line, column));
            return;
        case SampleValueType::Flags:
            c.set(s, static_cast<double>(
                         parseUnsigned(field, problem, line, column, sampleFlagsMask())));
            return;
    }
}

}  // namespace

// --- rows -----------------------------------------------------------------------------------

RecordedSample toRecordedSample(const EngineSample& e) {
    RecordedSample r;
    for (const SampleChannel& c : sampleChannels()) c.set(r, storedValue(c, c.fromEngine(e)));
    return r;
}

RecordedEvent toRecordedEvent(const SessionEvent& e) {
    RecordedEvent r;
    r.timeS = e.timeS;
    r.kind = QString::fromLatin1(eventKindName(e.kind));
    // As the recorder stores it: no cause is an empty field, a refused command is named.
    r.cause = e.fault == FaultKind::None ? QString() : QString::fromLatin1(faultKindName(e.fault));
    r.fromState = sessionStateText(static_cast<int>(e.fromState));
    r.toState = sessionStateText(static_cast<int>(e.toState));
    r.value = e.value;
    r.limit = e.limit;
    r.channel = e.channel;
    if (e.kind == EventKind::CommandRefused && std::isfinite(e.value)) {
        r.detail = QString::fromLatin1(
            sessionCommandName(static_cast<SessionCommand>(static_cast<int>(e.value))));
    } else if (e.kind == EventKind::Fault) {
        // A device failure in words: "Modbus exception 02 (illegal data address) on read".
        r.detail = QString::fromStdString(faultDetailText(e.fault, e.detail));
    }
    return r;
}

void appendSamplesCsvRow(QByteArray& csv, const RecordedSample& s) {
    char buffer[32];
    bool first = true;
    for (const SampleChannel& c : sampleChannels()) {
        if (!first) csv += ',';
        first = false;
        switch (c.type) {
            case SampleValueType::Sequence:
            case SampleValueType::Flags: {
                const auto end = std::to_chars(buffer, buffer + sizeof buffer,
                                               static_cast<std::uint64_t>(c.get(s)));
                csv.append(buffer, end.ptr - buffer);
                break;
            }
            case SampleValueType::State:
                csv += s.state.toLatin1();
                break;
            case SampleValueType::Time:
            case SampleValueType::Real:
                if (c.csvDecimals >= 0) {
                    appendFixed(csv, c.get(s), c.csvDecimals);
                } else {
                    appendGeneral(csv, c.get(s), 6);
                }
                break;
        }
    }
    csv += '\n';
}

void appendEventsCsvRow(QByteArray& csv, const RecordedEvent& e) {
    appendFixed(csv, e.timeS, 4);
    csv += ',' + csvField(e.kind) + ',' + csvField(e.cause) + ',' + csvField(e.fromState) + ',' +
           csvField(e.toState) + ',';
    appendGeneral(csv, e.value, 6);
    csv += ',';
    appendGeneral(csv, e.limit, 6);
    csv += ',' + QByteArray::number(e.channel) + ',' + csvField(e.detail) + '\n';
}

QJsonObject cpmSettingsToJson(const CpmSessionConfig& c) {
    return QJsonObject{
        {QStringLiteral("lower_deg"), c.lowerDeg},
        {QStringLiteral("upper_deg"), c.upperDeg},
        {QStringLiteral("speed_deg_per_s"), c.speedDegPerS},
        {QStringLiteral("acceleration_deg_per_s2"), c.accelerationDegPerS2},
        {QStringLiteral("pause_lower_s"), c.pauseLowerS},
        {QStringLiteral("pause_upper_s"), c.pauseUpperS},
        {QStringLiteral("cycles"), c.cycles},
        {QStringLiteral("duration_s"), c.durationS},
        {QStringLiteral("warmup_cycles"), c.warmupCycles},
        {QStringLiteral("prescribed_lower_deg"), c.prescribedLowerDeg},
        {QStringLiteral("prescribed_upper_deg"), c.prescribedUpperDeg},
        {QStringLiteral("prescribed_max_speed_deg_per_s"), c.prescribedMaxSpeedDegPerS},
        {QStringLiteral("machine_limit_deg"), c.machineLimitDeg},
        {QStringLiteral("rest_angle_deg"), c.restAngleDeg},
        {QStringLiteral("approach_speed_deg_per_s"), c.approachSpeedDegPerS},
        {QStringLiteral("approach_acceleration_deg_per_s2"), c.approachAccelerationDegPerS2},
        {QStringLiteral("nominal_pressure_bar"), c.nominalPressureBar},
        {QStringLiteral("supply_pressure_bar"), c.supplyPressureBar},
        {QStringLiteral("checks_duration_s"), c.checksDurationS},
        {QStringLiteral("checks_pressure_tolerance_bar"), c.checksPressureToleranceBar},
        {QStringLiteral("ramp_down_s"), c.rampDownS},
        {QStringLiteral("rest_pressure_bar"), c.restPressureBar},
        {QStringLiteral("reverse_on_load"), c.reverseOnLoadEnabled},
        {QStringLiteral("reverse_on_load_threshold_nm"), c.reverseOnLoadThresholdNm},
        {QStringLiteral("reverse_on_load_hold_s"), c.reverseOnLoadHoldS},
        {QStringLiteral("comfort_shrink_deg"), c.comfortShrinkDeg},
        {QStringLiteral("comfort_cycles"), c.comfortCycles},
        {QStringLiteral("comfort_climb_deg_per_cycle"), c.comfortClimbDegPerCycle},
        {QStringLiteral("patient_stop_reaction"), c.patientStopReaction == PatientStopReaction::Stop
                                                      ? QStringLiteral("stop")
                                                      : QStringLiteral("reverse")},
    };
}

QJsonObject controllerGainsToJson(const Controller& controller) {
    QJsonObject gains;
    for (const ParameterSpec& spec : controller.parameterSpecs()) {
        gains.insert(QString::fromStdString(spec.name), controller.parameter(spec.name));
    }
    return gains;
}

// --- reading the records --------------------------------------------------------------------

void forEachSample(Database& db, qint64 sessionId,
                   const std::function<void(const RecordedSample&)>& visit) {
    forEachStoredSample(db, sessionId, {}, visit, nullptr);
}

std::vector<RecordedSample> loadSamples(Database& db, qint64 sessionId) {
    std::vector<RecordedSample> samples;
    forEachSample(db, sessionId, [&](const RecordedSample& s) { samples.push_back(s); });
    return samples;
}

std::vector<RecordedEvent> loadEvents(Database& db, qint64 sessionId) {
    QSqlQuery query(db.sql());
    query.setForwardOnly(true);
    if (!query.prepare(QStringLiteral(
            "SELECT time_s, kind, cause, from_state, to_state, value, limit_value, channel, "
            "detail FROM events WHERE session_id = ? ORDER BY time_s, id"))) {
        throwQueryError(QStringLiteral("reading the events of session %1").arg(sessionId), query);
    }
    query.addBindValue(sessionId);
    if (!query.exec()) {
        throwQueryError(QStringLiteral("reading the events of session %1").arg(sessionId), query);
    }
    std::vector<RecordedEvent> events;
    while (query.next()) {
        RecordedEvent e;
        e.timeS = query.value(0).toDouble();
        e.kind = query.value(1).toString();
        e.cause = query.value(2).toString();
        e.fromState = query.value(3).toString();
        e.toState = query.value(4).toString();
        e.value = realOrNaN(query.value(5));
        e.limit = realOrNaN(query.value(6));
        e.channel = query.value(7).toInt();
        e.detail = query.value(8).toString();
        events.push_back(std::move(e));
    }
    return events;
}

std::optional<Prescription> prescriptionAtSessionStart(Database& db, const SessionRecord& session) {
    if (session.patientId == 0) {
        return std::nullopt;
    }
    RecordStore store(db);
    const QDate day = session.startedAt.toUTC().date();
    for (const Prescription& p : store.prescriptions(session.patientId)) {  // newest first
        const bool createdBefore = !p.createdAt.isValid() || p.createdAt <= session.startedAt;
        if (p.validFrom.isValid() && p.validFrom <= day && createdBefore) {
            return p;
        }
    }
    return std::nullopt;
}

QJsonObject sessionSummaryJson(Database& db, qint64 sessionId) {
    const SessionRecord s = requireSession(db, sessionId);
    RecordStore store(db);
    QJsonObject session{
        {QStringLiteral("id"), static_cast<double>(s.id)},
        {QStringLiteral("status"), sessionStatusName(s.status)},
        {QStringLiteral("started_at"), isoUtc(s.startedAt)},
        {QStringLiteral("ended_at"),
         s.endedAt.isValid() ? QJsonValue(isoUtc(s.endedAt)) : QJsonValue(QJsonValue::Null)},
        {QStringLiteral("device"), s.device},
        {QStringLiteral("simulation"), s.simulation},
        {QStringLiteral("station"), s.station},
        {QStringLiteral("program_version"), s.programVersion},
        {QStringLiteral("sample_count"), static_cast<double>(s.sampleCount)},
    };
    if (const std::optional<User> user = store.user(s.userId)) {
        session.insert(QStringLiteral("user"),
                       QJsonObject{{QStringLiteral("login"), user->login},
                                   {QStringLiteral("full_name"), user->fullName},
                                   {QStringLiteral("role"), roleName(user->role)}});
    }
    QJsonObject summary{
        {QStringLiteral("format"), QStringLiteral("softcpm-session")},
        {QStringLiteral("format_version"), 1},
        {QStringLiteral("exported_by"),
         QStringLiteral("SoftCPM %1").arg(QCoreApplication::applicationVersion())},
        {QStringLiteral("session"), session},
        {QStringLiteral("cpm_settings"), s.cpmSettings},
        {QStringLiteral("controller"), QJsonObject{{QStringLiteral("kind"), s.controllerKind},
                                                   {QStringLiteral("gain_set"), s.gainSetName},
                                                   {QStringLiteral("gains"), s.gains}}},
        {QStringLiteral("calibration"), s.calibration},
        {QStringLiteral("metrics"), s.metrics},
        // The therapy plan step the session was (proposal and accepted settings); null: none.
        {QStringLiteral("plan_step"),
         s.planStep ? QJsonValue(s.planStep->toJson()) : QJsonValue(QJsonValue::Null)},
    };
    if (s.patientId != 0) {
        if (const std::optional<Patient> patient = store.patient(s.patientId)) {
            summary.insert(QStringLiteral("patient"), patientJson(*patient));
        }
        if (const std::optional<Prescription> p = prescriptionAtSessionStart(db, s)) {
            summary.insert(QStringLiteral("prescription"), prescriptionJson(*p));
        }
    }
    return summary;
}

std::vector<DamagedSampleBlock> exportSessionFiles(
    Database& db, qint64 sessionId, const QString& dir,
    const std::function<void(qint64 done, qint64 total)>& progress) {
    requireSamplesInDatabase(db, sessionId);  // archived: refused before anything is written
    const QJsonObject summary = sessionSummaryJson(db, sessionId);  // throws if it is not there
    QString error;
    if (!makePrivateDirectory(dir, &error)) throw RecordsError(error);
    const QDir out(dir);

    const QString samplesPath = out.filePath(QStringLiteral("samples.csv"));
    QSaveFile samples(samplesPath);
    if (!openPrivateSaveFile(samples, &error)) throw RecordsError(error);
    QByteArray buffer = samplesCsvHeader() + '\n';
    buffer.reserve(1 << 20);
    bool writeOk = true;
    std::vector<DamagedSampleBlock> damaged;
    const qint64 total = static_cast<qint64>(summary.value(QStringLiteral("session"))
                                                 .toObject()
                                                 .value(QStringLiteral("sample_count"))
                                                 .toDouble());
    qint64 done = 0;
    forEachStoredSample(
        db, sessionId, {},
        [&](const RecordedSample& s) {
            appendSamplesCsvRow(buffer, s);
            if (progress && ++done % 10000 == 0) progress(done, total);
            if (buffer.size() > (1 << 20) - 512) {
                writeOk = writeOk && samples.write(buffer) == buffer.size();
                buffer.clear();
            }
        },
        &damaged);
    writeOk = writeOk && samples.write(buffer) == buffer.size();
    if (!writeOk) {
        samples.cancelWriting();
        throw RecordsError(QStringLiteral("%1: cannot be written (the old file is unchanged): %2")
                               .arg(samplesPath, samples.errorString()));
    }
    if (!commitPrivateSaveFile(samples, &error)) throw RecordsError(error);
    if (progress) progress(total, total);

    QByteArray events = QByteArray(kEventsCsvHeader) + '\n';
    for (const RecordedEvent& e : loadEvents(db, sessionId)) {
        appendEventsCsvRow(events, e);
    }
    writeOrThrow(out.filePath(QStringLiteral("events.csv")), events);
    writeOrThrow(out.filePath(QStringLiteral("session.json")),
                 QJsonDocument(summary).toJson(QJsonDocument::Indented));
    return damaged;
}

// --- import ---------------------------------------------------------------------------------

std::vector<RecordedSample> importSamplesCsv(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw RecordsError(QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString()));
    }
    const CsvProblem problem(QFileInfo(path).fileName());
    const QList<QByteArray>& names = sampleColumnNames();
    std::vector<RecordedSample> samples;
    QByteArray line;
    std::vector<QByteArrayView> fields;
    qint64 lineNumber = 0;
    qint64 emptyLine = 0;  // an empty line is allowed only at the very end
    while (!file.atEnd()) {
        line = file.readLine();
        ++lineNumber;
        if (line.endsWith('\n')) {
            line.chop(1);
        }
        if (line.endsWith('\r')) {
            line.chop(1);
        }
        if (line.isEmpty() && lineNumber > 1) {
            emptyLine = emptyLine == 0 ? lineNumber : emptyLine;
            continue;
        }
        if (emptyLine != 0) {
            problem.fail(emptyLine, 1, QStringLiteral("empty line inside the file"));
        }
        splitFields(line, fields);
        if (lineNumber == 1) {
            if (line.isEmpty()) {
                problem.fail(1, 1,
                             QStringLiteral("empty; expected the header '%1'")
                                 .arg(QString::fromLatin1(samplesCsvHeader())));
            }
            for (int c = 0; c < std::max<int>(static_cast<int>(fields.size()), kSampleColumns);
                 ++c) {
                if (c >= static_cast<int>(fields.size())) {
                    problem.fail(1, c + 1,
                                 QStringLiteral("header column missing: not a samples.csv of "
                                                "SoftCPM (expected '%1')")
                                     .arg(QString::fromLatin1(samplesCsvHeader())));
                }
                if (c >= kSampleColumns || fields[c] != names[c]) {
                    problem.fail(
                        1, c + 1,
                        QStringLiteral("header is %1: not a samples.csv of SoftCPM "
                                       "(expected '%2')")
                            .arg(quoted(fields[c]), QString::fromLatin1(samplesCsvHeader())));
                }
            }
            continue;
        }
        if (static_cast<int>(fields.size()) != kSampleColumns) {
            const int column = static_cast<int>(fields.size()) < kSampleColumns
                                   ? static_cast<int>(fields.size()) + 1
                                   : kSampleColumns + 1;
            problem.fail(lineNumber, column,
                         QStringLiteral("the row has %1 columns, expected %2")
                             .arg(static_cast<int>(fields.size()))
                             .arg(kSampleColumns));
        }
        RecordedSample s;
        const RecordedSample* previous = samples.empty() ? nullptr : &samples.back();
        const std::span<const SampleChannel> channels = sampleChannels();
        for (int c = 0; c < kSampleColumns; ++c) {
            parseSampleField(channels[static_cast<std::size_t>(c)], fields[c], previous, s, problem,
                             lineNumber, c + 1);
        }
        samples.push_back(std::move(s));
    }
    if (lineNumber == 0) {
        problem.fail(1, 1,
                     QStringLiteral("the file is empty; expected the header '%1'")
                         .arg(QString::fromLatin1(samplesCsvHeader())));
    }
    return samples;
}

}  // namespace softcpm
