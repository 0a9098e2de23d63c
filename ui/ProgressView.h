#pragma once
/// @file ProgressView.h
/// A patient's progress across sessions (RecordStore::sessions(), their metrics JSON): range
/// reached per session as a min/max bar with the prescribed range, RMS tracking error,
/// resistance (peak and mean load, reverse-on-load count) and completed versus prescribed
/// time, as Qwt plots over the session number, with a table that gives the date of each.
/// Sessions without metrics (still running, never ran) are listed but not plotted. Sessions
/// of a therapy plan also show the plan: the planned range (the plan's proposal) over the
/// range reached, and in the table the plan step, the planned range and speed and what was
/// accepted when the therapist changed it.

#include <QString>
#include <QWidget>
#include <array>
#include <vector>

#include "ui/records/RecordTypes.h"

class QEvent;
class QLabel;
class QTableWidget;
class QwtPlot;
class QwtPlotBarChart;
class QwtPlotCurve;
class QwtPlotIntervalCurve;

namespace softcpm {

class AppContext;

/// GUI thread only.
class ProgressView final : public QWidget {
    Q_OBJECT

public:
    /// Follows the context's patient (AppContext::patientChanged).
    explicit ProgressView(AppContext& context, QWidget* parent = nullptr);

    /// Re-reads the sessions of the context's patient.
    void reload();
    /// Sessions plotted (one point per session with metrics).
    int plottedSessionCount() const;
    /// Rows of the table (every session of the patient).
    int tableRowCount() const;
    /// The RMS tracking error plotted for each session, in session order (tests).
    std::vector<double> rmsErrors() const;
    /// The planned range plotted for each session of a plan: (session number, lower, upper).
    std::vector<std::array<double, 3>> plannedRanges() const;
    /// The planned and the run speed plotted for each session of a plan: (session number,
    /// planned deg/s, run deg/s).
    std::vector<std::array<double, 3>> planSpeeds() const;
    /// The text of a table cell (tests).
    QString cellText(int row, int column) const;
    /// The table's columns (tests, cellText()).
    enum Column {
        NumberColumn,
        DateColumn,
        StatusColumn,
        PlanStepColumn,
        PlannedColumn,
        AcceptedColumn,
        RangeColumn,
        RmsColumn,
        PeakLoadColumn,
        MeanLoadColumn,
        ReverseColumn,
        TimeColumn,
        ColumnCount
    };

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    QwtPlot* makePlot();

    AppContext& m_context;
    bool m_stale = true;  // reload when shown next

    QLabel* m_title = nullptr;
    QwtPlot* m_rangePlot = nullptr;
    QwtPlot* m_errorPlot = nullptr;
    QwtPlot* m_loadPlot = nullptr;
    QwtPlot* m_timePlot = nullptr;
    QwtPlotIntervalCurve* m_rangeBars = nullptr;
    QwtPlotCurve* m_prescribedLower = nullptr;
    QwtPlotCurve* m_prescribedUpper = nullptr;
    QwtPlotCurve* m_plannedLower = nullptr;
    QwtPlotCurve* m_plannedUpper = nullptr;
    QwtPlotCurve* m_plannedSpeed = nullptr;   ///< the plan's proposal, right axis
    QwtPlotCurve* m_acceptedSpeed = nullptr;  ///< the speed the session ran with
    QwtPlotCurve* m_rmsCurve = nullptr;
    QwtPlotCurve* m_peakLoadCurve = nullptr;
    QwtPlotCurve* m_meanLoadCurve = nullptr;
    QwtPlotCurve* m_reverseCurve = nullptr;
    QwtPlotBarChart* m_completedBars = nullptr;
    QwtPlotCurve* m_prescribedTime = nullptr;
    QTableWidget* m_table = nullptr;
};

}  // namespace softcpm
