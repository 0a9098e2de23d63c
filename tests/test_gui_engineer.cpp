// The engineer's and trainee's pages against the simulated joint in lock-step: the tuning table
// shows every parameter with unit, range and meaning and bounds what is typed; gains applied
// live reach the running controller and the audit log; next-session gains and gain sets flow
// into the context and the records; the internals view receives the fuzzy activations; the
// calibration wizard recovers a known sensor line from two captured points and saves it; the
// training injections produce the supervisor's reactions; each simulated patient is checked
// in a closed-loop session.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <memory>

#include "app/AppRigFactory.h"
#include "app/DeviceConfigFile.h"
#include "app/SimulatedPatients.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/ControlEngine.h"
#include "devices/SimulatedJointDevice.h"
#include "ui/AppContext.h"
#include "ui/CalibrationWizard.h"
#include "ui/ControllerInternalsView.h"
#include "ui/SessionHost.h"
#include "ui/TrainingPanel.h"
#include "ui/TuningPanel.h"

using namespace softcpm;

namespace {

/// The app's factory, except that the calibration device is a simulated joint whose sensors
/// follow a known, non-default line (the "hardware" the wizard must find).
class TestFactory final : public RigFactory {
public:
    explicit TestFactory(const QString& configPath) : m_inner(QStringLiteral("sim"), configPath) {}

    QString deviceName() const override { return m_inner.deviceName(); }
    bool isSimulation() const override { return m_inner.isSimulation(); }
    QString deviceSpec() const override { return m_inner.deviceSpec(); }
    QString setDeviceSpec(const QString& spec) override { return m_inner.setDeviceSpec(spec); }
    QStringList controllerKinds() const override { return m_inner.controllerKinds(); }
    std::unique_ptr<Controller> makeController(const QString& kind) const override {
        return m_inner.makeController(kind);
    }
    SessionRig makeRig(const SessionRequest& request) const override {
        SessionRig rig = m_inner.makeRig(request);
        // Lock-step on a shared 2-core VM: a descheduled read (wall clock) is not a device
        // timeout of the simulated joint, and not what these tests are about.
        rig.limits.deviceTimeoutS = 1.0;
        return rig;
    }
    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override {
        SimulatedJointConfig config;
        config.sensorCalibration = sensorCalibration;
        auto device = std::make_unique<SimulatedJointDevice>(config);
        lastCalibrationDevice = device.get();  // the test looks at the plant's truth
        return std::make_unique<DeviceHandle>(std::move(device));
    }
    JointCalibration calibration() const override { return m_inner.calibration(); }
    QString calibrationPath() const override { return m_inner.calibrationPath(); }
    QString saveCalibration(const JointCalibration& c) override {
        return m_inner.saveCalibration(c);
    }

    JointCalibration sensorCalibration;
    mutable SimulatedJointDevice* lastCalibrationDevice = nullptr;

private:
    AppRigFactory m_inner;
};

// What the GUI holds of a device: the checks below must see read and write where they exist...
template <class T>
concept CanWriteValves = requires(T& device, const JointCommand& command) {
    device.write(command);
};
template <class T>
concept CanReadSensors = requires(T& device, JointReading& reading) {
    device.read(reading);
};
template <class T>
concept CanReadRaw = requires(T& device, JointRawReading& raw) {
    device.readRaw(raw);
};
static_assert(CanWriteValves<JointDevice> && CanReadSensors<JointDevice> && CanReadRaw<JointDevice>,
              "the checks see a device's read and write");
// ... and find none on what the RigFactory hands the GUI (sessions and the calibration
// wizard): only a ControlEngine built on the handle reaches the device.
static_assert(!CanWriteValves<DeviceHandle> && !CanReadSensors<DeviceHandle> &&
                  !CanReadRaw<DeviceHandle>,
              "the GUI must not reach a device's read or write except through the engine");
static_assert(std::is_same_v<decltype(SessionRig::device), std::unique_ptr<DeviceHandle>>);
static_assert(std::is_same_v<decltype(std::declval<const RigFactory&>().makeCalibrationDevice()),
                             std::unique_ptr<DeviceHandle>>);

CpmSessionConfig shortSession() {
    CpmSessionConfig c;
    c.lowerDeg = -15.0;
    c.upperDeg = 15.0;
    c.speedDegPerS = 15.0;
    c.pauseLowerS = 0.3;
    c.pauseUpperS = 0.3;
    c.cycles = 3;
    c.prescribedLowerDeg = -25.0;
    c.prescribedUpperDeg = 25.0;
    c.prescribedMaxSpeedDegPerS = 30.0;
    c.checksDurationS = 0.5;
    c.rampDownS = 0.5;
    return c;
}

QString screenshotDir() {
    const QString dir = QDir::temp().filePath(QStringLiteral("softcpm-test-gui-engineer"));
    QDir().mkpath(dir);
    return dir;
}

}  // namespace

