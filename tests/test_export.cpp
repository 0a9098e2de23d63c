// Records through the softcpm-cli binary, end to end: a clinic set up from scratch (first
// administrator, a therapist, a patient with a prescription), a lock-step session recorded
// with --db, the session list, the export (samples.csv, events.csv, session.json, report.pdf),
// the CSV import of what was exported, and the refusals: malformed CSV files with line and
// column, a wrong password, bad options (exit 2, the option named).
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <memory>

#include "CliTestSupport.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"

namespace softcpm {
namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_export";
    static char* argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

using test_support::CliRun;

/// Runs softcpm-cli with @p args; @p password / @p newPassword go into the environment.
CliRun cli(const QStringList& args, const QString& password = QString(),
           const QString& newPassword = QString()) {
    return test_support::runCli(args, password, newPassword, 120000);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

qint64 countLines(const QByteArray& bytes) { return bytes.count('\n'); }

const char* const kScenario = test_support::kLockStepSessionScenario;

const QString kAdminPassword = QStringLiteral("admin-secret-1");
const QString kTherapistPassword = QStringLiteral("therapist-secret-2");

/// The clinic of every test: a database with an administrator, a therapist and a patient,
/// and one recorded session, made once for the whole suite through the CLI.
class Export : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        app();
        s_dir = std::make_unique<QTemporaryDir>();
        s_db = s_dir->filePath(QStringLiteral("records.sqlite"));
        s_setupLog.clear();
        auto step = [](const QString& what, const CliRun& r, int expected = 0) {
            s_setupLog +=
                QStringLiteral("== %1 -> %2\n%3\n").arg(what).arg(r.exitCode).arg(r.all());
            if (r.exitCode != expected) {
                s_setupFailed = true;
            }
            return r;
        };
        step("first administrator", cli({"user", "add", "--db", s_db, "--login", "admin", "--name",
                                         "Ada Admin", "--role", "administrator"},
                                        QString(), kAdminPassword));
        step("therapist", cli({"user", "add", "--db", s_db, "--login", "tina", "--name",
                               "Tina Therapist", "--role", "therapist", "--as", "admin"},
                              kAdminPassword, kTherapistPassword));
        step(
            "patient",
            cli({"patient",         "add",    "--db",        s_db,        "--as",      "tina",
                 "--record-number", "K-1001", "--name",      "Karl Knee", "--born",    "1960-04-01",
                 "--joint",         "knee",   "--side",      "left",      "--lower",   "-30",
                 "--upper",         "30",     "--max-speed", "10",        "--minutes", "30"},
                kTherapistPassword));
        const QString scenario = s_dir->filePath(QStringLiteral("scenario.json"));
        QFile f(scenario);
        f.open(QIODevice::WriteOnly);
        f.write(kScenario);
        f.close();
        s_cliOut = s_dir->filePath(QStringLiteral("cli-out"));
        s_sessionRun =
            step("session", cli({"session", "--device", "sim", "--scenario", scenario, "--db", s_db,
                                 "--user", "tina", "--patient", "K-1001", "--out", s_cliOut},
                                kTherapistPassword));
        const QRegularExpression id(QStringLiteral("recording as session (\\d+)"));
        const auto m = id.match(s_sessionRun.out);
        s_sessionId = m.hasMatch() ? m.captured(1).toLongLong() : 0;
        s_export = s_dir->filePath(QStringLiteral("export"));
        s_exportRun = step("export", cli({"export", "--db", s_db, "--user", "tina", "--session",
                                          QString::number(s_sessionId), "--out", s_export},
                                         kTherapistPassword));
    }
    static void TearDownTestSuite() { s_dir.reset(); }

    void SetUp() override { ASSERT_FALSE(s_setupFailed) << s_setupLog.toStdString(); }

    QString exported(const char* name) const {
        return QDir(s_export).filePath(QString::fromLatin1(name));
    }

    static inline std::unique_ptr<QTemporaryDir> s_dir;
    static inline QString s_db, s_cliOut, s_export, s_setupLog;
    static inline bool s_setupFailed = false;
    static inline CliRun s_sessionRun, s_exportRun;
    static inline qint64 s_sessionId = 0;
};

TEST(RecordedEvents, ADeviceFailureKeepsItsCauseAndItsWordsInEventsCsv) {
    SessionEvent e;
    e.timeS = 3.25;
    e.kind = EventKind::Fault;
    e.fault = FaultKind::DeviceReplyTimeout;
    e.value = 3;
    e.limit = 3;
    e.detail.number = 5.0;
    setFaultDetailText(e.detail, "read");
    const RecordedEvent r = toRecordedEvent(e);
    EXPECT_EQ(r.cause, QStringLiteral("device_reply_timeout"));
    EXPECT_EQ(r.detail, QStringLiteral("no reply within 5 ms on read"));
    QByteArray csv;
    appendEventsCsvRow(csv, r);
    EXPECT_TRUE(csv.contains("device_reply_timeout")) << csv.constData();
    EXPECT_TRUE(csv.contains("no reply within 5 ms on read")) << csv.constData();
}

