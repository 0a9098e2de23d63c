// Qt Test (offscreen) of the records pages: patients and prescriptions, users and roles,
// the audit log, the progress view, exports and replay on a worker thread, the settings
// dialog and the run-time language switch. Each test case works on one temporary SQLite
// database with real RecordStore and SessionRecorder code; only the rig factory is a stub
// (no session is started here).
#include <sys/stat.h>
#include <sys/types.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QDirIterator>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "app/ApplicationLog.h"
#include "core/SpscRing.h"
#include "ui/AppContext.h"
#include "ui/AuditPage.h"
#include "ui/LanguageManager.h"
#include "ui/LoginDialog.h"
#include "ui/PatientsPage.h"
#include "ui/ProgressView.h"
#include "ui/ReplayPlotWindow.h"
#include "ui/SessionsPage.h"
#include "ui/SettingsDialog.h"
#include "ui/UsersPage.h"
#include "ui/records/Database.h"
#include "ui/records/PasswordHasher.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionArchive.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionRecorder.h"

#include "StubRigFactory.h"

using namespace softcpm;

namespace {

/// Saves @p widget as PNG into $SOFTCPM_SCREENSHOT_DIR when that is set (to look at them).
void screenshot(QWidget& widget, const char* name) {
    const QString dir = qEnvironmentVariable("SOFTCPM_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    QDir().mkpath(dir);
    widget.grab().save(QDir(dir).filePath(QString::fromLatin1(name) + ".png"));
}

template <typename T>
T* child(QWidget& parent, const char* name) {
    T* widget = parent.findChild<T*>(QString::fromLatin1(name));
    if (!widget) qFatal("no child %s", name);
    return widget;
}

}  // namespace

class TestGuiRecords : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();
    void patientFormShowsValidationErrorsAndSaves();
    void prescriptionAddedNewestFirst();
    void therapistSeesNoUserActionsAndStoreRefuses();
    void administratorAddsUser();
    void repeatedFailedSignInsWaitWithoutFreezingAndAdminClearsThem();
    void auditPageListsTheChanges();
    void progressViewHasOnePointPerSession();
    void exportRunsOffTheGuiThreadAndWritesFiles();
    void pdfReportIsWritten();
    void filesTheGuiWritesAreOwnerOnlyWhateverTheUmask();
    void replayImportOpensPlotWindow();
    void malformedCsvShowsLineAndColumn();
    void administratorArchivesAndRestoresFromTheSessionsPage();
    void settingsDialogValidatesAndStores();
    void languageSwitchChangesVisibleTexts();

private:
    /// Records a session of @p samples Running samples through SessionRecorder; returns its id
    /// and the RMS of the error pushed.
    qint64 recordSession(double amplitudeDeg, double errorAmplitudeDeg, int samples,
                         double* rmsError);
    RecordStore& store() { return *m_context->records(); }

    QTemporaryDir m_dir;
    QString m_dbPath;
    std::unique_ptr<AppContext> m_context;
    User m_admin, m_therapist, m_engineer;
    qint64 m_patientId = 0;
    std::vector<qint64> m_sessionIds;
    std::vector<double> m_rms;
};

void TestGuiRecords::initTestCase() {
    QVERIFY(m_dir.isValid());
    // Settings of this test only, not the user's.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.filePath("config"));
    QCoreApplication::setOrganizationName(QStringLiteral("SoftCPM-test"));
    QCoreApplication::setApplicationName(QStringLiteral("test_gui_records"));
    QSettings().clear();
    m_dbPath = m_dir.filePath("records.sqlite");
    std::unique_ptr<Database> db = Database::open(DatabaseLocation::parse(m_dbPath));
    m_context = std::make_unique<AppContext>(
        std::move(db), std::make_unique<test_support::StubRigFactory>(), true);
    m_admin = store().createFirstAdministrator("admin", "Ada Admin", "admin-password");
    m_therapist = store().createUser(m_admin, "thea", "Thea Therapist", Role::Therapist,
                                     "therapist-password");
    m_engineer =
        store().createUser(m_admin, "enzo", "Enzo Engineer", Role::Engineer, "engineer-password");
}

void TestGuiRecords::cleanupTestCase() { m_context.reset(); }

