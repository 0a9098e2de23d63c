#include "ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QEvent>
#include <QFont>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ui/AppContext.h"
#include "ui/AuditPage.h"
#include "ui/CalibrationWizard.h"
#include "ui/CommissioningPage.h"
#include "ui/ControllerInternalsView.h"
#include "ui/FaultText.h"
#include "ui/LanguageManager.h"
#include "ui/LoginDialog.h"
#include "ui/PatientsPage.h"
#include "ui/PlotPanel.h"
#include "ui/ReplayPlotWindow.h"  // SessionsPage.h needs it complete (replayWindow())
#include "ui/SessionHost.h"
#include "ui/SessionProgressPanel.h"
#include "ui/SessionSetupPage.h"
#include "ui/SessionsPage.h"
#include "ui/SettingsDialog.h"
#include "ui/TrainingPanel.h"
#include "ui/TuningPanel.h"
#include "ui/UsersPage.h"

namespace softcpm {

namespace {

constexpr int kStatusRefreshMs = 500;

QString stateText(SessionState state) {
    switch (state) {
        case SessionState::Idle:
            return MainWindow::tr("Idle");
        case SessionState::Checks:
            return MainWindow::tr("Checks");
        case SessionState::Approach:
            return MainWindow::tr("Approach");
        case SessionState::Running:
            return MainWindow::tr("Running");
        case SessionState::Paused:
            return MainWindow::tr("Paused");
        case SessionState::Finishing:
            return MainWindow::tr("Finishing");
        case SessionState::Done:
            return MainWindow::tr("Done");
        case SessionState::SafeStop:
            return MainWindow::tr("SAFE STOP");
    }
    return {};
}

QString number(double value, int decimals) {
    return std::isfinite(value) ? QLocale().toString(value, 'f', decimals) : QStringLiteral("—");
}

/// A colour-coded label style: background, text colour.
QString badgeStyle(const char* background, const char* foreground) {
    return QStringLiteral(
               "QLabel { background: %1; color: %2; border-radius: 3px;"
               " padding: 2px 8px; font-weight: bold; }")
        .arg(QLatin1String(background), QLatin1String(foreground));
}

/// Style sheets are costly to re-apply (the widget is re-polished): only on a change, since
/// the status row refreshes at 30 Hz.
void setStyleIfChanged(QWidget* widget, const QString& style) {
    if (widget->styleSheet() != style) {
        widget->setStyleSheet(style);
    }
}

}  // namespace

MainWindow::MainWindow(AppContext& context, LanguageManager& languages, QWidget* parent)
    : QMainWindow(parent),
      m_context(context),
      m_languages(languages),
      m_pageStash(std::make_unique<QWidget>()) {
    setObjectName(QStringLiteral("mainWindow"));
    buildUi();
    buildPages();

    SessionHost& host = m_context.session();
    connect(&host, &SessionHost::preparing, this, [this] {
        m_events->clear();
        setMessage(tr("Preparing the device…"));
        updateControls();
    });
    connect(&host, &SessionHost::started, this, [this] {
        m_rateClock.start();
        m_rateTicks = 0;
        m_loopRateHz = 0.0;
        const QString warning = m_context.session().lastError();
        setMessage(warning.isEmpty() ? tr("Session started.")
                                     : tr("Session started. Note: %1").arg(warning));
        updateControls();
    });
    connect(&host, &SessionHost::startFailed, this, [this](const QString& reason) {
        setMessage(tr("The session could not start: %1").arg(reason), true);
        updateControls();
    });
    connect(&host, &SessionHost::eventArrived, this, &MainWindow::addSafetyEvent);
    connect(&host, &SessionHost::stateChanged, this, [this] { updateControls(); });
    connect(&host, &SessionHost::recordingFailed, this, [this](const QString& cause) {
        addSafetyNote(tr("Recording failed"), cause);
        setMessage(tr("Recording failed: %1. The session was put in its safe state.").arg(cause),
                   true);
    });
    connect(&host, &SessionHost::ended, this, [this](SessionStatus status) {
        QString text;
        switch (status) {
            case SessionStatus::Completed:
                text = tr("Session completed.");
                break;
            case SessionStatus::Stopped:
                text = tr("Session stopped before the end of its profile.");
                break;
            default:
                text = tr("Session aborted after a safe stop.");
                break;
        }
        if (!m_messageAlarm) {
            setMessage(text);
        } else {
            setMessage(m_messageText + QLatin1Char(' ') + text, true);
        }
        updateControls();
        updateStatus();
    });
    connect(&host, &SessionHost::frame, this, &MainWindow::updateStatus);
    connect(&m_context, &AppContext::userChanged, this, &MainWindow::onUserChanged);

    m_statusTimer.setInterval(kStatusRefreshMs);
    connect(&m_statusTimer, &QTimer::timeout, this, &MainWindow::updateStatus);
    m_statusTimer.start();

    retranslateUi();
    onUserChanged();
}

MainWindow::~MainWindow() {
    // Pages in the stash hold references to the context, which outlives this window.
    m_pageStash.reset();
}

void MainWindow::buildUi() {
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    m_banner = new QLabel(central);
    m_banner->setObjectName(QStringLiteral("simulationBanner"));
    m_banner->setAlignment(Qt::AlignCenter);
    QFont bannerFont = m_banner->font();
    bannerFont.setPointSizeF(bannerFont.pointSizeF() * 1.4);
    bannerFont.setBold(true);
    m_banner->setFont(bannerFont);
    m_banner->setStyleSheet(
        QStringLiteral("QLabel { background: #FFB300; color: #1A1A1A; padding: 0.4em;"
                       " border-bottom: 3px solid #E65100; }"));
    m_banner->setVisible(m_context.factory().isSimulation());
    layout->addWidget(m_banner);

    // Status row: state, device, health, loop figures, then the user.
    auto* statusRow = new QFrame(central);
    statusRow->setObjectName(QStringLiteral("statusRow"));
    statusRow->setFrameShape(QFrame::StyledPanel);
    auto* status = new QHBoxLayout(statusRow);
    status->setContentsMargins(8, 4, 8, 4);
    auto makeLabel = [statusRow](const char* name) {
        auto* label = new QLabel(statusRow);
        label->setObjectName(QLatin1String(name));
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return label;
    };
    m_stateLabel = makeLabel("stateLabel");
    m_deviceLabel = makeLabel("deviceLabel");
    m_healthLabel = makeLabel("healthLabel");
    m_rateLabel = makeLabel("loopRateLabel");
    m_latencyLabel = makeLabel("latencyLabel");
    m_overrunsLabel = makeLabel("overrunsLabel");
    m_userLabel = makeLabel("userLabel");
    for (QLabel* label : {m_stateLabel, m_deviceLabel, m_healthLabel, m_rateLabel, m_latencyLabel,
                          m_overrunsLabel}) {
        status->addWidget(label);
    }
    status->addStretch(1);
    status->addWidget(m_userLabel);

    m_settingsAction = new QAction(this);
    m_settingsAction->setObjectName(QStringLiteral("settingsAction"));
    m_settingsAction->setShortcut(QKeySequence::Preferences);
    connect(m_settingsAction, &QAction::triggered, this, &MainWindow::openSettings);
    m_calibrateAction = new QAction(this);
    m_calibrateAction->setObjectName(QStringLiteral("calibrateAction"));
    connect(m_calibrateAction, &QAction::triggered, this, &MainWindow::openCalibration);
    m_logOffAction = new QAction(this);
    m_logOffAction->setObjectName(QStringLiteral("logOffAction"));
    m_logOffAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    connect(m_logOffAction, &QAction::triggered, this, &MainWindow::logOff);

    m_calibrateButton = new QToolButton(statusRow);
    m_calibrateButton->setObjectName(QStringLiteral("calibrateButton"));
    m_calibrateButton->setDefaultAction(m_calibrateAction);
    m_settingsButton = new QToolButton(statusRow);
    m_settingsButton->setObjectName(QStringLiteral("settingsButton"));
    m_settingsButton->setDefaultAction(m_settingsAction);
    m_logOffButton = new QPushButton(statusRow);
    m_logOffButton->setObjectName(QStringLiteral("logOffButton"));
    connect(m_logOffButton, &QPushButton::clicked, this, &MainWindow::logOff);
    status->addWidget(m_calibrateButton);
    status->addWidget(m_settingsButton);
    status->addWidget(m_logOffButton);
    layout->addWidget(statusRow);

    // Controls: the emergency stop first, large and red.
    auto* controlsRow = new QWidget(central);
    controlsRow->setObjectName(QStringLiteral("controlsRow"));
    auto* controls = new QHBoxLayout(controlsRow);
    controls->setContentsMargins(8, 6, 8, 6);
    m_emergencyButton = new QPushButton(controlsRow);
    m_emergencyButton->setObjectName(QStringLiteral("emergencyStopButton"));
    QFont big = m_emergencyButton->font();
    big.setPointSizeF(big.pointSizeF() * 1.5);
    big.setBold(true);
    m_emergencyButton->setFont(big);
    m_emergencyButton->setMinimumHeight(QFontMetrics(big).height() * 9 / 4);
    m_emergencyButton->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    m_emergencyButton->setStyleSheet(
        QStringLiteral("QPushButton#emergencyStopButton { background: #C62828; color: white;"
                       " border: 3px solid #7F0000; border-radius: 6px; padding: 0.3em 1.5em; }"
                       "QPushButton#emergencyStopButton:hover { background: #D32F2F; }"
                       "QPushButton#emergencyStopButton:pressed { background: #8E0000; }"
                       "QPushButton#emergencyStopButton:focus { border: 3px solid #FFD600; }"));
    connect(m_emergencyButton, &QPushButton::clicked, this, &MainWindow::emergencyStop);
    controls->addWidget(m_emergencyButton, 2);

    QFont medium = font();
    medium.setPointSizeF(medium.pointSizeF() * 1.15);
    m_pauseButton = new QPushButton(controlsRow);
    m_pauseButton->setObjectName(QStringLiteral("pauseButton"));
    m_stopButton = new QPushButton(controlsRow);
    m_stopButton->setObjectName(QStringLiteral("stopButton"));
    m_acknowledgeButton = new QPushButton(controlsRow);
    m_acknowledgeButton->setObjectName(QStringLiteral("acknowledgeButton"));
    for (QPushButton* button : {m_pauseButton, m_stopButton, m_acknowledgeButton}) {
        button->setFont(medium);
        button->setMinimumHeight(QFontMetrics(medium).height() * 2);
        controls->addWidget(button, 1);
    }
    connect(m_pauseButton, &QPushButton::clicked, this, &MainWindow::togglePause);
    connect(m_stopButton, &QPushButton::clicked, this, &MainWindow::stopSession);
    connect(m_acknowledgeButton, &QPushButton::clicked, this, &MainWindow::acknowledge);
    layout->addWidget(controlsRow);

    m_messageLabel = new QLabel(central);
    m_messageLabel->setObjectName(QStringLiteral("messageLabel"));
    m_messageLabel->setWordWrap(true);
    m_messageLabel->setContentsMargins(10, 2, 10, 2);
    m_messageLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_messageLabel);

