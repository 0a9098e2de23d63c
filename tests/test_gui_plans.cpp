// Therapy plans in the GUI on the offscreen platform: the session setup page shows the plan's
// proposal and fills the fields with it, says when the therapist changed it and puts it back;
// a lock-step simulated session started from the page records its plan step (audited as
// accepted); the next proposal then comes from what that session reached; the progress view
// plots and lists planned against achieved; the PDF report names the plan step (pdftotext),
// or that a session had no plan. Screenshots of the page, the view and a report page at
// 1366x768 and 1680x1050 go to the temp directory (softcpm-plans-*.png).

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/AppRigFactory.h"
#include "ui/AppContext.h"
#include "ui/PatientsPage.h"
#include "ui/ProgressView.h"
#include "ui/SessionHost.h"
#include "ui/SessionReport.h"
#include "ui/SessionSetupPage.h"
#include "ui/TherapyPlanDialog.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"

using namespace softcpm;

namespace {

template <typename T>
T* field(QWidget& page, const char* name) {
    T* w = page.findChild<T*>(QLatin1String(name));
    if (w == nullptr) {
        qFatal("no field %s", name);
    }
    return w;
}

QString pdfText(const QString& pdf) {
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    if (!text.waitForFinished(60000)) {
        return {};
    }
    // NFKC: the PDF's "ﬁ" ligatures back to "fi".
    return QString::fromUtf8(text.readAllStandardOutput())
        .normalized(QString::NormalizationForm_KC)
        .simplified();
}

/// Grabs @p widget at @p size into the temp directory; false when it could not be saved.
bool screenshot(QWidget& widget, const QSize& size, const QString& name) {
    widget.resize(size);
    widget.show();
    QTest::qWait(30);
    return widget.grab().save(QDir::temp().filePath(QStringLiteral("softcpm-plans-%1-%2x%3.png")
                                                        .arg(name)
                                                        .arg(size.width())
                                                        .arg(size.height())));
}

}  // namespace