TEST_F(Export, TheSessionIsRecordedCompletedWithEveryTick) {
    ASSERT_GT(s_sessionId, 0) << s_sessionRun.all().toStdString();
    EXPECT_EQ(s_sessionRun.exitCode, 0);
    auto db = Database::open(DatabaseLocation::parse(s_db));
    RecordStore store(*db);
    const std::optional<SessionRecord> session = store.session(s_sessionId);
    ASSERT_TRUE(session);
    EXPECT_EQ(session->status, SessionStatus::Completed);
    EXPECT_TRUE(session->simulation);
    EXPECT_EQ(session->controllerKind, QStringLiteral("ASTFC"));
    const std::optional<Patient> patient = store.patientByRecordNumber(QStringLiteral("K-1001"));
    ASSERT_TRUE(patient);
    EXPECT_EQ(session->patientId, patient->id);
    // --patient replaced the scenario's prescription (-40..40, 30 deg/s) by the patient's.
    EXPECT_EQ(session->cpmSettings.value(QStringLiteral("prescribed_lower_deg")).toDouble(), -30.0);
    EXPECT_EQ(
        session->cpmSettings.value(QStringLiteral("prescribed_max_speed_deg_per_s")).toDouble(),
        10.0);
    EXPECT_EQ(session->cpmSettings.value(QStringLiteral("cycles")).toInt(), 3);
    EXPECT_TRUE(session->gains.contains(QStringLiteral("slope_per_s")));

    const QJsonObject timing =
        QJsonDocument::fromJson(readAll(QDir(s_cliOut).filePath(QStringLiteral("timing.json"))))
            .object();
    const qint64 ticks = static_cast<qint64>(timing.value(QStringLiteral("ticks")).toDouble());
    EXPECT_GT(ticks, 8000);  // ~10 s of 1 kHz
    EXPECT_EQ(session->sampleCount, ticks);
    EXPECT_EQ(timing.value(QStringLiteral("samples_lost"))
                  .toObject()
                  .value(QStringLiteral("logger"))
                  .toDouble(),
              0.0);
    EXPECT_EQ(session->metrics.value(QStringLiteral("samples")).toDouble(),
              static_cast<double>(ticks));
}

TEST_F(Export, TheSessionListShowsItWithPatientAndStatus) {
    const CliRun all = cli({"sessions", "--db", s_db, "--as", "tina"}, kTherapistPassword);
    ASSERT_EQ(all.exitCode, 0) << all.all().toStdString();
    const QString line =
        all.out.split('\n')
            .filter(QRegularExpression(QStringLiteral("^\\s*%1\\s").arg(s_sessionId)))
            .value(0);
    EXPECT_TRUE(line.contains(QStringLiteral("K-1001"))) << all.out.toStdString();
    EXPECT_TRUE(line.contains(QStringLiteral("completed"))) << all.out.toStdString();
    EXPECT_TRUE(line.contains(QStringLiteral("tina"))) << all.out.toStdString();
    const CliRun byPatient =
        cli({"sessions", "--db", s_db, "--as", "tina", "--patient", "K-1001"}, kTherapistPassword);
    ASSERT_EQ(byPatient.exitCode, 0);
    EXPECT_TRUE(byPatient.out.contains(QStringLiteral("K-1001")));
    const CliRun unknown =
        cli({"sessions", "--db", s_db, "--as", "tina", "--patient", "NOPE"}, kTherapistPassword);
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("--patient NOPE")))
        << unknown.all().toStdString();
}

// whatif reads the recorded session from the records as export does: the replay of the
// session from --db equals the one from the exported samples.csv; a wrong session, a second
// source or a missing --user is refused (exit 2) with the option named, nothing written.
TEST_F(Export, WhatIfReplaysASessionFromTheRecords) {
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("model"));
    CliRun r = cli({"identify", "--device", "sim", "--no-patient-attached", "--out", model});
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QString tuned = dir.filePath(QStringLiteral("tuned"));
    r = cli(
        {"tune", "--model", QDir(model).filePath(QStringLiteral("model.json")), "--out", tuned});
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QStringList common{"--model",      QDir(model).filePath(QStringLiteral("model.json")),
                             "--gains",      QDir(tuned).filePath(QStringLiteral("gains.json")),
                             "--controller", "PID"};
    const QString fromDb = dir.filePath(QStringLiteral("from-db"));
    r = cli(QStringList{"whatif", "--db", s_db, "--user", "tina", "--session",
                        QString::number(s_sessionId), "--out", fromDb} +
                common,
            kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("| recorded |"))) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("| what-if: PID"))) << r.all().toStdString();
    const QString fromCsv = dir.filePath(QStringLiteral("from-csv"));
    const CliRun csv =
        cli(QStringList{"whatif", "--samples", exported("samples.csv"), "--out", fromCsv} + common);
    ASSERT_EQ(csv.exitCode, 0) << csv.all().toStdString();
    EXPECT_EQ(readAll(QDir(fromDb).filePath(QStringLiteral("whatif.md"))),
              readAll(QDir(fromCsv).filePath(QStringLiteral("whatif.md"))));

    const QString refused = dir.filePath(QStringLiteral("refused"));
    r = cli(QStringList{"whatif", "--db", s_db, "--user", "tina", "--session", "999", "--out",
                        refused} +
                common,
            kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("--session 999: no such session")))
        << r.all().toStdString();
    r = cli(QStringList{"whatif", "--db", s_db, "--session", "1", "--out", refused} + common,
            kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("--user"))) << r.all().toStdString();
    r = cli(QStringList{"whatif", "--samples", exported("samples.csv"), "--db", s_db, "--user",
                        "tina", "--session", "1", "--out", refused} +
                common,
            kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("one source"))) << r.all().toStdString();
    EXPECT_FALSE(QFile::exists(refused));
}

TEST_F(Export, SamplesCsvHasOneRowPerTickAndEqualsTheCliFile) {
    ASSERT_EQ(s_exportRun.exitCode, 0) << s_exportRun.all().toStdString();
    const QByteArray csv = readAll(exported("samples.csv"));
    ASSERT_TRUE(csv.startsWith(samplesCsvHeader() + '\n'));
    auto db = Database::open(DatabaseLocation::parse(s_db));
    const std::optional<SessionRecord> session = RecordStore(*db).session(s_sessionId);
    ASSERT_TRUE(session);
    EXPECT_EQ(countLines(csv) - 1, session->sampleCount);
    // The CLI's own --out file (from the display ring) and the export (from the database) are
    // one layout with the same values: byte for byte the same file.
    const QByteArray cliCsv = readAll(QDir(s_cliOut).filePath(QStringLiteral("samples.csv")));
    EXPECT_EQ(cliCsv.size(), csv.size());
    EXPECT_TRUE(cliCsv == csv);
}

