#pragma once
/// @file PlotPanel.h
/// The session's live plots: angle with reference and range limits, tracking error, the four
/// muscle pressures, the control signal and, for engineers, the controller's internals.

#include <QWidget>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/CpmSession.h"
#include "core/SafetyTypes.h"
#include "core/EngineSample.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QToolBar;

namespace softcpm {

class AppContext;
class LivePlot;
class ActivationStripItem;

/// Stacked live plots sharing one time axis, fed by SessionHost::samplesArrived (30 Hz frames
/// of 1 kHz samples) and SessionHost::eventArrived:
///   - joint angle (deg): reference (dashed) and measured, with the session's lower and upper
///     angle and the patient's prescribed range drawn as horizontal lines;
///   - tracking error (deg);
///   - pressures (bar): commanded (dashed) and measured, muscle A and B;
///   - control signal dp (bar);
///   - engineers only (toggle): sliding variable s with the boundary layer +/-phi, f_hat, and
///     the 13 fuzzy activations xi as a heat strip (one row per set NVB..PVB, darker = more
///     active). A strip, not 13 curves: at most two neighbouring sets fire at once, so 13
///     overlapping lines in a small plot would be unreadable, while a strip shows at a glance
///     which set is active and how the firing moves with s. It is kept at 100 columns per
///     second, which is finer than a pixel at every window length.
/// Pauses, resumes, patient stops, reverse-on-load, faults and gain changes are vertical
/// markers on every plot (labelled on the top one, at most 200 kept).
///
/// A toolbar chooses the window (5, 10, 30, 60 s), freezes (F9: the view stops while data keeps
/// arriving; then drag to zoom, Shift+drag to pan, right click to return), autoscales y and
/// shows the engineer curves. Every ring keeps every 1 kHz point of the last 61 s; curves draw
/// only their visible range with aggressive point filtering, so cost and memory are bounded
/// whatever the session's length. A new session clears the plots.
///
/// GUI thread only.
class PlotPanel final : public QWidget {
    Q_OBJECT

public:
    /// Ring capacity of every curve: the longest window at 1 kHz, plus a margin.
    static constexpr std::size_t kCapacity = 61440;
    /// Window lengths offered, seconds.
    static constexpr double kWindowsS[] = {5.0, 10.0, 30.0, 60.0};
    static constexpr double kDefaultWindowS = 10.0;

    /// Connects to @p ctx's session host and user. GUI thread.
    explicit PlotPanel(AppContext& ctx, QWidget* parent = nullptr);
    ~PlotPanel() override;

    /// Appends @p samples (oldest first) to every plot and redraws once (what samplesArrived
    /// calls). GUI thread.
    void appendSamples(const std::vector<EngineSample>& samples);
    /// Adds a marker for @p event when it is one the plots show (pause, resume, patient stop,
    /// reverse on load, fault, parameter change); what eventArrived calls. GUI thread.
    void addEvent(const SessionEvent& event);
    /// Forgets every point and marker and unfreezes (a new session). GUI thread.
    void clear();

    /// Draws the session's lower/upper angle and the prescription of @p config on the angle
    /// plot. GUI thread.
    void setRangeLimits(const CpmSessionConfig& config);

    /// Window length in seconds; one of kWindowsS. GUI thread.
    void setWindowS(double windowS);
    double windowS() const;
    void setFrozen(bool frozen);
    bool isFrozen() const;
    void setAutoscale(bool on);
    bool autoscale() const;
    /// Shows the engineer plots (only when the user is an engineer). GUI thread.
    void setEngineerCurvesVisible(bool visible);
    bool engineerCurvesVisible() const;
    /// Whether the "Engineer curves" toggle is offered (the user is an engineer). GUI thread.
    bool engineerCurvesAvailable() const;

    /// Samples appended since the last clear(). GUI thread.
    std::uint64_t plottedSampleCount() const;
    /// Event markers on the angle plot (every plot has the same). GUI thread.
    std::size_t eventMarkerCount() const;
    /// Columns in the activation strip's ring (bounded like the curves). GUI thread.
    std::size_t activationColumnCount() const;

    /// Redraws every visible plot now (benchmarks; appendSamples() does it per frame).
    /// GUI thread.
    void replotAll();

    /// The plots, top to bottom (tests, benchmarks). GUI thread.
    LivePlot* anglePlot() const { return m_anglePlot; }
    LivePlot* errorPlot() const { return m_errorPlot; }
    LivePlot* pressurePlot() const { return m_pressurePlot; }
    LivePlot* slidingPlot() const { return m_slidingPlot; }
    LivePlot* activationPlot() const { return m_activationPlot; }
    std::vector<LivePlot*> plots() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void updateRoleGate();
    void updateTimeAxisTitles();
    void syncTimeRange(LivePlot* source, double t0, double t1);
    QString eventLabel(int tag) const;

    AppContext& m_ctx;
    QToolBar* m_toolBar = nullptr;
    QLabel* m_windowLabel = nullptr;
    QComboBox* m_windowCombo = nullptr;
    QPushButton* m_freezeButton = nullptr;
    QCheckBox* m_autoscaleCheck = nullptr;
    QCheckBox* m_engineerCheck = nullptr;
    QAction* m_engineerCheckAction = nullptr;  ///< the toolbar's handle on m_engineerCheck
    QLabel* m_hintLabel = nullptr;
    LivePlot* m_anglePlot = nullptr;
    LivePlot* m_errorPlot = nullptr;
    LivePlot* m_pressurePlot = nullptr;
    LivePlot* m_controlPlot = nullptr;
    LivePlot* m_slidingPlot = nullptr;
    LivePlot* m_fHatPlot = nullptr;
    LivePlot* m_activationPlot = nullptr;
    ActivationStripItem* m_activationStrip = nullptr;  ///< owned by m_activationPlot
    bool m_haveLimits = false;
    CpmSessionConfig m_limits;
};

}  // namespace softcpm
