#include "ui/MotionPreview.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <QCoreApplication>
#include <QEvent>
#include <QLabel>
#include <QLocale>
#include <QPen>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

namespace {

/// Duration of a rest-to-rest MotionGenerator stroke (trapezoidal velocity), as CpmSession
/// plans its nominal period.
double strokeTimeS(double distanceDeg, double speedDegPerS, double accelDegPerS2) {
    distanceDeg = std::abs(distanceDeg);
    if (distanceDeg <= 0.0) {
        return 0.0;
    }
    if (distanceDeg >= speedDegPerS * speedDegPerS / accelDegPerS2) {
        return distanceDeg / speedDegPerS + speedDegPerS / accelDegPerS2;
    }
    return 2.0 * std::sqrt(distanceDeg / accelDegPerS2);
}

struct CycleRange {
    double lowerDeg;
    double upperDeg;
};

/// The range of cycle @p i without comfort zones (CpmSession::baseRange).
CycleRange baseRange(const CpmSessionConfig& c, int i) {
    if (i >= c.warmupCycles) {
        return {c.lowerDeg, c.upperDeg};
    }
    const double centre = 0.5 * (c.lowerDeg + c.upperDeg);
    const double half =
        0.5 * (c.upperDeg - c.lowerDeg) * (i + 1) / static_cast<double>(c.warmupCycles + 1);
    return {centre - half, centre + half};
}

QString formatAngle(double deg) {
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return QCoreApplication::translate("softcpm::MotionPreview", "%1°")
        .arg(locale.toString(deg, 'g', 4));
}

}  // namespace

QString formatDuration(double seconds) {
    const auto total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
    const long long h = total / 3600;
    const long long m = (total % 3600) / 60;
    const long long s = total % 60;
    if (h > 0) {
        return QCoreApplication::translate("softcpm::MotionPreview", "%1 h %2 min")
            .arg(h)
            .arg(m, 2, 10, QLatin1Char('0'));
    }
    if (m > 0) {
        return QCoreApplication::translate("softcpm::MotionPreview", "%1 min %2 s")
            .arg(m)
            .arg(s, 2, 10, QLatin1Char('0'));
    }
    return QCoreApplication::translate("softcpm::MotionPreview", "%1 s").arg(s);
}

PlannedSession MotionPreview::plan(const CpmSessionConfig& c) {
    PlannedSession p;
    p.checksS = c.checksDurationS;
    const double period =
        c.pauseLowerS + c.pauseUpperS +
        2.0 * strokeTimeS(c.upperDeg - c.lowerDeg, c.speedDegPerS, c.accelerationDegPerS2);
    const CycleRange first = baseRange(c, 0);
    p.approachS = strokeTimeS(first.lowerDeg - c.restAngleDeg, c.approachSpeedDegPerS,
                              c.approachAccelerationDegPerS2);

    // Cycle i: pause, up from where cycle i-1 ended, pause, down. From cycle warmupCycles + 1
    // on every cycle starts and ends at lowerDeg and lasts exactly one period.
    double t = 0.0;
    int n = 0;
    double lastLower = first.lowerDeg;
    const auto done = [&] {
        return c.cycles > 0 ? n >= c.cycles : n > 0 && t >= c.durationS - 1e-9;
    };
    while (!done() && n <= c.warmupCycles) {
        const CycleRange r = baseRange(c, n);
        t += c.pauseLowerS + c.pauseUpperS +
             strokeTimeS(r.upperDeg - lastLower, c.speedDegPerS, c.accelerationDegPerS2) +
             strokeTimeS(r.upperDeg - r.lowerDeg, c.speedDegPerS, c.accelerationDegPerS2);
        lastLower = r.lowerDeg;
        ++n;
    }
    if (!done() && period > 0.0) {
        const int more = c.cycles > 0
                             ? c.cycles - n
                             : static_cast<int>(std::ceil((c.durationS - t) / period - 1e-9));
        n += std::max(more, 0);
        t += std::max(more, 0) * period;
        lastLower = c.lowerDeg;
    }
    p.runningS = t;
    p.cycles = n;
    p.finishingS = strokeTimeS(c.restAngleDeg - lastLower, c.approachSpeedDegPerS,
                               c.approachAccelerationDegPerS2) +
                   c.rampDownS;
    return p;
}

SampledProfile MotionPreview::sample(const CpmSessionConfig& config, double maxS, int maxCycles,
                                     double stepS) {
    SampledProfile result;
    if (!CpmSession::validate(config).empty() || !(stepS > 0.0)) {
        return result;
    }
    CpmSession session(config);
    SessionInput in;
    in.dtS = stepS;
    in.angleDeg = config.restAngleDeg;
    in.lastCommandABar = in.lastCommandBBar = config.restPressureBar;
    in.pressureABar = in.pressureBBar = config.restPressureBar;
    session.command(SessionCommand::Start, 0.0);

    // Checks and the approach come first (at most a minute each at the slowest settings).
    const double preS = config.checksDurationS + 2.0 * CpmSession::kMaxMachineLimitDeg / 0.5 + 60.0;
    const auto maxSteps = static_cast<long long>((maxS + preS) / stepS) + 10;
    result.points.reserve(static_cast<int>(std::min(maxS, 1e5) / stepS) + 16);
    int cyclesDone = 0;
    for (long long k = 1; k <= maxSteps; ++k) {
        in.timeS = static_cast<double>(k) * stepS;
        const SessionOutput out = session.update(in);
        // A joint that follows the reference exactly and valves that deliver their commands.
        in.angleDeg = out.reference.positionDeg;
        const double a = out.controllerActive ? out.nominalPressureBar : out.valves.pressureABar;
        const double b = out.controllerActive ? out.nominalPressureBar : out.valves.pressureBBar;
        in.lastCommandABar = in.pressureABar = a;
        in.lastCommandBBar = in.pressureBBar = b;
        if (out.state == SessionState::Running) {
            result.points.append(QPointF(out.profileTimeS, out.reference.positionDeg));
            cyclesDone = out.cyclesDone;
            if (cyclesDone >= maxCycles) {
                result.truncated = true;
                break;
            }
            if (out.profileTimeS >= maxS) {
                result.truncated = true;
                ++cyclesDone;  // the partial cycle shown
                break;
            }
        } else if (!result.points.isEmpty()) {
            cyclesDone = out.cyclesDone;  // the profile ended
            break;
        } else if (out.state == SessionState::SafeStop || out.state == SessionState::Done) {
            break;  // cannot happen with an exact joint; do not loop for nothing
        }
    }
    result.cyclesShown = cyclesDone;
    return result;
}

