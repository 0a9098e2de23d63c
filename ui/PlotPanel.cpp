#include "ui/PlotPanel.h"

#include <qwt_plot_item.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFontMetrics>
#include <QImage>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/FuzzySurface13.h"
#include "ui/AppContext.h"
#include "ui/LivePlot.h"
#include "ui/SessionHost.h"
#include "ui/records/SampleSchema.h"

namespace softcpm {

/// The 13 fuzzy activations as a heat strip: one row per set (NVB at the bottom, PVB at the
/// top), one column per kColumnS of time, white = 0 to dark blue = 1. The columns live in a
/// fixed ring like the curves' points. Drawn as one scaled image, so the cost is one
/// image fill of the visible columns per replot. GUI thread only.
class ActivationStripItem final : public QwtPlotItem {
public:
    static constexpr double kColumnS = 0.01;  ///< 100 columns per second
    static constexpr int kRows = kFuzzySetCount;

    explicit ActivationStripItem(std::size_t columns)
        : m_times(std::max<std::size_t>(columns, 1U)),
          m_values(std::max<std::size_t>(columns, 1U) * kRows) {
        setZ(10.0);
        setItemAttribute(QwtPlotItem::Legend, false);
    }

    int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 13; }

    /// Takes @p activations at @p tS when a column's time has passed since the last one.
    void append(double tS, const std::array<float, kFuzzySetCount>& activations) {
        if (m_next > m_first && tS < timeAt(m_next - 1) + kColumnS * (1.0 - 1e-6)) {
            return;
        }
        if (m_next - m_first == m_times.size()) {
            ++m_first;
        }
        const std::size_t slot = m_next % m_times.size();
        m_times[slot] = tS;
        std::copy(activations.begin(), activations.end(),
                  m_values.begin() + static_cast<std::ptrdiff_t>(slot * kRows));
        ++m_next;
    }

    void clear() { m_first = m_next; }

    std::size_t columnCount() const { return static_cast<std::size_t>(m_next - m_first); }

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override {
        Q_UNUSED(canvasRect);
        if (m_next == m_first) {
            return;
        }
        const double t0 = std::min(xMap.s1(), xMap.s2());
        const double t1 = std::max(xMap.s1(), xMap.s2());
        std::uint64_t begin = lowerBound(t0);
        if (begin > m_first) {
            --begin;
        }
        std::uint64_t end = lowerBound(t1 + kColumnS);
        if (end <= begin) {
            return;
        }
        const int width = static_cast<int>(end - begin);
        if (m_image.width() != width) {
            m_image = QImage(width, kRows, QImage::Format_RGB32);
        }
        for (int column = 0; column < width; ++column) {
            const std::size_t slot = (begin + static_cast<std::uint64_t>(column)) % m_times.size();
            const float* values = &m_values[slot * kRows];
            for (int row = 0; row < kRows; ++row) {
                // Row 0 of the image is the top: the highest set (PVB).
                const float v = std::clamp(values[kRows - 1 - row], 0.0F, 1.0F);
                const int r = static_cast<int>(255.0F + (13.0F - 255.0F) * v);
                const int g = static_cast<int>(255.0F + (71.0F - 255.0F) * v);
                const int b = static_cast<int>(255.0F + (161.0F - 255.0F) * v);
                reinterpret_cast<QRgb*>(m_image.scanLine(row))[column] = qRgb(r, g, b);
            }
        }
        const double left = xMap.transform(timeAt(begin));
        const double right = xMap.transform(timeAt(end - 1) + kColumnS);
        const double top = yMap.transform(kRows - 0.5);
        const double bottom = yMap.transform(-0.5);
        painter->save();
        painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
        painter->drawImage(QRectF(QPointF(left, top), QPointF(right, bottom)), m_image,
                           QRectF(0, 0, width, kRows));
        painter->restore();
    }

private:
    double timeAt(std::uint64_t sequence) const { return m_times[sequence % m_times.size()]; }