TEST_F(Export, EventsCsvHasTheStateChanges) {
    const QByteArray events = readAll(exported("events.csv"));
    ASSERT_TRUE(events.startsWith(QByteArray(kEventsCsvHeader) + '\n')) << events.left(200).data();
    for (const char* change : {",idle,checks,", ",checks,approach,", ",approach,running,",
                               ",running,finishing,", ",finishing,done,"}) {
        EXPECT_TRUE(events.contains(change)) << change << "\n" << events.data();
    }
    // The CLI's --out events.csv and the export are one layout with the same rows.
    EXPECT_EQ(events.toStdString(),
              readAll(QDir(s_cliOut).filePath(QStringLiteral("events.csv"))).toStdString());
}

TEST_F(Export, SessionJsonHasSettingsGainsMetricsPatientAndPrescription) {
    QJsonParseError error;
    const QJsonObject json =
        QJsonDocument::fromJson(readAll(exported("session.json")), &error).object();
    ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    const QJsonObject controller = json.value(QStringLiteral("controller")).toObject();
    EXPECT_EQ(controller.value(QStringLiteral("kind")).toString(), QStringLiteral("ASTFC"));
    const QJsonObject gains = controller.value(QStringLiteral("gains")).toObject();
    EXPECT_GE(gains.size(), 10);
    EXPECT_TRUE(gains.value(QStringLiteral("slope_per_s")).isDouble());
    const QJsonObject metrics = json.value(QStringLiteral("metrics")).toObject();
    for (const char* key : {"rms_error_deg", "range_reached_deg", "cycles_done", "duration_s"}) {
        EXPECT_TRUE(metrics.contains(QLatin1String(key))) << key;
    }
    EXPECT_EQ(metrics.value(QStringLiteral("cycles_done")).toInt(), 3);
    EXPECT_NEAR(metrics.value(QStringLiteral("range_reached_deg")).toDouble(), 10.0, 1.5);
    EXPECT_EQ(json.value(QStringLiteral("cpm_settings"))
                  .toObject()
                  .value(QStringLiteral("upper_deg"))
                  .toDouble(),
              10.0);
    EXPECT_EQ(json.value(QStringLiteral("patient"))
                  .toObject()
                  .value(QStringLiteral("record_number"))
                  .toString(),
              QStringLiteral("K-1001"));
    EXPECT_EQ(json.value(QStringLiteral("prescription"))
                  .toObject()
                  .value(QStringLiteral("max_speed_deg_per_s"))
                  .toDouble(),
              10.0);
    const QJsonObject session = json.value(QStringLiteral("session")).toObject();
    EXPECT_EQ(session.value(QStringLiteral("status")).toString(), QStringLiteral("completed"));
    EXPECT_EQ(
        session.value(QStringLiteral("user")).toObject().value(QStringLiteral("login")).toString(),
        QStringLiteral("tina"));
    EXPECT_FALSE(session.value(QStringLiteral("program_version")).toString().isEmpty());
}

TEST_F(Export, ReportPdfIsAPdfWithPages) {
    const QByteArray pdf = readAll(exported("report.pdf"));
    ASSERT_TRUE(pdf.startsWith("%PDF-")) << pdf.left(16).data();
    const qsizetype pages =
        QString::fromLatin1(pdf).count(QRegularExpression(QStringLiteral("/Type\\s*/Page[^s]")));
    EXPECT_GE(pages, 3);           // summary, plots, events
    EXPECT_GT(pdf.size(), 20000);  // plots drawn, not an empty page
    // --pdf-only writes only the report.
    const QString only = s_dir->filePath(QStringLiteral("pdf-only"));
    const CliRun r = cli({"export", "--db", s_db, "--user", "tina", "--session",
                          QString::number(s_sessionId), "--out", only, "--pdf-only"},
                         kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(QFile::exists(QDir(only).filePath(QStringLiteral("report.pdf"))));
    EXPECT_FALSE(QFile::exists(QDir(only).filePath(QStringLiteral("samples.csv"))));
}

TEST_F(Export, ImportOfTheExportedSamplesRoundTrips) {
    const std::vector<RecordedSample> imported = importSamplesCsv(exported("samples.csv"));
    auto db = Database::open(DatabaseLocation::parse(s_db));
    const std::vector<RecordedSample> stored = loadSamples(*db, s_sessionId);
    ASSERT_EQ(imported.size(), stored.size());
    ASSERT_GT(stored.size(), 8000u);
    std::size_t running = 0;
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const RecordedSample& a = imported[i];
        const RecordedSample& b = stored[i];
        ASSERT_EQ(a.sequence, i);
        ASSERT_EQ(a.sequence, b.sequence);
        ASSERT_EQ(a.state, b.state) << i;
        ASSERT_EQ(a.flags, b.flags) << i;
        ASSERT_NEAR(a.timeS, b.timeS, 5.1e-5) << i;
        ASSERT_NEAR(a.angleDeg, b.angleDeg, 5.1e-6) << i;
        ASSERT_NEAR(a.referenceDeg, b.referenceDeg, 5.1e-6) << i;
        ASSERT_NEAR(a.pressureABar, b.pressureABar, 5.1e-5) << i;
        ASSERT_NEAR(a.commandBBar, b.commandBBar, 5.1e-5) << i;
        ASSERT_NEAR(a.fHat, b.fHat, std::abs(b.fHat) * 1e-5 + 1e-9) << i;
        running += a.state == QLatin1String("running") ? 1 : 0;
    }
    EXPECT_GT(running, 5000u);
}