void TestGuiRecords::patientFormShowsValidationErrorsAndSaves() {
    m_context->setUser(m_therapist);
    PatientsPage page(*m_context);
    page.resize(1100, 700);
    page.show();
    auto* save = child<QPushButton>(page, "savePatient");
    auto* number = child<QLineEdit>(page, "recordNumber");
    auto* name = child<QLineEdit>(page, "patientName");
    auto* born = child<QDateEdit>(page, "dateOfBirth");

    // Missing record number: refused, the message names the field, nothing stored.
    name->setText("Maria Muster");
    QTest::mouseClick(save, Qt::LeftButton);
    QVERIFY2(page.patientError().contains("Record number"), qPrintable(page.patientError()));
    QVERIFY(child<QLabel>(page, "patientError")->isVisible());
    QCOMPARE(store().patients().size(), std::size_t(0));

    // Born in the future: refused with the allowed range.
    number->setText("P-0001");
    born->setDate(QDate::currentDate().addDays(3));
    QVERIFY(!page.savePatient());
    QVERIFY2(page.patientError().contains("Date of birth"), qPrintable(page.patientError()));
    screenshot(page, "patients-error");

    born->setDate(QDate(1961, 4, 12));
    child<QComboBox>(page, "joint")->setCurrentIndex(PatientsPage::jointIds().indexOf("elbow"));
    child<QComboBox>(page, "side")->setCurrentIndex(1);
    QTest::mouseClick(save, Qt::LeftButton);
    QCOMPARE(page.patientError(), QString());
    QCOMPARE(page.patientCount(), 1);
    const auto stored = store().patientByRecordNumber("P-0001");
    QVERIFY(stored.has_value());
    QCOMPARE(stored->name, QString("Maria Muster"));
    QCOMPARE(stored->joint, QString("elbow"));
    QCOMPARE(stored->side, QString("right"));
    QCOMPARE(stored->dateOfBirth, QDate(1961, 4, 12));
    QCOMPARE(page.editedPatientId(), stored->id);
    QCOMPARE(m_context->patientId(), stored->id);  // the selection is the context's patient
    m_patientId = stored->id;

    // Edit: the change is stored on the same record.
    name->setText("Maria Muster-Beispiel");
    QVERIFY(page.savePatient());
    QCOMPARE(store().patient(m_patientId)->name, QString("Maria Muster-Beispiel"));
    QCOMPARE(store().patients().size(), std::size_t(1));

    // A second patient; the search filters the list.
    page.newPatient();
    number->setText("P-0002");
    name->setText("Otto Beispiel");
    QVERIFY(page.savePatient());
    QCOMPARE(page.patientCount(), 2);
    child<QLineEdit>(page, "patientSearch")->setText("otto");
    QCOMPARE(page.patientCount(), 1);
    QVERIFY(page.selectPatient(m_patientId));  // clears the search to find it
    QCOMPARE(page.patientCount(), 2);
    QCOMPARE(m_context->patientId(), m_patientId);
}

void TestGuiRecords::prescriptionAddedNewestFirst() {
    QVERIFY(m_patientId != 0);
    m_context->setUser(m_therapist);
    PatientsPage page(*m_context);
    page.resize(1100, 700);
    page.show();
    QVERIFY(page.selectPatient(m_patientId));
    auto* lower = child<QDoubleSpinBox>(page, "prescriptionLower");
    auto* upper = child<QDoubleSpinBox>(page, "prescriptionUpper");
    auto* list = child<QTableWidget>(page, "prescriptionList");
    QCOMPARE(list->rowCount(), 0);

    // Less than 5 degrees of range: refused, named.
    lower->setValue(10.0);
    upper->setValue(12.0);
    QTest::mouseClick(child<QPushButton>(page, "addPrescription"), Qt::LeftButton);
    QVERIFY2(page.prescriptionError().contains("Upper limit"),
             qPrintable(page.prescriptionError()));
    QCOMPARE(store().prescriptions(m_patientId).size(), std::size_t(0));

    lower->setValue(-20.0);
    upper->setValue(25.0);
    child<QDoubleSpinBox>(page, "prescriptionSpeed")->setValue(8.0);
    child<QDoubleSpinBox>(page, "prescriptionMinutes")->setValue(20.0);
    child<QDateEdit>(page, "prescriptionValidFrom")->setDate(QDate::currentDate().addDays(-30));
    QVERIFY(page.addPrescription());
    QCOMPARE(page.prescriptionError(), QString());
    lower->setValue(-25.0);
    upper->setValue(30.0);
    child<QDoubleSpinBox>(page, "prescriptionMinutes")->setValue(25.0);
    child<QDateEdit>(page, "prescriptionValidFrom")->setDate(QDate::currentDate().addDays(-1));
    QVERIFY(page.addPrescription());

    const std::vector<Prescription> stored = store().prescriptions(m_patientId);
    QCOMPARE(stored.size(), std::size_t(2));
    QCOMPARE(list->rowCount(), 2);
    // Newest first, as the store lists them.
    QCOMPARE(list->item(0, 0)->data(Qt::UserRole).toLongLong(), stored[0].id);
    QCOMPARE(stored[0].upperDeg, 30.0);
    QCOMPARE(store().currentPrescription(m_patientId)->sessionMinutes, 25.0);
    screenshot(page, "patients");
}

void TestGuiRecords::therapistSeesNoUserActionsAndStoreRefuses() {
    m_context->setUser(m_therapist);
    UsersPage page(*m_context);
    page.show();
    QVERIFY(!page.actionsVisible());
    QVERIFY(!child<QWidget>(page, "addUser")->isVisible());
    QVERIFY(child<QLabel>(page, "usersNotice")->isVisible());
    QCOMPARE(page.userCount(), 0);  // not even the list
    // The store enforces the role, not only the page.
    QVERIFY_THROWS_EXCEPTION(
        PermissionDenied,
        store().createUser(m_therapist, "mallory", "Mallory", Role::Engineer, "mallory-password"));
    QVERIFY_THROWS_EXCEPTION(PermissionDenied,
                             store().setUserRole(m_therapist, m_therapist.id, Role::Administrator));

    m_context->setUser(m_engineer);
    QVERIFY(!page.actionsVisible());
    m_context->setUser(m_admin);
    QVERIFY(page.actionsVisible());
    QCOMPARE(page.userCount(), 3);
}

