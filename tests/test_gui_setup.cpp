// GUI tests of the therapist's session setup on the offscreen platform: live validation against
// the machine and the prescription blocks Start and names the reason next to the field, presets
// round-trip through the records, the preview follows the fields and matches the engine's
// profile, and a lock-step simulated session started from the page shows its progress.

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>

#include "app/AppRigFactory.h"
#include "core/CpmSession.h"
#include "ui/AppContext.h"
#include "ui/MotionPreview.h"
#include "ui/SessionHost.h"
#include "ui/SessionProgressPanel.h"
#include "ui/SessionSetupPage.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"

using namespace softcpm;

namespace {

/// A DAQ that is not a simulation, with a narrower machine: the page must insist on a patient
/// and on its range. It never builds a rig (no session is started with it).
class RealDeviceFactory final : public RigFactory {
public:
    QString deviceName() const override { return QStringLiteral("Comedi /dev/comedi0"); }
    bool isSimulation() const override { return false; }
    QString deviceSpec() const override { return QStringLiteral("comedi:/dev/comedi0"); }
    QString setDeviceSpec(const QString&) override { return QStringLiteral("fixed"); }
    QStringList controllerKinds() const override { return {QStringLiteral("ASTFC")}; }
    std::unique_ptr<Controller> makeController(const QString&) const override { return {}; }
    SessionRig makeRig(const SessionRequest&) const override {
        throw std::runtime_error("no DAQ in this test");
    }
    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override {
        throw std::runtime_error("no DAQ in this test");
    }
    JointCalibration calibration() const override { return {}; }
    QString calibrationPath() const override { return {}; }
    QString saveCalibration(const JointCalibration&) override { return QStringLiteral("fixed"); }
    double machineLimitDeg() const override { return 35.0; }
};

template <typename T>
T* field(QWidget& page, const char* name) {
    T* w = page.findChild<T*>(QLatin1String(name));
    if (w == nullptr) {
        qFatal("no field %s", name);
    }
    return w;
}

QString reasonShown(QWidget& page, const char* fieldName) {
    return field<QLabel>(page, (QByteArray(fieldName) + "Reason").constData())->text();
}

}  // namespace