TEST_F(Export, Hdf5HasOneDatasetPerChannelWithUnitsEventsAndSettingsReadByH5py) {
    const QString dir = s_dir->filePath(QStringLiteral("hdf5"));
    const CliRun r = cli({"export", "--db", s_db, "--user", "tina", "--session",
                          QString::number(s_sessionId), "--out", dir, "--format", "hdf5"},
                         kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QString file = QDir(dir).filePath(QStringLiteral("session.h5"));
    ASSERT_TRUE(QFile::exists(file));
    EXPECT_EQ(QFile::permissions(file) & (QFileDevice::ReadGroup | QFileDevice::ReadOther), 0)
        << "patient data: owner only";
    // Debian's h5py (python3-h5py) reads it back; the script prints what it found as JSON.
    const char* script = R"(
import h5py, json, math, sys
f = h5py.File(sys.argv[1], "r")
out = {"channels": {}, "attrs": {}}
for name, d in f["samples"].items():
    values = d[()]
    finite = [float(v) for v in values if math.isfinite(float(v))]
    out["channels"][name] = {"unit": d.attrs["unit"].decode() if isinstance(d.attrs["unit"], bytes) else str(d.attrs["unit"]),
                             "len": int(values.shape[0]), "sum": sum(finite),
                             "dtype": str(values.dtype)}
ev = f["events"][()]
out["events"] = int(ev.shape[0])
out["kinds"] = sorted(set(k.decode() if isinstance(k, bytes) else str(k) for k in ev["kind"]))
def text(v):
    return v.decode() if isinstance(v, bytes) else (v if isinstance(v, str) else float(v))
out["controller_kind"] = text(f["controller"].attrs["kind"])
out["gains"] = {k: float(v) for k, v in f["controller"]["gains"].attrs.items()}
out["lower_deg"] = float(f["cpm_settings"].attrs["lower_deg"])
out["record_number"] = text(f["patient"].attrs["record_number"])
out["session_id"] = float(f["session"].attrs["id"])
out["plan_step"] = text(f.attrs["plan_step"])
print(json.dumps(out))
)";
    QProcess python;
    python.start(QStringLiteral("/usr/bin/python3"),
                 {QStringLiteral("-c"), QString::fromLatin1(script), file});
    ASSERT_TRUE(python.waitForFinished(60000));
    ASSERT_EQ(python.exitCode(), 0) << python.readAllStandardError().toStdString();
    const QJsonObject found = QJsonDocument::fromJson(python.readAllStandardOutput()).object();
    auto db = Database::open(DatabaseLocation::parse(s_db));
    const std::vector<RecordedSample> stored = loadSamples(*db, s_sessionId);
    const QJsonObject channels = found.value(QStringLiteral("channels")).toObject();
    ASSERT_EQ(channels.size(), static_cast<qsizetype>(sampleChannels().size()));
    for (const SampleChannel& c : sampleChannels()) {
        const QString name =
            QString::fromLatin1(c.name.data(), static_cast<qsizetype>(c.name.size()));
        const QJsonObject ch = channels.value(name).toObject();
        ASSERT_FALSE(ch.isEmpty()) << name.toStdString();
        EXPECT_EQ(ch.value(QStringLiteral("unit")).toString(),
                  QString::fromLatin1(c.unit.data(), static_cast<qsizetype>(c.unit.size())));
        EXPECT_EQ(ch.value(QStringLiteral("len")).toInt(), static_cast<int>(stored.size()));
        double sum = 0.0;
        for (const RecordedSample& s : stored) {
            if (std::isfinite(c.get(s))) sum += c.get(s);
        }
        EXPECT_NEAR(ch.value(QStringLiteral("sum")).toDouble(), sum, 1e-6 * (1.0 + std::abs(sum)))
            << name.toStdString();
    }
    EXPECT_EQ(channels.value(QStringLiteral("sequence"))
                  .toObject()
                  .value(QStringLiteral("dtype"))
                  .toString(),
              QStringLiteral("uint64"));
    EXPECT_EQ(channels.value(QStringLiteral("angle"))
                  .toObject()
                  .value(QStringLiteral("dtype"))
                  .toString(),
              QStringLiteral("float64"));
    EXPECT_EQ(found.value(QStringLiteral("events")).toInt(),
              static_cast<int>(loadEvents(*db, s_sessionId).size()));
    EXPECT_TRUE(
        found.value(QStringLiteral("kinds")).toArray().contains(QStringLiteral("state_changed")));
    EXPECT_EQ(found.value(QStringLiteral("controller_kind")).toString(), QStringLiteral("ASTFC"));
    EXPECT_FALSE(found.value(QStringLiteral("gains")).toObject().isEmpty());
    EXPECT_EQ(found.value(QStringLiteral("record_number")).toString(), QStringLiteral("K-1001"));
    EXPECT_EQ(found.value(QStringLiteral("session_id")).toDouble(),
              static_cast<double>(s_sessionId));
    // A session without a therapy plan: the plan_step attribute says so.
    EXPECT_EQ(found.value(QStringLiteral("plan_step")).toString(), QStringLiteral("null"));
}