void TestGuiRecords::administratorAddsUser() {
    m_context->setUser(m_admin);
    UsersPage page(*m_context);
    page.resize(1000, 600);
    page.show();
    const int before = page.userCount();
    child<QLineEdit>(page, "newLogin")->setText("berta");
    child<QLineEdit>(page, "newFullName")->setText("Berta Beispiel");
    auto* role = child<QComboBox>(page, "newRole");
    role->setCurrentIndex(role->findData(static_cast<int>(Role::Engineer)));
    child<QLineEdit>(page, "newPassword")->setText("berta-password");
    child<QLineEdit>(page, "newPasswordRepeat")->setText("berta-passwort");
    QVERIFY(!page.addUser());  // typed differently twice
    QVERIFY(page.messageIsError());
    QVERIFY2(page.message().contains("Password"), qPrintable(page.message()));
    child<QLineEdit>(page, "newPasswordRepeat")->setText("berta-password");
    QTest::mouseClick(child<QPushButton>(page, "addUser"), Qt::LeftButton);
    QVERIFY2(!page.messageIsError(), qPrintable(page.message()));
    QCOMPARE(page.userCount(), before + 1);
    const auto berta = store().authenticate("berta", "berta-password");
    QVERIFY(berta.has_value());
    QCOMPARE(berta->role, Role::Engineer);

    // Duplicate login: the store's message is shown.
    child<QLineEdit>(page, "newLogin")->setText("berta");
    child<QLineEdit>(page, "newFullName")->setText("Another Berta");
    child<QLineEdit>(page, "newPassword")->setText("berta-password");
    child<QLineEdit>(page, "newPasswordRepeat")->setText("berta-password");
    QVERIFY(!page.addUser());
    QVERIFY2(page.message().contains("berta"), qPrintable(page.message()));

    // Change role, deactivate (login refused), reset password.
    QVERIFY(page.selectUser(berta->id));
    auto* selectedRole = child<QComboBox>(page, "selectedRole");
    selectedRole->setCurrentIndex(selectedRole->findData(static_cast<int>(Role::Therapist)));
    QVERIFY(page.changeRole());
    QCOMPARE(store().user(berta->id)->role, Role::Therapist);
    QVERIFY(page.toggleActive());
    QVERIFY(!store().authenticate("berta", "berta-password").has_value());
    QVERIFY(page.selectUser(berta->id));
    QVERIFY(page.toggleActive());
    child<QLineEdit>(page, "resetPassword")->setText("new-berta-password");
    child<QLineEdit>(page, "resetRepeat")->setText("new-berta-password");
    QVERIFY(page.resetPassword());
    QVERIFY(store().authenticate("berta", "new-berta-password").has_value());

    // The last administrator cannot demote themself.
    QVERIFY(page.selectUser(m_admin.id));
    selectedRole->setCurrentIndex(selectedRole->findData(static_cast<int>(Role::Therapist)));
    QVERIFY(!page.changeRole());
    QVERIFY(page.messageIsError());
    QCOMPARE(store().user(m_admin.id)->role, Role::Administrator);
    screenshot(page, "users");
}

void TestGuiRecords::repeatedFailedSignInsWaitWithoutFreezingAndAdminClearsThem() {
    const PasswordHasher::TestIterations fast(1000);
    store().createUser(m_admin, "lara", "Lara Login", Role::Therapist, "lara-password");
    LoginDialog dialog(store());
    dialog.show();
    auto* login = child<QLineEdit>(dialog, "loginEdit");
    auto* password = child<QLineEdit>(dialog, "passwordEdit");
    QPushButton* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    login->setText("lara");
    for (int i = 0; i < RecordStore::kLoginFailuresBeforeDelay; ++i) {
        password->setText("wrong-password");
        dialog.submit();
        QVERIFY(!dialog.user().has_value());
        QVERIFY(!dialog.isWaiting());
    }
    // The sixth attempt is refused by the records; the dialog counts the wait down on its
    // button. submit() returned while the wait still runs: nothing slept on the GUI thread.
    password->setText("lara-password");
    dialog.submit();
    QVERIFY(!dialog.user().has_value());
    QVERIFY2(dialog.errorText().contains("5 failed sign-in"), qPrintable(dialog.errorText()));
    QVERIFY(dialog.isWaiting());
    QVERIFY(!ok->isEnabled());
    QVERIFY2(ok->text().startsWith("Wait"), qPrintable(ok->text()));
    dialog.submit();  // ignored while waiting
    QVERIFY(dialog.isWaiting());

    // The administrator sees the login in the user management and clears it.
    m_context->setUser(m_admin);
    UsersPage page(*m_context);
    page.resize(1000, 700);
    page.show();
    QCOMPARE(page.lockoutCount(), 1);
    QVERIFY(page.selectLockout("lara"));
    QVERIFY(child<QPushButton>(page, "clearLockout")->isEnabled());
    QVERIFY2(page.clearLockout(), qPrintable(page.message()));
    QCOMPARE(page.lockoutCount(), 0);
    QVERIFY(store().loginFailures(m_admin).empty());

    QTRY_VERIFY_WITH_TIMEOUT(!dialog.isWaiting(), 5000);
    QVERIFY(ok->isEnabled());
    dialog.submit();
    QVERIFY(dialog.user().has_value());
    QCOMPARE(dialog.user()->login, QStringLiteral("lara"));
}