class TestGuiPlans : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<AppContext> m_ctx;
    User m_admin;
    qint64 m_patientId = 0;
    qint64 m_planId = 0;

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
            QFAIL("pdftotext (poppler-utils) is needed");
        }
        m_ctx = std::make_unique<AppContext>(
            Database::open(DatabaseLocation::parse(m_dir.filePath(QStringLiteral("r.db")))),
            std::make_unique<AppRigFactory>(QStringLiteral("sim"),
                                            m_dir.filePath(QStringLiteral("device.json"))),
            /*lockStep=*/true);
        RecordStore& store = *m_ctx->records();
        m_admin = store.createFirstAdministrator(QStringLiteral("admin"), QStringLiteral("Ada"),
                                                 QStringLiteral("secret-pass-1"));
        m_ctx->setUser(m_admin);
        Patient p;
        p.recordNumber = QStringLiteral("R-7");
        p.name = QStringLiteral("Anna Knee");
        p.dateOfBirth = QDate(1961, 4, 12);
        p.joint = QStringLiteral("knee");
        p.side = QStringLiteral("right");
        m_patientId = store.addPatient(m_admin, p);
        Prescription rx;
        rx.patientId = m_patientId;
        rx.lowerDeg = -30;
        rx.upperDeg = 30;
        rx.maxSpeedDegPerS = 12;
        rx.sessionMinutes = 20;
        rx.validFrom = QDate::currentDate().addDays(-1);
        TherapyPlan plan;
        plan.prescriptionId = store.addPrescription(m_admin, rx);
        plan.startLowerDeg = -5;
        plan.startUpperDeg = 5;
        plan.startSpeedDegPerS = 8;
        plan.goalLowerDeg = -25;
        plan.goalUpperDeg = 30;
        plan.goalSpeedDegPerS = 12;
        plan.rangeStepDeg = 5;
        plan.speedStepDegPerS = 1;
        m_planId = store.setTherapyPlan(m_admin, plan);
    }
    void cleanupTestCase() { m_ctx.reset(); }

    void setupPageProposesAcceptsAndRecordsTheStep() {
        SessionSetupPage page(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        QVERIFY(page.planProposal().has_value());
        QCOMPARE(page.planProposal()->step, 1);
        QCOMPARE(page.planProposal()->steps, 6);  // 5 -> 30 at 5 deg a session
        // The proposal is in the fields and shown in words.
        QCOMPARE(field<QDoubleSpinBox>(page, "lowerAngle")->value(), -5.0);
        QCOMPARE(field<QDoubleSpinBox>(page, "upperAngle")->value(), 5.0);
        QCOMPARE(field<QDoubleSpinBox>(page, "speed")->value(), 8.0);
        QVERIFY(page.followsPlanProposal());
        QVERIFY(!field<QWidget>(page, "planBox")->isHidden());
        const QString info = field<QLabel>(page, "planInfo")->text();
        QVERIFY2(info.startsWith(QStringLiteral("Plan step 1 of 6: range -5° to 5°, 8 deg/s")),
                 qPrintable(info));
        QVERIFY(!field<QPushButton>(page, "planApply")->isEnabled());

        // A change: said so, and the button puts the proposal back.
        field<QDoubleSpinBox>(page, "upperAngle")->setValue(4.0);
        QVERIFY(!page.followsPlanProposal());
        QVERIFY2(field<QLabel>(page, "planStatus")->text().startsWith("Changed from the proposal"),
                 qPrintable(field<QLabel>(page, "planStatus")->text()));
        QVERIFY(field<QPushButton>(page, "planApply")->isEnabled());
        QTest::mouseClick(field<QPushButton>(page, "planApply"), Qt::LeftButton);
        QCOMPARE(field<QDoubleSpinBox>(page, "upperAngle")->value(), 5.0);
        QVERIFY(page.followsPlanProposal());

        QVERIFY(screenshot(page, {1366, 768}, QStringLiteral("setup")));
        QVERIFY(screenshot(page, {1680, 1050}, QStringLiteral("setup")));

        // A short session on the simulated joint, accepted as proposed.
        field<QDoubleSpinBox>(page, "pauseLower")->setValue(0.2);
        field<QDoubleSpinBox>(page, "pauseUpper")->setValue(0.2);
        field<QRadioButton>(page, "byCycles")->setChecked(true);
        field<QSpinBox>(page, "cycles")->setValue(2);
        field<QSpinBox>(page, "warmup")->setValue(0);
        QVERIFY2(page.isValid(), qPrintable(page.firstProblem()));
        SessionHost& host = m_ctx->session();
        QTest::mouseClick(field<QPushButton>(page, "startButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Running, 20000);
        const qint64 sessionId = host.sessionId();
        QVERIFY(sessionId > 0);
        host.advance(40.0);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Ended, 20000);

        RecordStore& store = *m_ctx->records();
        const std::optional<SessionRecord> s = store.session(sessionId);
        QVERIFY(s && s->planStep);
        QCOMPARE(s->planStep->proposal.planId, m_planId);
        QCOMPARE(s->planStep->proposal.step, 1);
        QVERIFY(!s->planStep->changed());
        QCOMPARE(s->status, SessionStatus::Completed);
        QSqlQuery q(m_ctx->database()->sql());
        QVERIFY(
            q.exec(QStringLiteral("SELECT field, entity_id FROM audit_log WHERE entity = "
                                  "'plan_step'")));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("accepted"));
        QCOMPARE(q.value(1).toLongLong(), sessionId);
        q.finish();

        // The page now proposes step 2, from what the session reached.
        QTRY_VERIFY_WITH_TIMEOUT(page.planProposal() && page.planProposal()->step == 2, 5000);
        QCOMPARE(page.planProposal()->basedOnSessionId, sessionId);
        const double reachedMin = s->metrics.value(QStringLiteral("min_angle_deg")).toDouble();
        const double expectedLower =
            std::round(std::clamp(reachedMin, -5.0, 5.0) * 10.0) / 10.0 - 5.0;
        QCOMPARE(page.planProposal()->settings.lowerDeg, std::max(-25.0, expectedLower));
        QCOMPARE(field<QDoubleSpinBox>(page, "speed")->value(), 9.0);
        QVERIFY(page.followsPlanProposal());

        // A changed second session is audited as a change with both values.
        field<QDoubleSpinBox>(page, "speed")->setValue(8.5);
        QTest::mouseClick(field<QPushButton>(page, "startButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Running, 20000);
        const qint64 second = host.sessionId();
        host.advance(40.0);
        QTRY_VERIFY_WITH_TIMEOUT(host.phase() == HostPhase::Ended, 20000);
        QVERIFY(q.exec(QStringLiteral("SELECT field, old_value, new_value FROM audit_log WHERE "
                                      "entity = 'plan_step' AND entity_id = %1")
                           .arg(second)));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("changed"));
        const QJsonObject proposed = QJsonDocument::fromJson(q.value(1).toByteArray()).object();
        const QJsonObject accepted = QJsonDocument::fromJson(q.value(2).toByteArray()).object();
        QCOMPARE(proposed.value(QStringLiteral("speed_deg_per_s")).toDouble(), 9.0);
        QCOMPARE(accepted.value(QStringLiteral("speed_deg_per_s")).toDouble(), 8.5);
        q.finish();
    }

    void progressViewShowsPlannedAgainstAchieved() {
        m_ctx->setPatientId(m_patientId);
        ProgressView view(*m_ctx);
        view.reload();
        QCOMPARE(view.tableRowCount(), 2);
        const auto planned = view.plannedRanges();
        QCOMPARE(planned.size(), std::size_t(2));
        QCOMPARE(planned[0][0], 1.0);
        QCOMPARE(planned[0][1], -5.0);
        QCOMPARE(planned[0][2], 5.0);
        QCOMPARE(view.cellText(0, ProgressView::PlanStepColumn), QStringLiteral("1 of 6"));
        QCOMPARE(view.cellText(0, ProgressView::PlannedColumn),
                 QStringLiteral("-5.0 to 5.0, 8.0 deg/s"));
        QCOMPARE(view.cellText(0, ProgressView::AcceptedColumn), QStringLiteral("as planned"));
        QVERIFY(view.cellText(1, ProgressView::PlanStepColumn).startsWith(QStringLiteral("2 of")));
        QVERIFY2(
            view.cellText(1, ProgressView::AcceptedColumn).endsWith(QStringLiteral(", 8.5 deg/s")),
            qPrintable(view.cellText(1, ProgressView::AcceptedColumn)));
        QCOMPARE(view.plottedSessionCount(), 2);  // achieved ranges beside the planned ones
        const auto speeds = view.planSpeeds();
        QCOMPARE(speeds.size(), std::size_t(2));
        QCOMPARE(speeds[0][1], 8.0);  // planned and run
        QCOMPARE(speeds[0][2], 8.0);
        QCOMPARE(speeds[1][1], 9.0);
        QCOMPARE(speeds[1][2], 8.5);
        QVERIFY(screenshot(view, {1366, 768}, QStringLiteral("progress")));
        QVERIFY(screenshot(view, {1680, 1050}, QStringLiteral("progress")));
    }

    void reportNamesThePlanStep() {
        RecordStore& store = *m_ctx->records();
        const std::vector<SessionRecord> sessions = store.sessions(m_patientId);
        QCOMPARE(sessions.size(), std::size_t(2));
        const QString pdf = m_dir.filePath(QStringLiteral("first.pdf"));
        QString error;
        QVERIFY2(writeSessionReportPdf(*m_ctx->database(), sessions[0].id, pdf, &error),
                 qPrintable(error));
        QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Plan step 1 of 6: range -5.0 ° to 5.0 °, 8.0 °/s.")),
                 qPrintable(text.left(3000)));
        QVERIFY2(text.contains(QStringLiteral("The first session of the plan (its start "
                                              "settings). The therapist accepted the proposal.")),
                 qPrintable(text.left(3000)));
        // A PNG of page 1 to look at (pdftoppm, when installed).
        if (!QStandardPaths::findExecutable(QStringLiteral("pdftoppm")).isEmpty()) {
            QProcess::execute(QStringLiteral("pdftoppm"),
                              {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("80"),
                               QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                               QStringLiteral("1"), pdf,
                               QDir::temp().filePath(QStringLiteral("softcpm-plans-report"))});
        }

        const QString second = m_dir.filePath(QStringLiteral("second.pdf"));
        QVERIFY2(writeSessionReportPdf(*m_ctx->database(), sessions[1].id, second, &error),
                 qPrintable(error));
        text = pdfText(second);
        QVERIFY2(text.contains(QStringLiteral("Plan step 2 of ")), qPrintable(text.left(3000)));
        QVERIFY(text.contains(
            QStringLiteral("Widened from the range session %1 reached.").arg(sessions[0].id)));
        QVERIFY2(text.contains(QStringLiteral("The therapist changed the proposal: the session ran "
                                              "range")) &&
                     text.contains(QStringLiteral("8.5 °/s.")),
                 qPrintable(text.left(3000)));

        // A training session has no plan, and the report says so.
        SessionRecord training;
        training.device = QStringLiteral("SIMULATION");
        training.simulation = true;
        training.controllerKind = QStringLiteral("ASTFC");
        const qint64 id = store.beginSession(m_admin, training);
        store.finishSession(id, SessionStatus::Stopped, {});
        const QString none = m_dir.filePath(QStringLiteral("none.pdf"));
        QVERIFY2(writeSessionReportPdf(*m_ctx->database(), id, none, &error), qPrintable(error));
        QVERIFY(pdfText(none).contains(QStringLiteral("This session had no therapy plan.")));
    }

    void planDialogRefusesAPlanOutsideThePrescription() {
        PatientsPage page(*m_ctx);
        QVERIFY(page.selectPatient(m_patientId));
        QVERIFY(field<QPushButton>(page, "editPlan")->isEnabled());
        QTest::mouseClick(field<QPushButton>(page, "editPlan"), Qt::LeftButton);
        auto* dialog = page.findChild<TherapyPlanDialog*>();
        QVERIFY(dialog != nullptr);
        QCOMPARE(dialog->plan().id, m_planId);  // the stored plan is shown
        QCOMPARE(dialog->plan().goalUpperDeg, 30.0);
        QVERIFY(screenshot(*dialog, dialog->sizeHint(), QStringLiteral("dialog")));
        RecordStore& store = *m_ctx->records();
        const auto auditRows = [&] {
            QSqlQuery q(m_ctx->database()->sql());
            q.exec(QStringLiteral("SELECT count(*) FROM audit_log WHERE entity = 'plan'"));
            return q.next() ? q.value(0).toInt() : -1;
        };
        const int before = auditRows();
        field<QDoubleSpinBox>(*dialog, "planGoalLower")->setValue(-35.0);
        QVERIFY(!dialog->save());
        QCOMPARE(dialog->error(),
                 QStringLiteral("Goal lower angle must be at least -30 °, the prescription's "
                                "lower limit (got -35 °)."));
        QVERIFY(field<QLabel>(*dialog, "planError")->isVisible());
        QCOMPARE(auditRows(), before);
        const std::optional<Prescription> rx = store.currentPrescription(m_patientId);
        QCOMPARE(store.therapyPlan(rx->id)->goalLowerDeg, -25.0);  // unchanged
        field<QDoubleSpinBox>(*dialog, "planGoalLower")->setValue(-28.0);
        QVERIFY2(dialog->save(), qPrintable(dialog->error()));
        QCOMPARE(dialog->error(), QString());
        QCOMPARE(store.therapyPlan(rx->id)->goalLowerDeg, -28.0);
        QCOMPARE(auditRows(), before + 1);
        dialog->close();
    }
};

QTEST_MAIN(TestGuiPlans)
#include "test_gui_plans.moc"