    std::uint64_t lowerBound(double tS) const {
        std::uint64_t low = m_first;
        std::uint64_t high = m_next;
        while (low < high) {
            const std::uint64_t middle = low + (high - low) / 2;
            if (timeAt(middle) < tS) {
                low = middle + 1;
            } else {
                high = middle;
            }
        }
        return low;
    }

    std::vector<double> m_times;
    std::vector<float> m_values;  ///< kRows per column
    std::uint64_t m_first = 0;
    std::uint64_t m_next = 0;
    mutable QImage m_image;  ///< reused between draws
};

namespace {

/// Names the activation strip's rows by their fuzzy set.
class FuzzySetScaleDraw final : public QwtScaleDraw {
public:
    QwtText label(double value) const override {
        const long index = std::lround(value);
        if (std::abs(value - static_cast<double>(index)) > 1e-6 || index < 0 ||
            index >= kFuzzySetCount) {
            return {};
        }
        return QwtText(QString::fromLatin1(FuzzySurface13::label(static_cast<int>(index))));
    }
};

/// Marker kinds (LivePlot tags) and their colours.
enum EventTag : int {
    kTagPause = 1,
    kTagResume,
    kTagPatientStop,
    kTagReverse,
    kTagFault,
    kTagEmergencyStop,
    kTagGain,
};

QColor eventColor(int tag) {
    switch (tag) {
        case kTagPause:
            return {0xF9, 0xA8, 0x25};
        case kTagResume:
            return {0x2E, 0x7D, 0x32};
        case kTagPatientStop:
            return {0xEF, 0x6C, 0x00};
        case kTagReverse:
            return {0x6A, 0x1B, 0x9A};
        case kTagFault:
        case kTagEmergencyStop:
            return {0xC6, 0x28, 0x28};
        case kTagGain:
            return {0x54, 0x6E, 0x7A};
        default:
            return Qt::gray;
    }
}

/// The marker kind for @p event, 0 when the plots do not show it.
int eventTag(const SessionEvent& event) {
    switch (event.kind) {
        case EventKind::Paused:
            return kTagPause;
        case EventKind::Resumed:
            return kTagResume;
        case EventKind::PatientStop:
            return kTagPatientStop;
        case EventKind::ReverseOnLoad:
            return kTagReverse;
        case EventKind::ParameterChanged:
        case EventKind::SessionConfigChanged:
            return kTagGain;
        case EventKind::Fault:
            if (event.fault == FaultKind::EmergencyStop) {
                return kTagEmergencyStop;
            }
            return event.fault == FaultKind::PatientStop ? kTagPatientStop : kTagFault;
        default:
            return 0;
    }
}

const QColor kReferenceColor(0x42, 0x42, 0x42);
const QColor kMeasuredColor(0x15, 0x65, 0xC0);
const QColor kErrorColor(0xAD, 0x14, 0x57);
const QColor kMuscleAColor(0x15, 0x65, 0xC0);
const QColor kMuscleBColor(0xE6, 0x51, 0x00);
const QColor kControlColor(0x2E, 0x7D, 0x32);
const QColor kSlidingColor(0x6A, 0x1B, 0x9A);
const QColor kBoundaryColor(0x78, 0x78, 0x78);
const QColor kFHatColor(0x00, 0x83, 0x8F);
const QColor kSessionRangeColor(0x2E, 0x7D, 0x32);
const QColor kPrescriptionColor(0xC6, 0x28, 0x28);

// 1 px: Qt's raster engine draws thin pens with its fast cosmetic stroker; wider pens go
// through the general path stroker, 15x slower on 1 kHz curves (docs/benchmarks.md).
constexpr double kLiveWidth = 1.0;
constexpr double kMaxAngleAxisDeg = 45.0;    // the machine's +-40 deg and a margin
constexpr double kMaxPressureAxisBar = 6.5;  // supply 5.88 bar

}  // namespace

