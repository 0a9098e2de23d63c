// The commissioning GUI (issue 9, docs/commissioning.md) against the simulated joint: the
// identification wizard identifies the simulated machine, stores the model in the device file
// and audits it; it refuses a fit below quality (noisy pressure sensors) and stores nothing,
// refuses outside the machine's range, on an uncalibrated card and for a therapist, and a
// cancel ends in the safe state with nothing stored. The tuning runs off the GUI thread to the
// stated margins and shows the Bode plot with the crossover marked; tuned gain sets are saved
// with their margins and used for the next session, each audited; a manual gain change below
// 20 deg of phase margin is flagged before it is applied (cancel leaves the gains unchanged, a
// confirmation is audited); the what-if replays a recorded session (records and samples.csv)
// beside what was recorded. Screenshots of every screen at 1366x768 and 1680x1050.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <thread>

#include "app/AppRigFactory.h"
#include "core/ControllerFactory.h"
#include "core/PidController.h"
#include "devices/IdentificationRun.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/PlantParameters.h"
#include "ui/AppContext.h"
#include "ui/BodePlot.h"
#include "ui/CommissioningPage.h"
#include "ui/GainMargins.h"
#include "ui/IdentificationWizard.h"
#include "ui/LanguageManager.h"
#include "ui/MainWindow.h"
#include "ui/SessionHost.h"
#include "ui/TuningPanel.h"
#include "ui/WhatIfPanel.h"
#include "ui/records/SessionExport.h"

using namespace softcpm;

namespace {

QString screenshotDir() {
    const QString dir = QDir::temp().filePath(QStringLiteral("softcpm-test-gui-commissioning"));
    QDir().mkpath(dir);
    return dir;
}

/// Saves @p widget at both screen sizes the pages must fit.
void screenshots(QWidget& widget, const QString& name) {
    for (const QSize size : {QSize(1366, 768), QSize(1680, 1050)}) {
        widget.resize(size);
        QCoreApplication::processEvents();
        widget.grab().save(
            QDir(screenshotDir())
                .filePath(
                    QStringLiteral("%1-%2x%3.png").arg(name).arg(size.width()).arg(size.height())));
    }
}

/// Processes events until @p done or @p ms pass.
bool waitFor(const std::function<bool()>& done, int ms = 180000) {
    QElapsedTimer timer;
    timer.start();
    while (!done() && timer.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QTest::qWait(5);
    }
    return done();
}

/// When the next modal dialog opens (within 5 s): remembers its name and text in @p text and
/// clicks the button named @p buttonName ("applyAnyway"), or Cancel when empty.
void answerNextWarning(const std::shared_ptr<QString>& text, const QString& buttonName) {
    QTimer::singleShot(0, [text, buttonName] {
        waitFor([] { return qobject_cast<QMessageBox*>(QApplication::activeModalWidget()); }, 5000);
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box == nullptr) {
            return;
        }
        *text = box->objectName() + QLatin1Char(':') + box->text();
        QAbstractButton* button = buttonName.isEmpty() ? box->button(QMessageBox::Cancel)
                                                       : box->findChild<QPushButton*>(buttonName);
        if (button != nullptr) {
            button->click();
        }
    });
}

/// The app's factory; with pauseAtFifth its identification waits at 20 % of the run until the
/// wizard cancels (at most 60 s), so that the cancel test cancels mid-run whatever the load.
class PausingFactory final : public AppRigFactory {
public:
    using AppRigFactory::AppRigFactory;
    IdentificationRunOutcome identify(const IdentificationRunConfig& config,
                                      const std::function<void(double)>& progress,
                                      const std::atomic<bool>* cancel) const override {
        return AppRigFactory::identify(
            config,
            [this, &progress, cancel](double fraction) {
                progress(fraction);
                if (pauseAtFifth && fraction >= 0.2 && cancel != nullptr) {
                    QElapsedTimer waited;
                    waited.start();
                    while (!cancel->load() && waited.elapsed() < 60000) {
                        std::this_thread::sleep_for(std::chrono::milliseconds(5));
                    }
                }
            },
            cancel);
    }
    std::atomic<bool> pauseAtFifth{false};
};

}  // namespace