    // Centre: the pages (or the logged-off page) above this session's safety events.
    m_splitter = new QSplitter(Qt::Vertical, central);
    m_splitter->setObjectName(QStringLiteral("centreSplitter"));
    m_centre = new QStackedWidget(m_splitter);
    m_centre->setObjectName(QStringLiteral("centreStack"));
    m_tabs = new QTabWidget(m_centre);
    m_tabs->setObjectName(QStringLiteral("pageTabs"));
    m_tabs->setDocumentMode(true);
    m_loggedOffPage = new QWidget(m_centre);
    m_loggedOffPage->setObjectName(QStringLiteral("loggedOffPage"));
    auto* off = new QVBoxLayout(m_loggedOffPage);
    off->addStretch(1);
    m_loggedOffLabel = new QLabel(m_loggedOffPage);
    m_loggedOffLabel->setAlignment(Qt::AlignCenter);
    m_loggedOffLabel->setWordWrap(true);
    off->addWidget(m_loggedOffLabel);
    m_logInButton = new QPushButton(m_loggedOffPage);
    m_logInButton->setObjectName(QStringLiteral("logInButton"));
    connect(m_logInButton, &QPushButton::clicked, this, &MainWindow::showLogin);
    off->addWidget(m_logInButton, 0, Qt::AlignHCenter);
    off->addStretch(2);
    m_centre->addWidget(m_tabs);
    m_centre->addWidget(m_loggedOffPage);
    m_splitter->addWidget(m_centre);