PlotPanel::PlotPanel(AppContext& ctx, QWidget* parent) : QWidget(parent), m_ctx(ctx) {
    setObjectName(QStringLiteral("plotPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);

    // --- toolbar ---
    m_toolBar = new QToolBar(this);
    m_toolBar->setObjectName(QStringLiteral("plotToolBar"));
    m_windowLabel = new QLabel(m_toolBar);
    m_windowCombo = new QComboBox(m_toolBar);
    m_windowCombo->setObjectName(QStringLiteral("plotWindowCombo"));
    for (const double w : kWindowsS) {
        m_windowCombo->addItem(QString(), w);
    }
    m_windowLabel->setBuddy(m_windowCombo);
    m_freezeButton = new QPushButton(m_toolBar);
    m_freezeButton->setObjectName(QStringLiteral("plotFreezeButton"));
    m_freezeButton->setCheckable(true);
    m_autoscaleCheck = new QCheckBox(m_toolBar);
    m_autoscaleCheck->setObjectName(QStringLiteral("plotAutoscaleCheck"));
    m_engineerCheck = new QCheckBox(m_toolBar);
    m_engineerCheck->setObjectName(QStringLiteral("plotEngineerCheck"));
    m_hintLabel = new QLabel(m_toolBar);
    m_hintLabel->setObjectName(QStringLiteral("plotFrozenHint"));
    m_toolBar->addWidget(m_windowLabel);
    m_toolBar->addWidget(m_windowCombo);
    m_toolBar->addSeparator();
    m_toolBar->addWidget(m_freezeButton);
    m_toolBar->addWidget(m_autoscaleCheck);
    m_engineerCheckAction = m_toolBar->addWidget(m_engineerCheck);
    m_toolBar->addSeparator();
    m_toolBar->addWidget(m_hintLabel);
    layout->addWidget(m_toolBar);

    // --- plots ---
    // In a scroll area: the four plots fit a 768-line screen, the seven with the engineer curves
    // scroll there instead of being squeezed below what their axes need (or pushing the window
    // off the screen).
    auto* plotScroll = new QScrollArea(this);
    plotScroll->setObjectName(QStringLiteral("plotScroll"));
    plotScroll->setWidgetResizable(true);
    plotScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    plotScroll->setFrameShape(QFrame::NoFrame);
    auto* plotHost = new QWidget();
    auto* plotLayout = new QVBoxLayout(plotHost);
    plotLayout->setContentsMargins(0, 0, 0, 0);
    plotLayout->setSpacing(2);
    plotScroll->setWidget(plotHost);
    layout->addWidget(plotScroll, 1);
    const int line = QFontMetrics(font()).lineSpacing();
    auto makePlot = [&](const char* name, int stretch, int minLines) {
        auto* plot = new LivePlot(QString(), QString(), kDefaultWindowS, kCapacity, plotHost);
        plot->setObjectName(QString::fromLatin1(name));
        plot->setMinimumHeight(minLines * line);
        plot->setEventLabelsVisible(false);
        plotLayout->addWidget(plot, stretch);
        connect(plot, &LivePlot::timeRangeChangedByUser, this,
                [this, plot](double t0, double t1) { syncTimeRange(plot, t0, t1); });
        return plot;
    };
    m_anglePlot = makePlot("anglePlot", 3, 5);
    m_anglePlot->addCurve(QString(), kReferenceColor, kLiveWidth, true);
    m_anglePlot->addCurve(QString(), kMeasuredColor, kLiveWidth);
    // Top centre: the corners carry the range limits' labels (setRangeLimits()).
    m_anglePlot->showLegend(Qt::AlignTop | Qt::AlignHCenter);
    m_anglePlot->setFixedYRange(-kMaxAngleAxisDeg, kMaxAngleAxisDeg, 20.0);  // 30 when short
    m_anglePlot->setValueUnit(QStringLiteral("°"));
    m_anglePlot->setEventLabelsVisible(true);

    m_errorPlot = makePlot("errorPlot", 2, 4);
    m_errorPlot->addCurve(QString(), kErrorColor, kLiveWidth);
    m_errorPlot->setSymmetricAutoYRange(1.0);
    m_errorPlot->setValueUnit(QStringLiteral("°"));

    m_pressurePlot = makePlot("pressurePlot", 3, 5);
    m_pressurePlot->addCurve(QString(), kMuscleAColor, kLiveWidth, true);
    m_pressurePlot->addCurve(QString(), kMuscleAColor, kLiveWidth);
    m_pressurePlot->addCurve(QString(), kMuscleBColor, kLiveWidth, true);
    m_pressurePlot->addCurve(QString(), kMuscleBColor, kLiveWidth);
    m_pressurePlot->showLegend();
    m_pressurePlot->setFixedYRange(0.0, kMaxPressureAxisBar);
    m_pressurePlot->setValueUnit(QStringLiteral(" bar"));

    m_controlPlot = makePlot("controlPlot", 3, 7);  // also carries the time axis
    m_controlPlot->addCurve(QString(), kControlColor, kLiveWidth);
    m_controlPlot->setSymmetricAutoYRange(1.0);
    m_controlPlot->setValueUnit(QStringLiteral(" bar"));

    m_slidingPlot = makePlot("slidingPlot", 2, 5);
    m_slidingPlot->addCurve(QString(), kSlidingColor, kLiveWidth);
    m_slidingPlot->addCurve(QString(), kBoundaryColor, kLiveWidth, true);
    m_slidingPlot->addCurve(QString(), kBoundaryColor, kLiveWidth, true);
    m_slidingPlot->showLegend();
    m_slidingPlot->setSymmetricAutoYRange(1.0);

    m_fHatPlot = makePlot("fHatPlot", 2, 5);
    m_fHatPlot->addCurve(QString(), kFHatColor, kLiveWidth);
    m_fHatPlot->setSymmetricAutoYRange(1.0);

    m_activationPlot = makePlot("activationPlot", 2, 7);  // carries the time axis when shown
    m_activationPlot->setAxisScaleDraw(QwtAxis::YLeft, new FuzzySetScaleDraw());
    m_activationPlot->setFixedYRange(-0.5, kFuzzySetCount - 0.5, 6.0);  // NVB, ZO, PVB
    m_activationPlot->setAxisMaxMinor(QwtAxis::YLeft, 0);
    m_activationPlot->axisScaleDraw(QwtAxis::YLeft)
        ->setMinimumExtent(QFontMetrics(font()).horizontalAdvance(QStringLiteral("-000.0")) + 12);
    m_activationStrip = new ActivationStripItem(
        static_cast<std::size_t>(kWindowsS[3] / ActivationStripItem::kColumnS) + 200);
    m_activationStrip->attach(m_activationPlot);  // the plot owns it

    // --- behaviour ---
    connect(m_windowCombo, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index >= 0) {
            setWindowS(m_windowCombo->itemData(index).toDouble());
        }
    });
    connect(m_freezeButton, &QPushButton::toggled, this, &PlotPanel::setFrozen);
    connect(m_autoscaleCheck, &QCheckBox::toggled, this, &PlotPanel::setAutoscale);
    connect(m_engineerCheck, &QCheckBox::toggled, this, &PlotPanel::setEngineerCurvesVisible);

    SessionHost& host = m_ctx.session();
    connect(&host, &SessionHost::samplesArrived, this, &PlotPanel::appendSamples);
    connect(&host, &SessionHost::eventArrived, this, &PlotPanel::addEvent);
    connect(&host, &SessionHost::preparing, this, [this] {
        clear();
        setRangeLimits(m_ctx.session().request().session);
    });
    connect(&host, &SessionHost::started, this,
            [this] { setRangeLimits(m_ctx.session().request().session); });
    connect(&m_ctx, &AppContext::userChanged, this, &PlotPanel::updateRoleGate);

    m_windowCombo->setCurrentIndex(1);  // 10 s
    setTabOrder(m_windowCombo, m_freezeButton);
    setTabOrder(m_freezeButton, m_autoscaleCheck);
    setTabOrder(m_autoscaleCheck, m_engineerCheck);
    retranslateUi();
    setEngineerCurvesVisible(false);
    updateRoleGate();
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::retranslateUi() {
    m_windowLabel->setText(tr("&Window:"));
    for (int i = 0; i < m_windowCombo->count(); ++i) {
        m_windowCombo->setItemText(
            i, tr("%1 s").arg(static_cast<int>(m_windowCombo->itemData(i).toDouble())));
    }
    m_windowCombo->setAccessibleName(tr("Plot time window"));
    m_windowCombo->setToolTip(tr("How many seconds the plots show"));
    m_freezeButton->setText(tr("Freeze (F9)"));
    m_freezeButton->setShortcut(QKeySequence(Qt::Key_F9));  // setText() reset it
    m_freezeButton->setAccessibleName(tr("Freeze plots"));
    m_freezeButton->setToolTip(
        tr("Stop scrolling to inspect the plots while the session goes on (F9). Frozen: drag to "
           "zoom, Shift+drag to pan, right click to return."));
    m_autoscaleCheck->setText(tr("&Autoscale"));
    m_autoscaleCheck->setAccessibleName(tr("Autoscale the value axes"));
    m_autoscaleCheck->setToolTip(tr("Fit each value axis to the data shown"));
    m_engineerCheck->setText(tr("&Engineer curves"));
    m_engineerCheck->setAccessibleName(tr("Show engineer curves"));
    m_engineerCheck->setToolTip(
        tr("Show the sliding variable with its boundary layer, f̂ and the fuzzy activations"));
    m_hintLabel->setText(isFrozen() ? tr("Frozen: drag to zoom, Shift+drag to pan, right click "
                                         "to return")
                                    : QString());

    m_anglePlot->setTitles(tr("Joint angle"), tr("Angle (°)"), QStringLiteral("°"));
    m_anglePlot->setAccessibleName(tr("Joint angle plot"));
    m_anglePlot->setCurveTitle(0, tr("Reference"));
    m_anglePlot->setCurveTitle(1, tr("Measured"));
    m_errorPlot->setTitles(tr("Tracking error (measured − reference)"), tr("Error (°)"),
                           QStringLiteral("°"));
    m_errorPlot->setAccessibleName(tr("Tracking error plot"));
    m_errorPlot->setCurveTitle(0, tr("Error"));
    m_pressurePlot->setTitles(tr("Muscle pressures"), tr("Pressure (bar)"), QStringLiteral("bar"));
    m_pressurePlot->setAccessibleName(tr("Muscle pressure plot"));
    m_pressurePlot->setCurveTitle(0, tr("A commanded"));
    m_pressurePlot->setCurveTitle(1, tr("A measured"));
    m_pressurePlot->setCurveTitle(2, tr("B commanded"));
    m_pressurePlot->setCurveTitle(3, tr("B measured"));
    m_controlPlot->setTitles(tr("Control signal Δp"), tr("Δp (bar)"), QStringLiteral("bar"));
    m_controlPlot->setAccessibleName(tr("Control signal plot"));
    m_controlPlot->setCurveTitle(0, tr("Δp"));
    m_slidingPlot->setTitles(tr("Sliding variable s and boundary layer ±φ"), tr("s"));
    m_slidingPlot->setAccessibleName(tr("Sliding variable plot"));
    m_slidingPlot->setCurveTitle(0, tr("s"));
    m_slidingPlot->setCurveTitle(1, tr("+φ"));
    m_slidingPlot->setCurveTitle(2, tr("−φ"));
    m_fHatPlot->setTitles(tr("Estimated dynamics f̂"), tr("f̂ (°/s²)"), QStringLiteral("°/s²"));
    m_fHatPlot->setAccessibleName(tr("Estimated dynamics plot"));
    m_fHatPlot->setCurveTitle(0, tr("f̂"));
    m_activationPlot->setTitles(tr("Fuzzy activations ξ (white 0, dark blue 1)"), tr("Set"),
                                QStringLiteral("ξ"));
    m_activationPlot->setAccessibleName(tr("Fuzzy activation strip"));

    if (m_haveLimits) {
        setRangeLimits(m_limits);
    }
    for (LivePlot* plot : plots()) {
        plot->relabelEventMarkers([this](int tag) { return eventLabel(tag); });
        plot->replot();
    }
}

void PlotPanel::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
}

