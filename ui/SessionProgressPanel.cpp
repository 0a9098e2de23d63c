#include "ui/SessionProgressPanel.h"

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/AppContext.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

QString degText(double value) {
    return SessionProgressPanel::tr("%1°").arg(QLocale().toString(value, 'f', 1));
}

/// "12:05" or "1:02:03".
QString clock(double seconds) {
    const auto total = static_cast<long long>(std::floor(std::max(0.0, seconds)));
    const long long h = total / 3600;
    const long long m = (total % 3600) / 60;
    const long long s = total % 60;
    if (h > 0) {
        return QStringLiteral("%1:%2:%3")
            .arg(h)
            .arg(m, 2, 10, QLatin1Char('0'))
            .arg(s, 2, 10, QLatin1Char('0'));
    }
    return QStringLiteral("%1:%2").arg(m).arg(s, 2, 10, QLatin1Char('0'));
}

QLabel* valueLabel(const QString& name) {
    auto* label = new QLabel();
    label->setObjectName(name);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont f = label->font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.15);
    label->setFont(f);
    return label;
}

}  // namespace

QString SessionProgressPanel::stateName(SessionState state) {
    switch (state) {
        case SessionState::Idle:
            return tr("Idle");
        case SessionState::Checks:
            return tr("Pre-start checks");
        case SessionState::Approach:
            return tr("Moving to the start");
        case SessionState::Running:
            return tr("Running");
        case SessionState::Paused:
            return tr("Paused");
        case SessionState::Finishing:
            return tr("Finishing");
        case SessionState::Done:
            return tr("Done");
        case SessionState::SafeStop:
            return tr("Safe stop");
    }
    return tr("Unknown");
}

SessionProgressPanel::SessionProgressPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), m_ctx(context) {
    m_title = new QLabel();
    QFont titleFont = m_title->font();
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    m_stateLabel = new QLabel();
    m_state = valueLabel(QStringLiteral("progressState"));
    m_elapsedLabel = new QLabel();
    m_elapsed = valueLabel(QStringLiteral("progressElapsed"));
    m_remainingLabel = new QLabel();
    m_remaining = valueLabel(QStringLiteral("progressRemaining"));
    m_cyclesLabel = new QLabel();
    m_cycles = valueLabel(QStringLiteral("progressCycles"));
    m_rangeLabel = new QLabel();
    m_range = valueLabel(QStringLiteral("progressRange"));
    m_range->setWordWrap(true);
    m_progress = new QProgressBar();
    m_progress->setObjectName(QStringLiteral("progressBar"));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);

    // Two columns of rows: the plots below need the height on a 768-line screen.
    auto* grid = new QGridLayout();
    int index = 0;
    for (auto [label, value] : {std::pair{m_stateLabel, m_state},
                                {m_elapsedLabel, m_elapsed},
                                {m_remainingLabel, m_remaining},
                                {m_cyclesLabel, m_cycles},
                                {m_rangeLabel, m_range}}) {
        label->setBuddy(value);
        const int row = index < 3 ? index : index - 3;
        const int column = index < 3 ? 0 : 3;
        grid->addWidget(label, row, column);
        grid->addWidget(value, row, column + 1);
        ++index;
    }
    grid->setColumnMinimumWidth(2, fontMetrics().horizontalAdvance(QLatin1Char('M')) * 2);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(4, 2);
    auto* layout = new QVBoxLayout(this);
    auto* titleRow = new QHBoxLayout();
    titleRow->addWidget(m_title);
    titleRow->addWidget(m_progress, 1);  // beside the title: one line less above the plots
    layout->addLayout(titleRow);
    layout->addLayout(grid);
    layout->addStretch(1);

    SessionHost& host = m_ctx.session();
    connect(&host, &SessionHost::preparing, this, &SessionProgressPanel::onStarted);
    connect(&host, &SessionHost::started, this, &SessionProgressPanel::onStarted);
    connect(&host, &SessionHost::frame, this, &SessionProgressPanel::refresh);
    connect(&host, &SessionHost::stateChanged, this, &SessionProgressPanel::refresh);
    connect(&host, &SessionHost::ended, this, &SessionProgressPanel::refresh);
    if (host.phase() != HostPhase::Idle) {
        onStarted();
    }
    retranslateUi();
}