    auto* eventsBox = new QWidget(m_splitter);
    auto* eventsLayout = new QVBoxLayout(eventsBox);
    eventsLayout->setContentsMargins(8, 2, 8, 4);
    m_eventsTitle = new QLabel(eventsBox);
    m_eventsTitle->setObjectName(QStringLiteral("safetyEventsTitle"));
    m_events = new QTreeWidget(eventsBox);
    m_events->setObjectName(QStringLiteral("safetyEvents"));
    m_events->setColumnCount(3);
    m_events->setRootIsDecorated(false);
    m_events->setUniformRowHeights(true);
    m_events->header()->setStretchLastSection(true);
    m_events->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_events->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_eventsTitle->setBuddy(m_events);
    eventsLayout->addWidget(m_eventsTitle);
    eventsLayout->addWidget(m_events);
    m_splitter->addWidget(eventsBox);
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 0);
    m_events->setMinimumHeight(m_events->fontMetrics().height() * 2);  // header and a row at least
    // The events start a few rows high (the plots above need the height on a 768-line screen);
    // a drag on the handle makes them taller.
    m_splitter->setSizes(
        {m_events->fontMetrics().height() * 40, m_events->fontMetrics().height() * 4});
    layout->addWidget(m_splitter, 1);
    setCentralWidget(central);

    // Emergency stop from anywhere in the window; Ctrl+Space also from this window's dialogs.
    auto* escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    escape->setContext(Qt::WindowShortcut);
    connect(escape, &QShortcut::activated, this, &MainWindow::emergencyStop);
    auto* ctrlSpace = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space), this);
    ctrlSpace->setContext(Qt::ApplicationShortcut);
    connect(ctrlSpace, &QShortcut::activated, this, &MainWindow::emergencyStop);
    auto* pause = new QShortcut(QKeySequence(Qt::Key_F6), this);
    pause->setContext(Qt::WindowShortcut);
    connect(pause, &QShortcut::activated, this, &MainWindow::togglePause);
    auto* stop = new QShortcut(QKeySequence(Qt::Key_F8), this);
    stop->setContext(Qt::WindowShortcut);
    connect(stop, &QShortcut::activated, this, &MainWindow::stopSession);

    setTabOrder(m_emergencyButton, m_pauseButton);
    setTabOrder(m_pauseButton, m_stopButton);
    setTabOrder(m_stopButton, m_acknowledgeButton);
    setTabOrder(m_acknowledgeButton, m_tabs);
    setTabOrder(m_tabs, m_events);
    setTabOrder(m_events, m_calibrateButton);
    setTabOrder(m_calibrateButton, m_settingsButton);
    setTabOrder(m_settingsButton, m_logOffButton);

    const QFontMetrics fm(font());
    resize(fm.averageCharWidth() * 180, fm.height() * 52);
}