QString PlotPanel::eventLabel(int tag) const {
    switch (tag) {
        case kTagPause:
            return tr("Pause");
        case kTagResume:
            return tr("Resume");
        case kTagPatientStop:
            return tr("Patient stop");
        case kTagReverse:
            return tr("Reverse");
        case kTagFault:
            return tr("Fault");
        case kTagEmergencyStop:
            return tr("E-stop");
        case kTagGain:
            return tr("Gain");
        default:
            return QString();
    }
}

std::vector<LivePlot*> PlotPanel::plots() const {
    return {m_anglePlot,   m_errorPlot, m_pressurePlot,  m_controlPlot,
            m_slidingPlot, m_fHatPlot,  m_activationPlot};
}

void PlotPanel::appendSamples(const std::vector<EngineSample>& samples) {
    constexpr std::size_t kMaxCurvesPerPlot = 4;
    const std::array<std::pair<LivePlot*, SamplePlotGroup>, 6> groupPlots{{
        {m_anglePlot, SamplePlotGroup::Angle},
        {m_errorPlot, SamplePlotGroup::Error},
        {m_pressurePlot, SamplePlotGroup::Pressure},
        {m_controlPlot, SamplePlotGroup::Control},
        {m_slidingPlot, SamplePlotGroup::Sliding},
        {m_fHatPlot, SamplePlotGroup::FHat},
    }};
    for (const EngineSample& sample : samples) {
        const ClosedLoopSample& s = sample.loop;
        const double t = s.timeS;
        if (t < m_anglePlot->latestTimeS() - 0.5 && m_anglePlot->plottedSampleCount() > 0) {
            clear();  // time went back: a new session we were not told about
        }
        // The curves of each plot are its plot group's channels in the sample schema, in
        // their slot order; the sliding plot adds its boundary layer ±φ after them.
        for (const auto& [plot, group] : groupPlots) {
            std::array<double, kMaxCurvesPerPlot> values{};
            std::size_t count = 0;
            for (const SampleChannel& c : sampleChannels()) {
                if (c.plotGroup == group) {
                    values[static_cast<std::size_t>(c.plotSlot)] = c.fromEngine(sample);
                    ++count;
                }
            }
            if (group == SamplePlotGroup::Sliding) {
                values[count++] = sample.internals.boundaryLayer;
                values[count++] = -sample.internals.boundaryLayer;
            }
            plot->append(t, std::span<const double>(values.data(), count));
        }
        m_activationPlot->append(t, {});
        m_activationStrip->append(t, sample.internals.activations);
    }
    if (samples.empty()) {
        return;
    }
    for (LivePlot* plot : plots()) {
        if (!plot->isHidden()) {  // hidden: the engineer plots when off
            plot->refresh();
        }
    }
}

