#include "ui/InactivityWatcher.h"

#include <QCoreApplication>
#include <QEvent>
#include <algorithm>

#include "ui/AppContext.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

bool isUserInput(QEvent::Type type) {
    switch (type) {
        case QEvent::KeyPress:
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::TouchBegin:
        case QEvent::TouchUpdate:
        case QEvent::TabletPress:
            return true;
        default:
            return false;
    }
}

bool sessionBusy(const SessionHost& host) {
    return host.phase() == HostPhase::Preparing || host.phase() == HostPhase::Running;
}

}  // namespace

InactivityWatcher::InactivityWatcher(AppContext& context, QObject* parent)
    : QObject(parent), m_context(context) {
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &InactivityWatcher::onTimeout);
    connect(&m_context, &AppContext::userChanged, this, [this] {
        m_pending = false;
        restart();
    });
    connect(&m_context.session(), &SessionHost::ended, this, &InactivityWatcher::onSessionEnded);
    QCoreApplication::instance()->installEventFilter(this);
    restart();
}

InactivityWatcher::~InactivityWatcher() {
    if (QCoreApplication::instance() != nullptr) {
        QCoreApplication::instance()->removeEventFilter(this);
    }
}

void InactivityWatcher::setTimeoutOverrideMs(int ms) {
    m_overrideMs = ms < 0 ? -1 : ms;
    restart();
}

int InactivityWatcher::timeoutMs() const {
    if (m_overrideMs >= 0) {
        return m_overrideMs;
    }
    bool ok = false;
    const int minutes = m_context.settings()
                            .value(QStringLiteral("security/auto_logoff_minutes"), kDefaultMinutes)
                            .toInt(&ok);
    if (!ok || minutes < 0) {
        return kDefaultMinutes * 60 * 1000;
    }
    return std::min(minutes, 24 * 60) * 60 * 1000;
}

bool InactivityWatcher::eventFilter(QObject* watched, QEvent* event) {
    // Cheap on purpose: this sees every event of the application.
    if (isUserInput(event->type()) && m_context.user().has_value() && !m_pending) {
        m_timer.start();
    }
    return QObject::eventFilter(watched, event);
}

void InactivityWatcher::restart() {
    m_timer.stop();
    const int ms = timeoutMs();
    if (ms > 0 && m_context.user().has_value()) {
        m_timer.setInterval(ms);
        m_timer.start();
    }
}

void InactivityWatcher::onTimeout() {
    if (!m_context.user().has_value()) {
        return;
    }
    if (sessionBusy(m_context.session())) {
        m_pending = true;  // never leave a running session without its operator's login
        return;
    }
    m_context.setUser(std::nullopt);
    emit loggedOff();
}

void InactivityWatcher::onSessionEnded() {
    if (m_pending) {
        m_pending = false;
        onTimeout();
    }
}

}  // namespace softcpm