TEST_F(Export, Hdf5OptionsAreChecked) {
    const CliRun r =
        cli({"export", "--db", s_db, "--user", "tina", "--session", QString::number(s_sessionId),
             "--out", s_dir->filePath("h5bad"), "--format", "xls"},
            kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--format: 'xls' is not a format")))
        << r.all().toStdString();
}

/// A malformed copy of the exported file must be refused with this line, column and name.
struct Malformation {
    const char* name;
    int line;    // 1-based line to change
    int column;  // 1-based column to change (0: replace the whole line)
    const char* replacement;
    const char* expected;  // part of the message, e.g. "line 3, column 5 (angle_deg)"
};

TEST_F(Export, MalformedSamplesCsvIsRefusedWithLineAndColumn) {
    const Malformation cases[] = {
        {"header", 1, 3, "mode", "line 1, column 3 (state)"},
        {"header_short", 1, 0, "sequence,time_s", "line 1, column 3 (state)"},
        {"too_few_columns", 3, 0, "1,0.0010,idle,0", "line 3, column 5 (angle_deg)"},
        {"too_many_columns", 4, 15, "0,7", "line 4, column 16"},
        {"bad_number", 5, 5, "12.3x", "line 5, column 5 (angle_deg): '12.3x' is not a number"},
        {"empty_number", 6, 8, "", "line 6, column 8 (pressure_b_bar): empty"},
        {"sequence_repeated", 7, 1, "4", "line 7, column 1 (sequence): sequence 4 after 4"},
        {"sequence_negative", 8, 1, "-6", "line 8, column 1 (sequence)"},
        {"time_goes_back", 9, 2, "0.0001", "line 9, column 2 (time_s)"},
        {"unknown_state", 10, 3, "flying",
         "line 10, column 3 (state): 'flying' is not a session state"},
        {"flags_out_of_range", 11, 15, "9", "line 11, column 15 (flags)"},
        {"empty_line_inside", 12, 0, "", "line 12, column 1"},
    };
    const QList<QByteArray> good = readAll(exported("samples.csv")).split('\n');
    ASSERT_GT(good.size(), 20);
    for (const Malformation& m : cases) {
        SCOPED_TRACE(m.name);
        QList<QByteArray> lines = good;
        QByteArray& line = lines[m.line - 1];
        if (m.column == 0) {
            line = m.replacement;
        } else {
            QList<QByteArray> fields = line.split(',');
            fields[m.column - 1] = m.replacement;
            line = fields.join(',');
        }
        const QString file = QStringLiteral("bad-%1.csv").arg(QLatin1String(m.name));
        const QString path = s_dir->filePath(file);
        writeAll(path, lines.join('\n'));
        try {
            importSamplesCsv(path);
            ADD_FAILURE() << m.name << ": accepted";
        } catch (const InvalidRecord& e) {
            EXPECT_TRUE(e.message().startsWith(file + QStringLiteral(": line "))) << e.what();
            EXPECT_TRUE(e.message().contains(QLatin1String(m.expected))) << e.what();
        }
    }
}

TEST_F(Export, EmptyAndMissingFilesAreRefused) {
    const QString empty = s_dir->filePath(QStringLiteral("empty.csv"));
    writeAll(empty, QByteArray());
    EXPECT_THROW(importSamplesCsv(empty), InvalidRecord);
    EXPECT_THROW(importSamplesCsv(s_dir->filePath(QStringLiteral("missing.csv"))), RecordsError);
}

TEST_F(Export, AWrongPasswordIsRefused) {
    for (const QStringList& args :
         {QStringList{"sessions", "--db", s_db, "--as", "tina"},
          QStringList{"export", "--db", s_db, "--user", "tina", "--session",
                      QString::number(s_sessionId), "--out", s_dir->filePath("never")}}) {
        const CliRun wrong = cli(args, QStringLiteral("not-the-password"));
        EXPECT_EQ(wrong.exitCode, 2) << wrong.all().toStdString();
        EXPECT_TRUE(wrong.err.contains(QStringLiteral("wrong login or password")))
            << wrong.all().toStdString();
        const CliRun none = cli(args);
        EXPECT_EQ(none.exitCode, 2);
        EXPECT_TRUE(none.err.contains(QStringLiteral("SOFTCPM_PASSWORD")))
            << none.all().toStdString();
    }
    EXPECT_FALSE(QFile::exists(s_dir->filePath("never")));
    // A therapist cannot add users: the store refuses, naming the role.
    const CliRun notAdmin = cli({"user", "add", "--db", s_db, "--login", "eve", "--name", "Eve",
                                 "--role", "administrator", "--as", "tina"},
                                kTherapistPassword, QStringLiteral("eve-password-3"));
    EXPECT_EQ(notAdmin.exitCode, 2) << notAdmin.all().toStdString();
    EXPECT_TRUE(notAdmin.err.contains(QStringLiteral("administrator")))
        << notAdmin.all().toStdString();
}

TEST_F(Export, BadOptionsExitTwoNamingTheOption) {
    struct Case {
        QStringList args;
        const char* expected;
    };
    const QString scenario = s_dir->filePath(QStringLiteral("scenario.json"));
    const QString tight = s_dir->filePath(QStringLiteral("too-fast.json"));
    QByteArray fast = kScenario;
    fast.replace("\"speed_deg_per_s\": 10", "\"speed_deg_per_s\": 12");
    writeAll(tight, fast);
    const std::vector<Case> cases = {
        {{"patient",         "add",  "--db",        s_db,   "--as",      "tina",
          "--record-number", "X-1",  "--name",      "X",    "--born",    "1970-01-01",
          "--joint",         "knee", "--side",      "left", "--lower",   "-50",
          "--upper",         "30",   "--max-speed", "10",   "--minutes", "30"},
         "--lower: '-50' is outside the allowed range -40 .. 40 deg"},
        {{"patient",         "add",  "--db",        s_db,   "--as",      "tina",
          "--record-number", "X-2",  "--name",      "X",    "--born",    "1970-13-01",
          "--joint",         "knee", "--side",      "left", "--lower",   "-30",
          "--upper",         "30",   "--max-speed", "10",   "--minutes", "30"},
         "--born"},
        {{"patient",         "add",  "--db",        s_db,     "--as",      "tina",
          "--record-number", "X-3",  "--name",      "X",      "--born",    "1970-01-01",
          "--joint",         "knee", "--side",      "middle", "--lower",   "-30",
          "--upper",         "30",   "--max-speed", "10",     "--minutes", "30"},
         "--side"},
        {{"export", "--db", s_db, "--user", "tina", "--session", "abc", "--out",
          s_dir->filePath("x")},
         "--session: 'abc'"},
        {{"export", "--db", s_db, "--user", "tina", "--session", "999999", "--out",
          s_dir->filePath("x")},
         "--session 999999: no such session"},
        {{"export", "--db", s_db, "--user", "tina", "--session", "1", "--out", s_dir->filePath("x"),
          "--pdf-only", "--no-pdf"},
         "--pdf-only and --no-pdf"},
        {{"session", "--device", "sim", "--scenario", scenario, "--db", s_db}, "--user"},
        {{"session", "--device", "sim", "--scenario", scenario, "--user", "tina"}, "usage"},
        {{"session", "--device", "modbus://127.0.0.1:1", "--scenario", scenario, "--db", s_db,
          "--user", "tina"},
         "--patient RECORD_NUMBER: required for a session on a real device"},
        {{"session", "--device", "sim", "--scenario", tight, "--db", s_db, "--user", "tina",
          "--patient", "K-1001"},
         "--patient K-1001: the scenario's session does not fit the patient's prescription"},
        {{"sessions", "--db", s_db, "--as", "tina", "--bogus", "1"},
         "unexpected argument '--bogus'"},
        {{"user", "add", "--db", s_db, "--login", "z", "--name", "Z", "--role", "boss", "--as",
          "admin"},
         "--role: 'boss'"},
    };
    for (const Case& c : cases) {
        const CliRun r = cli(c.args, kTherapistPassword, QStringLiteral("new-password-4"));
        EXPECT_EQ(r.exitCode, 2) << c.args.join(' ').toStdString() << "\n" << r.all().toStdString();
        EXPECT_TRUE(r.err.contains(QLatin1String(c.expected)))
            << "expected '" << c.expected << "' in: " << r.all().toStdString();
    }
    EXPECT_FALSE(QFile::exists(s_dir->filePath("x")));
    // Nothing was recorded by the refused sessions or added by the refused patients.
    auto db = Database::open(DatabaseLocation::parse(s_db));
    RecordStore store(*db);
    EXPECT_EQ(store.recentSessions().size(), 1u);
    EXPECT_FALSE(store.patientByRecordNumber(QStringLiteral("X-1")));
}

TEST_F(Export, AdministratorArchivesAndRestoresFromTheCommandLine) {
    ASSERT_GT(s_sessionId, 0);
    auto setStart = [&](const QString& startedAt) {
        auto db = Database::open(DatabaseLocation::parse(s_db));
        QSqlQuery q(db->sql());
        ASSERT_TRUE(q.prepare(QStringLiteral("UPDATE sessions SET started_at = ? WHERE id = ?")));
        q.addBindValue(startedAt);
        q.addBindValue(s_sessionId);
        ASSERT_TRUE(q.exec());
    };
    setStart(QStringLiteral("2024-02-02T08:00:00.000Z"));
    const QString dir = s_dir->filePath(QStringLiteral("archive"));
    const QStringList archive{"archive",  "--db",       s_db,   "--as", "admin",
                              "--before", "2025-01-01", "--to", dir};

    // Bad input and a therapist: exit 2, nothing written.
    const CliRun therapist =
        cli({"archive", "--db", s_db, "--as", "tina", "--before", "2025-01-01", "--to", dir},
            kTherapistPassword);
    EXPECT_EQ(therapist.exitCode, 2) << therapist.all().toStdString();
    EXPECT_TRUE(therapist.err.contains(QStringLiteral("administrator")))
        << therapist.all().toStdString();
    const CliRun badDate =
        cli({"archive", "--db", s_db, "--as", "admin", "--before", "2025-13-01", "--to", dir},
            kAdminPassword);
    EXPECT_EQ(badDate.exitCode, 2);
    EXPECT_TRUE(badDate.err.contains(QStringLiteral("--before"))) << badDate.all().toStdString();
    const CliRun future =
        cli({"archive", "--db", s_db, "--as", "admin", "--before", "2999-01-01", "--to", dir},
            kAdminPassword);
    EXPECT_EQ(future.exitCode, 2);
    EXPECT_TRUE(future.err.contains(QStringLiteral("future"))) << future.all().toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir));

    const CliRun dry = cli(archive + QStringList{"--dry-run"}, kAdminPassword);
    EXPECT_EQ(dry.exitCode, 0) << dry.all().toStdString();
    EXPECT_TRUE(dry.out.contains(QStringLiteral("would archive session %1").arg(s_sessionId)))
        << dry.out.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir));

    const CliRun done = cli(archive, kAdminPassword);
    ASSERT_EQ(done.exitCode, 0) << done.all().toStdString();
    EXPECT_TRUE(done.out.contains(QStringLiteral("sessions archived: 1")))
        << done.out.toStdString();
    const QStringList files = QDir(dir).entryList({QStringLiteral("*.softcpm-archive")});
    ASSERT_EQ(files.size(), 1);
    const QString file = QDir(dir).filePath(files.first());
    EXPECT_EQ(QFileInfo(file).permissions() & (QFile::ReadGroup | QFile::ReadOther), 0);

    // The session is still listed; its export is refused naming the archive.
    const CliRun listed = cli({"sessions", "--db", s_db, "--as", "tina"}, kTherapistPassword);
    EXPECT_TRUE(listed.out.contains(QStringLiteral("completed")));
    const QString out = s_dir->filePath(QStringLiteral("export-archived"));
    const CliRun refused = cli({"export", "--db", s_db, "--user", "tina", "--session",
                                QString::number(s_sessionId), "--out", out},
                               kTherapistPassword);
    EXPECT_EQ(refused.exitCode, 2) << refused.all().toStdString();
    EXPECT_TRUE(refused.err.contains(file)) << refused.all().toStdString();
    EXPECT_FALSE(QFileInfo::exists(out));

    const CliRun restored =
        cli({"restore", "--db", s_db, "--as", "admin", "--file", file}, kAdminPassword);
    ASSERT_EQ(restored.exitCode, 0) << restored.all().toStdString();
    const CliRun again =
        cli({"restore", "--db", s_db, "--as", "admin", "--file", file}, kAdminPassword);
    EXPECT_EQ(again.exitCode, 2) << again.all().toStdString();
    const CliRun exportedAgain = cli({"export", "--db", s_db, "--user", "tina", "--session",
                                      QString::number(s_sessionId), "--out", out, "--no-pdf"},
                                     kTherapistPassword);
    EXPECT_EQ(exportedAgain.exitCode, 0) << exportedAgain.all().toStdString();
    EXPECT_EQ(readAll(QDir(out).filePath(QStringLiteral("samples.csv"))),
              readAll(exported("samples.csv")))
        << "the restored samples are the recorded ones";
    setStart(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
}

