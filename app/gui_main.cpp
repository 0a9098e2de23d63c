// softcpm: the control station's main window.
//
//   softcpm [--db LOCATION] [--device sim|modbus://HOST:PORT|comedi:/dev/comediN]
//           [--device-config FILE] [--lock-step] [--user LOGIN]
//   softcpm --screenshot FILE.png [--after-ms N]   saves the window after N ms and exits
//   softcpm --screenshots DIR                      a demo database and a lock-step simulated
//                                                  session; saves every main screen to DIR
//
// --user LOGIN takes the password from the environment variable SOFTCPM_PASSWORD and skips
// the login dialog (kiosk and training stations, screenshots).
#include <QApplication>
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QDate>
#include <QDialog>
#include <QDir>
#include <QEventLoop>
#include <QFileInfo>
#include <QMessageBox>
#include <QPixmap>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>

#include "app/AppRigFactory.h"
#include "app/ApplicationLog.h"
#include "ui/AppContext.h"
#include "ui/CommissioningPage.h"
#include "ui/IdentificationWizard.h"
#include "ui/InactivityWatcher.h"
#include "ui/LanguageManager.h"
#include "ui/LoginDialog.h"
#include "ui/MainWindow.h"
#include "ui/SessionHost.h"
#include "ui/SessionSetupPage.h"
#include "ui/WhatIfPanel.h"
#include "ui/records/Database.h"
#include "ui/records/MigrationProgress.h"
#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"