class TestGuiSetup : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<AppContext> m_ctx;
    qint64 m_patientId = 0;
    qint64 m_noPrescriptionPatientId = 0;

    /// A fresh context on a new database with an administrator logged in, a patient with a
    /// prescription (-30..30 deg, 10 deg/s, 20 min) and one without.
    void makeContext(std::unique_ptr<RigFactory> factory = nullptr) {
        m_ctx.reset();
        static int n = 0;
        const QString db = m_dir.filePath(QStringLiteral("records-%1.db").arg(++n));
        if (!factory) {
            factory = std::make_unique<AppRigFactory>(
                QStringLiteral("sim"), m_dir.filePath(QStringLiteral("device.json")));
        }
        m_ctx = std::make_unique<AppContext>(Database::open(DatabaseLocation::parse(db)),
                                             std::move(factory), /*lockStep=*/true);
        RecordStore& store = *m_ctx->records();
        const User admin = store.createFirstAdministrator(
            QStringLiteral("admin"), QStringLiteral("Ada Admin"), QStringLiteral("secret-pass-1"));
        m_ctx->setUser(admin);
        Patient p;
        p.recordNumber = QStringLiteral("R-1001");
        p.name = QStringLiteral("Anna Knee");
        p.dateOfBirth = QDate(1961, 4, 12);
        p.joint = QStringLiteral("knee");
        p.side = QStringLiteral("right");
        m_patientId = store.addPatient(admin, p);
        Prescription rx;
        rx.patientId = m_patientId;
        rx.lowerDeg = -30.0;
        rx.upperDeg = 30.0;
        rx.maxSpeedDegPerS = 10.0;
        rx.sessionMinutes = 20.0;
        rx.validFrom = QDate::currentDate().addDays(-1);
        store.addPrescription(admin, rx);
        p.recordNumber = QStringLiteral("R-1002");
        p.name = QStringLiteral("Bert Elbow");
        p.joint = QStringLiteral("elbow");
        p.side = QStringLiteral("left");
        m_noPrescriptionPatientId = store.addPatient(admin, p);
    }

    /// Sets a valid motion inside the prescription.
    static void setGoodFields(SessionSetupPage& page) {
        field<QDoubleSpinBox>(page, "lowerAngle")->setValue(-20.0);
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(25.0);
        field<QDoubleSpinBox>(page, "speed")->setValue(8.0);
        field<QDoubleSpinBox>(page, "pauseLower")->setValue(1.0);
        field<QDoubleSpinBox>(page, "pauseUpper")->setValue(2.0);
        field<QRadioButton>(page, "byCycles")->setChecked(true);
        field<QSpinBox>(page, "cycles")->setValue(5);
        field<QSpinBox>(page, "warmup")->setValue(1);
    }

    /// The page and the engine agree: a page that says valid builds a config the engine takes.
    static void verifyAgreesWithEngine(const SessionSetupPage& page) {
        const std::string engine = CpmSession::validate(page.request().session);
        if (page.problems().contains(QStringLiteral("user")) ||
            page.problems().contains(QStringLiteral("patientCombo"))) {
            return;  // not about the profile
        }
        QCOMPARE(page.isValid(), engine.empty());
    }

    static void verifyBlocked(SessionSetupPage& page, const char* fieldName,
                              const QStringList& mustMention) {
        QVERIFY(!page.isValid());
        const QString reason = page.problems().value(QLatin1String(fieldName));
        QVERIFY2(!reason.isEmpty(), fieldName);
        for (const QString& word : mustMention) {
            QVERIFY2(reason.contains(word), qPrintable(reason + " lacks " + word));
        }
        QCOMPARE(reasonShown(page, fieldName), reason);
        QVERIFY(field<QLabel>(page, (QByteArray(fieldName) + "Reason").constData())
                    ->isVisibleTo(&page));
        auto* start = field<QPushButton>(page, "startButton");
        QVERIFY(!start->isEnabled());
        QCOMPARE(start->toolTip(), page.firstProblem());
        QVERIFY(field<QLabel>(page, "setupSummary")->text().contains(page.firstProblem()));
        verifyAgreesWithEngine(page);
    }

    static void verifyStartable(SessionSetupPage& page) {
        QVERIFY2(page.isValid(), qPrintable(page.firstProblem()));
        QVERIFY(page.problems().isEmpty());
        QVERIFY(field<QPushButton>(page, "startButton")->isEnabled());
        QVERIFY(CpmSession::validate(page.request().session).empty());
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                           m_dir.filePath(QStringLiteral("settings")));
    }

    void cleanup() { m_ctx.reset(); }

    void previewMatchesTheEngineProfile() {
        CpmSessionConfig c;
        c.lowerDeg = -20.0;
        c.upperDeg = 25.0;
        c.speedDegPerS = 8.0;
        c.pauseLowerS = 0.5;
        c.pauseUpperS = 1.5;
        c.cycles = 4;
        c.warmupCycles = 2;
        QVERIFY(CpmSession::validate(c).empty());
        // The whole profile, sampled by the engine's session: it ends where plan() says.
        const SampledProfile all = MotionPreview::sample(c, 1e4, 100);
        const PlannedSession plan = MotionPreview::plan(c);
        QVERIFY(!all.truncated);
        QCOMPARE(all.cyclesShown, 4);
        QCOMPARE(plan.cycles, 4);
        QVERIFY(std::abs(all.points.back().x() - plan.runningS) <= 2 * MotionPreview::kSampleStepS);
        // Steady cycles turn exactly at the set angles; the warm-up ones inside them.
        double lo = 1e9;
        double hi = -1e9;
        for (const QPointF& p : all.points) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
        QCOMPARE(lo, c.lowerDeg);
        QCOMPARE(hi, c.upperDeg);
        // The first warm-up cycle reaches only a third of the half-range about the centre.
        double firstHi = -1e9;
        for (const QPointF& p : all.points) {
            if (p.x() < c.pauseLowerS + 0.5 * c.pauseUpperS + 3.0) {
                firstHi = std::max(firstHi, p.y());
            }
        }
        QVERIFY(std::abs(firstHi - (2.5 + 22.5 / 3.0)) < 1e-6);

        // Duration mode: the cycle in progress when the time is up is completed.
        c.cycles = 0;
        c.durationS = 40.0;
        const SampledProfile timed = MotionPreview::sample(c, 1e4, 1000);
        const PlannedSession timedPlan = MotionPreview::plan(c);
        QCOMPARE(timed.cyclesShown, timedPlan.cycles);
        QVERIFY(timedPlan.runningS >= c.durationS);
        QVERIFY(std::abs(timed.points.back().x() - timedPlan.runningS) <=
                2 * MotionPreview::kSampleStepS);

        // The preview is capped; the cap is reported.
        c.durationS = 3600.0;
        const SampledProfile capped =
            MotionPreview::sample(c, MotionPreview::kMaxPreviewS, MotionPreview::kMaxPreviewCycles);
        QVERIFY(capped.truncated);
        QCOMPARE(capped.cyclesShown, MotionPreview::kMaxPreviewCycles);
    }

    void invalidFieldsBlockStartWithTheReason() {
        makeContext();
        SessionSetupPage page(*m_ctx);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QVERIFY(page.selectPatient(m_patientId));
        QCOMPARE(m_ctx->patientId(), m_patientId);
        QVERIFY(page.prescription().has_value());
        QVERIFY(field<QLabel>(page, "patientInfo")->text().contains(QStringLiteral("R-1001")));
        setGoodFields(page);
        verifyStartable(page);

        auto* upper = field<QDoubleSpinBox>(page, "upperAngle");
        upper->setValue(35.0);  // prescription: at most 30
        verifyBlocked(page, "upperAngle",
                      {QStringLiteral("35"), QStringLiteral("30"), QStringLiteral("prescription")});
        upper->setValue(30.0);
        verifyStartable(page);
        QVERIFY(reasonShown(page, "upperAngle").isEmpty());

        // Typed, not set: validation is live on every key.
        auto* speed = field<QDoubleSpinBox>(page, "speed");
        speed->setFocus();
        speed->selectAll();
        QTest::keyClicks(speed, QStringLiteral("15"));
        QCOMPARE(speed->value(), 15.0);
        verifyBlocked(page, "speed", {QStringLiteral("15"), QStringLiteral("10")});
        // Beyond the machine's 60 deg/s too, but the prescription's 10 is the limit that binds.
        speed->setValue(70.0);
        verifyBlocked(page, "speed",
                      {QStringLiteral("70"), QStringLiteral("10"), QStringLiteral("prescription")});
        speed->setValue(0.2);  // the allowed range is the engine's minimum to the prescription's
        verifyBlocked(page, "speed", {QStringLiteral("0.5–10 deg/s")});
        speed->setValue(10.0);
        verifyStartable(page);

        auto* lower = field<QDoubleSpinBox>(page, "lowerAngle");
        lower->setValue(12.0);
        upper->setValue(12.0);  // lower >= upper
        verifyBlocked(page, "upperAngle", {QStringLiteral("12"), QStringLiteral("lower")});
        upper->setValue(13.0);  // less than the 2 deg minimum span
        verifyBlocked(page, "upperAngle", {QStringLiteral("2")});
        upper->setValue(20.0);
        lower->setValue(-20.0);
        verifyStartable(page);

        lower->setValue(-45.0);  // beyond the machine's -40, but the prescription's -30 binds
        verifyBlocked(
            page, "lowerAngle",
            {QStringLiteral("-45"), QStringLiteral("prescription"), QStringLiteral("-30")});
        lower->setValue(-35.0);  // inside the machine, beyond the prescription's -30
        verifyBlocked(page, "lowerAngle", {QStringLiteral("prescription"), QStringLiteral("30")});
        lower->setValue(-30.0);
        verifyStartable(page);

        // Several problems: the first in form order is on Start; fixing all enables it.
        lower->setValue(-50.0);
        speed->setValue(12.0);
        QCOMPARE(page.problems().size(), 2);
        QCOMPARE(field<QPushButton>(page, "startButton")->toolTip(),
                 page.problems().value(QStringLiteral("lowerAngle")));
        lower->setValue(-25.0);
        speed->setValue(9.0);
        verifyStartable(page);

        // Cycles / duration.
        field<QSpinBox>(page, "cycles")->setValue(0);
        verifyBlocked(page, "cycles", {QStringLiteral("1–100000")});
        field<QRadioButton>(page, "byDuration")->setChecked(true);  // cycles no longer count
        field<QDoubleSpinBox>(page, "duration")->setValue(0.0);
        verifyBlocked(page, "duration", {QStringLiteral("1440")});
        field<QDoubleSpinBox>(page, "duration")->setValue(15.0);
        verifyStartable(page);
        QCOMPARE(page.request().session.cycles, 0);
        QCOMPARE(page.request().session.durationS, 900.0);

        field<QSpinBox>(page, "warmup")->setValue(60);
        verifyBlocked(page, "warmup", {QStringLiteral("50")});
        field<QSpinBox>(page, "warmup")->setValue(2);
        field<QCheckBox>(page, "restEnabled")->setChecked(true);
        field<QDoubleSpinBox>(page, "restAngle")->setValue(-32.0);
        verifyBlocked(page, "restAngle", {QStringLiteral("prescription")});
        field<QDoubleSpinBox>(page, "restAngle")->setValue(-5.0);
        verifyStartable(page);
        QCOMPARE(page.request().session.restAngleDeg, -5.0);

        // The request carries the prescription and the machine.
        const CpmSessionConfig c = page.request().session;
        QCOMPARE(c.prescribedLowerDeg, -30.0);
        QCOMPARE(c.prescribedUpperDeg, 30.0);
        QCOMPARE(c.prescribedMaxSpeedDegPerS, 10.0);
        QCOMPARE(c.machineLimitDeg, 40.0);

        const QString png = QDir::temp().filePath(QStringLiteral("softcpm-g1b-setup-valid.png"));
        page.resize(760, 1100);
        upper->setValue(33.0);
        speed->setValue(14.0);
        QTest::qWait(50);  // let the layouts settle (the reasons' heights) before the grab
        QVERIFY(page.grab().save(
            QDir::temp().filePath(QStringLiteral("softcpm-g1b-setup-invalid.png"))));
        upper->setValue(30.0);
        speed->setValue(9.0);
        QVERIFY(page.grab().save(png));
        page.resize(460, 900);  // as a narrow column beside the plots
        QTest::qWait(50);
        QVERIFY(page.grab().save(
            QDir::temp().filePath(QStringLiteral("softcpm-g1b-setup-narrow.png"))));
    }

    void plannedTimeBeyondThePrescriptionWarns() {
        makeContext();
        SessionSetupPage page(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        setGoodFields(page);
        QVERIFY(page.warnings().isEmpty());
        field<QSpinBox>(page, "cycles")->setValue(500);  // hours, prescription: 20 min
        QVERIFY(page.isValid());                         // a warning, not a refusal
        const QString warning = page.warnings().value(QStringLiteral("cycles"));
        QVERIFY2(warning.contains(QStringLiteral("20 min")), qPrintable(warning));
        QCOMPARE(reasonShown(page, "cycles"), warning);
        field<QRadioButton>(page, "byDuration")->setChecked(true);
        field<QDoubleSpinBox>(page, "duration")->setValue(19.0);
        QVERIFY(page.warnings().isEmpty());
        field<QDoubleSpinBox>(page, "duration")->setValue(25.0);
        QVERIFY(page.warnings().contains(QStringLiteral("duration")));
    }

    void patientRulesFollowTheDevice() {
        // Simulation: training without a patient, the machine's range applies.
        makeContext();
        {
            SessionSetupPage page(*m_ctx);
            QVERIFY(page.selectPatient(0));
            setGoodFields(page);
            field<QDoubleSpinBox>(page, "upperAngle")->setValue(38.0);
            field<QDoubleSpinBox>(page, "speed")->setValue(40.0);
            verifyStartable(page);
            // Without a prescription the machine's range and the engine's speeds are the limits.
            field<QDoubleSpinBox>(page, "upperAngle")->setValue(45.0);
            verifyBlocked(
                page, "upperAngle",
                {QStringLiteral("45"), QStringLiteral("machine"), QStringLiteral("-40° to 40°")});
            field<QDoubleSpinBox>(page, "upperAngle")->setValue(38.0);
            field<QDoubleSpinBox>(page, "speed")->setValue(70.0);
            verifyBlocked(page, "speed", {QStringLiteral("0.5–60 deg/s")});
            field<QDoubleSpinBox>(page, "speed")->setValue(40.0);
            verifyStartable(page);
            // A patient without a prescription cannot start.
            QVERIFY(page.selectPatient(m_noPrescriptionPatientId));
            verifyBlocked(page, "patientCombo", {QStringLiteral("prescription")});
            // Logged off: no start.
            QVERIFY(page.selectPatient(0));
            setGoodFields(page);
            verifyStartable(page);
            m_ctx->setUser(std::nullopt);
            QVERIFY(!page.isValid());
            QVERIFY(page.problems().contains(QStringLiteral("user")));
            QVERIFY(!field<QPushButton>(page, "startButton")->isEnabled());
        }
        // A real DAQ: a patient is required, and its narrower machine range is enforced.
        makeContext(std::make_unique<RealDeviceFactory>());
        SessionSetupPage page(*m_ctx);
        QVERIFY(page.selectPatient(0));
        setGoodFields(page);
        verifyBlocked(page, "patientCombo", {QStringLiteral("simulated")});
        QVERIFY(page.selectPatient(m_patientId));
        setGoodFields(page);
        verifyStartable(page);
        // Searching filters the list.
        field<QLineEdit>(page, "patientSearch")->setText(QStringLiteral("elbow-none"));
        QCOMPARE(field<QComboBox>(page, "patientCombo")->count(), 1);
        field<QLineEdit>(page, "patientSearch")->setText(QStringLiteral("anna"));
        QCOMPARE(field<QComboBox>(page, "patientCombo")->count(), 2);
        QCOMPARE(page.selectedPatientId(), m_patientId);
        QVERIFY(page.selectPatient(m_patientId));
        // Machine limit 35 here, prescription 30: at 36 the prescription is the binding limit.
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(36.0);
        verifyBlocked(page, "upperAngle",
                      {QStringLiteral("36"), QStringLiteral("prescription"), QStringLiteral("30")});

        // A prescription wider than this machine (written for another one): no start, and the
        // profile is still held to the machine's range.
        RecordStore& store = *m_ctx->records();
        Patient wide;
        wide.recordNumber = QStringLiteral("R-1003");
        wide.name = QStringLiteral("Carl Wide");
        wide.dateOfBirth = QDate(1970, 1, 1);
        wide.joint = QStringLiteral("knee");
        wide.side = QStringLiteral("left");
        const qint64 wideId = store.addPatient(*m_ctx->user(), wide);
        Prescription rx;
        rx.patientId = wideId;
        rx.lowerDeg = -10.0;
        rx.upperDeg = 40.0;
        rx.maxSpeedDegPerS = 10.0;
        rx.sessionMinutes = 20.0;
        rx.validFrom = QDate::currentDate().addDays(-1);
        store.addPrescription(*m_ctx->user(), rx);
        QVERIFY(page.selectPatient(wideId));
        setGoodFields(page);
        field<QDoubleSpinBox>(page, "lowerAngle")->setValue(-5.0);
        QVERIFY(!page.isValid());
        const QString rxProblem = page.problems().value(QStringLiteral("session"));
        QVERIFY2(rxProblem.contains(QStringLiteral("prescription's upper angle 40°")) &&
                     rxProblem.contains(QStringLiteral("-35° to 35°")),
                 qPrintable(rxProblem));
        QCOMPARE(page.problems().size(), 1);
        QVERIFY(!field<QPushButton>(page, "startButton")->isEnabled());
        QCOMPARE(field<QPushButton>(page, "startButton")->toolTip(), rxProblem);
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(37.0);
        verifyBlocked(page, "upperAngle",
                      {QStringLiteral("37"), QStringLiteral("machine"), QStringLiteral("35°")});
        QCOMPARE(page.problems().size(), 2);
    }

    void everyProblemTheEngineFindsShowsNextToItsField() {
        makeContext();
        SessionSetupPage page(*m_ctx);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QVERIFY(page.selectPatient(m_patientId));  // -30..30 deg, at most 10 deg/s
        setGoodFields(page);
        verifyStartable(page);

        auto* lower = field<QDoubleSpinBox>(page, "lowerAngle");
        auto* speed = field<QDoubleSpinBox>(page, "speed");
        auto* pauseLower = field<QDoubleSpinBox>(page, "pauseLower");
        auto* pauseUpper = field<QDoubleSpinBox>(page, "pauseUpper");
        auto* warmup = field<QSpinBox>(page, "warmup");
        lower->setValue(-33.0);
        speed->setValue(12.0);
        pauseLower->setValue(650.0);
        pauseUpper->setValue(700.0);
        warmup->setValue(51);
        // One reason per problem the engine reports, each next to its own field.
        const std::vector<CpmSessionIssue> issues = CpmSession::check(page.request().session);
        QCOMPARE(issues.size(), std::size_t(5));
        QCOMPARE(page.problems().size(), 5);
        verifyBlocked(
            page, "lowerAngle",
            {QStringLiteral("-33"), QStringLiteral("prescription"), QStringLiteral("-30")});
        verifyBlocked(page, "speed",
                      {QStringLiteral("12"), QStringLiteral("prescription"), QStringLiteral("10")});
        verifyBlocked(page, "pauseLower", {QStringLiteral("lower end"), QStringLiteral("0–600 s")});
        verifyBlocked(page, "pauseUpper", {QStringLiteral("upper end"), QStringLiteral("0–600 s")});
        verifyBlocked(page, "warmup", {QStringLiteral("0–50")});
        QCOMPARE(page.firstProblem(), page.problems().value(QStringLiteral("lowerAngle")));
        QVERIFY(reasonShown(page, "upperAngle").isEmpty());

        // Start stays off until the last one is fixed.
        lower->setValue(-30.0);
        speed->setValue(10.0);
        pauseLower->setValue(600.0);
        pauseUpper->setValue(1.0);
        QCOMPARE(page.problems().keys(), QStringList{QStringLiteral("warmup")});
        QVERIFY(!field<QPushButton>(page, "startButton")->isEnabled());
        QVERIFY(reasonShown(page, "pauseLower").isEmpty());
        warmup->setValue(50);  // allowed, but not fewer than the cycles: a warning only
        QVERIFY(page.isValid());
        QVERIFY(page.warnings().contains(QStringLiteral("warmup")));
        warmup->setValue(2);
        verifyStartable(page);

        // Neither cycles nor a duration: the field of the chosen mode says so.
        field<QSpinBox>(page, "cycles")->setValue(0);
        verifyBlocked(page, "cycles", {QStringLiteral("1–100000")});
        field<QSpinBox>(page, "cycles")->setValue(200000);  // the engine's own range
        verifyBlocked(page, "cycles", {QStringLiteral("1–100000")});
        field<QSpinBox>(page, "cycles")->setValue(5);
        field<QRadioButton>(page, "byDuration")->setChecked(true);
        field<QDoubleSpinBox>(page, "duration")->setValue(1500.0);  // 25 h
        verifyBlocked(page, "duration", {QStringLiteral("1440 min")});
        QVERIFY(page.problems().value(QStringLiteral("cycles")).isEmpty());
        field<QDoubleSpinBox>(page, "duration")->setValue(10.0);
        verifyStartable(page);

        // A rest angle outside the prescription, checked only when set.
        field<QDoubleSpinBox>(page, "restAngle")->setValue(35.0);
        verifyStartable(page);
        field<QCheckBox>(page, "restEnabled")->setChecked(true);
        verifyBlocked(page, "restAngle",
                      {QStringLiteral("35°"), QStringLiteral("prescription's -30° to 30°")});
        field<QCheckBox>(page, "restEnabled")->setChecked(false);
        verifyStartable(page);

        page.resize(760, 1100);
        lower->setValue(-33.0);
        pauseUpper->setValue(700.0);
        QTest::qWait(50);
        QVERIFY(page.grab().save(
            QDir::temp().filePath(QStringLiteral("softcpm-setup-engine-reasons.png"))));
    }

    void presetsRoundTrip() {
        makeContext();
        SessionSetupPage page(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        setGoodFields(page);
        field<QDoubleSpinBox>(page, "pauseUpper")->setValue(3.5);
        field<QRadioButton>(page, "byDuration")->setChecked(true);
        field<QDoubleSpinBox>(page, "duration")->setValue(12.5);
        field<QSpinBox>(page, "warmup")->setValue(3);
        const QJsonObject saved = page.presetSettings();

        auto* save = field<QPushButton>(page, "presetSave");
        QVERIFY(!save->isEnabled());  // no name yet
        field<QLineEdit>(page, "presetName")->setText(QStringLiteral("week 2 gentle"));
        QVERIFY(save->isEnabled());
        QTest::mouseClick(save, Qt::LeftButton);
        const std::vector<CpmPreset> stored = m_ctx->records()->presets(m_patientId);
        QCOMPARE(stored.size(), std::size_t(1));
        QCOMPARE(stored[0].name, QStringLiteral("week 2 gentle"));
        QCOMPARE(stored[0].settings, saved);

        // Change everything, then load: the fields come back.
        setGoodFields(page);
        field<QDoubleSpinBox>(page, "lowerAngle")->setValue(-5.0);
        QVERIFY(page.presetSettings() != saved);
        auto* combo = field<QComboBox>(page, "presetCombo");
        QCOMPARE(combo->count(), 1);
        combo->setCurrentIndex(0);
        QTest::mouseClick(field<QPushButton>(page, "presetLoad"), Qt::LeftButton);
        QCOMPARE(page.presetSettings(), saved);
        QCOMPARE(field<QDoubleSpinBox>(page, "pauseUpper")->value(), 3.5);
        QVERIFY(field<QRadioButton>(page, "byDuration")->isChecked());
        QCOMPARE(page.request().session.durationS, 12.5 * 60.0);

        // Presets are per patient; deleting removes it.
        QVERIFY(page.selectPatient(m_noPrescriptionPatientId));
        QCOMPARE(combo->count(), 0);
        QVERIFY(page.selectPatient(m_patientId));
        QCOMPARE(combo->count(), 1);
        QTest::mouseClick(field<QPushButton>(page, "presetDelete"), Qt::LeftButton);
        QCOMPARE(combo->count(), 0);
        QVERIFY(m_ctx->records()->presets(m_patientId).empty());
    }

    void previewFollowsTheFields() {
        makeContext();
        SessionSetupPage page(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        setGoodFields(page);
        auto* preview = page.findChild<MotionPreview*>(QStringLiteral("motionPreview"));
        QVERIFY(preview != nullptr);
        QVERIFY(preview->hasPlan());
        const auto maxAngle = [preview] {
            double hi = -1e9;
            for (const QPointF& p : preview->profile().points) {
                hi = std::max(hi, p.y());
            }
            return hi;
        };
        QCOMPARE(maxAngle(), 25.0);
        const double before = preview->planned().runningS;
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(15.0);
        QCOMPARE(maxAngle(), 15.0);
        QVERIFY(preview->planned().runningS < before);  // shorter strokes
        QCOMPARE(preview->planned().runningS, MotionPreview::plan(page.request().session).runningS);
        // Cost of one edit (validation and a new preview), reported, not judged.
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < 20; ++i) {
            field<QDoubleSpinBox>(page, "upperAngle")->setValue(16.0 + (i % 2));
        }
        qInfo("one edit with its preview: %.2f ms", timer.nsecsElapsed() * 1e-6 / 20);
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(15.0);
        // A language switch re-sets the texts without losing the fields.
        QEvent languageChange(QEvent::LanguageChange);
        QApplication::sendEvent(&page, &languageChange);
        QCOMPARE(maxAngle(), 15.0);
        QVERIFY(page.isValid());
        field<QSpinBox>(page, "cycles")->setValue(7);
        QCOMPARE(preview->planned().cycles, 7);
        QVERIFY(preview->summaryText().contains(QStringLiteral("7")));
        // Invalid fields: no plan, and the label says why.
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(35.0);
        QVERIFY(!preview->hasPlan());
        QVERIFY(preview->profile().points.isEmpty());
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(20.0);
        QVERIFY(preview->hasPlan());
        QCOMPARE(maxAngle(), 20.0);
    }

    void startedSessionShowsProgress() {
        makeContext();
        m_ctx->settings().setValue(QStringLiteral("training/patient"), QStringLiteral("light"));
        SessionSetupPage page(*m_ctx);
        SessionProgressPanel progress(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        setGoodFields(page);
        field<QDoubleSpinBox>(page, "lowerAngle")->setValue(-10.0);
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(10.0);
        field<QDoubleSpinBox>(page, "speed")->setValue(10.0);
        field<QDoubleSpinBox>(page, "pauseLower")->setValue(0.2);
        field<QDoubleSpinBox>(page, "pauseUpper")->setValue(0.2);
        field<QSpinBox>(page, "cycles")->setValue(2);
        field<QSpinBox>(page, "warmup")->setValue(0);
        verifyStartable(page);
        QCOMPARE(page.request().simulatedPatient, QStringLiteral("light"));
        QCOMPARE(progress.elapsedText(), QStringLiteral("–"));

        SessionHost& host = m_ctx->session();
        QSignalSpy started(&host, &SessionHost::started);
        QTest::mouseClick(field<QPushButton>(page, "startButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Running, 20000);
        QVERIFY(!field<QPushButton>(page, "startButton")->isEnabled());
        QVERIFY(field<QDoubleSpinBox>(page, "upperAngle")->isReadOnly());
        QVERIFY(!field<QComboBox>(page, "patientCombo")->isEnabled());
        QCOMPARE(host.request().session.upperDeg, 10.0);
        QCOMPARE(progress.plannedTotalS(), MotionPreview::plan(host.request().session).totalS());

        // A bit more than one cycle in (checks 1 s, approach about 2.5 s, a cycle 5.4 s):
        // elapsed and remaining time, one cycle done, a range reached.
        host.advance(10.5);
        const double elapsed = host.elapsedS();
        QVERIFY2(elapsed >= 10.5 && elapsed < 13.0, qPrintable(QString::number(elapsed)));
        QVERIFY2(host.cyclesDone() >= 1, qPrintable(progress.stateText()));
        QCOMPARE(progress.cyclesText(), QStringLiteral("%1 of 2").arg(host.cyclesDone()));
        QCOMPARE(progress.elapsedText(),
                 QStringLiteral("0:%1").arg(static_cast<int>(elapsed), 2, 10, QLatin1Char('0')));
        const int remaining = static_cast<int>(std::ceil(progress.plannedTotalS() - elapsed));
        QVERIFY(remaining > 0);
        QCOMPARE(progress.remainingText(),
                 QStringLiteral("about 0:%1").arg(remaining, 2, 10, QLatin1Char('0')));
        QVERIFY2(progress.rangeText().contains(QStringLiteral("set -10.0° to 10.0°")),
                 qPrintable(progress.rangeText()));
        QVERIFY(!progress.rangeText().startsWith(QStringLiteral("not yet")));
        QVERIFY(host.rangeReachedHighDeg() > 8.0 && host.rangeReachedLowDeg() < -8.0);
        QVERIFY(progress.rangeText().contains(
            QLocale().toString(host.rangeReachedHighDeg(), 'f', 1) + QStringLiteral("°")));
        QCOMPARE(progress.stateText(), SessionProgressPanel::stateName(host.state()));
        QVERIFY(!progress.stateText().isEmpty());

        const QString png = QDir::temp().filePath(QStringLiteral("softcpm-g1b-progress.png"));
        progress.resize(420, 260);
        QTest::qWait(20);
        QVERIFY(progress.grab().save(png));

        // Pausing stops the clock of the remaining time.
        QVERIFY(host.pause());
        host.advance(0.2);
        QCOMPARE(host.state(), SessionState::Paused);
        QCOMPARE(progress.stateText(), SessionProgressPanel::stateName(SessionState::Paused));
        const QString remainingWhenPaused = progress.remainingText();
        host.advance(3.0);
        QCOMPARE(progress.remainingText(), remainingWhenPaused);
        QVERIFY(host.resume());
        host.advance(0.2);
        QCOMPARE(host.state(), SessionState::Running);

        // To the end: the fields are editable again.
        host.advance(20.0);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Ended, 10000);
        QCOMPARE(progress.cyclesText(), QStringLiteral("2 of 2"));
        QCOMPARE(progress.remainingText(), QStringLiteral("about 0:00"));
        QVERIFY(!field<QDoubleSpinBox>(page, "upperAngle")->isReadOnly());
        QVERIFY(field<QPushButton>(page, "startButton")->isEnabled());
    }
};

QTEST_MAIN(TestGuiSetup)
#include "test_gui_setup.moc"