// Failed sign-ins through the command line: counted in the database, so a new process waits
// like the last one did; an administrator lists and clears them (issue 13, item 5).
TEST_F(Export, RepeatedFailedSignInsWaitAndAnAdministratorClearsThem) {
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("lockout.sqlite"));
    const QString adminPassword = QStringLiteral("admin-password-1");
    const QString theaPassword = QStringLiteral("thea-password-1");
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "admin", "--name", "A", "--role",
                   "administrator"},
                  QString(), adminPassword)
                  .exitCode,
              0);
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "thea", "--name", "T", "--role",
                   "therapist", "--as", "admin"},
                  adminPassword, theaPassword)
                  .exitCode,
              0);
    const QStringList asThea{"sessions", "--db", db, "--as", "thea"};
    for (int i = 0; i < 5; ++i) {
        const CliRun wrong = cli(asThea, QStringLiteral("wrong-password"));
        EXPECT_EQ(wrong.exitCode, 2) << wrong.all().toStdString();
        EXPECT_FALSE(wrong.err.contains(QStringLiteral("Waiting"))) << wrong.all().toStdString();
    }
    const CliRun listed = cli({"user", "lockouts", "--db", db, "--as", "admin"}, adminPassword);
    EXPECT_EQ(listed.exitCode, 0) << listed.all().toStdString();
    EXPECT_TRUE(listed.out.contains(QStringLiteral("\nthea\t5\t"))) << listed.all().toStdString();
    // The fifth failure set a 1 s wait, which the listing above (a sign-in of its own, slow on a
    // loaded machine) may outlast: a 5-run proof under load saw the sixth attempt find its wait
    // over. The wait is moved 8 s ahead, as if the fifth failure had just happened, so that
    // the sixth attempt (a new process) must wait for its turn.
    {
        auto records = Database::open(DatabaseLocation::parse(db));
        QSqlQuery later(records->sql());
        ASSERT_TRUE(later.prepare(
            QStringLiteral("UPDATE login_failures SET next_attempt_ms = ? WHERE login = ?")));
        later.addBindValue(QDateTime::currentMSecsSinceEpoch() + 8000);
        later.addBindValue(QStringLiteral("thea"));
        ASSERT_TRUE(later.exec());
        ASSERT_EQ(later.numRowsAffected(), 1);
    }
    const CliRun sixth = cli(asThea, QStringLiteral("wrong-password"));
    EXPECT_EQ(sixth.exitCode, 2);
    EXPECT_TRUE(sixth.err.contains(QStringLiteral("5 failed sign-in(s) in a row for \"thea\"")) &&
                sixth.err.contains(QStringLiteral("Waiting")))
        << sixth.all().toStdString();
    EXPECT_TRUE(sixth.err.contains(QStringLiteral("wrong login or password")))
        << sixth.all().toStdString();
    const CliRun unlock =
        cli({"user", "unlock", "--db", db, "--as", "admin", "--login", "thea"}, adminPassword);
    EXPECT_EQ(unlock.exitCode, 0) << unlock.all().toStdString();
    const CliRun after = cli({"user", "lockouts", "--db", db, "--as", "admin"}, adminPassword);
    EXPECT_FALSE(after.out.contains(QStringLiteral("thea"))) << after.all().toStdString();
    const CliRun right = cli(asThea, theaPassword);
    EXPECT_EQ(right.exitCode, 0) << right.all().toStdString();
    EXPECT_FALSE(right.err.contains(QStringLiteral("Waiting"))) << right.all().toStdString();
    EXPECT_EQ(cli({"user", "unlock", "--db", db, "--as", "admin", "--login", "thea"}, adminPassword)
                  .exitCode,
              2)
        << "nothing left to clear";
    // Only an administrator sees or clears them.
    const CliRun therapist = cli({"user", "lockouts", "--db", db, "--as", "thea"}, theaPassword);
    EXPECT_EQ(therapist.exitCode, 2);
    EXPECT_TRUE(therapist.err.contains(QStringLiteral("administrator")))
        << therapist.all().toStdString();
}