class TestGuiEngineer : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<AppContext> m_context;
    TestFactory* m_factory = nullptr;
    User m_admin;
    User m_engineer;

    AppContext& ctx() { return *m_context; }

    /// Starts a lock-step session and runs it until the motion runs (Running state).
    bool startSession(const QString& kind = QStringLiteral("ASTFC"),
                      const QString& patient = QStringLiteral("typical"),
                      CpmSessionConfig config = shortSession()) {
        SessionRequest request;
        request.session = config;
        request.controllerKind = kind;
        request.simulatedPatient = patient;
        const QJsonObject gains = ctx().nextSessionGains(kind);
        for (auto it = gains.begin(); it != gains.end(); ++it) {
            request.gains.emplace_back(it.key().toStdString(), it.value().toDouble());
        }
        SessionHost& host = ctx().session();
        if (!host.start(request, m_engineer, 0)) {
            qWarning() << "start refused";
            return false;
        }
        QElapsedTimer wait;
        wait.start();
        while (host.phase() == HostPhase::Preparing && wait.elapsed() < 10000) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        }
        if (host.phase() != HostPhase::Running) {
            qWarning() << "session did not start:" << host.lastError();
            return false;
        }
        for (int i = 0; i < 200 && host.state() != SessionState::Running; ++i) {
            host.advance(0.05);
        }
        return host.state() == SessionState::Running;
    }

    void endSession() {
        SessionHost& host = ctx().session();
        if (host.phase() == HostPhase::Running) {
            host.emergencyStop();
            host.advance(0.05);
            host.acknowledge();
            host.advance(0.05);
        }
        for (int i = 0; i < 100 && host.phase() == HostPhase::Running; ++i) {
            host.stop();
            host.advance(0.5);
        }
        QCoreApplication::processEvents();
    }

    bool auditHas(const QString& entity, const QString& field, const QString& login) {
        for (const AuditEntry& e : ctx().records()->auditLog(m_admin)) {
            // Gain changes name the controller and the mode: "ASTFC.eta (live)".
            if (e.entity == entity && e.login == login &&
                (e.field == field ||
                 e.field.contains(QLatin1Char('.') + field + QLatin1Char(' ')))) {
                return true;
            }
        }
        return false;
    }