class TestGuiCommissioning : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<AppContext> m_context;
    PausingFactory* m_factory = nullptr;
    User m_admin;
    User m_engineer;
    User m_therapist;
    IdentifiedModel m_model;  ///< the reference plant, identified once for the tuning tests

    AppContext& ctx() { return *m_context; }
    QString devicePath() const { return m_dir->filePath(QStringLiteral("device.json")); }

    int auditCount(const QString& entity, const QString& fieldPart) {
        int n = 0;
        for (const AuditEntry& e : ctx().records()->auditLog(m_admin)) {
            if (e.entity == entity && e.field.contains(fieldPart) && e.login == m_engineer.login) {
                ++n;
            }
        }
        return n;
    }

    /// Runs the wizard's identification to its end on the Run page.
    void runWizard(IdentificationWizard& wizard) {
        wizard.show();
        wizard.setNoPatientAttached(true);
        QVERIFY2(wizard.refusal().isEmpty(), qPrintable(wizard.refusal()));
        QSignalSpy finished(&wizard, &IdentificationWizard::runFinished);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(IdentificationWizard::RunPageId));
        QVERIFY(wizard.isRunning());
        QVERIFY(waitFor([&] { return finished.count() > 0; }));
        QVERIFY(wizard.outcome().has_value());
    }