TEST_F(Export, TheFirstUserMustBeAnAdministrator) {
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("fresh.sqlite"));
    const CliRun therapist =
        cli({"user", "add", "--db", db, "--login", "t", "--name", "T", "--role", "therapist"},
            QString(), QStringLiteral("long-enough-5"));
    EXPECT_EQ(therapist.exitCode, 2);
    EXPECT_TRUE(therapist.err.contains(QStringLiteral("first user must be an administrator")))
        << therapist.all().toStdString();
    const CliRun noPassword =
        cli({"user", "add", "--db", db, "--login", "a", "--name", "A", "--role", "administrator"});
    EXPECT_EQ(noPassword.exitCode, 2);
    EXPECT_TRUE(noPassword.err.contains(QStringLiteral("SOFTCPM_NEW_PASSWORD")));
    const CliRun admin =
        cli({"user", "add", "--db", db, "--login", "a", "--name", "A", "--role", "administrator"},
            QString(), QStringLiteral("long-enough-5"));
    EXPECT_EQ(admin.exitCode, 0) << admin.all().toStdString();
    // The second user needs an administrator's login.
    const CliRun second =
        cli({"user", "add", "--db", db, "--login", "b", "--name", "B", "--role", "therapist"},
            QString(), QStringLiteral("long-enough-6"));
    EXPECT_EQ(second.exitCode, 2);
    EXPECT_TRUE(second.err.contains(QStringLiteral("--as ADMIN"))) << second.all().toStdString();
}