void SessionProgressPanel::onStarted() {
    m_planned = MotionPreview::plan(m_ctx.session().request().session);
    m_havePlan = true;
    m_sawRunning = false;
    m_pausedS = 0.0;
    m_lastElapsedS = 0.0;
    refresh();
}

void SessionProgressPanel::retranslateUi() {
    m_title->setText(tr("Session progress"));
    m_stateLabel->setText(tr("State:"));
    m_elapsedLabel->setText(tr("Elapsed:"));
    m_remainingLabel->setText(tr("Remaining:"));
    m_cyclesLabel->setText(tr("Cycles:"));
    m_rangeLabel->setText(tr("Range reached:"));
    m_state->setAccessibleName(tr("Session state"));
    m_elapsed->setAccessibleName(tr("Elapsed time"));
    m_remaining->setAccessibleName(tr("Remaining time"));
    m_cycles->setAccessibleName(tr("Cycles done"));
    m_range->setAccessibleName(tr("Range reached"));
    m_progress->setAccessibleName(tr("Session progress"));
    m_remaining->setToolTip(tr("Estimated from the planned session; pauses add to it."));
    refresh();
}

void SessionProgressPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void SessionProgressPanel::refresh() {
    const SessionHost& host = m_ctx.session();
    const HostPhase phase = host.phase();
    const QString none = tr("–");
    if (phase == HostPhase::Idle || !m_havePlan) {
        m_state->setText(phase == HostPhase::Idle ? tr("No session") : stateName(host.state()));
        m_elapsed->setText(none);
        m_remaining->setText(none);
        m_cycles->setText(none);
        m_range->setText(none);
        m_progress->setValue(0);
        return;
    }
    const SessionState state = host.state();
    const CpmSessionConfig& c = host.request().session;
    m_state->setText(phase == HostPhase::Preparing ? tr("Preparing the device") : stateName(state));

    const double elapsed = phase == HostPhase::Preparing ? 0.0 : host.elapsedS();
    const double total = m_planned.totalS();
    const bool finished = state == SessionState::Done || phase == HostPhase::Ended;
    if (state == SessionState::Paused && elapsed > m_lastElapsedS) {
        m_pausedS += elapsed - m_lastElapsedS;
    }
    m_lastElapsedS = elapsed;
    const double remaining = finished ? 0.0 : std::max(0.0, total + m_pausedS - elapsed);
    m_elapsed->setText(clock(elapsed));
    m_remaining->setText(state == SessionState::SafeStop
                             ? tr("stopped")
                             : tr("about %1").arg(clock(std::ceil(remaining))));
    m_progress->setValue(total > 0.0
                             ? static_cast<int>(std::lround(
                                   1000.0 * std::clamp((elapsed - m_pausedS) / total, 0.0, 1.0)))
                             : 0);
    if (finished) {
        m_progress->setValue(1000);
    }

    const int done = host.cyclesDone();
    m_cycles->setText(c.cycles > 0 ? tr("%1 of %2").arg(done).arg(c.cycles)
                                   : tr("%1 of about %2").arg(done).arg(m_planned.cycles));

    if (state == SessionState::Running || host.cyclesDone() > 0) {
        m_sawRunning = true;
    }
    const double low = host.rangeReachedLowDeg();
    const double high = host.rangeReachedHighDeg();
    const QString set = tr("set %1 to %2").arg(degText(c.lowerDeg), degText(c.upperDeg));
    if (m_sawRunning && std::isfinite(low) && std::isfinite(high) && low <= high) {
        m_range->setText(tr("%1 to %2 (%3)").arg(degText(low), degText(high), set));
    } else {
        m_range->setText(tr("not yet (%1)").arg(set));
    }
}

QString SessionProgressPanel::stateText() const { return m_state->text(); }
QString SessionProgressPanel::elapsedText() const { return m_elapsed->text(); }
QString SessionProgressPanel::remainingText() const { return m_remaining->text(); }
QString SessionProgressPanel::cyclesText() const { return m_cycles->text(); }
QString SessionProgressPanel::rangeText() const { return m_range->text(); }

}  // namespace softcpm