void TestGuiRecords::auditPageListsTheChanges() {
    m_context->setUser(m_admin);
    AuditPage page(*m_context);
    page.resize(1000, 500);
    page.show();
    QVERIFY(page.entryCount() > 0);
    QCOMPARE(page.notice(), QString());
    // The patient's renaming, with old and new value, by the therapist.
    page.setFilterText("Muster-Beispiel");
    QVERIFY(page.visibleRowCount() >= 1);
    bool found = false;
    for (int row = 0; row < page.visibleRowCount(); ++row) {
        if (page.visibleText(row, 5) == "Maria Muster-Beispiel") {
            found =
                page.visibleText(row, 4) == "Maria Muster" && page.visibleText(row, 1) == "thea";
        }
    }
    QVERIFY2(found, "the name change (old, new, who) is listed");
    // Every change to the user the administrator added: created, role, (de)activated,
    // password (its values are not stored).
    qint64 bertaId = 0;
    for (const User& user : store().users()) {
        if (user.login == "berta") bertaId = user.id;
    }
    QVERIFY(bertaId != 0);
    page.setFilterText(QString("user #%1").arg(bertaId));
    QStringList fields;
    for (int row = 0; row < page.visibleRowCount(); ++row) {
        QCOMPARE(page.visibleText(row, 1), QString("admin"));
        fields << page.visibleText(row, 3);
    }
    for (const char* field : {"login", "role", "active", "password"}) {
        QVERIFY2(fields.contains(field), field);
    }
    QCOMPARE(fields.count("active"), 3);  // created active, deactivated, activated again
    page.setFilterText("no-such-text-anywhere");
    QCOMPARE(page.visibleRowCount(), 0);
    page.setFilterText(QString());
    QCOMPARE(page.visibleRowCount(), page.entryCount());
    screenshot(page, "audit");

    m_context->setUser(std::nullopt);
    QCOMPARE(page.entryCount(), 0);
    QVERIFY(!page.notice().isEmpty());
}

qint64 TestGuiRecords::recordSession(double amplitudeDeg, double errorAmplitudeDeg, int samples,
                                     double* rmsError) {
    SessionRecord record;
    record.patientId = m_patientId;
    record.userId = m_therapist.id;
    record.device = QStringLiteral("SIMULATION");
    record.simulation = true;
    record.station = Database::stationName();
    record.controllerKind = QStringLiteral("ASTFC");
    record.programVersion = QStringLiteral("test");
    record.cpmSettings = QJsonObject{{"lower_deg", -amplitudeDeg}, {"upper_deg", amplitudeDeg}};
    const qint64 id = store().beginSession(m_therapist, record);

    SpscRing<EngineSample> sampleRing(8192);
    SpscRing<SessionEvent> eventRing(64);
    SessionRecorder recorder(m_context->database()->location(), id, sampleRing, eventRing);
    double sumSquares = 0.0;
    for (int i = 0; i < samples; ++i) {
        EngineSample sample;
        sample.sequence = static_cast<std::uint64_t>(i);
        sample.state = SessionState::Running;
        sample.controllerActive = true;
        sample.loop.timeS = i * 0.001;
        sample.loop.referenceDeg =
            amplitudeDeg * std::sin(2.0 * std::numbers::pi * 0.5 * sample.loop.timeS);
        sample.loop.errorDeg =
            errorAmplitudeDeg * std::sin(2.0 * std::numbers::pi * 3.0 * sample.loop.timeS);
        sample.loop.angleDeg = sample.loop.referenceDeg + sample.loop.errorDeg;
        sample.loadTorqueNm = 0.5 * std::sin(sample.loop.timeS);
        sumSquares += sample.loop.errorDeg * sample.loop.errorDeg;
        if (!sampleRing.tryPush(sample)) qFatal("ring full");
    }
    if (!recorder.drainOnce()) qFatal("recording failed: %s", qPrintable(recorder.failure()));
    recorder.finish();
    store().finishSession(id, SessionStatus::Completed, recorder.metrics().toJson());
    *rmsError = std::sqrt(sumSquares / samples);
    return id;
}