// Commissioning through the CLI with records (docs/commissioning.md): identify --db audits the
// model it stores, gains save keeps a tuned set with its predicted margins (audited), gains
// list and show read it back, and show --out writes a gains.json that run --gains takes.
TEST_F(Export, IdentifyAuditsAndGainSetsAreSavedListedAndShownThroughTheCli) {
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("clinic.sqlite"));
    const QString adminPassword = QStringLiteral("admin-secret-9");
    const QString evePassword = QStringLiteral("engineer-secret-9");
    const QString tinaPassword = QStringLiteral("therapist-secret-9");
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "admin", "--name", "A", "--role",
                   "administrator"},
                  QString(), adminPassword)
                  .exitCode,
              0);
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "eve", "--name", "Eve", "--role",
                   "engineer", "--as", "admin"},
                  adminPassword, evePassword)
                  .exitCode,
              0);
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "tina", "--name", "Tina", "--role",
                   "therapist", "--as", "admin"},
                  adminPassword, tinaPassword)
                  .exitCode,
              0);
    const QString device = dir.filePath(QStringLiteral("device.json"));
    writeAll(device, R"({"type": "comedi", "description": "rig 3"})");
    const QString model = dir.filePath(QStringLiteral("model"));
    // --db without --user, and a therapist: refused before anything moves.
    CliRun r =
        cli({"identify", "--device", "sim", "--no-patient-attached", "--out", model, "--db", db});
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("--user"))) << r.all().toStdString();
    r = cli({"identify", "--device", "sim", "--no-patient-attached", "--out", model, "--db", db,
             "--user", "tina"},
            tinaPassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("engineer"))) << r.all().toStdString();
    EXPECT_FALSE(QFile::exists(model));
    r = cli({"identify", "--device", "sim", "--no-patient-attached", "--out", model,
             "--device-config", device, "--db", db, "--user", "eve"},
            evePassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(readAll(device).contains("\"identified_model\""));

    const QString tuned = dir.filePath(QStringLiteral("tuned"));
    r = cli(
        {"tune", "--model", QDir(model).filePath(QStringLiteral("model.json")), "--out", tuned});
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QString gains = QDir(tuned).filePath(QStringLiteral("gains.json"));
    r = cli({"gains", "save", "--db", db, "--user", "eve", "--gains", gains, "--controller", "PID",
             "--name", "rig 3 tuned"},
            evePassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("saved PID gain set \"rig 3 tuned\"")))
        << r.all().toStdString();
    r = cli({"gains", "save", "--db", db, "--user", "tina", "--gains", gains, "--controller", "PID",
             "--name", "x"},
            tinaPassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("engineer")));
    r = cli({"gains", "list", "--db", db, "--user", "eve"}, evePassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QJsonObject file = QJsonDocument::fromJson(readAll(gains)).object();
    const double pm = file["controllers"]["PID"]["predicted"]["phase_margin_deg"].toDouble();
    EXPECT_TRUE(r.out.contains(QStringLiteral("PID\trig 3 tuned\tPM %1 deg").arg(pm, 0, 'f', 1)))
        << r.all().toStdString();
    const QString shown = dir.filePath(QStringLiteral("shown.json"));
    r = cli({"gains", "show", "--db", db, "--user", "eve", "--controller", "PID", "--name",
             "rig 3 tuned", "--out", shown},
            evePassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("kp_bar_per_deg = "))) << r.all().toStdString();
    r = cli({"gains", "show", "--db", db, "--user", "eve", "--controller", "PID", "--name",
             "no such set"},
            evePassword);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    const QString scenario = dir.filePath(QStringLiteral("run.json"));
    writeAll(scenario, R"({"duration_s": 1, "controller": {"type": "PID"},
        "trajectory": {"type": "sine", "amplitude_deg": 5, "frequency_hz": 0.2}})");
    r = cli({"run", scenario, "--gains", shown, "--out", dir.filePath(QStringLiteral("run"))});
    EXPECT_EQ(r.exitCode, 0) << r.all().toStdString();

    // The audit log has the stored model and the saved set, by eve.
    auto records = Database::open(DatabaseLocation::parse(db));
    RecordStore store(*records);
    const auto admin = store.authenticate("admin", adminPassword);
    ASSERT_TRUE(admin.has_value());
    int modelRows = 0;
    int marginRows = 0;
    for (const AuditEntry& e : store.auditLog(*admin)) {
        if (e.entity == QLatin1String("identified_model") && e.login == QLatin1String("eve")) {
            ++modelRows;
            EXPECT_TRUE(e.field.contains(device)) << e.field.toStdString();
            EXPECT_TRUE(e.newValue.contains(QStringLiteral("VAF"))) << e.newValue.toStdString();
        }
        if (e.entity == QLatin1String("gain_set") &&
            e.field == QLatin1String("predicted_margins") && e.login == QLatin1String("eve")) {
            ++marginRows;
        }
    }
    EXPECT_EQ(modelRows, 1);
    EXPECT_EQ(marginRows, 1);
    const std::vector<GainSet> sets = store.gainSets(QStringLiteral("PID"));
    ASSERT_EQ(sets.size(), 1u);
    ASSERT_TRUE(sets[0].margins.has_value());
    EXPECT_DOUBLE_EQ(sets[0].margins->phaseMarginDeg, pm);
}

}  // namespace
}  // namespace softcpm