namespace {

using namespace softcpm;

void printError(const QString& text) {
    std::fprintf(stderr, "softcpm: %s\n", text.toLocal8Bit().constData());
}

/// A message for the user: on stderr always, and in a box when a window can be shown.
void reportFatal(const QString& title, const QString& text, bool interactive) {
    printError(text);
    if (interactive) {
        QMessageBox::critical(nullptr, title, text);
    }
}

/// Lets queued work, timers and repaints run for @p ms (screenshot tool only).
void settle(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

bool saveShot(QWidget* widget, const QDir& dir, const QString& name) {
    settle(150);
    const QString path = dir.filePath(name);
    if (!widget->grab().save(path, "PNG")) {
        printError(QCoreApplication::translate("main", "cannot write %1").arg(path));
        return false;
    }
    std::printf("%s\n", path.toLocal8Bit().constData());
    return true;
}

struct DemoUsers {
    User admin, engineer, therapist;
    qint64 patientA = 0, patientB = 0;
};

constexpr auto kDemoPassword = "demo-password-1";

/// Demo staff and two patients with prescriptions (the screenshots' database).
DemoUsers createDemoRecords(RecordStore& store) {
    DemoUsers d;
    const QString password = QString::fromLatin1(kDemoPassword);
    d.admin = store.createFirstAdministrator(QStringLiteral("admin"), QStringLiteral("Alex Admin"),
                                             password);
    d.engineer = store.createUser(d.admin, QStringLiteral("erin"), QStringLiteral("Erin Engineer"),
                                  Role::Engineer, password);
    d.therapist = store.createUser(d.admin, QStringLiteral("theo"),
                                   QStringLiteral("Theo Therapist"), Role::Therapist, password);
    Patient a;
    a.recordNumber = QStringLiteral("P-0001");
    a.name = QStringLiteral("Maria Example");
    a.dateOfBirth = QDate(1961, 4, 17);
    a.joint = QStringLiteral("knee");
    a.side = QStringLiteral("left");
    a.notes = QStringLiteral("Total knee replacement, day 3.");
    d.patientA = store.addPatient(d.therapist, a);
    Patient b;
    b.recordNumber = QStringLiteral("P-0002");
    b.name = QStringLiteral("Jonas Sample");
    b.dateOfBirth = QDate(1978, 11, 2);
    b.joint = QStringLiteral("elbow");
    b.side = QStringLiteral("right");
    d.patientB = store.addPatient(d.therapist, b);
    Prescription pa;
    pa.patientId = d.patientA;
    pa.lowerDeg = -25.0;
    pa.upperDeg = 30.0;
    pa.maxSpeedDegPerS = 12.0;
    pa.sessionMinutes = 20.0;
    pa.validFrom = QDate::currentDate().addDays(-2);
    store.addPrescription(d.therapist, pa);
    Prescription pb = pa;
    pb.patientId = d.patientB;
    pb.lowerDeg = -15.0;
    pb.upperDeg = 20.0;
    pb.maxSpeedDegPerS = 8.0;
    store.addPrescription(d.therapist, pb);
    return d;
}

/// The commissioning screens: the identification wizard on the simulated machine (its safety
/// page and its fits), the tuning with the Bode plot, the gain sets and the what-if replay of
/// the demo session. False when a step failed (printed).
bool commissioningShots(AppContext& ctx, MainWindow& window, const QDir& dir, qint64 sessionId) {
    SessionHost& host = ctx.session();
    for (int i = 0; i < 100 && host.phase() == HostPhase::Running; ++i) {
        host.stop();
        host.advance(0.5);
    }
    settle(100);
    if (!window.showPage(QStringLiteral("commissioningPage"))) {
        return true;
    }
    auto* page = window.findChild<CommissioningPage*>();
    if (page == nullptr) {
        return false;
    }
    bool ok = true;
    auto waitUntil = [](const std::function<bool()>& done) {
        for (int i = 0; i < 6000 && !done(); ++i) {
            settle(20);
        }
        return done();
    };
    page->openIdentificationWizard();
    settle(100);
    if (auto* wizard = window.findChild<IdentificationWizard*>()) {
        wizard->setNoPatientAttached(true);
        settle(100);
        ok = saveShot(wizard, dir, QStringLiteral("identify.png")) && ok;
        wizard->next();
        if (!waitUntil([wizard] { return !wizard->isRunning(); }) || !wizard->outcome()) {
            printError(QStringLiteral("the demo identification did not finish: %1")
                           .arg(wizard->statusText()));
            return false;
        }
        wizard->next();
        settle(100);
        ok = saveShot(wizard, dir, QStringLiteral("identify-result.png")) && ok;
        wizard->button(QWizard::FinishButton)->click();
        settle(100);
    }
    if (page->startTuning() && waitUntil([page] { return !page->isTuning(); }) &&
        !page->tunedGains().empty()) {
        settle(100);
        ok = saveShot(&window, dir, QStringLiteral("commissioning.png")) && ok;
        page->saveTunedGainSet(QStringLiteral("ASTFC"), QStringLiteral("demo tuned"));
        page->saveTunedGainSet(QStringLiteral("PID"), QStringLiteral("demo tuned"));
        auto* tabs = page->findChild<QTabWidget*>(QStringLiteral("commissioningTabs"));
        tabs->setCurrentIndex(1);
        settle(100);
        ok = saveShot(&window, dir, QStringLiteral("gain-sets.png")) && ok;
        WhatIfPanel* whatIf = page->whatIfPanel();
        whatIf->refreshSessions();
        if (whatIf->loadSession(sessionId) &&
            whatIf->startReplay(QStringLiteral("ASTFC"), QStringLiteral("demo tuned")) &&
            waitUntil([whatIf] { return !whatIf->isReplaying(); })) {
            tabs->setCurrentIndex(2);
            settle(100);
            ok = saveShot(&window, dir, QStringLiteral("what-if.png")) && ok;
        } else {
            printError(
                QStringLiteral("the demo what-if did not run: %1").arg(whatIf->statusText()));
            ok = false;
        }
        tabs->setCurrentIndex(0);
    } else {
        printError(QStringLiteral("the demo tuning did not run: %1").arg(page->statusText()));
        ok = false;
    }
    return ok;
}

/// The --screenshots run: returns the exit code.
int runScreenshots(AppContext& ctx, MainWindow& window, const DemoUsers& demo, const QDir& dir) {
    bool ok = true;
    // A common clinic monitor, or SOFTCPM_SCREENSHOT_SIZE=WxH (scripts/screenshots.sh also
    // takes every screen at 1366x768, the smallest laptop screen the pages must fit).
    QSize size(1680, 1050);
    const QStringList requested =
        qEnvironmentVariable("SOFTCPM_SCREENSHOT_SIZE").split(QLatin1Char('x'));
    if (requested.size() == 2 && requested[0].toInt() >= 640 && requested[1].toInt() >= 480) {
        size = QSize(requested[0].toInt(), requested[1].toInt());
    }
    window.resize(size);
    ctx.setUser(demo.engineer);
    settle(200);

    SessionHost& host = ctx.session();
    host.setLockStepSpeed(1.0);
    window.showPage(QStringLiteral("sessionPage"));
    auto* setup = window.findChild<SessionSetupPage*>();
    if (setup != nullptr) {
        setup->selectPatient(demo.patientA);
        settle(100);
        ok = saveShot(&window, dir, QStringLiteral("session-setup.png")) && ok;
        if (!setup->startSession()) {
            printError(QCoreApplication::translate("main", "the demo session did not start: %1")
                           .arg(setup->firstProblem()));
            return 1;
        }
    }
    for (int i = 0; i < 100 && host.phase() == HostPhase::Preparing; ++i) {
        settle(50);
    }
    if (host.phase() != HostPhase::Running) {
        printError(QCoreApplication::translate("main", "the demo session did not start: %1")
                       .arg(host.lastError()));
        return 1;
    }
    host.advance(25.0);  // well into the profile
    const qint64 demoSessionId = host.sessionId();
    ok = saveShot(&window, dir, QStringLiteral("session-running.png")) && ok;
    if (window.showPage(QStringLiteral("engineeringPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("engineering.png")) && ok;
    }
    if (window.showPage(QStringLiteral("trainingPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("training.png")) && ok;
    }

    // A trainee's fault: the angle sensor freezes; the supervisor stops within 0.1 s.
    window.showPage(QStringLiteral("sessionPage"));
    host.injectFault(InjectedFault::AngleStuck);
    host.advance(0.5);
    ok = saveShot(&window, dir, QStringLiteral("safe-stop.png")) && ok;
    host.injectFault(InjectedFault::None);
    host.acknowledge();
    host.advance(0.1);
    settle(100);

    if (window.showPage(QStringLiteral("patientsPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("patients.png")) && ok;
    }
    if (window.showPage(QStringLiteral("sessionsPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("history.png")) && ok;
    }
    if (window.showPage(QStringLiteral("auditPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("audit.png")) && ok;
    }
    ok = commissioningShots(ctx, window, dir, demoSessionId) && ok;
    ctx.setUser(demo.admin);
    settle(100);
    if (window.showPage(QStringLiteral("usersPage"))) {
        ok = saveShot(&window, dir, QStringLiteral("users.png")) && ok;
    }

    window.openSettings();
    settle(200);
    for (QDialog* dialog : window.findChildren<QDialog*>()) {
        if (dialog->isVisible() && dialog->objectName() != QLatin1String("loginDialog")) {
            ok = saveShot(dialog, dir, QStringLiteral("settings.png")) && ok;
            dialog->reject();
        }
    }

    ctx.setUser(std::nullopt);
    LoginDialog login(*ctx.records(), &window);
    login.show();
    ok = saveShot(&login, dir, QStringLiteral("login.png")) && ok;
    login.reject();
    ok = saveShot(&window, dir, QStringLiteral("logged-off.png")) && ok;
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char* argv[]) {
    softcpm::useOwnerOnlyUmask();  // patient data: whatever this process creates is owner-only
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("SoftCPM"));
    QApplication::setApplicationName(QStringLiteral("SoftCPM"));
    QApplication::setApplicationVersion(QStringLiteral(SOFTCPM_VERSION));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "SoftCPM control station."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption dbOption(
        QStringLiteral("db"),
        QCoreApplication::translate(
            "main",
            "Records database: an existing SQLite file or postgresql://USER@HOST:PORT/DB, the "
            "password from PGPASSWORD, ~/.pgpass or a service file (default: the setting "
            "records/location, else %1).")
            .arg(DatabaseLocation::defaultSqlitePath()),  // --help creates no folder
        QCoreApplication::translate("main", "location"));
    const QCommandLineOption createOption(
        QStringLiteral("create"),
        QCoreApplication::translate("main",
                                    "Create the SQLite file given with --db when it does not "
                                    "exist (otherwise a missing file is refused)."));
    const QCommandLineOption deviceOption(
        QStringLiteral("device"),
        QCoreApplication::translate(
            "main",
            "sim, modbus://HOST:PORT or comedi:/dev/comediN (default: the setting device/spec, "
            "else sim)."),
        QCoreApplication::translate("main", "device"));
    const QCommandLineOption deviceConfigOption(
        QStringLiteral("device-config"),
        QCoreApplication::translate("main",
                                    "Device config file with the calibration (default: the setting "
                                    "device/config_path, else %1).")
            .arg(AppRigFactory::defaultDeviceConfigPath()),
        QCoreApplication::translate("main", "file"));
    const QCommandLineOption lockStepOption(
        QStringLiteral("lock-step"),
        QCoreApplication::translate("main", "Virtual time instead of the real-time loop (tests)."));
    const QCommandLineOption userOption(
        QStringLiteral("user"),
        QCoreApplication::translate(
            "main", "Log in as <login> with the password in SOFTCPM_PASSWORD (no login dialog)."),
        QCoreApplication::translate("main", "login"));
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("main", "Save the window to <file> after --after-ms and exit."),
        QCoreApplication::translate("main", "file"));
    const QCommandLineOption afterOption(
        QStringLiteral("after-ms"),
        QCoreApplication::translate("main", "With --screenshot: wait <ms> (default 4000)."),
        QCoreApplication::translate("main", "ms"), QStringLiteral("4000"));
    const QCommandLineOption screenshotsOption(
        QStringLiteral("screenshots"),
        QCoreApplication::translate(
            "main",
            "Demo database and simulated session; save every main screen into <dir> and exit."),
        QCoreApplication::translate("main", "dir"));
    for (const QCommandLineOption* o :
         {&dbOption, &createOption, &deviceOption, &deviceConfigOption, &lockStepOption,
          &userOption, &screenshotOption, &afterOption, &screenshotsOption}) {
        parser.addOption(*o);
    }
    parser.process(app);  // --help and --version print and exit here
    // After the command line: --help and --version (help2man runs them at build time) write
    // no settings file and start no log.
    {
        const QSettings settings;
        softcpm::makeSettingsFileOwnerOnly(settings);  // one of an older version was 0644
    }
    softcpm::installApplicationLog();
    qInfo().noquote() << "SoftCPM" << QStringLiteral(SOFTCPM_VERSION) << "started, pid"
                      << QCoreApplication::applicationPid();

    const bool screenshots = parser.isSet(screenshotsOption);
    const bool interactive = !screenshots && !parser.isSet(screenshotOption);

    LanguageManager languages;
    languages.setLanguage(screenshots ? QStringLiteral("en") : languages.savedLanguage());

    // Records.
    QTemporaryDir demoDir;
    DatabaseLocation location;
    std::unique_ptr<Database> database;
    // Only the default file is created on a first start (or --db with --create): a mistyped
    // --db or a setting that points at a missing disk must not become a new, empty record.
    Database::OpenMode openMode = Database::OpenMode::OpenExisting;
    try {
        if (screenshots) {
            if (!demoDir.isValid()) {
                printError(QCoreApplication::translate(
                    "main", "cannot create a temporary folder for the demo database"));
                return 1;
            }
            location = DatabaseLocation::parse(demoDir.filePath(QStringLiteral("demo.sqlite")));
            openMode = Database::OpenMode::CreateIfMissing;
        } else if (parser.isSet(dbOption)) {
            location = DatabaseLocation::parse(parser.value(dbOption));
            if (parser.isSet(createOption)) openMode = Database::OpenMode::CreateIfMissing;
        } else if (const QString saved =
                       QSettings().value(QStringLiteral("records/location")).toString();
                   !saved.isEmpty()) {
            location = DatabaseLocation::parse(saved);  // chosen in the settings dialog
        } else {
            location = DatabaseLocation::defaultLocation();
            openMode = Database::OpenMode::CreateIfMissing;
        }
        {
            // An older schema is migrated here (minutes for a year of samples): show how far.
            std::unique_ptr<QProgressDialog> progress;
            const MigrationProgressHandler previous =
                setMigrationProgressHandler([&](const MigrationProgress& p) {
                    if (!progress) {
                        progress = std::make_unique<QProgressDialog>();
                        progress->setWindowTitle(
                            QCoreApplication::translate("main", "SoftCPM — records"));
                        progress->setCancelButton(nullptr);  // a half migration is never kept
                        progress->setMinimumDuration(0);
                        progress->setRange(0, 1000);
                    }
                    progress->setLabelText(
                        QCoreApplication::translate("main", "Updating the records database: %1")
                            .arg(p.what));
                    progress->setValue(p.total > 0 ? static_cast<int>(1000 * p.done / p.total)
                                                   : 1000);
                    QCoreApplication::processEvents();
                });
            try {
                database = Database::open(location, openMode);
            } catch (...) {
                setMigrationProgressHandler(previous);
                throw;
            }
            setMigrationProgressHandler(previous);
        }
        qInfo().noquote() << "records database:" << location.displayName();
        const int interrupted = database->markInterruptedSessions();
        if (interrupted > 0) {
            printError(QCoreApplication::translate(
                "main", "%n session(s) of an earlier run were marked interrupted", nullptr,
                interrupted));
        }
    } catch (const std::exception& e) {
        reportFatal(
            QCoreApplication::translate("main", "SoftCPM — records"),
            QCoreApplication::translate("main", "The records database %1 cannot be used: %2")
                .arg(location.displayName(), QString::fromStdString(e.what())),
            interactive);
        return 1;
    }

    // Device.
    QSettings settings;
    const QString deviceSpec =
        screenshots ? QStringLiteral("sim")
        : parser.isSet(deviceOption)
            ? parser.value(deviceOption)
            : settings.value(QStringLiteral("device/spec"), QStringLiteral("sim")).toString();
    std::unique_ptr<AppRigFactory> factory;
    try {
        const QString deviceConfig =
            parser.isSet(deviceConfigOption)
                ? parser.value(deviceConfigOption)
                : settings.value(QStringLiteral("device/config_path")).toString();
        factory = std::make_unique<AppRigFactory>(
            deviceSpec, screenshots ? demoDir.filePath("device.json") : deviceConfig);
    } catch (const std::exception& e) {
        reportFatal(QCoreApplication::translate("main", "SoftCPM — device"),
                    QString::fromStdString(e.what()), interactive);
        return 2;
    }

    DemoUsers demo;
    if (screenshots) {
        try {
            RecordStore store(*database);
            demo = createDemoRecords(store);
        } catch (const std::exception& e) {
            printError(QCoreApplication::translate("main", "cannot create the demo records: %1")
                           .arg(QString::fromStdString(e.what())));
            return 1;
        }
    }

    const bool lockStep = screenshots || parser.isSet(lockStepOption);
    AppContext context(std::move(database), std::move(factory), lockStep);
    InactivityWatcher watcher(context);
    MainWindow window(context, languages);
    window.show();

    if (screenshots) {
        const QDir dir(parser.value(screenshotsOption));
        if (!QDir().mkpath(dir.absolutePath())) {
            printError(
                QCoreApplication::translate("main", "cannot create %1").arg(dir.absolutePath()));
            return 1;
        }
        int code = 0;
        QTimer::singleShot(0, &window, [&] {
            code = runScreenshots(context, window, demo, dir);
            QCoreApplication::exit(0);  // not quit(): that would ask to close a running session
        });
        QApplication::exec();
        return code;
    }

    if (parser.isSet(userOption)) {
        const QString login = parser.value(userOption);
        const QString password = qEnvironmentVariable("SOFTCPM_PASSWORD");
        std::optional<User> user;
        try {
            user = context.records()->authenticate(login, password);
        } catch (const std::exception& e) {
            printError(QString::fromStdString(e.what()));
            return 1;
        }
        if (!user) {
            printError(QCoreApplication::translate(
                           "main", "--user %1: wrong user name or password (SOFTCPM_PASSWORD)")
                           .arg(login));
            return 1;
        }
        context.setUser(user);
    } else if (!parser.isSet(screenshotOption)) {
        QTimer::singleShot(0, &window, &MainWindow::showLogin);
    }

    if (!parser.isSet(screenshotOption)) {
        return QApplication::exec();
    }

    bool ok = false;
    const int afterMs = parser.value(afterOption).toInt(&ok);
    if (!ok || afterMs < 0) {
        printError(
            QCoreApplication::translate("main", "--after-ms needs a number of milliseconds >= 0"));
        return 2;
    }
    const QString path = parser.value(screenshotOption);
    int exitCode = 0;
    if (context.user()) {
        QTimer::singleShot(0, &window, [&window] {
            if (auto* setup = window.findChild<SessionSetupPage*>()) {
                setup->startSession();
            }
        });
    }
    QTimer::singleShot(afterMs, &window, [&] {
        if (!window.grab().save(path, "PNG")) {
            printError(QCoreApplication::translate("main", "cannot write %1").arg(path));
            exitCode = 1;
        }
        QCoreApplication::exit(0);  // not quit(): that would ask to close a running session
    });
    const int rc = QApplication::exec();
    return rc != 0 ? rc : exitCode;
}