private slots:
    void initTestCase() {
        // The model of the tuning tests: the reference plant identified once, as the wizard
        // does (the wizard tests below check the GUI path itself).
        SimulatedJointConfig config;
        SimulatedJointDevice device(config);
        std::string error;
        QVERIFY(device.configure(&error) && device.activate(&error));
        IdentificationRunConfig run;
        run.supplyPressureBar = config.plant.supplyPressureBar;
        run.nominalPressureBar = 0.5 * run.supplyPressureBar;
        const IdentificationRunOutcome outcome = runIdentification(device, run);
        device.deactivate();
        QCOMPARE(int(outcome.status), int(IdentificationStatus::Identified));
        m_model = outcome.result.model;
    }

    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir->path());
        auto factory = std::make_unique<PausingFactory>(QStringLiteral("sim"), devicePath(),
                                                        AppRigFactory::ConfigFile::AsGiven);
        m_factory = factory.get();
        auto db = Database::open(DatabaseLocation::parse(m_dir->filePath("records.sqlite")));
        m_context = std::make_unique<AppContext>(std::move(db), std::move(factory), true);
        RecordStore& store = *ctx().records();
        m_admin = store.createFirstAdministrator("admin", "Ada Admin", "admin-password");
        m_engineer =
            store.createUser(m_admin, "eve", "Eve Engineer", Role::Engineer, "engineer-password");
        m_therapist = store.createUser(m_admin, "tom", "Tom Therapist", Role::Therapist,
                                       "therapist-password");
        ctx().setUser(m_engineer);
    }

    void cleanup() {
        m_context.reset();
        m_dir.reset();
    }

    void therapistCannotOpenCommissioning() {
        LanguageManager languages;
        MainWindow window(ctx(), languages);
        ctx().setUser(m_therapist);
        QCoreApplication::processEvents();
        QVERIFY(window.page(QStringLiteral("commissioningPage")) == nullptr);
        QVERIFY(!window.showPage(QStringLiteral("commissioningPage")));
        ctx().setUser(m_engineer);
        QCoreApplication::processEvents();
        QVERIFY(window.page(QStringLiteral("commissioningPage")) != nullptr);
        // The wizard itself refuses a therapist, whoever opens it.
        ctx().setUser(m_therapist);
        IdentificationWizard wizard(ctx());
        wizard.show();
        wizard.setNoPatientAttached(true);
        QVERIFY2(wizard.refusal().contains(QStringLiteral("engineer")),
                 qPrintable(wizard.refusal()));
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        QVERIFY(!wizard.startRun());
    }

    void wizardIdentifiesTheSimulatedMachineAndStoresTheAuditedModel() {
        QVERIFY(!ctx().identifiedModel().has_value());
        IdentificationWizard wizard(ctx());
        wizard.show();
        QVERIFY2(wizard.refusal().contains(QStringLiteral("no patient")),
                 qPrintable(wizard.refusal()));
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        screenshots(wizard, QStringLiteral("identify-safety"));
        runWizard(wizard);
        QCOMPARE(int(wizard.outcome()->status), int(IdentificationStatus::Identified));
        QCOMPARE(wizard.progressPercent(), 100);
        QVERIFY(!QFile::exists(devicePath()));  // nothing stored before the engineer accepts
        wizard.next();
        QCOMPARE(wizard.currentId(), int(IdentificationWizard::ResultPageId));
        const QString table = wizard.fitTableText();
        // The table shows the estimate the model holds, within 1 % of the plant's 25 ms.
        const QRegularExpression tau(QStringLiteral("Valve time constant \\(ms\\) \\| ([0-9.]+)"));
        const QRegularExpressionMatch shown = tau.match(table);
        QVERIFY2(shown.hasMatch(), qPrintable(table));
        QVERIFY2(std::abs(shown.captured(1).toDouble() - 25.0) < 0.25, qPrintable(table));
        QVERIFY(table.contains(QStringLiteral("Control gain b")));
        QVERIFY(wizard.valvePlotPoints() > 100);
        QCOMPARE(wizard.button(QWizard::FinishButton)->text(), wizard.tr("&Store model"));
        screenshots(wizard, QStringLiteral("identify-result"));
        wizard.button(QWizard::FinishButton)->click();
        QVERIFY2(!wizard.isVisible(), qPrintable(wizard.statusText()));
        // Stored in the machine's device file, read back, audited.
        QFile file(devicePath());
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject stored = QJsonDocument::fromJson(file.readAll()).object();
        QVERIFY(stored.value(QStringLiteral("identified_model")).isObject());
        QVERIFY(ctx().identifiedModel().has_value());
        const double truthB = nominalControlGainDegPerS2PerBar(referencePlantParameters(), 2.94);
        QVERIFY(std::abs(ctx().identifiedModel()->valveTimeConstantS.value - 0.025) < 0.025 * 0.15);
        QVERIFY(std::abs(ctx().identifiedModel()->controlGain.value - truthB) < truthB * 0.15);
        QCOMPARE(auditCount(QStringLiteral("identified_model"), QStringLiteral("SIMULATION")), 1);
    }

    void wizardRefusesABadFitAndStoresNothing() {
        PlantParameters noisy = referencePlantParameters();
        noisy.pressureNoiseSigmaBar = 0.2;  // the valve fit cannot reach 90 % VAF
        m_factory->setIdentificationPlant(noisy);
        IdentificationWizard wizard(ctx());
        runWizard(wizard);
        QCOMPARE(int(wizard.outcome()->status), int(IdentificationStatus::Refused));
        QVERIFY(wizard.statusText().contains(QStringLiteral("VAF")));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(IdentificationWizard::ResultPageId));
        auto* verdict = wizard.findChild<QLabel*>(QStringLiteral("identificationVerdict"));
        QVERIFY2(verdict->text().contains(QStringLiteral("below the required 90 %")),
                 qPrintable(verdict->text()));
        QVERIFY(verdict->text().contains(QStringLiteral("nothing stored")));
        QCOMPARE(wizard.button(QWizard::FinishButton)->text(), wizard.tr("&Close"));
        QVERIFY(!wizard.storeModel());
        screenshots(wizard, QStringLiteral("identify-refused"));
        wizard.button(QWizard::FinishButton)->click();
        QVERIFY(!QFile::exists(devicePath()));
        QVERIFY(!ctx().identifiedModel().has_value());
        QCOMPARE(auditCount(QStringLiteral("identified_model"), QString()), 0);
    }

    void wizardRefusesOutsideTheRangeAndOnAnUncalibratedCard() {
        IdentificationWizard wizard(ctx());
        wizard.show();
        wizard.setNoPatientAttached(true);
        wizard.setAnglesText(QStringLiteral("-15, 0, 39"));
        QVERIFY2(wizard.refusal().contains(QStringLiteral("outside the machine range")),
                 qPrintable(wizard.refusal()));
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        wizard.setAnglesText(QStringLiteral("-15, 0, 15"));
        QVERIFY(wizard.refusal().isEmpty());

        // A Comedi card whose device file calibrates the angle only.
        const QString partial = m_dir->filePath(QStringLiteral("partial.json"));
        QFile f(partial);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"type": "comedi", "calibration": {"angle": {"gain": 34, "offset": -170}}})");
        f.close();
        AppContext card(
            nullptr,
            std::make_unique<AppRigFactory>(QStringLiteral("comedi:/dev/comedi0"), partial,
                                            AppRigFactory::ConfigFile::AsGiven),
            true);
        card.setUser(m_engineer);
        IdentificationWizard refused(card);
        refused.show();
        refused.setNoPatientAttached(true);
        QVERIFY2(refused.refusal().contains(QStringLiteral("not calibrated")) &&
                     refused.refusal().contains(QStringLiteral("pressure_a, pressure_b")),
                 qPrintable(refused.refusal()));
        QVERIFY(!refused.button(QWizard::NextButton)->isEnabled());
        QVERIFY(!refused.startRun());
    }

    void cancelEndsInTheSafeStateWithNothingStored() {
        m_factory->pauseAtFifth = true;
        IdentificationWizard wizard(ctx());
        wizard.show();
        wizard.setNoPatientAttached(true);
        QSignalSpy finished(&wizard, &IdentificationWizard::runFinished);
        wizard.next();
        QVERIFY(wizard.isRunning());
        QVERIFY(waitFor([&] { return wizard.progressPercent() >= 20; }));
        QVERIFY(wizard.isRunning());
        screenshots(wizard, QStringLiteral("identify-running"));
        wizard.reject();  // the wizard's Cancel mid-run: stops through the session, then closes
        QVERIFY(waitFor([&] { return finished.count() > 0; }));
        QCOMPARE(int(wizard.outcome()->status), int(IdentificationStatus::Cancelled));
        QVERIFY(wizard.statusText().contains(QStringLiteral("safe state")));
        // The session went through its stop to Done: the finishing ramp, valves at p0.
        SessionState last = SessionState::Idle;
        for (const SessionEvent& e : wizard.outcome()->events) {
            if (e.kind == EventKind::StateChanged) {
                last = e.toState;
            }
        }
        QVERIFY(last == SessionState::Done || last == SessionState::SafeStop);
        QVERIFY(wizard.outcome()->machineTimeS < 51.0);
        QVERIFY(!wizard.isVisible());
        QVERIFY(!QFile::exists(devicePath()));
        QCOMPARE(auditCount(QStringLiteral("identified_model"), QString()), 0);
    }

    void tuningMeetsTheMarginsShowsTheBodePlotAndSavesAuditedGainSets() {
        ctx().setIdentifiedModel(m_model, QStringLiteral("test model"));
        CommissioningPage page(ctx());
        page.show();
        QSignalSpy finished(&page, &CommissioningPage::tuningFinished);
        QVERIFY2(page.startTuning(), qPrintable(page.statusText()));
        QVERIFY(page.isTuning());
        QVERIFY(waitFor([&] { return finished.count() > 0; }));
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(page.tuningProgressPercent(), 100);
        QCOMPARE(page.tunedGains().size(), std::size_t(3));
        for (const TunedGains& g : page.tunedGains()) {
            QVERIFY2(g.margins.phaseMarginDeg >= 35.0 && g.margins.gainMarginDb >= 6.0,
                     g.kind.c_str());
        }
        page.selectController(QStringLiteral("PID"));
        const TunedGains& pid = page.tunedGains()[1];
        QCOMPARE(QString::fromStdString(pid.kind), QStringLiteral("PID"));
        QCOMPARE(page.bodePlot()->pointCount(), std::size_t(400));
        QCOMPARE(page.bodePlot()->markedCrossoverHz(), pid.margins.crossoverHz);
        QVERIFY(page.bodePlot()->summary().contains(QStringLiteral("phase margin")));
        screenshots(page, QStringLiteral("commissioning-tuning"));

        QVERIFY2(page.saveTunedGainSet(QStringLiteral("PID"), QStringLiteral("rig 3 tuned")),
                 qPrintable(page.statusText()));
        QCOMPARE(page.gainSetRowCount(), 1);
        const std::vector<GainSet> sets = ctx().records()->gainSets(QStringLiteral("PID"));
        QCOMPARE(sets.size(), std::size_t(1));
        QVERIFY(sets[0].margins.has_value());
        QCOMPARE(sets[0].margins->phaseMarginDeg, pid.margins.phaseMarginDeg);
        QCOMPARE(sets[0].margins->targetPhaseMarginDeg, 35.0);
        QVERIFY(auditCount(QStringLiteral("gain_set"), QStringLiteral("predicted_margins")) == 1);
        QVERIFY(auditCount(QStringLiteral("gain_set"), QStringLiteral("kp_bar_per_deg")) == 1);

        QVERIFY2(page.useGainSet(QStringLiteral("PID"), QStringLiteral("rig 3 tuned")),
                 qPrintable(page.statusText()));
        QCOMPARE(ctx().controllerKind(), QStringLiteral("PID"));
        QCOMPARE(ctx().gainSetName(QStringLiteral("PID")), QStringLiteral("rig 3 tuned"));
        const double kp = pid.parameters[0].second;
        QCOMPARE(ctx()
                     .nextSessionGains(QStringLiteral("PID"))
                     .value(QString::fromStdString(pid.parameters[0].first))
                     .toDouble(),
                 kp);
        QCOMPARE(
            auditCount(QStringLiteral("gain_set"), QStringLiteral("used for the next session")), 1);
        auto* tabs = page.findChild<QTabWidget*>(QStringLiteral("commissioningTabs"));
        tabs->setCurrentIndex(1);
        screenshots(page, QStringLiteral("commissioning-gain-sets"));
    }

    void tuningRefusesWithoutAModel() {
        CommissioningPage page(ctx());
        QVERIFY(!page.startTuning());
        QVERIFY(page.statusText().contains(QStringLiteral("No identified model")));
        QVERIFY(page.tunedGains().empty());
    }

    void thePanelsMarginsAreTheTunersWithTheValveLead() {
        // What the tuning panel predicts for a tuned gain set is what the tuner computed,
        // lead included; the paper's law (ASTFC mode 0) has no lead to count.
        const std::vector<TunedGains> tuned = tuneControllers(loopPlantFrom(m_model), {});
        QCOMPARE(tuned.size(), std::size_t(3));
        for (const TunedGains& g : tuned) {
            const QString kind = QString::fromStdString(g.kind);
            const std::vector<ParameterSpec> specs = makeController(g.kind)->parameterSpecs();
            std::map<QString, double> values;
            for (const auto& [name, value] : g.parameters) {
                values[QString::fromStdString(name)] = value;
            }
            const std::optional<LinearController> linear = linearActionOf(kind, specs, values);
            QVERIFY(linear);
            QVERIFY(linear->valveLeadTimeS > 0.0);
            const std::optional<LoopMargins> margins =
                predictedMargins(m_model, kind, specs, values);
            QVERIFY(margins);
            QVERIFY2(std::abs(margins->phaseMarginDeg - g.margins.phaseMarginDeg) < 0.01,
                     qPrintable(kind));
            if (kind == QLatin1String("ASTFC")) {
                values[QStringLiteral("mode")] = 0.0;
                QCOMPARE(linearActionOf(kind, specs, values)->valveLeadTimeS, 0.0);
            }
        }
    }

    void manualChangeBelow20DegIsFlaggedBeforeItIsApplied() {
        ctx().setIdentifiedModel(m_model, QStringLiteral("test model"));
        TuningPanel panel(ctx());
        panel.show();
        panel.setControllerKind(QStringLiteral("PID"));
        const std::vector<ParameterSpec> specs = PidController::parameterTable().specs();
        // The tuned PID scaled up until the model predicts less than 20 deg.
        const std::vector<TunedGains> tuned = tuneControllers(loopPlantFrom(m_model), {});
        const TunedGains& pid = tuned[1];
        std::map<QString, double> values;
        std::optional<LoopMargins> margins;
        for (double scale = 1.0; scale < 20.0; scale *= 1.1) {
            for (const auto& [name, value] : pid.parameters) {
                // The gains, not the valve lead, which stays the identified valve's.
                const bool gain = name.rfind("k", 0) == 0;
                values[QString::fromStdString(name)] = gain ? value * scale : value;
            }
            margins = predictedMargins(m_model, QStringLiteral("PID"), specs, values);
            if (margins && margins->phaseMarginDeg < kMinManualPhaseMarginDeg) {
                break;
            }
        }
        QVERIFY(margins && margins->phaseMarginDeg < kMinManualPhaseMarginDeg);
        for (const auto& [name, value] : values) {
            panel.setEditedValue(name, value);
        }
        QVERIFY2(panel.predictedMarginsText().contains(QStringLiteral("below 20 deg")),
                 qPrintable(panel.predictedMarginsText()));
        screenshots(panel, QStringLiteral("tuning-low-margin"));

        // Cancel: the warning was shown, nothing changed, nothing audited.
        auto warning = std::make_shared<QString>();
        answerNextWarning(warning, QString());
        panel.useForNextSession();
        QVERIFY2(warning->startsWith(QStringLiteral("lowMarginWarning:")), qPrintable(*warning));
        QVERIFY(warning->contains(QStringLiteral("phase margin")));
        QVERIFY(ctx().nextSessionGains(QStringLiteral("PID")).isEmpty());
        QVERIFY(panel.statusText().contains(QStringLiteral("Not applied")));
        QVERIFY(panel.isPending(QStringLiteral("kp_bar_per_deg")));
        QCOMPARE(auditCount(QStringLiteral("gains"), QStringLiteral("warning confirmed")), 0);

        // Confirmed: applied and audited.
        warning = std::make_shared<QString>();
        answerNextWarning(warning, QStringLiteral("applyAnyway"));
        panel.useForNextSession();
        QVERIFY(!warning->isEmpty());
        QCOMPARE(ctx()
                     .nextSessionGains(QStringLiteral("PID"))
                     .value(QStringLiteral("kp_bar_per_deg"))
                     .toDouble(),
                 panel.editedValue(QStringLiteral("kp_bar_per_deg")));
        QCOMPARE(auditCount(QStringLiteral("gains"), QStringLiteral("PID phase margin warning "
                                                                    "confirmed")),
                 1);

        // A change that keeps the margin is applied without a question.
        for (const auto& [name, value] : pid.parameters) {
            panel.setEditedValue(QString::fromStdString(name), value);
        }
        warning = std::make_shared<QString>();
        answerNextWarning(warning, QString());  // would cancel a box that must not appear
        panel.useForNextSession();
        QVERIFY(warning->isEmpty());
        QVERIFY(!panel.isPending(QStringLiteral("kp_bar_per_deg")));
    }

    void whatIfReplaysARecordedSessionBesideTheRecording() {
        ctx().setIdentifiedModel(m_model, QStringLiteral("test model"));
        // A recorded lock-step session of the default ASTFC.
        SessionRequest request;
        request.session.lowerDeg = -10.0;
        request.session.upperDeg = 10.0;
        request.session.speedDegPerS = 10.0;
        request.session.cycles = 2;
        request.session.prescribedLowerDeg = -25.0;
        request.session.prescribedUpperDeg = 25.0;
        request.session.prescribedMaxSpeedDegPerS = 30.0;
        request.session.checksDurationS = 0.5;
        request.session.rampDownS = 0.5;
        SessionHost& host = ctx().session();
        QVERIFY(host.start(request, m_engineer, 0));
        QVERIFY(waitFor([&] { return host.phase() != HostPhase::Preparing; }, 20000));
        QCOMPARE(int(host.phase()), int(HostPhase::Running));
        const qint64 sessionId = host.sessionId();
        for (int i = 0; i < 400 && host.phase() == HostPhase::Running; ++i) {
            host.advance(0.25);
        }
        QVERIFY(waitFor([&] { return host.phase() != HostPhase::Running; }, 20000));

        CommissioningPage page(ctx());
        page.show();
        QSignalSpy tuned(&page, &CommissioningPage::tuningFinished);
        QVERIFY(page.startTuning());
        QVERIFY(waitFor([&] { return tuned.count() > 0; }));
        QVERIFY(page.saveTunedGainSet(QStringLiteral("ASTFC"), QStringLiteral("candidate")));
        WhatIfPanel& whatIf = *page.whatIfPanel();
        whatIf.refreshSessions();
        QVERIFY2(whatIf.loadSession(sessionId), qPrintable(whatIf.statusText()));
        QSignalSpy replayed(&whatIf, &WhatIfPanel::replayFinished);
        QVERIFY2(whatIf.startReplay(QStringLiteral("ASTFC"), QStringLiteral("candidate")),
                 qPrintable(whatIf.statusText()));
        QVERIFY(waitFor([&] { return replayed.count() > 0; }));
        QCOMPARE(replayed.first().first().toBool(), true);
        QVERIFY(whatIf.result().has_value());
        QVERIFY(whatIf.recordedPointCount() > 100);
        QCOMPARE(whatIf.replayPointCount(), whatIf.recordedPointCount());
        QCOMPARE(whatIf.metricText(0, 0),
                 QString::number(whatIf.result()->recorded.rmsErrorDeg, 'f', 4));
        QCOMPARE(whatIf.metricText(1, 0),
                 QString::number(whatIf.result()->replay.rmsErrorDeg, 'f', 4));
        QVERIFY(std::isfinite(whatIf.result()->replay.maxAbsErrorDeg));
        QVERIFY(whatIf.result()->replay.maxAbsErrorDeg < 10.0);  // bounded on the identified plant
        auto* tabs = page.findChild<QTabWidget*>(QStringLiteral("commissioningTabs"));
        tabs->setCurrentIndex(2);
        screenshots(page, QStringLiteral("commissioning-what-if"));

        // The same motion from an exported samples.csv gives the same replay.
        const QString exportDir = m_dir->filePath(QStringLiteral("export"));
        QDir().mkpath(exportDir);
        exportSessionFiles(*ctx().database(), sessionId, exportDir);
        const double fromRecords = whatIf.result()->replay.rmsErrorDeg;
        QVERIFY2(whatIf.loadSamplesFile(QDir(exportDir).filePath(QStringLiteral("samples.csv"))),
                 qPrintable(whatIf.statusText()));
        QVERIFY(!whatIf.result().has_value());
        QVERIFY(whatIf.startReplay(QStringLiteral("ASTFC"), QStringLiteral("candidate")));
        QVERIFY(waitFor([&] { return replayed.count() > 1; }));
        QVERIFY(whatIf.result().has_value());
        QVERIFY(std::abs(whatIf.result()->replay.rmsErrorDeg - fromRecords) < 1e-6);

        // A file with too few running samples is refused naming why.
        const QString shortCsv = m_dir->filePath(QStringLiteral("short.csv"));
        QFile s(shortCsv);
        QVERIFY(s.open(QIODevice::WriteOnly));
        QFile full(QDir(exportDir).filePath(QStringLiteral("samples.csv")));
        QVERIFY(full.open(QIODevice::ReadOnly));
        for (int i = 0; i < 50 && !full.atEnd(); ++i) {
            s.write(full.readLine());
        }
        s.close();
        QVERIFY(!whatIf.loadSamplesFile(shortCsv));
        QVERIFY2(whatIf.statusText().contains(QStringLiteral("fewer than 1000")),
                 qPrintable(whatIf.statusText()));
    }
};

QTEST_MAIN(TestGuiCommissioning)
#include "test_gui_commissioning.moc"