void PlotPanel::addEvent(const SessionEvent& event) {
    const int tag = eventTag(event);
    if (tag == 0) {
        return;
    }
    const QString label = eventLabel(tag);
    for (LivePlot* plot : plots()) {
        plot->addEventMarker(event.timeS, label, eventColor(tag), tag);
        if (plot->isFrozen() && !plot->isHidden()) {
            plot->replot();
        }
    }
}

void PlotPanel::clear() {
    for (LivePlot* plot : plots()) {
        plot->clear();
    }
    m_activationStrip->clear();
    m_freezeButton->setChecked(false);
}

void PlotPanel::setRangeLimits(const CpmSessionConfig& config) {
    m_limits = config;
    m_haveLimits = true;
    const QLocale locale;
    auto deg = [&](double v) { return locale.toString(v, 'f', 1); };
    m_anglePlot->setLimitLines({
        // Session range labelled on the right, the prescription on the left: they often coincide.
        {config.lowerDeg, tr("Lower %1°").arg(deg(config.lowerDeg)), kSessionRangeColor,
         Qt::DashLine, Qt::AlignRight | Qt::AlignBottom},
        {config.upperDeg, tr("Upper %1°").arg(deg(config.upperDeg)), kSessionRangeColor,
         Qt::DashLine, Qt::AlignRight | Qt::AlignTop},
        {config.prescribedLowerDeg, tr("Prescribed min %1°").arg(deg(config.prescribedLowerDeg)),
         kPrescriptionColor, Qt::DashDotLine, Qt::AlignLeft | Qt::AlignBottom},
        {config.prescribedUpperDeg, tr("Prescribed max %1°").arg(deg(config.prescribedUpperDeg)),
         kPrescriptionColor, Qt::DashDotLine, Qt::AlignLeft | Qt::AlignTop},
    });
}

