#pragma once
/// @file MotionPreview.h
/// The planned CPM motion before a session starts: the angle the session will command over
/// time, sampled by running the engine's own CpmSession (and its MotionGenerator) in virtual
/// time on a perfectly tracking joint, with the prescription's limits as dashed lines and the
/// planned total time in a label.

#include <qwt_plot.h>

#include <QPointF>
#include <QVector>
#include <QWidget>

#include "core/CpmSession.h"

class QLabel;
class QEvent;
class QwtPlotCurve;
class QwtPlotMarker;

namespace softcpm {

/// How long a session with a configuration takes, phase by phase (s). Plain data; any thread.
struct PlannedSession {
    double checksS = 0.0;     ///< pre-start checks
    double approachS = 0.0;   ///< from the rest angle to the start of the profile
    double runningS = 0.0;    ///< the CPM profile (what the therapist prescribes minutes for)
    double finishingS = 0.0;  ///< back to the rest angle and the pressure ramp-down
    int cycles = 0;           ///< cycles the profile consists of (duration mode: completed ones)
    double totalS() const { return checksS + approachS + runningS + finishingS; }
};

/// The Running profile sampled in virtual time. Plain data; any thread.
struct SampledProfile {
    QVector<QPointF> points;  ///< (profile time s, reference angle deg)
    int cyclesShown = 0;      ///< complete or partial cycles covered by the points
    bool truncated = false;   ///< the profile goes on after the last point
};

/// Qwt plot of the planned motion. GUI thread only (the static functions: any thread).
class MotionPreview final : public QWidget {
    Q_OBJECT

public:
    /// Longest stretch of profile the plot shows (s) and most cycles it shows.
    static constexpr double kMaxPreviewS = 120.0;
    static constexpr int kMaxPreviewCycles = 3;
    /// Step of the virtual-time sampling; the session's profile is exact at any step.
    static constexpr double kSampleStepS = 0.01;

    explicit MotionPreview(QWidget* parent = nullptr);

    /// Shows the motion of @p config; a configuration CpmSession::validate() rejects clears the
    /// plot and says so. Cheap enough for every edit (a few thousand session ticks). GUI thread.
    void setConfig(const CpmSessionConfig& config);
    /// Clears the plot with @p reason in the label (e.g. "fix the fields"). GUI thread.
    void showInvalid(const QString& reason);

    /// Phase durations of a valid @p config, computed in closed form from the profile the
    /// session runs (trapezoidal strokes, warm-up ranges). Any thread.
    static PlannedSession plan(const CpmSessionConfig& config);
    /// Runs a CpmSession on @p config (must be valid) with a joint that follows the reference
    /// exactly and returns the Running reference until the profile ends, @p maxS seconds or
    /// @p maxCycles cycles, whichever comes first. Any thread.
    static SampledProfile sample(const CpmSessionConfig& config, double maxS, int maxCycles,
                                 double stepS = kSampleStepS);

    /// What the plot shows now (for tests). GUI thread.
    const SampledProfile& profile() const { return m_profile; }
    const PlannedSession& planned() const { return m_planned; }
    bool hasPlan() const { return m_valid; }
    /// The label under the plot. GUI thread.
    QString summaryText() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void updateSummary();

    QwtPlot* m_plot = nullptr;
    QwtPlotCurve* m_curve = nullptr;
    QwtPlotMarker* m_prescribedLower = nullptr;
    QwtPlotMarker* m_prescribedUpper = nullptr;
    QLabel* m_summary = nullptr;
    CpmSessionConfig m_config;
    SampledProfile m_profile;
    PlannedSession m_planned;
    bool m_valid = false;
    QString m_invalidReason;
};

/// "1 h 05 min", "12 min 30 s", "45 s" for a duration in seconds (translated). Any thread.
QString formatDuration(double seconds);

}  // namespace softcpm