void MainWindow::buildPages() {
    AppContext& ctx = m_context;
    auto loggedIn = [&ctx] { return ctx.user().has_value(); };

    // Session: setup on the left, progress and live plots on the right.
    auto* sessionPage = new QSplitter(Qt::Horizontal);
    sessionPage->setObjectName(QStringLiteral("sessionPage"));
    sessionPage->setChildrenCollapsible(false);
    auto* setup = new SessionSetupPage(ctx, sessionPage);
    setup->setObjectName(QStringLiteral("sessionSetupPage"));
    auto* right = new QWidget(sessionPage);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* progress = new SessionProgressPanel(ctx, right);
    progress->setObjectName(QStringLiteral("sessionProgressPanel"));
    auto* plots = new PlotPanel(ctx, right);
    plots->setObjectName(QStringLiteral("plotPanel"));
    rightLayout->addWidget(progress);
    rightLayout->addWidget(plots, 1);
    sessionPage->addWidget(setup);
    sessionPage->addWidget(right);
    sessionPage->setStretchFactor(0, 2);
    sessionPage->setStretchFactor(1, 3);
    m_pages.push_back({sessionPage, [] { return tr("&Session"); }, loggedIn});

    // Engineering (engineers): gains, and the controller's internals live.
    auto* engineering = new QSplitter(Qt::Horizontal);
    engineering->setObjectName(QStringLiteral("engineeringPage"));
    engineering->setChildrenCollapsible(false);
    auto* tuning = new TuningPanel(ctx, engineering);
    tuning->setObjectName(QStringLiteral("tuningPanel"));
    auto* internals = new ControllerInternalsView(ctx, engineering);
    internals->setObjectName(QStringLiteral("controllerInternalsView"));
    engineering->addWidget(tuning);
    engineering->addWidget(internals);
    m_pages.push_back({engineering, [] { return tr("&Engineering"); },
                       [&ctx] { return ctx.can(Role::Engineer); }});

    // Commissioning (engineers): identification, tuning with margins, gain sets, what-if.
    auto* commissioning = new CommissioningPage(ctx);
    commissioning->setObjectName(QStringLiteral("commissioningPage"));
    m_pages.push_back({commissioning, [] { return tr("&Commissioning"); },
                       [&ctx] { return ctx.can(Role::Engineer); }});

    // Training: only on a simulated joint.
    auto* training = new TrainingPanel(ctx);
    training->setObjectName(QStringLiteral("trainingPage"));
    m_pages.push_back({training, [] { return tr("&Training"); },
                       [&ctx] { return ctx.user().has_value() && ctx.factory().isSimulation(); }});

    auto* patients = new PatientsPage(ctx);
    patients->setObjectName(QStringLiteral("patientsPage"));
    m_pages.push_back({patients, [] { return tr("&Patients"); }, loggedIn});

    auto* sessions = new SessionsPage(ctx);
    sessions->setObjectName(QStringLiteral("sessionsPage"));
    m_pages.push_back({sessions, [] { return tr("&History"); }, loggedIn});

    auto* users = new UsersPage(ctx);
    users->setObjectName(QStringLiteral("usersPage"));
    m_pages.push_back(
        {users, [] { return tr("&Users"); }, [&ctx] { return ctx.can(Role::Administrator); }});

    auto* audit = new AuditPage(ctx);
    audit->setObjectName(QStringLiteral("auditPage"));
    m_pages.push_back(
        {audit, [] { return tr("Au&dit"); }, [&ctx] { return ctx.can(Role::Engineer); }});

    for (const PageEntry& entry : m_pages) {
        entry.widget->setParent(m_pageStash.get());
    }
}