void TestGuiRecords::progressViewHasOnePointPerSession() {
    QVERIFY(m_patientId != 0);
    m_context->setUser(m_therapist);
    m_context->setPatientId(m_patientId);
    ProgressView view(*m_context);
    view.resize(1100, 800);
    view.show();
    QCOMPARE(view.plottedSessionCount(), 0);

    const double amplitudes[] = {10.0, 15.0, 20.0, 25.0};
    const double errors[] = {2.0, 1.5, 1.0, 0.6};
    for (int i = 0; i < 4; ++i) {
        double rms = 0.0;
        m_sessionIds.push_back(recordSession(amplitudes[i], errors[i], 4000, &rms));
        m_rms.push_back(rms);
    }
    // A session of another patient (training, no patient) does not count.
    SessionRecord training;
    training.userId = m_therapist.id;
    training.device = "SIMULATION";
    training.simulation = true;
    training.controllerKind = "PID";
    const qint64 trainingId = store().beginSession(m_therapist, training);
    store().finishSession(trainingId, SessionStatus::Aborted, QJsonObject{});

    view.reload();
    QCOMPARE(view.plottedSessionCount(), 4);
    QCOMPARE(view.tableRowCount(), 4);
    const std::vector<double> plotted = view.rmsErrors();
    QCOMPARE(plotted.size(), m_rms.size());
    for (std::size_t i = 0; i < plotted.size(); ++i) {
        QVERIFY2(
            std::abs(plotted[i] - m_rms[i]) < 1e-6,
            qPrintable(
                QString("session %1: plotted %2, pushed %3").arg(i).arg(plotted[i]).arg(m_rms[i])));
    }
    screenshot(view, "progress");
}

void TestGuiRecords::exportRunsOffTheGuiThreadAndWritesFiles() {
    QVERIFY(!m_sessionIds.empty());
    m_context->setUser(m_therapist);
    m_context->setPatientId(m_patientId);
    SessionsPage page(*m_context);
    page.resize(1100, 600);
    page.show();
    QCOMPARE(page.sessionCount(), 4);
    QVERIFY(!child<QCheckBox>(page, "allSessions")->isChecked());
    child<QCheckBox>(page, "allSessions")->setChecked(true);
    QCOMPARE(page.sessionCount(), 5);  // the training session too
    // The aborted session's status is coloured, the completed ones' are not; SIM is marked.
    auto* list = child<QTableWidget>(page, "sessionList");
    int aborted = 0;
    for (int row = 0; row < list->rowCount(); ++row) {
        QTableWidgetItem* status = list->item(row, 6);
        const bool coloured = status->background().style() != Qt::NoBrush;
        QCOMPARE(coloured, status->text() == "aborted");
        aborted += coloured ? 1 : 0;
        QVERIFY(list->item(row, 4)->text().startsWith("SIM"));
    }
    QCOMPARE(aborted, 1);
    child<QCheckBox>(page, "allSessions")->setChecked(false);
    QCOMPARE(page.sessionCount(), 4);

    const qint64 id = m_sessionIds.back();
    QVERIFY(page.selectSession(id));
    const QString out = m_dir.filePath("export");
    QDir().mkpath(out);
    // The GUI thread keeps running its event loop while the worker exports.
    int ticks = 0;
    QTimer ticker;
    connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
    ticker.start(1);
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QSignalSpy progress(&page, &SessionsPage::progressChanged);
    QVERIFY(page.exportSelected(out));
    QVERIFY(page.isBusy());
    QVERIFY(child<QProgressBar>(page, "sessionsBusy")->isVisible());
    QVERIFY(!child<QPushButton>(page, "exportSession")->isEnabled());
    QVERIFY(!page.exportSelected(out));  // one job at a time
    screenshot(page, "sessions-busy");
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY(page.lastJobRanOffGuiThread());
    QVERIFY(ticks > 0);
    // The bar showed how far the export was: the CSV half, then all of it, never backwards.
    QVERIFY2(progress.size() >= 2, qPrintable(QString::number(progress.size())));
    int last = 0;
    for (const QList<QVariant>& p : progress) {
        QVERIFY(p.first().toInt() >= last);
        last = p.first().toInt();
    }
    QCOMPARE(last, 1000);
    QCOMPARE(page.progressPerMille(), -1);  // busy-only again for the next job
    QVERIFY(!page.isBusy());
    QVERIFY(!child<QProgressBar>(page, "sessionsBusy")->isVisible());
    QVERIFY2(page.statusText().contains(QString::number(id)), qPrintable(page.statusText()));

    for (const char* name : {"samples.csv", "events.csv", "session.json"}) {
        QVERIFY2(QFile::exists(QDir(out).filePath(name)), name);
    }
    // The exported samples read back: one row per recorded sample.
    const std::vector<RecordedSample> samples = importSamplesCsv(QDir(out).filePath("samples.csv"));
    QCOMPARE(samples.size(), std::size_t(4000));
    screenshot(page, "sessions");
}

void TestGuiRecords::pdfReportIsWritten() {
    QVERIFY(!m_sessionIds.empty());
    m_context->setPatientId(m_patientId);
    SessionsPage page(*m_context);
    page.show();
    QVERIFY(page.selectSession(m_sessionIds.front()));
    const QString path = m_dir.filePath("report.pdf");
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QVERIFY(page.writeReport(path));
    QVERIFY(page.isBusy());
    QVERIFY(finished.wait(60000));
    QVERIFY2(finished.first().first().toBool(), qPrintable(page.statusText()));
    QVERIFY(page.lastJobRanOffGuiThread());
    QFile pdf(path);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY(pdf.size() > 1000);
    QCOMPARE(pdf.read(5), QByteArray("%PDF-"));
}

