#pragma once
/// @file SessionProgressPanel.h
/// What the therapist watches during a session: the state, elapsed and remaining time, cycles
/// done of those planned, and the range reached while Running against the range set. Fed by
/// SessionHost::frame() (30 Hz).

#include <QString>
#include <QWidget>

#include "core/SafetyTypes.h"
#include "ui/MotionPreview.h"

class QEvent;
class QLabel;
class QProgressBar;

namespace softcpm {

class AppContext;

/// GUI thread only.
class SessionProgressPanel final : public QWidget {
    Q_OBJECT

public:
    explicit SessionProgressPanel(AppContext& context, QWidget* parent = nullptr);

    /// Reads the host's state, time, cycles and range now (the frame() slot). GUI thread.
    void refresh();

    /// The texts shown (for tests and screenshots). GUI thread.
    QString stateText() const;
    QString elapsedText() const;
    QString remainingText() const;
    QString cyclesText() const;
    QString rangeText() const;
    /// Planned length of the session in progress (s), from the request; 0 when none.
    double plannedTotalS() const { return m_planned.totalS(); }

    /// Translated name of a session state. Any thread.
    static QString stateName(SessionState state);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void onStarted();

    AppContext& m_ctx;
    PlannedSession m_planned;
    bool m_havePlan = false;
    bool m_sawRunning = false;
    double m_pausedS = 0.0;       ///< engine time spent Paused: it adds to the remaining time
    double m_lastElapsedS = 0.0;  ///< the host's range is meaningful only once Running was seen

    QLabel* m_title = nullptr;
    QLabel* m_stateLabel = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_elapsedLabel = nullptr;
    QLabel* m_elapsed = nullptr;
    QLabel* m_remainingLabel = nullptr;
    QLabel* m_remaining = nullptr;
    QLabel* m_cyclesLabel = nullptr;
    QLabel* m_cycles = nullptr;
    QLabel* m_rangeLabel = nullptr;
    QLabel* m_range = nullptr;
    QProgressBar* m_progress = nullptr;
};

}  // namespace softcpm