MotionPreview::MotionPreview(QWidget* parent) : QWidget(parent) {
    m_plot = new QwtPlot(this);
    m_plot->setAutoReplot(false);
    m_plot->setCanvasBackground(Qt::white);
    m_plot->setObjectName(QStringLiteral("previewPlot"));
    // Small enough for a narrow column, tall enough to read the strokes (font-relative: high-DPI).
    const int line = fontMetrics().height();
    m_plot->setMinimumSize(line * 14, line * 7);

    auto* grid = new QwtPlotGrid();
    grid->setMajorPen(QColor(210, 210, 210), 0.0, Qt::DotLine);
    grid->attach(m_plot);

    m_curve = new QwtPlotCurve();
    m_curve->setPen(QColor(0, 90, 170), 2.0);
    m_curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_curve->attach(m_plot);

    for (QwtPlotMarker** marker : {&m_prescribedLower, &m_prescribedUpper}) {
        *marker = new QwtPlotMarker();
        (*marker)->setLineStyle(QwtPlotMarker::HLine);
        (*marker)->setLinePen(QColor(190, 30, 30), 1.5, Qt::DashLine);
        (*marker)->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
        (*marker)->attach(m_plot);
    }
    m_prescribedLower->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);

    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("previewSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_summary);

    retranslateUi();
    showInvalid(QString());
}

void MotionPreview::retranslateUi() {
    m_plot->setTitle(tr("Planned motion"));
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_plot->setAxisTitle(QwtAxis::YLeft, tr("Angle (deg)"));
    m_curve->setTitle(tr("Planned angle"));
    m_plot->setAccessibleName(tr("Preview of the planned motion"));
    m_summary->setAccessibleName(tr("Planned session time"));
    if (m_valid) {
        m_prescribedLower->setLabel(
            QwtText(tr("prescribed lower %1").arg(formatAngle(m_config.prescribedLowerDeg))));
        m_prescribedUpper->setLabel(
            QwtText(tr("prescribed upper %1").arg(formatAngle(m_config.prescribedUpperDeg))));
    }
    updateSummary();
    m_plot->replot();
}

void MotionPreview::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void MotionPreview::setConfig(const CpmSessionConfig& config) {
    const std::string error = CpmSession::validate(config);
    if (!error.empty()) {
        showInvalid(QString::fromStdString(error));
        return;
    }
    m_config = config;
    m_valid = true;
    m_invalidReason.clear();
    m_planned = plan(config);
    m_profile = sample(config, kMaxPreviewS, kMaxPreviewCycles);
    m_curve->setSamples(m_profile.points);
    m_prescribedLower->setYValue(config.prescribedLowerDeg);
    m_prescribedUpper->setYValue(config.prescribedUpperDeg);
    m_prescribedLower->setVisible(true);
    m_prescribedUpper->setVisible(true);
    const double m = config.machineLimitDeg;
    m_plot->setAxisScale(QwtAxis::YLeft, -m, m);
    const double lastS = m_profile.points.isEmpty() ? 1.0 : m_profile.points.back().x();
    m_plot->setAxisScale(QwtAxis::XBottom, 0.0, std::max(lastS, 1.0));
    retranslateUi();  // the marker labels carry the prescription
}

void MotionPreview::showInvalid(const QString& reason) {
    m_valid = false;
    m_invalidReason = reason;
    m_profile = {};
    m_planned = {};
    m_curve->setSamples(QVector<QPointF>());
    m_prescribedLower->setVisible(false);
    m_prescribedUpper->setVisible(false);
    updateSummary();
    m_plot->replot();
}

QString MotionPreview::summaryText() const { return m_summary->text(); }

void MotionPreview::updateSummary() {
    if (!m_valid) {
        m_summary->setText(m_invalidReason.isEmpty()
                               ? tr("No preview: the settings are not complete.")
                               : tr("No preview: %1").arg(m_invalidReason));
        return;
    }
    QString text = tr("%n cycle(s), %1 of motion; about %2 in all with the checks, the "
                      "approach and the return to rest.",
                      nullptr, m_planned.cycles)
                       .arg(formatDuration(m_planned.runningS), formatDuration(m_planned.totalS()));
    if (m_profile.truncated) {
        text += QLatin1Char(' ') +
                tr("The plot shows the first %n cycle(s).", nullptr, m_profile.cyclesShown);
    }
    m_summary->setText(text);
}

}  // namespace softcpm