void TestGuiRecords::filesTheGuiWritesAreOwnerOnlyWhateverTheUmask() {
    QVERIFY(!m_sessionIds.empty());
    const mode_t oldUmask = ::umask(022);  // what a clinic's desktop usually has
    QTemporaryDir root;
    QVERIFY(root.isValid());
    // The GUI's own log (installed by main(); here under a data folder of this test).
    const QByteArray oldDataHome = qgetenv("XDG_DATA_HOME");
    qputenv("XDG_DATA_HOME", QFile::encodeName(root.filePath("data")));
    const QString logDir = installApplicationLog();
    qInfo("a line for the log of this test");
    qputenv("XDG_DATA_HOME", oldDataHome);
    QVERIFY(logDir.startsWith(root.path()));

    m_context->setUser(m_therapist);
    m_context->setPatientId(m_patientId);
    SessionsPage page(*m_context);
    page.show();
    QVERIFY(page.selectSession(m_sessionIds.front()));
    const QString exportDir = root.filePath("exports/session-1");  // folders that do not exist
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QVERIFY(page.exportSelected(exportDir));
    QVERIFY(finished.wait(30000));
    QVERIFY2(finished.last().first().toBool(), qPrintable(page.statusText()));
    // The status line says where the files went.
    QVERIFY2(page.statusText().contains(QDir::toNativeSeparators(exportDir)),
             qPrintable(page.statusText()));
    const QString report = root.filePath("exports/session-1/report.pdf");
    QVERIFY(page.writeReport(report));
    QVERIFY(finished.wait(60000));
    QVERIFY2(finished.last().first().toBool(), qPrintable(page.statusText()));
    QVERIFY2(page.statusText().contains(QDir::toNativeSeparators(report)),
             qPrintable(page.statusText()));
    // The settings, written through the settings dialog's QSettings.
    m_context->settings().setValue(QStringLiteral("test/owner_only"), true);
    m_context->settings().sync();
    ::umask(oldUmask);

    auto modeOf = [](const QString& path) {
        struct stat st {};
        return ::lstat(QFile::encodeName(path).constData(), &st) == 0 ? int(st.st_mode & 07777)
                                                                      : -1;
    };
    QStringList checked;
    QDirIterator it(root.path(), QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (path.startsWith(root.filePath("data")) && !path.startsWith(logDir)) continue;
        const int expected = QFileInfo(path).isDir() ? 0700 : 0600;
        QVERIFY2(modeOf(path) == expected,
                 qPrintable(QStringLiteral("%1: %2").arg(path).arg(modeOf(path), 0, 8)));
        checked << QFileInfo(path).fileName();
    }
    for (const char* name : {"samples.csv", "events.csv", "session.json", "report.pdf", "logs"}) {
        QVERIFY2(checked.contains(QString::fromLatin1(name)), name);
    }
    QVERIFY2(checked.filter(QRegularExpression("^softcpm-.*\\.log$")).size() == 1,
             qPrintable(checked.join(' ')));
    QCOMPARE(modeOf(m_context->settings().fileName()), 0600);
    QCOMPARE(modeOf(m_context->database()->location().sqlitePath), 0600);
}

void TestGuiRecords::replayImportOpensPlotWindow() {
    const QString csv = m_dir.filePath("export/samples.csv");
    QVERIFY(QFile::exists(csv));
    SessionsPage page(*m_context);
    page.show();
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QVERIFY(page.importForReplay(csv));
    QVERIFY(finished.wait(30000));
    QVERIFY2(finished.first().first().toBool(), qPrintable(page.statusText()));
    QVERIFY(page.lastJobRanOffGuiThread());
    ReplayPlotWindow* window = page.replayWindow();
    QVERIFY(window);
    QVERIFY(window->isVisible());
    QVERIFY(window->plottedPoints() > 0);
    QVERIFY(window->plottedPoints() <= kReportMaxPointsPerCurve + 2);
    QVERIFY(page.statusText().contains("4000") || page.statusText().contains("4,000"));
    screenshot(*window, "replay");
    window->close();
}

void TestGuiRecords::malformedCsvShowsLineAndColumn() {
    const QString good = m_dir.filePath("export/samples.csv");
    QFile in(good);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QList<QByteArray> lines = in.readAll().split('\n');
    QVERIFY(lines.size() > 5);
    // Line 4 (header is line 1): the angle column is not a number.
    QList<QByteArray> fields = lines[3].split(',');
    fields[4] = "12.5x";
    lines[3] = fields.join(',');
    const QString bad = m_dir.filePath("bad-samples.csv");
    QFile out(bad);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(lines.join('\n'));
    out.close();

    SessionsPage page(*m_context);
    page.resize(1100, 600);
    page.show();
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QVERIFY(page.importForReplay(bad));
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY2(page.statusText().contains("line 4"), qPrintable(page.statusText()));
    QVERIFY2(page.statusText().contains("column 5"), qPrintable(page.statusText()));
    QVERIFY(child<QLabel>(page, "sessionsStatus")->text().contains("line 4"));
    QVERIFY(page.replayWindow() == nullptr);
    screenshot(page, "sessions-import-error");
}

