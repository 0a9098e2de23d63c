#pragma once
/// @file InactivityWatcher.h
/// Automatic log-off after inactivity (issue 5, part 3): an application-wide event filter
/// restarts a timer on every keyboard, mouse, wheel or touch input; when it runs out the user
/// is logged off. Never while a session is running: then at the session's end. The delay is
/// QSettings "security/auto_logoff_minutes" (default 15, 0 = never), read again at every
/// login.
///
/// GUI thread only.

#include <QObject>
#include <QTimer>

class QEvent;

namespace softcpm {

class AppContext;

class InactivityWatcher final : public QObject {
    Q_OBJECT

public:
    static constexpr int kDefaultMinutes = 15;

    /// Watches the whole application's input for @p context's user. GUI thread.
    explicit InactivityWatcher(AppContext& context, QObject* parent = nullptr);
    ~InactivityWatcher() override;

    /// The delay in ms from now on, overriding the setting (tests; 0 = never). -1 goes back to
    /// the setting. GUI thread.
    void setTimeoutOverrideMs(int ms);
    /// The delay in effect, ms (0 = never). GUI thread.
    int timeoutMs() const;
    /// True when the delay ran out during a session: the log-off waits for its end.
    bool isLogoffPending() const { return m_pending; }

signals:
    /// The user was logged off for inactivity.
    void loggedOff();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void restart();
    void onTimeout();
    void onSessionEnded();

    AppContext& m_context;
    QTimer m_timer;
    int m_overrideMs = -1;
    bool m_pending = false;
};

}  // namespace softcpm