private slots:
    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir->path());
        auto factory =
            std::make_unique<TestFactory>(m_dir->filePath(QStringLiteral("device.json")));
        m_factory = factory.get();
        auto db = Database::open(DatabaseLocation::parse(m_dir->filePath("records.sqlite")));
        m_context = std::make_unique<AppContext>(std::move(db), std::move(factory), true);
        RecordStore& store = *ctx().records();
        m_admin = store.createFirstAdministrator("admin", "Ada Admin", "admin-password");
        m_engineer =
            store.createUser(m_admin, "eve", "Eve Engineer", Role::Engineer, "engineer-password");
        ctx().setUser(m_engineer);
    }

    void cleanup() {
        if (m_context) {
            endSession();
        }
        m_context.reset();
        m_dir.reset();
    }

    void tableListsEveryParameterWithUnitRangeAndTooltip() {
        TuningPanel panel(ctx());
        for (const QString& kind : ctx().factory().controllerKinds()) {
            panel.setControllerKind(kind);
            QCOMPARE(panel.controllerKind(), kind);
            const auto specs = ctx().factory().makeController(kind)->parameterSpecs();
            auto* table = panel.findChild<QTableWidget*>(QStringLiteral("parameterTable"));
            QVERIFY(table != nullptr);
            QCOMPARE(table->rowCount(), static_cast<int>(specs.size()));
            QVERIFY(!specs.empty());
            for (int row = 0; row < table->rowCount(); ++row) {
                const ParameterSpec& spec = specs[static_cast<std::size_t>(row)];
                const QString name = QString::fromStdString(spec.name);
                QCOMPARE(table->item(row, 0)->text(), name);
                QCOMPARE(table->item(row, 2)->text(), QString::fromStdString(spec.unit));
                const QString range = table->item(row, 3)->text();
                QVERIFY2(range.contains(QString::number(spec.minValue, 'g', 8)) &&
                             range.contains(QString::number(spec.maxValue, 'g', 8)),
                         qPrintable(name + ": " + range));
                QVERIFY(!spec.description.empty());
                QVERIFY2(table->item(row, 0)->toolTip().contains(
                             QString::fromStdString(spec.description).toHtmlEscaped()),
                         qPrintable(name));
                auto* editor = qobject_cast<QAbstractSpinBox*>(table->cellWidget(row, 1));
                QVERIFY(editor != nullptr);
                QVERIFY(
                    editor->toolTip().contains(QString::fromStdString(spec.unit).toHtmlEscaped()));
                QCOMPARE(editor->accessibleName(), name);
                if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
                    QCOMPARE(d->minimum(), spec.minValue);
                    QCOMPARE(d->maximum(), spec.maxValue);
                    QVERIFY(!spec.isInteger);
                } else {
                    auto* i = qobject_cast<QSpinBox*>(editor);
                    QVERIFY(i != nullptr && spec.isInteger);
                    QCOMPARE(i->minimum(), static_cast<int>(spec.minValue));
                    QCOMPARE(i->maximum(), static_cast<int>(spec.maxValue));
                }
                QCOMPARE(panel.editedValue(name), spec.defaultValue);
                QVERIFY(table->item(row, 4)->text() ==
                        (spec.liveTunable ? "live" : "next session"));
            }
        }
        panel.setControllerKind("ASTFC");
        panel.resize(900, 640);
        panel.show();
        QVERIFY(panel.grab().save(screenshotDir() + "/tuning-panel.png"));
    }

    void outOfRangeValuesAreBounded() {
        TuningPanel panel(ctx());
        panel.setControllerKind("ASTFC");
        const QString name = "slope_per_s";  // 0.1 .. 1000
        panel.setEditedValue(name, 5000.0);
        QCOMPARE(panel.editedValue(name), 1000.0);
        panel.setEditedValue(name, -3.0);
        QCOMPARE(panel.editedValue(name), 0.1);
        QVERIFY(panel.isPending(name));  // differs from the 60 in effect: highlighted
        auto* editor = panel.findChild<QDoubleSpinBox*>("value_" + name);
        QVERIFY(editor != nullptr);
        QVERIFY(editor->property("pending").toBool());
        // Typing: the spin box refuses the digit that would leave the range.
        panel.show();
        editor->setFocus();
        editor->selectAll();
        QTest::keyClicks(editor, "50000");
        QTest::keyClick(editor, Qt::Key_Return);
        QVERIFY2(editor->value() <= 1000.0 && editor->value() >= 0.1,
                 qPrintable(QString::number(editor->value())));
        auto* harmonics = panel.findChild<QSpinBox*>("value_fa_harmonics");
        QVERIFY(harmonics != nullptr);
        panel.setEditedValue("fa_harmonics", 99.0);
        QCOMPARE(harmonics->value(), harmonics->maximum());
        panel.revert();
        QCOMPARE(panel.editedValue(name), 60.0);
        QVERIFY(!panel.isPending(name));
    }

    void applyLiveChangesTheControllerAndIsAudited() {
        TuningPanel panel(ctx());
        panel.setControllerKind("ASTFC");
        // Without a session the panel refuses and says why.
        panel.setEditedValue("robust_gain_deg_per_s2", 900.0);
        panel.applyLive();
        QVERIFY(panel.statusText().contains("only while a session runs"));

        QVERIFY(startSession());
        ctx().session().advance(1.0);
        QVERIFY(ctx().session().controller() != nullptr);
        QCOMPARE(ctx().session().controller()->parameter("robust_gain_deg_per_s2"), 800.0);
        panel.setEditedValue("robust_gain_deg_per_s2", 900.0);
        panel.setEditedValue("fa_harmonics", 4.0);  // sizes the controller: not live
        QVERIFY(panel.isPending("robust_gain_deg_per_s2"));
        panel.applyLive();
        ctx().session().advance(0.01);
        QCOMPARE(ctx().session().controller()->parameter("robust_gain_deg_per_s2"), 900.0);
        QCOMPARE(ctx().session().controller()->parameter("fa_harmonics"), 6.0);
        QVERIFY2(panel.statusText().contains("fa_harmonics"), qPrintable(panel.statusText()));
        QVERIFY(!panel.isPending("robust_gain_deg_per_s2"));
        QCOMPARE(panel.valueInEffect("robust_gain_deg_per_s2"), 900.0);
        QVERIFY(auditHas("gains", "robust_gain_deg_per_s2", "eve"));

        // A therapist is refused.
        User therapist = ctx().records()->createUser(m_admin, "tom", "Tom Therapist",
                                                     Role::Therapist, "therapist-password");
        ctx().setUser(therapist);
        panel.setEditedValue("robust_gain_deg_per_s2", 950.0);
        panel.applyLive();
        QVERIFY(panel.statusText().contains("engineer role"));
        ctx().session().advance(0.01);
        QCOMPARE(ctx().session().controller()->parameter("robust_gain_deg_per_s2"), 900.0);
        ctx().setUser(m_engineer);
    }

    void nextSessionGainsFlowIntoTheContext() {
        TuningPanel panel(ctx());
        panel.setControllerKind("PID");
        panel.setEditedValue("kp_bar_per_deg", 1.25);
        QVERIFY(panel.isPending("kp_bar_per_deg"));
        panel.useForNextSession();
        QCOMPARE(ctx().controllerKind(), QString("PID"));
        const QJsonObject gains = ctx().nextSessionGains("PID");
        QCOMPARE(gains.value("kp_bar_per_deg").toDouble(), 1.25);
        QCOMPARE(gains.size(), 1);  // only what differs from the defaults
        QVERIFY(!panel.isPending("kp_bar_per_deg"));
        QVERIFY(auditHas("gains", "kp_bar_per_deg", "eve"));
        // The next session runs with them.
        QVERIFY(startSession("PID"));
        QCOMPARE(ctx().session().controller()->parameter("kp_bar_per_deg"), 1.25);
        // Defaults puts the defaults into the editors, pending until used.
        panel.restoreDefaults();
        QCOMPARE(panel.editedValue("kp_bar_per_deg"), 0.8);
        QVERIFY(panel.isPending("kp_bar_per_deg"));
    }

    void gainSetsAreSavedAndLoaded() {
        TuningPanel panel(ctx());
        panel.setControllerKind("ASTFC");
        panel.setEditedValue("slope_per_s", 72.5);
        panel.setEditedValue("fuzzy_gain_per_s2", 31.0);
        QVERIFY(!panel.saveGainSet(""));
        QVERIFY(panel.statusText().contains("1 to 100"));
        QVERIFY2(panel.saveGainSet("soft knee"), qPrintable(panel.statusText()));
        auto* combo = panel.findChild<QComboBox*>("gainSets");
        QVERIFY(combo != nullptr);
        QVERIFY(combo->findText("soft knee") >= 0);
        const auto sets = ctx().records()->gainSets("ASTFC");
        QCOMPARE(sets.size(), std::size_t{1});
        QCOMPARE(sets[0].parameters.value("slope_per_s").toDouble(), 72.5);
        panel.restoreDefaults();
        QCOMPARE(panel.editedValue("slope_per_s"), 60.0);
        QVERIFY(panel.loadGainSet("soft knee"));
        QCOMPARE(panel.editedValue("slope_per_s"), 72.5);
        QCOMPARE(panel.editedValue("fuzzy_gain_per_s2"), 31.0);
        QVERIFY(panel.isPending("slope_per_s"));
        panel.useForNextSession();
        QCOMPARE(ctx().gainSetName("ASTFC"), QString("soft knee"));
        QCOMPARE(ctx().nextSessionGains("ASTFC").value("slope_per_s").toDouble(), 72.5);
        // Another kind does not list it.
        panel.setControllerKind("FSMC");
        QCOMPARE(combo->findText("soft knee"), -1);
        QVERIFY(!panel.loadGainSet("soft knee"));
    }

    void panelRefusesWithoutTheEngineerRole() {
        User therapist = ctx().records()->createUser(m_admin, "tina", "Tina Therapist",
                                                     Role::Therapist, "therapist-password");
        ctx().setUser(therapist);
        TuningPanel panel(ctx());
        auto* next = panel.findChild<QPushButton*>("useForNextSession");
        QVERIFY(next != nullptr && !next->isEnabled());
        panel.setEditedValue("slope_per_s", 70.0);
        panel.useForNextSession();
        QVERIFY(ctx().nextSessionGains("ASTFC").isEmpty());
        ctx().setUser(m_engineer);
        QVERIFY(next->isEnabled());
    }

    void internalsViewReceivesActivations() {
        ControllerInternalsView view(ctx());
        view.resize(760, 520);
        view.show();
        QVERIFY(startSession());
        ctx().session().advance(5.0);
        QVERIFY(view.framesShown() > 0);
        const EngineSample& s = view.shownSample();
        QVERIFY(s.controllerActive);
        double sum = 0.0;
        double consequentMagnitude = 0.0;
        const auto bars = view.shownActivations();
        const auto sticks = view.shownConsequents();
        for (int j = 0; j < kFuzzySetCount; ++j) {
            QCOMPARE(bars[j], static_cast<double>(s.internals.activations[j]));
            QCOMPARE(sticks[j], static_cast<double>(s.internals.consequents[j]));
            sum += bars[j];
            consequentMagnitude += std::abs(sticks[j]);
        }
        QVERIFY2(std::abs(sum - 1.0) < 1e-3, qPrintable(QString::number(sum)));  // normalised
        QVERIFY(consequentMagnitude > 0.0);  // the adaptive consequents have learnt something
        QVERIFY(s.internals.boundaryLayer > 0.0);
        QVERIFY(view.readout("s").contains(QString::number(s.loop.slidingVariable, 'f', 3)));
        QVERIFY(view.readout("phi").contains(QString::number(s.internals.boundaryLayer, 'f', 3)));
        QVERIFY(!view.readout("f_hat").isEmpty());
        QVERIFY(view.grab().save(screenshotDir() + "/controller-internals.png"));
    }

    void calibrationWizardFindsTheSensorLineAndSavesIt() {
        // The simulated potentiometer really reads 30 deg per volt, -150 deg at 0 V.
        m_factory->sensorCalibration.angle = {30.0, -150.0};
        CalibrationWizard wizard(ctx());
        QVERIFY2(wizard.refusal().isEmpty(), qPrintable(wizard.refusal()));
        SimulatedJointDevice* joint = m_factory->lastCalibrationDevice;
        QVERIFY(joint != nullptr && joint->plant() != nullptr);
        wizard.setChannel(CalibrationChannel::Angle);
        wizard.show();

        // Point 1: where the joint rests; the "goniometer" is the simulator's truth.
        const double angle1 = joint->plant()->state().angleDeg;
        wizard.setKnownValue(1, angle1);
        QSignalSpy captured(&wizard, &CalibrationWizard::captureFinished);
        QElapsedTimer clock;
        clock.start();
        wizard.startCapture(1);
        QVERIFY(wizard.isCapturing());
        QTRY_VERIFY_WITH_TIMEOUT(!wizard.isCapturing(), 5000);
        QVERIFY(clock.elapsed() >= 400);  // ~0.5 s of readings, on a timer (the GUI ran)
        QCOMPARE(captured.count(), 1);
        QVERIFY(wizard.capturedRaw(1).has_value());
        // The noise (0.01 deg) averages out; the quantum of the 16-bit reading is 0.005 deg.
        QVERIFY(std::abs(*wizard.capturedRaw(1) - (angle1 + 150.0) / 30.0) < 2e-3);

        // Point 2 at the same place: refused as too close.
        wizard.setKnownValue(2, angle1 + 10.0);
        wizard.startCapture(2);
        QTRY_VERIFY_WITH_TIMEOUT(!wizard.isCapturing(), 5000);
        QVERIFY(!wizard.newCalibration().has_value());
        QVERIFY2(wizard.resultProblem().contains("differ by only"),
                 qPrintable(wizard.resultProblem()));
        QVERIFY(!wizard.save());

        // Move the joint with the valves, then point 2.
        // In small steps: one jump from p0 to near the supply swings the joint past the
        // supervisor's speed limit, which ends the calibration in the safe state.
        for (const double dp : {0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4}) {
            wizard.setValveDrive(true, 3.0 + dp, 3.0 - dp);
            QTest::qWait(400);
        }
        // Point 2 while the valves hold the joint there (the engineer's goniometer reading),
        // then back down in steps as well: a release in one step swings the joint just as fast.
        QTest::qWait(2500);  // settled, so the capture sees the angle read here
        QVERIFY2(!wizard.lastError().contains("Safety stop"), qPrintable(wizard.lastError()));
        const double angle2 = joint->plant()->state().angleDeg;
        QVERIFY2(std::abs(angle2 - angle1) > 5.0, qPrintable(QString::number(angle2)));
        wizard.setKnownValue(2, angle2);
        wizard.startCapture(2);
        QTRY_VERIFY_WITH_TIMEOUT(!wizard.isCapturing(), 5000);
        for (const double dp : {1.2, 1.0, 0.8, 0.6, 0.4, 0.2}) {
            wizard.setValveDrive(true, 3.0 + dp, 3.0 - dp);
            QTest::qWait(400);
        }
        wizard.setValveDrive(false, 3.2, 2.8);
        QTest::qWait(400);
        QVERIFY2(!wizard.lastError().contains("Safety stop"), qPrintable(wizard.lastError()));
        const auto fresh = wizard.newCalibration();
        QVERIFY2(fresh.has_value(), qPrintable(wizard.resultProblem()));
        QVERIFY2(std::abs(fresh->gain - 30.0) < 0.05, qPrintable(QString::number(fresh->gain)));
        QVERIFY2(std::abs(fresh->offset + 150.0) < 0.25,
                 qPrintable(QString::number(fresh->offset)));
        wizard.next();
        wizard.next();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::ResultPageId));
        QVERIFY(wizard.grab().save(screenshotDir() + "/calibration-result.png"));

        const LinearCalibration oldAngle = ctx().factory().calibration().angle;
        QVERIFY2(wizard.save(), qPrintable(wizard.lastError()));
        const QString path = ctx().factory().calibrationPath();
        QVERIFY(QFile::exists(path));
        const ComediDeviceConfig saved = loadDeviceConfig(path);
        QCOMPARE(saved.calibration.angle, *fresh);
        QCOMPARE(saved.calibration.pressureA, JointCalibration{}.pressureA);  // others untouched
        QCOMPARE(ctx().factory().calibration().angle, *fresh);
        QVERIFY(!(oldAngle == *fresh));
        QVERIFY(auditHas("calibration", "angle", "eve"));
    }

    void guiCannotReachTheDevice() {
        // The static_asserts above are the proof that nothing the GUI holds has read or write;
        // here the wizard's valve drive arrives at the plant through the engine.
        CalibrationWizard wizard(ctx());
        QVERIFY2(wizard.refusal().isEmpty(), qPrintable(wizard.refusal()));
        SimulatedJointDevice* joint = m_factory->lastCalibrationDevice;
        QVERIFY(joint != nullptr && joint->plant() != nullptr);
        wizard.setValveDrive(true, 3.2, 2.7);
        // Both at once: the engine thread writes A and then B, and a loaded machine can let this
        // thread look in between (seen in a run of the whole suite beside a build).
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(joint->plant()->state().commandABar - 3.2) < 1e-9 &&
                                     std::abs(joint->plant()->state().commandBBar - 2.7) < 1e-9,
                                 5000);
    }

    void calibrationWizardRefusesDuringASession() {
        QVERIFY(startSession());
        CalibrationWizard wizard(ctx());
        QVERIFY(!wizard.refusal().isEmpty());
        QVERIFY(wizard.refusal().contains("session"));
        wizard.startCapture(1);
        QVERIFY(!wizard.isCapturing());
        QVERIFY(!wizard.save());
    }

    void trainingDaqLossStopsSafely() {
        TrainingPanel panel(ctx());
        QVERIFY(!panel.inject(TrainingAction::DaqLoss));  // nothing runs
        QVERIFY(startSession());
        QVERIFY(panel.expectedReaction(TrainingAction::DaqLoss).contains("device_read_error"));
        QVERIFY(panel.inject(TrainingAction::DaqLoss));
        ctx().session().advance(0.05);
        QCOMPARE(ctx().session().state(), SessionState::SafeStop);
        const QString log = panel.logLines().join('\n');
        QVERIFY2(log.contains("fault device_read_error"), qPrintable(log));
        QVERIFY(log.contains("safe_stop"));
        panel.resize(700, 720);
        panel.show();
        QVERIFY(panel.grab().save(screenshotDir() + "/training-panel.png"));
    }

    void trainingAngleStuckStopsSafely() {
        TrainingPanel panel(ctx());
        QVERIFY(startSession());
        ctx().session().advance(0.3);  // the reference moves
        QVERIFY(panel.inject(TrainingAction::AngleStuck));
        // The stuck check needs the reference to move (after Checks and the approach): 5 s.
        ctx().session().advance(5.0);
        QVERIFY2(ctx().session().state() == SessionState::SafeStop,
                 qPrintable(panel.logLines().join('\n')));
        QVERIFY2(panel.logLines().join('\n').contains("fault sensor_stuck"),
                 qPrintable(panel.logLines().join('\n')));
    }

    void trainingPressureSpikeAndTorquePulse() {
        TrainingPanel panel(ctx());
        QVERIFY(startSession());
        std::vector<EngineSample> seen;
        QObject receiver;  // disconnects when this test returns
        connect(&ctx().session(), &SessionHost::samplesArrived, &receiver,
                [&seen](const std::vector<EngineSample>& s) {
                    seen.insert(seen.end(), s.begin(), s.end());
                });
        panel.setPulse(4.0, 5.0);
        QVERIFY(panel.inject(TrainingAction::TorquePulse));
        ctx().session().advance(0.5);
        QVERIFY(!seen.empty());
        QVERIFY2(std::abs(seen.back().loop.disturbanceNm - 4.0) < 1e-9,
                 qPrintable(QString::number(seen.back().loop.disturbanceNm)));
        QCOMPARE(ctx().session().state(), SessionState::Running);  // rejected, not a fault
        QVERIFY(panel.inject(TrainingAction::ClearFault));
        ctx().session().advance(0.1);
        QVERIFY(std::abs(seen.back().loop.disturbanceNm) < 1e-9);
        QVERIFY(panel.inject(TrainingAction::PressureSpike));
        ctx().session().advance(0.05);
        QCOMPARE(ctx().session().state(), SessionState::SafeStop);
        QVERIFY(panel.logLines().join('\n').contains("fault pressure_limit"));
    }

    void trainingResistingPatientReversesOnLoad() {
        TrainingPanel panel(ctx());
        panel.setPatient("resisting");
        QCOMPARE(ctx().settings().value(TrainingPanel::kPatientSettingsKey).toString(),
                 QString("resisting"));
        QVERIFY(startSession("ASTFC", panel.patient()));
        for (int i = 0; i < 40 && !panel.logLines().join('\n').contains("reverse on load"); ++i) {
            ctx().session().advance(0.5);
        }
        QVERIFY2(panel.logLines().join('\n').contains("reverse on load"),
                 qPrintable(panel.logLines().join('\n')));
    }

    void simulatedPatientsInClosedLoop_data() {
        QTest::addColumn<QString>("patient");
        for (const QString& id : kSimulatedPatients) {
            QTest::newRow(qPrintable(id)) << id;
        }
    }

    void simulatedPatientsInClosedLoop() {
        QFETCH(QString, patient);
        SessionRequest request;
        request.session = shortSession();
        request.session.cycles = 4;
        request.simulatedPatient = patient;
        SessionRig rig = ctx().factory().makeRig(request);
        std::string error;
        QVERIFY(rig.device->configure(&error) && rig.device->activate(&error));
        CpmSession session(request.session);
        // Lock-step on a shared 2-core VM: a descheduled read is not what this test is about.
        rig.limits.deviceTimeoutS = 1.0;
        SafetySupervisor supervisor(rig.limits);
        ControlEngine engine(*rig.device, *rig.controller, session, supervisor, *rig.load, {});
        engine.post(SessionCommand::Start);
        double sumSquares = 0.0;
        long running = 0;
        double minDisturbance = 0.0;
        long burstTicks = 0;
        int reversals = 0;
        int therapistResumes = 0;
        QStringList faults;
        for (int k = 0; k < 120 && session.state() != SessionState::Done &&
                        session.state() != SessionState::SafeStop;
             ++k) {
            engine.runTicks(1000, true);
            EngineSample s;
            while (engine.loggerRing().tryPop(s)) {
                if (s.state == SessionState::Running) {
                    sumSquares += s.loop.errorDeg * s.loop.errorDeg;
                    ++running;
                }
                minDisturbance = std::min(minDisturbance, s.loop.disturbanceNm);
                burstTicks += s.loop.disturbanceNm < -1.0 ? 1 : 0;
            }
            while (engine.guiRing().tryPop(s)) {
            }
            SessionEvent e;
            while (engine.eventRing().tryPop(e)) {
                reversals += e.kind == EventKind::ReverseOnLoad ? 1 : 0;
                if (e.kind == EventKind::Fault) {
                    faults << faultKindName(e.fault);
                }
            }
            while (engine.guiEventRing().tryPop(e)) {
            }
            if (session.state() == SessionState::Paused) {
                // The reverse-on-load limit paused the session for the therapist: go on.
                engine.post(SessionCommand::Resume);
                ++therapistResumes;
            }
        }
        rig.device->deactivate();
        const double rms = running > 0 ? std::sqrt(sumSquares / running) : 1e9;
        qInfo(
            "%s: rms error %.3f deg over %ld ticks, %d reversals (%d resumes), min disturbance "
            "%.2f N*m",
            qPrintable(patient), rms, running, reversals, therapistResumes, minDisturbance);
        QVERIFY2(faults.isEmpty(), qPrintable(faults.join(", ")));
        QCOMPARE(session.state(), SessionState::Done);
        if (patient == "resisting") {
            QVERIFY(reversals > 0);
        } else {
            QCOMPARE(reversals, 0);
            QVERIFY2(rms < 1.5, qPrintable(QString::number(rms)));  // still tracks
        }
        if (patient == "spastic") {
            QVERIFY(minDisturbance < -1.9);
            QVERIFY(burstTicks > 1000);         // bursts...
            QVERIFY(burstTicks < running / 2);  // ...that come and go
        } else if (patient != "resisting") {
            QCOMPARE(minDisturbance, 0.0);
        }
    }

    void simulatedDeviceReadsThroughItsCalibration() {
        SimulatedJointConfig config;
        config.initialAngleDeg = 10.0;
        config.sensorCalibration.angle = {30.0, -150.0};  // the hardware
        // config.calibration keeps the default 34 deg/V, -170 deg: a wrong calibration
        SimulatedJointDevice joint(config);
        std::string error;
        QVERIFY(joint.configure(&error) && joint.activate(&error));
        JointRawReading raw;
        QVERIFY(joint.readRaw(raw));
        const double truth = joint.plant()->state().angleDeg;
        QVERIFY(std::abs(raw.angleVolts - (truth + 150.0) / 30.0) < 1e-3);
        QVERIFY(std::abs(raw.pressureAVolts - joint.plant()->state().pressureABar) < 0.05);
        JointReading reading;
        QVERIFY(joint.read(reading));
        const double expected = 34.0 * (truth + 150.0) / 30.0 - 170.0;  // 11.33 deg, not 10
        QVERIFY2(std::abs(reading.angleDeg - expected) < 0.05,
                 qPrintable(QString::number(reading.angleDeg)));
        // The training torque acts from the next write on and shows in the reading.
        QVERIFY(joint.simulationHooks() == &joint);
        joint.setTrainingTorqueNm(2.5);
        QVERIFY(
            joint.write({joint.plant()->state().commandABar, joint.plant()->state().commandBBar}));
        QVERIFY(joint.read(reading));
        QCOMPARE(reading.disturbanceNm, 2.5);
        FaultInjectingDevice wrapped(joint);
        QVERIFY(wrapped.simulationHooks() == &joint);  // the wrapper passes the hooks through
        QVERIFY(wrapped.readRaw(raw));
        joint.deactivate();
        QVERIFY(!joint.readRaw(raw));
    }

    void unknownPatientChangesNothing() {
        PlantParameters plant = referencePlantParameters();
        DisturbanceConfig disturbance;
        QVERIFY(!applySimulatedPatient("giant", plant, disturbance));
        QCOMPARE(plant.linkMassKg, referencePlantParameters().linkMassKg);
        QVERIFY(disturbance.kind == DisturbanceKind::None);
        QVERIFY(applySimulatedPatient("heavy", plant, disturbance));
        QCOMPARE(plant.linkMassKg, 1.6 * referencePlantParameters().linkMassKg);
    }
};

QTEST_MAIN(TestGuiEngineer)
#include "test_gui_engineer.moc"