void PlotPanel::setWindowS(double windowS) {
    const auto* match = std::find(std::begin(kWindowsS), std::end(kWindowsS), windowS);
    if (match == std::end(kWindowsS)) {
        return;
    }
    const int index = static_cast<int>(match - std::begin(kWindowsS));
    if (m_windowCombo->currentIndex() != index) {
        m_windowCombo->setCurrentIndex(index);  // comes back here through the signal
        return;
    }
    for (LivePlot* plot : plots()) {
        plot->setWindowS(windowS);
    }
}

double PlotPanel::windowS() const { return m_anglePlot->windowS(); }

void PlotPanel::setFrozen(bool frozen) {
    if (m_freezeButton->isChecked() != frozen) {
        m_freezeButton->setChecked(frozen);  // comes back here through the signal
        return;
    }
    for (LivePlot* plot : plots()) {
        plot->setFrozen(frozen);
    }
    m_hintLabel->setText(
        frozen ? tr("Frozen: drag to zoom, Shift+drag to pan, right click to return") : QString());
}

bool PlotPanel::isFrozen() const { return m_anglePlot->isFrozen(); }

void PlotPanel::setAutoscale(bool on) {
    if (m_autoscaleCheck->isChecked() != on) {
        m_autoscaleCheck->setChecked(on);
        return;
    }
    for (LivePlot* plot : plots()) {
        if (plot != m_activationPlot) {
            plot->setAutoscale(on);
        }
    }
}