void TestGuiRecords::settingsDialogValidatesAndStores() {
    LanguageManager languages;
    m_context->setUser(m_therapist);
    {
        SettingsDialog dialog(*m_context, languages);
        QVERIFY(!dialog.deviceSettingsVisible());  // engineers only
    }
    m_context->setUser(m_engineer);
    SettingsDialog dialog(*m_context, languages);
    dialog.show();
    QVERIFY(dialog.deviceSettingsVisible());
    QCOMPARE(child<QLineEdit>(dialog, "deviceSpec")->text(), QString("sim"));

    child<QLineEdit>(dialog, "deviceSpec")->setText("modbus://10.0.0.5:70000");
    QVERIFY(!dialog.apply());
    QVERIFY2(dialog.errorText().contains("65535"), qPrintable(dialog.errorText()));
    child<QLineEdit>(dialog, "deviceSpec")->setText("serial:/dev/ttyS0");
    QVERIFY(!dialog.apply());
    QVERIFY2(dialog.errorText().startsWith("Device"), qPrintable(dialog.errorText()));
    QVERIFY(!m_context->settings().contains(SettingsDialog::kAutoLogoffKey));  // nothing stored
    screenshot(dialog, "settings-error");

    // PostgreSQL without a host: refused, named.
    child<QRadioButton>(dialog, "databasePostgres")->setChecked(true);
    child<QLineEdit>(dialog, "deviceSpec")->setText("sim");
    QVERIFY(!dialog.apply());
    QVERIFY2(dialog.errorText().startsWith("Host"), qPrintable(dialog.errorText()));
    child<QLineEdit>(dialog, "postgresHost")->setText("db.clinic.example");
    child<QSpinBox>(dialog, "postgresPort")->setValue(5433);
    child<QLineEdit>(dialog, "postgresDatabase")->setText("softcpm");
    child<QLineEdit>(dialog, "postgresUser")->setText("station1");
    // No password field: the note says where PostgreSQL takes it from instead.
    QVERIFY(dialog.findChild<QLineEdit*>("postgresPassword") == nullptr);
    QVERIFY(child<QLabel>(dialog, "postgresPasswordNote")->text().contains("PGPASSWORD"));

    child<QSpinBox>(dialog, "autoLogoff")->setValue(300);  // clamped by the field
    QCOMPARE(child<QSpinBox>(dialog, "autoLogoff")->value(), 240);
    child<QSpinBox>(dialog, "autoLogoff")->setValue(20);
    child<QLineEdit>(dialog, "deviceSpec")->setText("modbus://127.0.0.1:1502");
    QVERIFY2(dialog.apply(), qPrintable(dialog.errorText()));
    QCOMPARE(dialog.errorText(), QString());
    QCOMPARE(m_context->factory().deviceSpec(), QString("modbus://127.0.0.1:1502"));  // at once
    QSettings& settings = m_context->settings();
    QCOMPARE(settings.value(SettingsDialog::kAutoLogoffKey).toInt(), 20);
    QCOMPARE(settings.value(SettingsDialog::kDeviceSpecKey).toString(),
             QString("modbus://127.0.0.1:1502"));
    const DatabaseLocation location =
        DatabaseLocation::parse(settings.value(SettingsDialog::kLocationKey).toString());
    QCOMPARE(location.kind, DatabaseLocation::Kind::Postgres);
    QCOMPARE(location.host, QString("db.clinic.example"));
    QCOMPARE(location.port, 5433);
    QCOMPARE(location.user, QString("station1"));
    // The settings file holds no secret and only its owner may read it.
    QVERIFY(!settings.value(SettingsDialog::kLocationKey).toString().contains(':' + QString("@")));
    struct stat settingsStat {};
    QCOMPARE(::stat(QFile::encodeName(settings.fileName()).constData(), &settingsStat), 0);
    QCOMPARE(int(settingsStat.st_mode & 0777), 0600);
    QVERIFY(dialog.appliedText().contains("next start"));
    screenshot(dialog, "settings");

    // A reopened dialog shows what was stored.
    SettingsDialog again(*m_context, languages);
    QVERIFY(child<QRadioButton>(again, "databasePostgres")->isChecked());
    QCOMPARE(child<QLineEdit>(again, "postgresUser")->text(), QString("station1"));
    QCOMPARE(child<QSpinBox>(again, "autoLogoff")->value(), 20);
    m_context->factory().setDeviceSpec("sim");
    settings.remove(SettingsDialog::kLocationKey);
}