void MainWindow::retranslateUi() {
    const bool simulation = m_context.factory().isSimulation();
    setWindowTitle(simulation ? tr("SoftCPM — SIMULATION")
                              : tr("SoftCPM — %1").arg(m_context.factory().deviceName()));
    m_banner->setText(tr("SIMULATION — no machine and no patient are connected"));
    m_banner->setAccessibleName(tr("Simulation mode"));
    m_banner->setAccessibleDescription(
        tr("The joint is simulated; no machine and no patient are connected."));

    m_emergencyButton->setText(tr("EMERGENCY STOP  (Esc)"));
    m_emergencyButton->setAccessibleName(tr("Emergency stop"));
    m_emergencyButton->setAccessibleDescription(
        tr("Stops the machine at once and holds the joint where it is. Shortcuts: Escape, or "
           "Ctrl+Space from any dialog."));
    m_emergencyButton->setToolTip(
        tr("Stop at once, holding the joint (Esc; Ctrl+Space also in dialogs)"));
    m_stopButton->setText(tr("Stop (F8)"));
    m_stopButton->setAccessibleName(tr("Stop session"));
    m_stopButton->setToolTip(tr("Finish the session in order: back to rest, pressures down (F8)"));
    m_acknowledgeButton->setText(tr("&Acknowledge"));
    m_acknowledgeButton->setAccessibleName(tr("Acknowledge safe stop"));
    m_acknowledgeButton->setToolTip(tr("Confirm the safe stop and return to Idle"));
    m_pauseButton->setAccessibleName(tr("Pause or resume"));
    m_pauseButton->setToolTip(tr("Hold the motion where it is, or continue it (F6)"));

    m_settingsAction->setText(tr("Setti&ngs…"));
    m_settingsAction->setToolTip(tr("Language, records, device and security settings"));
    m_calibrateAction->setText(tr("&Calibrate…"));
    m_calibrateAction->setToolTip(tr("Two-point calibration of the angle and pressure channels"));
    m_logOffAction->setText(tr("Log &off"));
    m_settingsButton->setAccessibleName(tr("Settings"));
    m_calibrateButton->setAccessibleName(tr("Calibrate"));
    m_logOffButton->setText(tr("Log &off"));
    m_logOffButton->setAccessibleName(tr("Log off"));
    m_logOffButton->setToolTip(tr("Log off (Ctrl+L)"));

    m_loggedOffLabel->setText(tr("Nobody is logged in. Log in to set up and run sessions."));
    m_logInButton->setText(tr("&Log in…"));
    m_logInButton->setAccessibleName(tr("Log in"));

    m_eventsTitle->setText(tr("Safety e&vents of this session"));
    m_events->setHeaderLabels({tr("Time (s)"), tr("Event"), tr("Detail")});
    m_events->setAccessibleName(tr("Safety events of this session"));
    m_tabs->setAccessibleName(tr("Pages"));

    m_stateLabel->setAccessibleName(tr("Session state"));
    m_deviceLabel->setAccessibleName(tr("Device"));
    m_healthLabel->setAccessibleName(tr("Connection health"));
    m_rateLabel->setAccessibleName(tr("Loop rate"));
    m_latencyLabel->setAccessibleName(tr("Latency p99"));
    m_overrunsLabel->setAccessibleName(tr("Overruns"));
    m_userLabel->setAccessibleName(tr("Logged-in user"));
    m_messageLabel->setAccessibleName(tr("Message"));

    for (int i = 0; i < m_tabs->count(); ++i) {
        for (const PageEntry& entry : m_pages) {
            if (entry.widget == m_tabs->widget(i)) {
                m_tabs->setTabText(i, entry.title());
            }
        }
    }
    updateControls();
    updateStatus();
    onUserChanged();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::onUserChanged() {
    const std::optional<User>& user = m_context.user();
    const HostPhase phase = m_context.session().phase();
    if (!user && phase != HostPhase::Running && phase != HostPhase::Preparing) {
        m_events->clear();  // the last session's events are not for the next user
    }
    m_userLabel->setText(
        user ? tr("%1 (%2)").arg(user->fullName.isEmpty() ? user->login : user->fullName,
                                 user->login)
             : tr("Not logged in"));
    applyRoleGates();
}

void MainWindow::applyRoleGates() {
    const bool loggedIn = m_context.user().has_value();
    QWidget* current = m_tabs->currentWidget();
    m_tabs->blockSignals(true);
    while (m_tabs->count() > 0) {
        m_tabs->removeTab(0);
    }
    for (const PageEntry& entry : m_pages) {
        if (entry.allowed()) {
            m_tabs->addTab(entry.widget, entry.title());
        } else {
            entry.widget->setParent(m_pageStash.get());  // removed from the window entirely
        }
    }
    if (current != nullptr && m_tabs->indexOf(current) >= 0) {
        m_tabs->setCurrentWidget(current);
    }
    m_tabs->blockSignals(false);
    m_centre->setCurrentWidget(loggedIn ? static_cast<QWidget*>(m_tabs) : m_loggedOffPage);

    const bool engineer = m_context.can(Role::Engineer);
    if (engineer) {
        addAction(m_calibrateAction);
    } else {
        removeAction(m_calibrateAction);
    }
    m_calibrateAction->setEnabled(engineer);
    m_calibrateButton->setVisible(engineer);
    if (loggedIn) {
        addAction(m_settingsAction);
        addAction(m_logOffAction);
    } else {
        removeAction(m_settingsAction);
        removeAction(m_logOffAction);
    }
    m_settingsAction->setEnabled(loggedIn);
    m_settingsButton->setVisible(loggedIn);
    m_logOffAction->setEnabled(loggedIn);
    m_logOffButton->setVisible(loggedIn);
}

QStringList MainWindow::pageTitles() const {
    QStringList titles;
    if (m_centre->currentWidget() != m_tabs) {
        return titles;
    }
    for (int i = 0; i < m_tabs->count(); ++i) {
        titles << m_tabs->tabText(i).remove(QLatin1Char('&'));
    }
    return titles;
}

bool MainWindow::showPage(const QString& objectName) {
    QWidget* widget = page(objectName);
    if (widget == nullptr) {
        return false;
    }
    m_tabs->setCurrentWidget(widget);
    return true;
}

QWidget* MainWindow::page(const QString& objectName) const {
    if (m_centre->currentWidget() != m_tabs) {
        return nullptr;
    }
    for (int i = 0; i < m_tabs->count(); ++i) {
        if (m_tabs->widget(i)->objectName() == objectName) {
            return m_tabs->widget(i);
        }
    }
    return nullptr;
}

QAction* MainWindow::calibrateAction() const {
    return m_context.can(Role::Engineer) ? m_calibrateAction : nullptr;
}

int MainWindow::safetyEventCount() const { return m_events->topLevelItemCount(); }

QString MainWindow::message() const { return m_messageText; }

void MainWindow::setMessage(const QString& text, bool alarm) {
    m_messageText = text;
    m_messageAlarm = alarm;
    m_messageLabel->setText(text);
    m_messageLabel->setStyleSheet(alarm ? QStringLiteral("QLabel { color: #B71C1C; font-weight: "
                                                         "bold; }")
                                        : QString());
}

void MainWindow::emergencyStop() {
    SessionHost& host = m_context.session();
    if (host.phase() != HostPhase::Running) {
        return;  // nothing drives the joint
    }
    if (!host.emergencyStop()) {
        setMessage(tr("The emergency stop could not be queued: the engine is not running."), true);
        return;
    }
    setMessage(tr("EMERGENCY STOP: the joint is held where it is. Acknowledge to continue."), true);
}

void MainWindow::togglePause() {
    SessionHost& host = m_context.session();
    if (host.phase() != HostPhase::Running) {
        return;
    }
    if (host.state() == SessionState::Paused) {
        host.resume();
    } else if (host.state() == SessionState::Running || host.state() == SessionState::Approach) {
        host.pause();
    }
}

void MainWindow::stopSession() {
    if (m_context.session().phase() == HostPhase::Running) {
        m_context.session().stop();
    }
}

void MainWindow::acknowledge() {
    if (m_context.session().acknowledge()) {
        setMessage(tr("Safe stop acknowledged."));
    }
}

void MainWindow::openSettings() {
    if (!m_context.user()) {
        return;
    }
    if (m_settingsDialog) {
        m_settingsDialog->raise();
        m_settingsDialog->activateWindow();
        return;
    }
    auto* dialog = new SettingsDialog(m_context, m_languages, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::finished, this, &MainWindow::onDeviceMaybeChanged);
    m_settingsDialog = dialog;
    dialog->open();
}

void MainWindow::openCalibration() {
    if (!m_context.can(Role::Engineer)) {
        return;
    }
    const HostPhase phase = m_context.session().phase();
    if (phase == HostPhase::Running || phase == HostPhase::Preparing) {
        setMessage(tr("Calibration needs the machine: stop the session first."), true);
        return;
    }
    if (m_calibrationWizard) {
        m_calibrationWizard->raise();
        m_calibrationWizard->activateWindow();
        return;
    }
    auto* wizard = new CalibrationWizard(m_context, this);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    m_calibrationWizard = wizard;
    wizard->open();
}

void MainWindow::onDeviceMaybeChanged() {
    m_banner->setVisible(m_context.factory().isSimulation());
    m_context.reloadIdentifiedModel();  // the model of the machine now chosen
    retranslateUi();  // title, device label, role gates (the Training page follows the device)
}

void MainWindow::showLogin() {
    if (m_context.records() == nullptr) {
        setMessage(tr("No records database is open: nobody can log in."), true);
        return;
    }
    if (m_loginDialog) {
        m_loginDialog->raise();
        m_loginDialog->activateWindow();
        return;
    }
    auto* dialog = new LoginDialog(*m_context.records(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        if (dialog->user()) {
            m_context.setUser(dialog->user());
        }
    });
    m_loginDialog = dialog;
    dialog->open();
}

bool MainWindow::logOff() {
    const HostPhase phase = m_context.session().phase();
    if (phase == HostPhase::Running || phase == HostPhase::Preparing) {
        setMessage(tr("A session is running: stop it before logging off."), true);
        return false;
    }
    m_context.setUser(std::nullopt);
    setMessage(tr("Logged off."));
    return true;
}

void MainWindow::updateControls() {
    const SessionHost& host = m_context.session();
    const bool running = host.phase() == HostPhase::Running;
    const SessionState state = host.state();
    const bool paused = running && state == SessionState::Paused;
    m_pauseButton->setText(paused ? tr("Resume (F6)") : tr("Pause (F6)"));
    m_pauseButton->setEnabled(
        running && (paused || state == SessionState::Running || state == SessionState::Approach));
    m_stopButton->setEnabled(running &&
                             (state == SessionState::Checks || state == SessionState::Approach ||
                              state == SessionState::Running || state == SessionState::Paused));
    m_acknowledgeButton->setEnabled(running && state == SessionState::SafeStop);
}

void MainWindow::updateStatus() {
    const SessionHost& host = m_context.session();
    const HostPhase phase = host.phase();
    const SessionState state = host.state();
    QString text;
    const char* background = "#ECEFF1";
    const char* foreground = "#263238";
    if (phase == HostPhase::Preparing) {
        text = tr("Preparing…");
    } else if (phase == HostPhase::Idle) {
        text = tr("Idle");
    } else {
        text = stateText(state);
        if (state == SessionState::SafeStop) {
            background = "#C62828";
            foreground = "white";
        } else if (state == SessionState::Paused) {
            background = "#FFB300";
            foreground = "#1A1A1A";
        } else if (state == SessionState::Running || state == SessionState::Approach ||
                   state == SessionState::Checks) {
            background = "#2E7D32";
            foreground = "white";
        }
    }
    m_stateLabel->setText(tr("State: %1").arg(text));
    setStyleIfChanged(m_stateLabel, badgeStyle(background, foreground));

    m_deviceLabel->setText(tr("Device: %1").arg(host.deviceName()));
    setStyleIfChanged(m_deviceLabel,
                      host.isSimulation() ? badgeStyle("#FFB300", "#1A1A1A") : QString());

    const EngineStats stats = host.stats();
    if (phase != HostPhase::Running) {
        m_healthLabel->setText(tr("Connection: —"));
        setStyleIfChanged(m_healthLabel, QString());
        m_rateLabel->setText(tr("Loop: —"));
        m_latencyLabel->setText(tr("Latency p99: —"));
        m_overrunsLabel->setText(tr("Overruns: —"));
        return;
    }
    if (stats.readErrors == 0 && stats.writeErrors == 0) {
        m_healthLabel->setText(tr("Connection: OK"));
        setStyleIfChanged(m_healthLabel, badgeStyle("#2E7D32", "white"));
    } else {
        m_healthLabel->setText(tr("Connection: %1 read errors, %2 write errors")
                                   .arg(stats.readErrors)
                                   .arg(stats.writeErrors));
        setStyleIfChanged(m_healthLabel, badgeStyle("#C62828", "white"));
    }
    if (m_rateClock.isValid() && m_rateClock.elapsed() >= kStatusRefreshMs) {
        const double seconds = static_cast<double>(m_rateClock.nsecsElapsed()) * 1e-9;
        m_loopRateHz =
            static_cast<double>(stats.ticks - std::min(stats.ticks, m_rateTicks)) / seconds;
        m_rateTicks = stats.ticks;
        m_rateClock.restart();
    }
    if (m_context.session().isLockStep()) {
        // Virtual time: no real tick rate and no wake-up latency to show.
        m_rateLabel->setText(tr("Loop: virtual time"));
        m_latencyLabel->setText(tr("Latency p99: — (virtual time)"));
    } else {
        m_rateLabel->setText(tr("Loop: %1 ticks/s").arg(number(m_loopRateHz, 0)));
        m_latencyLabel->setText(tr("Latency p99: %1 µs").arg(number(stats.latencyP99Us, 0)));
    }
    m_overrunsLabel->setText(tr("Overruns: %1").arg(stats.overruns));
    setStyleIfChanged(m_overrunsLabel,
                      stats.overruns > 0 ? badgeStyle("#FFB300", "#1A1A1A") : QString());
}

void MainWindow::addSafetyEvent(const SessionEvent& event) {
    QString what;
    QString detail;
    switch (event.kind) {
        case EventKind::Fault:
            what = event.fault == FaultKind::EmergencyStop ? tr("Emergency stop") : tr("Fault");
            detail = faultText(event.fault);
            if (event.fault != FaultKind::EmergencyStop) {
                setMessage(tr("SAFE STOP: %1. The joint is held where it is; find the cause, "
                              "then acknowledge.")
                               .arg(detail),
                           true);
            }
            if (const std::string words = faultDetailText(event.fault, event.detail);
                !words.empty()) {
                detail += QStringLiteral(": ") + QString::fromStdString(words);
            }
            if (std::isfinite(event.value) && event.fault != FaultKind::EmergencyStop) {
                detail +=
                    tr(" (value %1, limit %2)").arg(number(event.value, 3), number(event.limit, 3));
            }
            break;
        case EventKind::Acknowledged:
            what = tr("Acknowledged");
            break;
        case EventKind::Paused:
            what = tr("Paused");
            break;
        case EventKind::Resumed:
            what = tr("Resumed");
            break;
        case EventKind::PatientStop:
            what = tr("Patient stop");
            detail = tr("the patient pressed the stop button");
            break;
        case EventKind::ReverseOnLoad:
            what = tr("Reverse on load");
            detail = tr("resisting torque %1 N·m").arg(number(event.value, 2));
            break;
        case EventKind::ReverseOnLoadLimit:
            what = tr("Paused: patient resisting");
            detail = tr("reversal %1 of at most %2 in a short time")
                         .arg(number(event.value, 0), number(event.limit, 0));
            setMessage(tr("PAUSED: the patient keeps resisting the motion (reverse-on-load "
                          "%1 times in a short time). Check on the patient, then resume, "
                          "change the range, or stop.")
                           .arg(number(event.value, 0)),
                       true);
            break;
        case EventKind::RunCapReached:
            what = tr("Time limit");
            detail = tr("the session ran out of its time limit");
            setMessage(tr("STOPPED: the session did not end within its time limit."), true);
            break;
        case EventKind::ComfortZoneEntered:
            what = tr("Comfort zone");
            detail = tr("range narrowed for the next cycles");
            break;
        case EventKind::ParameterChanged: {
            what = tr("Parameter changed");
            const Controller* controller = m_context.session().controller();
            const QString name =
                controller != nullptr && event.channel < controller->parameterSpecs().size()
                    ? QString::fromStdString(controller->parameterSpecs()[event.channel].name)
                    : QString::number(event.channel);
            detail = tr("%1 = %2").arg(name, number(event.value, 4));
            break;
        }
        case EventKind::SessionConfigChanged:
            what = tr("Parameter changed");
            detail = tr("session settings");
            break;
        case EventKind::StateChanged:
        case EventKind::CommandRefused:
        case EventKind::ModeEntered:
        case EventKind::ModeLeft:
            return;  // not safety events: the state is in the status row
    }
    auto* item = new QTreeWidgetItem({number(event.timeS, 3), what, detail});
    if (event.kind == EventKind::Fault) {
        for (int c = 0; c < 3; ++c) {
            item->setForeground(c, QColor(0xB7, 0x1C, 0x1C));
        }
    }
    m_events->addTopLevelItem(item);
    m_events->scrollToItem(item);
}

void MainWindow::addSafetyNote(const QString& what, const QString& detail) {
    auto* item = new QTreeWidgetItem({number(m_context.session().elapsedS(), 3), what, detail});
    for (int c = 0; c < 3; ++c) {
        item->setForeground(c, QColor(0xB7, 0x1C, 0x1C));
    }
    m_events->addTopLevelItem(item);
    m_events->scrollToItem(item);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    const HostPhase phase = m_context.session().phase();
    if (phase == HostPhase::Running || phase == HostPhase::Preparing) {
        const auto answer = QMessageBox::question(
            this, tr("Session running"),
            tr("A session is running. Quitting stops it at once and holds the joint where it "
               "is. Quit anyway?"),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        m_context.session().emergencyStop();  // the host closes the record when it goes
    }
    event->accept();
}

}  // namespace softcpm