bool PlotPanel::autoscale() const { return m_autoscaleCheck->isChecked(); }

void PlotPanel::setEngineerCurvesVisible(bool visible) {
    visible = visible && engineerCurvesAvailable();
    if (m_engineerCheck->isChecked() != visible) {
        m_engineerCheck->setChecked(visible);
        return;
    }
    for (LivePlot* plot : {m_slidingPlot, m_fHatPlot, m_activationPlot}) {
        plot->setVisible(visible);
        if (visible) {
            // Hidden plots were fed but not drawn; catch up (or match the frozen view).
            if (isFrozen()) {
                plot->showTimeRange(m_anglePlot->visibleTimeFrom(), m_anglePlot->visibleTimeTo());
            } else {
                plot->refresh();
            }
        }
    }
    updateTimeAxisTitles();
}

bool PlotPanel::engineerCurvesVisible() const { return m_engineerCheck->isChecked(); }

bool PlotPanel::engineerCurvesAvailable() const { return m_ctx.can(Role::Engineer); }

void PlotPanel::updateRoleGate() {
    const bool available = engineerCurvesAvailable();
    m_engineerCheckAction->setVisible(available);
    if (!available) {
        setEngineerCurvesVisible(false);
    }
}

void PlotPanel::updateTimeAxisTitles() {
    LivePlot* bottom = m_engineerCheck->isChecked() ? m_activationPlot : m_controlPlot;
    for (LivePlot* plot : plots()) {
        plot->setTimeAxisTitleVisible(plot == bottom);
    }
}

void PlotPanel::syncTimeRange(LivePlot* source, double t0, double t1) {
    for (LivePlot* plot : plots()) {
        if (plot != source && !plot->isHidden()) {
            plot->showTimeRange(t0, t1);
        }
    }
}

std::uint64_t PlotPanel::plottedSampleCount() const { return m_anglePlot->plottedSampleCount(); }

std::size_t PlotPanel::eventMarkerCount() const { return m_anglePlot->eventMarkerCount(); }

std::size_t PlotPanel::activationColumnCount() const { return m_activationStrip->columnCount(); }

void PlotPanel::replotAll() {
    for (LivePlot* plot : plots()) {
        if (!plot->isHidden()) {
            plot->replot();
        }
    }
}

}  // namespace softcpm