void TestGuiRecords::administratorArchivesAndRestoresFromTheSessionsPage() {
    QVERIFY(!m_sessionIds.empty());
    const qint64 id = m_sessionIds.front();
    Database& db = *m_context->database();
    QSqlQuery q(db.sql());
    QVERIFY(q.prepare("SELECT started_at FROM sessions WHERE id = ?"));
    q.addBindValue(id);
    QVERIFY(q.exec() && q.next());
    const QString startedAt = q.value(0).toString();
    q.finish();
    auto setStart = [&](const QString& value) {
        QSqlQuery u(db.sql());
        QVERIFY(u.prepare("UPDATE sessions SET started_at = ? WHERE id = ?"));
        u.addBindValue(value);
        u.addBindValue(id);
        QVERIFY2(u.exec(), qPrintable(u.lastError().text()));
    };
    setStart(QStringLiteral("2024-01-05T09:00:00.000Z"));  // the one old session

    m_context->setPatientId(m_patientId);
    m_context->setUser(m_therapist);
    {
        SessionsPage page(*m_context);
        page.show();
        QVERIFY(!child<QPushButton>(page, "archiveSessions")->isVisible());
        QVERIFY(!child<QPushButton>(page, "restoreArchive")->isVisible());
        QVERIFY(!page.archiveSessionsBefore(QDate(2025, 1, 1), m_dir.filePath("archive")));
        QVERIFY(page.statusText().contains("administrator"));
    }
    m_context->setUser(m_admin);
    SessionsPage page(*m_context);
    page.resize(1100, 600);
    page.show();
    QVERIFY(child<QPushButton>(page, "archiveSessions")->isVisible());
    const QString dir = m_dir.filePath("archive");
    QSignalSpy finished(&page, &SessionsPage::jobFinished);
    QVERIFY(page.archiveSessionsBefore(QDate(2025, 1, 1), dir));
    QVERIFY(finished.wait(30000));
    QVERIFY2(finished.takeFirst().first().toBool(), qPrintable(page.statusText()));
    QVERIFY2(page.statusText().contains("1 session"), qPrintable(page.statusText()));
    const auto entry = sessionArchiveEntry(db, id);
    QVERIFY(entry);
    QVERIFY(QFile::exists(entry->file));
    for (qint64 other : m_sessionIds) {
        if (other != id) QVERIFY(!sessionArchiveEntry(db, other));
    }
    // The list says so; an export is refused with where the samples are, and writes nothing.
    QVERIFY(page.selectSession(id));
    auto* list = child<QTableWidget>(page, "sessionList");
    const int row = list->selectedItems().first()->row();
    QVERIFY2(list->item(row, 6)->text().contains("archived"),
             qPrintable(list->item(row, 6)->text()));
    QVERIFY(list->item(row, 6)->toolTip().contains(QDir::toNativeSeparators(entry->file)));
    screenshot(page, "sessions-archived");
    const QString out = m_dir.filePath("export-archived");
    QVERIFY(page.exportSelected(out));
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.takeFirst().first().toBool(), false);
    QVERIFY2(page.statusText().contains("archived"), qPrintable(page.statusText()));
    QVERIFY(!QFileInfo::exists(QDir(out).filePath("samples.csv")));

    QVERIFY(page.restoreFromArchive(entry->file));
    QVERIFY(finished.wait(30000));
    QVERIFY2(finished.takeFirst().first().toBool(), qPrintable(page.statusText()));
    QVERIFY(!sessionArchiveEntry(db, id));
    QVERIFY(!list->item(row, 6)->text().contains("archived"));
    setStart(startedAt);
}

void TestGuiRecords::languageSwitchChangesVisibleTexts() {
    m_context->setUser(m_admin);
    m_context->setPatientId(m_patientId);
    LanguageManager languages;
    QVERIFY(languages.setLanguage("en"));
    PatientsPage patients(*m_context);
    SessionsPage sessions(*m_context);
    UsersPage users(*m_context);
    AuditPage audit(*m_context);
    SettingsDialog dialog(*m_context, languages);
    patients.show();
    sessions.show();
    auto* newPatient = child<QPushButton>(patients, "newPatient");
    auto* tabs = child<QTabWidget>(sessions, "sessionsTabs");
    auto* addUser = child<QPushButton>(users, "addUser");
    QCOMPARE(newPatient->text(), QString("&New patient"));
    QCOMPARE(tabs->tabText(0), QString("&Sessions"));
    QCOMPARE(addUser->text(), QString("Add &user"));
    QCOMPARE(dialog.windowTitle(), QString("Settings"));

    // Switching through the dialog's list takes effect at once and is remembered.
    auto* language = child<QComboBox>(dialog, "language");
    language->setCurrentIndex(language->findData("de"));
    QCOMPARE(languages.language(), QString("de"));
    QTRY_COMPARE(newPatient->text(), QString("&Neuer Patient"));
    QCOMPARE(tabs->tabText(0), QString("&Sitzungen"));
    QCOMPARE(addUser->text(), QString("Benutzer hinzu&fügen"));
    QCOMPARE(dialog.windowTitle(), QString("Einstellungen"));
    QCOMPARE(m_context->settings().value("ui/language").toString(), QString("de"));
    QCOMPARE(LanguageManager().savedLanguage(), QString("de"));
    screenshot(patients, "patients-de");

    QVERIFY(languages.setLanguage("zh_TW"));
    QTRY_COMPARE(newPatient->text(), QString::fromUtf8("新增病患(&N)"));
    QCOMPARE(dialog.windowTitle(), QString::fromUtf8("設定"));
    QVERIFY(!languages.setLanguage("xx"));
    QVERIFY(languages.setLanguage("en"));
    QTRY_COMPARE(newPatient->text(), QString("&New patient"));
    QCOMPARE(tabs->tabText(0), QString("&Sessions"));
}

QTEST_MAIN(TestGuiRecords)
#include "test_gui_records.moc"
