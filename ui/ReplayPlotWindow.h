#pragma once
/// @file ReplayPlotWindow.h
/// A recorded session replayed from its samples.csv (exported, or written by softcpm-cli
/// session): angle with reference and the tracking error over time, zoomable.

#include <QString>
#include <QWidget>
#include <cstddef>

#include "ui/SessionReport.h"

class QEvent;
class QLabel;
class QwtPlot;
class QwtPlotCurve;

namespace softcpm {

/// What the window plots: the file's curves, min/max-decimated (peaks kept).
struct ReplayData {
    QString path;
    std::size_t samples = 0;
    double durationS = 0.0;
    ReportSeries reference, angle, error;
};

/// GUI thread only, except load().
class ReplayPlotWindow final : public QWidget {
    Q_OBJECT

public:
    /// Reads and decimates @p path (importSamplesCsv). Throws InvalidRecord with the line and
    /// column of the first problem. Any thread: the sessions page calls it on a worker.
    static ReplayData load(const QString& path);

    /// A top-level window (deleted when closed) showing @p data.
    explicit ReplayPlotWindow(ReplayData data, QWidget* parent = nullptr);

    /// Points plotted in the angle curve (tests).
    std::size_t plottedPoints() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();

    ReplayData m_data;
    QLabel* m_summary = nullptr;
    QwtPlot* m_anglePlot = nullptr;
    QwtPlot* m_errorPlot = nullptr;
    QwtPlotCurve* m_reference = nullptr;
    QwtPlotCurve* m_angle = nullptr;
    QwtPlotCurve* m_error = nullptr;
};

}  // namespace softcpm
