#pragma once
/// @file MainWindow.h
/// The application shell: what is always visible (simulation banner, status row, emergency
/// stop, pause/resume, stop, acknowledge, this session's safety events, the user and log off)
/// and, in the centre, the pages each role may use. Pages are removed, not merely disabled,
/// for a role that may not use them, and come back when such a user logs in.
///
/// Keyboard: Esc or Ctrl+Space = EMERGENCY STOP (Ctrl+Space also while a dialog of this
/// window is open), F6 = pause / resume, F8 = stop, Ctrl+L = log off.
///
/// GUI thread only.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/SafetyTypes.h"
#include "ui/records/RecordTypes.h"

class QAction;
class QCloseEvent;
class QEvent;
class QLabel;
class QPushButton;
class QSplitter;
class QStackedWidget;
class QTabWidget;
class QToolButton;
class QTreeWidget;

namespace softcpm {

class AppContext;
class LanguageManager;

class MainWindow final : public QMainWindow {
    Q_OBJECT

public:
    /// Builds the shell around @p context (records, user, session host, rig factory) and
    /// @p languages (the settings dialog switches the language). Shows the logged-off page
    /// until a user logs in. GUI thread.
    MainWindow(AppContext& context, LanguageManager& languages, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens the login dialog (non-modal to the event loop: returns at once). GUI thread.
    void showLogin();
    /// Logs the user off; refused (false, with a message) while a session runs. GUI thread.
    bool logOff();

    /// Titles of the pages the present user sees, in tab order (tests, screenshots).
    QStringList pageTitles() const;
    /// Shows the page with this objectName ("sessionPage", "engineeringPage",
    /// "commissioningPage", "trainingPage", "patientsPage", "sessionsPage", "usersPage",
    /// "auditPage"); false when not present.
    bool showPage(const QString& objectName);
    /// The page widget with this objectName when the present user sees it, else nullptr.
    QWidget* page(const QString& objectName) const;
    /// The Calibrate… action when the present user may calibrate, else nullptr.
    QAction* calibrateAction() const;
    /// Number of rows in the safety event list.
    int safetyEventCount() const;
    /// The message line under the controls (errors, recording failures).
    QString message() const;

public slots:
    void emergencyStop();
    void togglePause();
    void stopSession();
    void acknowledge();
    void openSettings();
    void openCalibration();

protected:
    void changeEvent(QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    struct PageEntry {
        QWidget* widget = nullptr;
        std::function<QString()> title;
        std::function<bool()> allowed;
    };

    void buildUi();
    void buildPages();
    void retranslateUi();
    void applyRoleGates();
    void updateStatus();
    void updateControls();
    void addSafetyEvent(const SessionEvent& event);
    void addSafetyNote(const QString& what, const QString& detail);
    void setMessage(const QString& text, bool alarm = false);
    void onUserChanged();
    void onDeviceMaybeChanged();

    AppContext& m_context;
    LanguageManager& m_languages;
    std::vector<PageEntry> m_pages;
    std::unique_ptr<QWidget> m_pageStash;  // pages the present user may not see (not children)
    QTimer m_statusTimer;
    QElapsedTimer m_rateClock;
    std::uint64_t m_rateTicks = 0;
    double m_loopRateHz = 0.0;

    QLabel* m_banner = nullptr;
    QLabel* m_stateLabel = nullptr;
    QLabel* m_deviceLabel = nullptr;
    QLabel* m_healthLabel = nullptr;
    QLabel* m_rateLabel = nullptr;
    QLabel* m_latencyLabel = nullptr;
    QLabel* m_overrunsLabel = nullptr;
    QLabel* m_userLabel = nullptr;
    QToolButton* m_settingsButton = nullptr;
    QToolButton* m_calibrateButton = nullptr;
    QPushButton* m_logOffButton = nullptr;
    QPushButton* m_emergencyButton = nullptr;
    QPushButton* m_pauseButton = nullptr;
    QPushButton* m_stopButton = nullptr;
    QPushButton* m_acknowledgeButton = nullptr;
    QLabel* m_messageLabel = nullptr;
    QLabel* m_eventsTitle = nullptr;
    QTreeWidget* m_events = nullptr;
    QStackedWidget* m_centre = nullptr;
    QWidget* m_loggedOffPage = nullptr;
    QLabel* m_loggedOffLabel = nullptr;
    QPushButton* m_logInButton = nullptr;
    QSplitter* m_splitter = nullptr;
    QTabWidget* m_tabs = nullptr;
    QAction* m_settingsAction = nullptr;
    QAction* m_calibrateAction = nullptr;
    QAction* m_logOffAction = nullptr;
    QPointer<QDialog> m_loginDialog;
    QPointer<QDialog> m_settingsDialog;
    QPointer<QDialog> m_calibrationWizard;
    QString m_messageText;
    bool m_messageAlarm = false;
};

}  // namespace softcpm
