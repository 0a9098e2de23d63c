// Live plots (issue 4, part 2): LivePlot and PlotPanel fed with synthetic EngineSamples on the
// offscreen platform. Window switching, freeze, zoom, event markers, limit lines, the cursor
// readout, the engineer gate and bounded memory over a long session.

#include <qwt_picker.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <unistd.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QtTest>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/FuzzySurface13.h"
#include "ui/AppContext.h"
#include "ui/LivePlot.h"
#include "ui/PlotPanel.h"
#include "ui/RingSeriesData.h"
#include "ui/SessionHost.h"

#include "StubRigFactory.h"

using namespace softcpm;

namespace {

constexpr double kPeriodS = 0.001;

/// Synthetic tick @p k: a 0.1 Hz CPM-like sine, its error, pressures, control and internals.
EngineSample syntheticSample(std::uint64_t k) {
    EngineSample s;
    s.sequence = k;
    const double t = static_cast<double>(k) * kPeriodS;
    ClosedLoopSample& l = s.loop;
    l.timeS = t;
    l.referenceDeg = 30.0 * std::sin(2.0 * M_PI * 0.1 * t);
    l.angleDeg = l.referenceDeg + 0.5 * std::sin(2.0 * M_PI * 1.3 * t);
    l.errorDeg = l.angleDeg - l.referenceDeg;
    l.controlBar = 1.5 * std::sin(2.0 * M_PI * 0.1 * t + 0.3);
    l.commandABar = 2.94 + l.controlBar;
    l.commandBBar = 2.94 - l.controlBar;
    l.pressureABar = l.commandABar - 0.05;
    l.pressureBBar = l.commandBBar + 0.05;
    l.slidingVariable = 2.5 * std::sin(2.0 * M_PI * 0.2 * t);
    l.fHat = 40.0 * std::cos(2.0 * M_PI * 0.1 * t);
    s.controllerActive = true;
    s.internals.boundaryLayer = 1.0;
    FuzzySurface13::Vector xi{};
    FuzzySurface13::activations(l.slidingVariable, xi);
    for (int j = 0; j < kFuzzySetCount; ++j) {
        s.internals.activations[static_cast<std::size_t>(j)] = static_cast<float>(xi[j]);
    }
    return s;
}

/// Feeds ticks [first, first + count) in frames of @p frame samples.
void feed(PlotPanel& panel, std::uint64_t first, std::uint64_t count, std::size_t frame = 33) {
    std::vector<EngineSample> batch;
    batch.reserve(frame);
    for (std::uint64_t k = first; k < first + count; ++k) {
        batch.push_back(syntheticSample(k));
        if (batch.size() == frame) {
            panel.appendSamples(batch);
            batch.clear();
        }
    }
    if (!batch.empty()) {
        panel.appendSamples(batch);
    }
}

double residentMiB() {
    QFile statm(QStringLiteral("/proc/self/statm"));
    if (!statm.open(QIODevice::ReadOnly)) {
        return 0.0;
    }
    const QList<QByteArray> fields = statm.readAll().split(' ');
    const double pages = fields.size() > 1 ? fields[1].toDouble() : 0.0;
    return pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

SessionEvent makeEvent(double tS, EventKind kind, FaultKind fault = FaultKind::None) {
    SessionEvent e;
    e.timeS = tS;
    e.kind = kind;
    e.fault = fault;
    return e;
}

QwtPicker* readoutPicker(LivePlot* plot) {
    for (QwtPicker* picker : plot->canvas()->findChildren<QwtPicker*>()) {
        if (picker->trackerMode() == QwtPicker::AlwaysOn) {
            return picker;
        }
    }
    return nullptr;
}

/// Pixels of @p a that differ from @p b and have no pixel of their own colour within one pixel
/// (horizontally, vertically or diagonally) in @p b: what anti-aliasing or a shifted dash could
/// not explain.
int pixelsFurtherThanOneAway(const QImage& a, const QImage& b) {
    int far = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb colour = a.pixel(x, y);
            if (b.pixel(x, y) == colour) {
                continue;
            }
            bool near = false;
            for (int dy = -1; dy <= 1 && !near; ++dy) {
                for (int dx = -1; dx <= 1 && !near; ++dx) {
                    const QPoint p(x + dx, y + dy);
                    near = b.rect().contains(p) && b.pixel(p) == colour;
                }
            }
            far += near ? 0 : 1;
        }
    }
    return far;
}

int differingPixels(const QImage& a, const QImage& b) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return count;
}

/// drawCanvas() of @p plot into an image of its canvas size, with or without decimation.
QImage renderCanvas(LivePlot& plot, bool decimated) {
    QImage image(plot.canvas()->size(), QImage::Format_RGB32);
    image.fill(Qt::white);
    plot.setDecimation(decimated);
    {
        QPainter painter(&image);
        plot.drawCanvas(&painter);
    }
    plot.setDecimation(true);
    return image;
}

}  // namespace

class TestPlots : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<AppContext> m_ctx;
    std::unique_ptr<PlotPanel> m_panel;

    PlotPanel& freshPanel() {
        m_panel.reset();
        m_ctx = std::make_unique<AppContext>(
            nullptr, std::make_unique<test_support::StubRigFactory>(), true);
        m_panel = std::make_unique<PlotPanel>(*m_ctx);
        m_panel->resize(1400, 1000);
        m_panel->show();
        return *m_panel;
    }

private slots:
    void cleanup() {
        m_panel.reset();
        m_ctx.reset();
    }

    void windowSwitchingMovesEveryPlotAndSlicesTheRing() {
        PlotPanel& panel = freshPanel();
        QCOMPARE(panel.windowS(), 10.0);
        feed(panel, 0, 40000);  // 40 s
        for (LivePlot* plot : panel.plots()) {
            if (plot->isHidden()) {
                continue;
            }
            QCOMPARE(plot->visibleTimeTo(), panel.anglePlot()->latestTimeS());
            QCOMPARE(plot->visibleTimeTo() - plot->visibleTimeFrom(), 10.0);
        }
        // The ring holds all 40 s, the curve draws the visible 10 s (plus an edge point).
        QCOMPARE(panel.anglePlot()->curveData(1).heldCount(), std::size_t{40000});
        QVERIFY(panel.anglePlot()->curveData(1).size() <= 10003);
        QVERIFY(panel.anglePlot()->curveData(1).size() >= 9999);

        for (const double w : {5.0, 30.0, 60.0, 10.0}) {
            panel.setWindowS(w);
            QCOMPARE(panel.windowS(), w);
            const double right = std::max(panel.anglePlot()->latestTimeS(), w);
            for (LivePlot* plot : panel.plots()) {
                QCOMPARE(plot->windowS(), w);
                if (!plot->isHidden()) {
                    QCOMPARE(plot->visibleTimeTo(), right);
                    QCOMPARE(plot->visibleTimeFrom(), right - w);
                }
            }
        }
        // Through the combo box, as the user does it.
        auto* combo = panel.findChild<QComboBox*>(QStringLiteral("plotWindowCombo"));
        QVERIFY(combo != nullptr);
        QCOMPARE(combo->count(), 4);
        combo->setCurrentIndex(0);
        QCOMPARE(panel.windowS(), 5.0);
        panel.anglePlot()->replot();
        QVERIFY(panel.anglePlot()->curveData(1).size() <= 5003);
        // Values outside the known windows are refused.
        panel.setWindowS(7.0);
        QCOMPARE(panel.windowS(), 5.0);
    }

    void freezeKeepsTheViewWhileDataArrives() {
        PlotPanel& panel = freshPanel();
        feed(panel, 0, 20000);
        QVERIFY(!panel.isFrozen());
        panel.setFrozen(true);
        QVERIFY(panel.isFrozen());
        const double from = panel.anglePlot()->visibleTimeFrom();
        const double to = panel.anglePlot()->visibleTimeTo();
        QCOMPARE(to, panel.anglePlot()->latestTimeS());
        const std::uint64_t before = panel.plottedSampleCount();
        feed(panel, 20000, 5000);
        QCOMPARE(panel.plottedSampleCount(), before + 5000);  // still appended
        QCOMPARE(panel.anglePlot()->curveData(0).heldCount(), std::size_t{25000});
        for (LivePlot* plot : panel.plots()) {
            if (!plot->isHidden()) {
                QCOMPARE(plot->visibleTimeFrom(), from);
                QCOMPARE(plot->visibleTimeTo(), to);
            }
        }
        // Switching the window while frozen keeps the frozen right edge.
        panel.setWindowS(5.0);
        QCOMPARE(panel.anglePlot()->visibleTimeTo(), to);
        QCOMPARE(panel.anglePlot()->visibleTimeFrom(), to - 5.0);
        // Unfreeze jumps to now.
        panel.setFrozen(false);
        QCOMPARE(panel.anglePlot()->visibleTimeTo(), panel.anglePlot()->latestTimeS());
        QVERIFY(panel.anglePlot()->visibleTimeTo() > to + 4.9);
    }

    void f9TogglesFreeze() {
        PlotPanel& panel = freshPanel();
        QApplication::setActiveWindow(&panel);  // shortcuts need the active window
        QVERIFY(QTest::qWaitForWindowActive(&panel));
        feed(panel, 0, 3000);
        // A button's shortcut animates a click: the toggle lands ~100 ms later.
        QTest::keyClick(&panel, Qt::Key_F9);
        QTRY_VERIFY(panel.isFrozen());
        QTest::keyClick(&panel, Qt::Key_F9);
        QTRY_VERIFY(!panel.isFrozen());
    }

    void zoomWhileFrozenFollowsOnEveryPlot() {
        PlotPanel& panel = freshPanel();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        feed(panel, 0, 20000);
        LivePlot* angle = panel.anglePlot();
        QWidget* canvas = angle->canvas();
        // Live: a drag does not zoom.
        QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(100, 40));
        QTest::mouseMove(canvas, QPoint(300, 120));
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(300, 120));
        QCOMPARE(angle->visibleTimeTo() - angle->visibleTimeFrom(), 10.0);

        panel.setFrozen(true);
        const QwtScaleMap map = angle->canvasMap(QwtAxis::XBottom);
        const double expectedFrom = map.invTransform(100);
        const double expectedTo = map.invTransform(300);
        QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(100, 40));
        QTest::mouseMove(canvas, QPoint(200, 80));
        QTest::mouseMove(canvas, QPoint(300, 120));
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(300, 120));
        QVERIFY2(std::abs(angle->visibleTimeFrom() - expectedFrom) < 0.05,
                 qPrintable(QString::number(angle->visibleTimeFrom())));
        QVERIFY(std::abs(angle->visibleTimeTo() - expectedTo) < 0.05);
        // The other plots follow the zoomed time range.
        QCOMPARE(panel.errorPlot()->visibleTimeFrom(), angle->visibleTimeFrom());
        QCOMPARE(panel.pressurePlot()->visibleTimeTo(), angle->visibleTimeTo());
        // New data does not move the zoomed view.
        const double zoomedTo = angle->visibleTimeTo();
        feed(panel, 20000, 2000);
        QCOMPARE(angle->visibleTimeTo(), zoomedTo);
        // Unfreezing leaves the zoom and shows the newest 10 s again.
        panel.setFrozen(false);
        QCOMPARE(angle->visibleTimeTo() - angle->visibleTimeFrom(), 10.0);
        QCOMPARE(angle->visibleTimeTo(), angle->latestTimeS());
    }

    void eventMarkersAppearAndStayBounded() {
        PlotPanel& panel = freshPanel();
        feed(panel, 0, 5000);
        panel.addEvent(makeEvent(1.0, EventKind::Paused));
        panel.addEvent(makeEvent(1.5, EventKind::Resumed));
        panel.addEvent(makeEvent(2.0, EventKind::PatientStop));
        panel.addEvent(makeEvent(3.0, EventKind::Fault, FaultKind::PressureLimit));
        panel.addEvent(makeEvent(3.0, EventKind::StateChanged));    // not a marker
        panel.addEvent(makeEvent(3.1, EventKind::CommandRefused));  // not a marker
        QCOMPARE(panel.eventMarkerCount(), std::size_t{4});
        for (LivePlot* plot : panel.plots()) {
            QCOMPARE(plot->eventMarkerTimes(), (std::vector<double>{1.0, 1.5, 2.0, 3.0}));
        }
        const std::size_t limit = panel.anglePlot()->maxEventMarkers();
        QCOMPARE(limit, std::size_t{200});
        for (int i = 0; i < 1000; ++i) {
            panel.addEvent(makeEvent(4.0 + i * 0.01, EventKind::Paused));
        }
        QCOMPARE(panel.eventMarkerCount(), limit);
        const std::vector<double> times = panel.anglePlot()->eventMarkerTimes();
        QCOMPARE(times.size(), limit);
        QCOMPARE(times.front(), 4.0 + 800 * 0.01);  // the oldest were dropped
        QCOMPARE(times.back(), 4.0 + 999 * 0.01);
        // A new session clears them.
        emit m_ctx->session().preparing();
        QCOMPARE(panel.eventMarkerCount(), std::size_t{0});
        QCOMPARE(panel.plottedSampleCount(), std::uint64_t{0});
    }

    void rangeLimitLinesFromTheSessionRequest() {
        PlotPanel& panel = freshPanel();
        CpmSessionConfig config;
        config.lowerDeg = -20.0;
        config.upperDeg = 25.0;
        config.prescribedLowerDeg = -30.0;
        config.prescribedUpperDeg = 35.0;
        panel.setRangeLimits(config);
        QCOMPARE(panel.anglePlot()->limitLineValues(),
                 (std::vector<double>{-20.0, 25.0, -30.0, 35.0}));
        QVERIFY(panel.errorPlot()->limitLineValues().empty());
        // A new session takes its limits from the host's request.
        emit m_ctx->session().preparing();
        const CpmSessionConfig& requested = m_ctx->session().request().session;
        QCOMPARE(panel.anglePlot()->limitLineValues(),
                 (std::vector<double>{requested.lowerDeg, requested.upperDeg,
                                      requested.prescribedLowerDeg, requested.prescribedUpperDeg}));
        // Autoscale keeps the limit lines in view and follows the data.
        feed(panel, 0, 10000);
        panel.setAutoscale(true);
        panel.setFrozen(false);
        const QwtScaleDiv& y = panel.anglePlot()->axisScaleDiv(QwtAxis::YLeft);
        QVERIFY(y.lowerBound() <= requested.prescribedLowerDeg);
        QVERIFY(y.upperBound() >= requested.prescribedUpperDeg);
        const QwtScaleDiv& pressure = panel.pressurePlot()->axisScaleDiv(QwtAxis::YLeft);
        QVERIFY2(pressure.lowerBound() > 0.5, qPrintable(QString::number(pressure.lowerBound())));
        panel.setAutoscale(false);
        QCOMPARE(panel.pressurePlot()->axisScaleDiv(QwtAxis::YLeft).lowerBound(), 0.0);
    }

    void samplesArriveThroughTheHostSignal() {
        PlotPanel& panel = freshPanel();
        std::vector<EngineSample> frame;
        for (std::uint64_t k = 0; k < 33; ++k) {
            frame.push_back(syntheticSample(k));
        }
        emit m_ctx->session().samplesArrived(frame);
        QCOMPARE(panel.plottedSampleCount(), std::uint64_t{33});
        emit m_ctx->session().eventArrived(makeEvent(0.02, EventKind::Paused));
        QCOMPARE(panel.eventMarkerCount(), std::size_t{1});
    }

    void cursorReadoutShowsEachCurveAtTheCursor() {
        PlotPanel& panel = freshPanel();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        feed(panel, 0, 8000);
        const QLocale locale;
        const EngineSample at = syntheticSample(4321);  // t = 4.321 s
        const QString text = panel.anglePlot()->readoutText(4.321);
        QVERIFY2(text.contains(QStringLiteral("t = ") + locale.toString(4.321, 'f', 3)),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Reference: ") +
                               locale.toString(at.loop.referenceDeg, 'f', 2) + QStringLiteral("°")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Measured: ") +
                               locale.toString(at.loop.angleDeg, 'f', 2) + QStringLiteral("°")),
                 qPrintable(text));
        const QString pressures = panel.pressurePlot()->readoutText(4.321);
        QVERIFY2(pressures.contains(QStringLiteral("B measured: ") +
                                    locale.toString(at.loop.pressureBBar, 'f', 2) +
                                    QStringLiteral(" bar")),
                 qPrintable(pressures));
        // Beyond the data there is no value.
        QVERIFY(panel.anglePlot()->readoutText(9.5).contains(QStringLiteral("Measured: —")));

        // The always-on picker on the canvas shows the same text at the cursor's time.
        QwtPicker* picker = readoutPicker(panel.anglePlot());
        QVERIFY(picker != nullptr);
        const QwtScaleMap map = panel.anglePlot()->canvasMap(QwtAxis::XBottom);
        const int x = static_cast<int>(std::lround(map.transform(5.0)));
        const double tAtPixel = map.invTransform(x);
        const QString tracker = picker->trackerText(QPoint(x, 50)).text();
        QCOMPARE(tracker, panel.anglePlot()->readoutText(tAtPixel));
        QVERIFY(tracker.contains(QStringLiteral("Measured: ")));
    }

    void engineerCurvesOnlyForEngineers() {
        PlotPanel& panel = freshPanel();
        auto* toggle = panel.findChild<QCheckBox*>(QStringLiteral("plotEngineerCheck"));
        QVERIFY(toggle != nullptr);
        QVERIFY(!panel.engineerCurvesAvailable());
        panel.setEngineerCurvesVisible(true);
        QVERIFY(!panel.engineerCurvesVisible());
        QVERIFY(panel.slidingPlot()->isHidden());
        QVERIFY(!toggle->isVisible());

        User engineer;
        engineer.id = 7;
        engineer.login = QStringLiteral("eng");
        engineer.role = Role::Engineer;
        m_ctx->setUser(engineer);
        QVERIFY(panel.engineerCurvesAvailable());
        QTRY_VERIFY(toggle->isVisible());  // the toolbar shows it at its next layout
        toggle->click();
        QVERIFY(panel.engineerCurvesVisible());
        QVERIFY(!panel.slidingPlot()->isHidden());
        QVERIFY(!panel.activationPlot()->isHidden());
        feed(panel, 0, 12000);
        // 100 activation columns per second, every engineer curve fed.
        QVERIFY(panel.activationColumnCount() >= 1190 && panel.activationColumnCount() <= 1201);
        QCOMPARE(panel.slidingPlot()->curveData(0).heldCount(), std::size_t{12000});
        QCOMPARE(panel.slidingPlot()->curveData(1).sample(0).y(), 1.0);   // +phi
        QCOMPARE(panel.slidingPlot()->curveData(2).sample(0).y(), -1.0);  // -phi

        const QString png = QDir::temp().filePath(QStringLiteral("softcpm_test_plots.png"));
        panel.addEvent(makeEvent(9.0, EventKind::Paused));
        panel.addEvent(makeEvent(10.0, EventKind::Resumed));
        CpmSessionConfig config;
        panel.setRangeLimits(config);
        panel.replotAll();
        QVERIFY(panel.grab().save(png));

        // Logging off (a therapist) takes them away again.
        User therapist = engineer;
        therapist.role = Role::Therapist;
        m_ctx->setUser(therapist);
        QVERIFY(!panel.engineerCurvesVisible());
        QVERIFY(panel.slidingPlot()->isHidden());
    }

    void memoryStaysBoundedOverTenMinutes() {
        PlotPanel& panel = freshPanel();
        User engineer;
        engineer.id = 1;
        engineer.role = Role::Engineer;
        m_ctx->setUser(engineer);
        panel.setEngineerCurvesVisible(true);
        // 2 minutes fill every ring; then 8 more minutes must not add memory. Frames of 1 s
        // keep the test short (same code path as 33-sample frames, fewer replots).
        feed(panel, 0, 120000, 1000);
        for (int i = 0; i < 300; ++i) {
            panel.addEvent(makeEvent(i * 0.4, EventKind::Paused));
        }
        const double rssAfterFill = residentMiB();
        feed(panel, 120000, 480000, 1000);
        for (int i = 0; i < 300; ++i) {
            panel.addEvent(makeEvent(120.0 + i * 1.6, EventKind::Resumed));
        }
        const double rssAfterTenMinutes = residentMiB();
        QCOMPARE(panel.plottedSampleCount(), std::uint64_t{600000});
        for (LivePlot* plot : panel.plots()) {
            for (int c = 0; c < plot->curveCount(); ++c) {
                QCOMPARE(plot->curveData(c).heldCount(), PlotPanel::kCapacity);
                QCOMPARE(plot->curveData(c).appendedCount(), std::uint64_t{600000});
            }
            QCOMPARE(plot->eventMarkerCount(), plot->maxEventMarkers());
        }
        const std::size_t columns = panel.activationColumnCount();
        QVERIFY(columns >= 6000 && columns <= 6400);
        qInfo("RSS after 2 min %.1f MiB, after 10 min %.1f MiB", rssAfterFill, rssAfterTenMinutes);
        QVERIFY2(rssAfterTenMinutes - rssAfterFill < 3.0,
                 qPrintable(QStringLiteral("RSS grew from %1 to %2 MiB")
                                .arg(rssAfterFill)
                                .arg(rssAfterTenMinutes)));
    }

    void decimationKeepsEachPixelColumnsFirstLowestHighestAndLast() {
        RingSeriesData ring(20000);
        for (int i = 0; i < 12000; ++i) {
            const double y = (i == 5000) ? std::nan("") : std::sin(i * 0.37) + 0.001 * i;
            ring.append(QPointF(i * 0.001, y));
        }
        ring.setVisibleRange(2.0, 10.0);
        const std::size_t sliceSize = ring.size();
        std::vector<QPointF> slice;
        for (std::size_t i = 0; i < sliceSize; ++i) {
            slice.push_back(ring.sample(i));
        }
        QwtScaleMap xMap;
        xMap.setScaleInterval(2.0, 10.0);
        xMap.setPaintInterval(0.0, 400.0);  // 50 px per second: 20 points per column
        ring.decimateForPixels(xMap);
        QVERIFY(ring.isDecimated());
        QVERIFY2(ring.size() <= 4 * 403 + 1, qPrintable(QString::number(ring.size())));
        QVERIFY(ring.size() < sliceSize / 4);
        // Expected per column, from the full slice.
        struct Column {
            double firstX, lastX, lowY, highY;
        };
        auto addToColumn = [&](std::map<int, Column>& columns, QPointF p) {
            const int pixel = qRound(xMap.transform(p.x()));
            auto [it, inserted] = columns.try_emplace(pixel, Column{p.x(), p.x(), p.y(), p.y()});
            it->second.lastX = p.x();
            it->second.lowY = std::min(it->second.lowY, p.y());
            it->second.highY = std::max(it->second.highY, p.y());
        };
        std::map<int, Column> expected;
        for (const QPointF& p : slice) {
            if (!std::isnan(p.y())) {
                addToColumn(expected, p);
            }
        }
        std::map<int, Column> got;
        double previousX = -1.0;
        int nanCount = 0;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const QPointF p = ring.sample(i);
            QVERIFY2(p.x() > previousX, "time order, each point once");
            previousX = p.x();
            if (std::isnan(p.y())) {
                ++nanCount;
                continue;
            }
            addToColumn(got, p);
        }
        QCOMPARE(nanCount, 1);
        QCOMPARE(got.size(), expected.size());
        for (const auto& [pixel, column] : expected) {
            const Column& g = got.at(pixel);
            QCOMPARE(g.lowY, column.lowY);
            QCOMPARE(g.highY, column.highY);
            if (std::abs(column.firstX - 5.0) > 0.03) {  // the NaN splits its column in two
                QCOMPARE(g.firstX, column.firstX);
                QCOMPARE(g.lastX, column.lastX);
            }
        }
        // The whole slice again after clearDecimation(), and after a new range.
        ring.clearDecimation();
        QCOMPARE(ring.size(), sliceSize);
        ring.decimateForPixels(xMap);
        ring.setVisibleRange(2.0, 10.0);
        QVERIFY(!ring.isDecimated());
        QCOMPARE(ring.size(), sliceSize);
    }

    void decimatedCanvasLooksLikeEveryPointDrawn() {
        // Solid and dashed 1 px curves with ripple faster than a pixel column (30 s at 1 kHz
        // on about 1 300 px: 20-25 points per column), live and zoomed in while frozen.
        LivePlot plot(QStringLiteral("Decimation"), QStringLiteral("deg"), 30.0, 61440);
        plot.addCurve(QStringLiteral("reference"), Qt::darkGray, 1.0, true);
        const QColor angleColour(0x15, 0x65, 0xC0);
        plot.addCurve(QStringLiteral("angle"), angleColour, 1.0);
        plot.addCurve(QStringLiteral("noise"), Qt::darkGreen, 1.0);
        plot.setFixedYRange(-40.0, 40.0);
        plot.resize(1400, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        for (int k = 0; k < 40000; ++k) {
            const double t = k * 0.001;
            const double reference = 30.0 * std::sin(2.0 * M_PI * 0.05 * t);
            const double angle = reference + 0.8 * std::sin(2.0 * M_PI * 7.0 * t) +
                                 0.3 * std::sin(2.0 * M_PI * 31.0 * t);
            const double noise = -20.0 + 6.0 * std::sin(k * 1.7) * std::sin(k * 0.013);
            plot.append(t, {reference, angle, noise});
        }
        plot.refresh();
        QApplication::processEvents();

        const auto compare = [&](const char* view) {
            const QImage every = renderCanvas(plot, false);
            const QImage decimated = renderCanvas(plot, true);
            const int differing = differingPixels(every, decimated);
            qInfo("%s: %d of %lld pixels differ", view, differing,
                  static_cast<long long>(every.width()) * every.height());
            QCOMPARE(pixelsFurtherThanOneAway(every, decimated), 0);
            QCOMPARE(pixelsFurtherThanOneAway(decimated, every), 0);
            // The comparison is about curves: the image holds thousands of the angle's pixels.
            int anglePixels = 0;
            for (int y = 0; y < every.height(); ++y) {
                for (int x = 0; x < every.width(); ++x) {
                    anglePixels += every.pixel(x, y) == angleColour.rgb() ? 1 : 0;
                }
            }
            QVERIFY2(anglePixels > 500, qPrintable(QString::number(anglePixels)));
        };
        compare("live 30 s");
        plot.setFrozen(true);
        plot.showTimeRange(31.0, 32.5);
        compare("frozen 1.5 s");
    }

    void ringSeriesDataBoundsAndSlices() {
        RingSeriesData ring(1000);
        for (int i = 0; i < 5000; ++i) {
            const double y = (i == 4500) ? 99.0 : (i == 4100 ? -42.0 : std::sin(i * 0.01));
            ring.append(QPointF(i * 0.001, y));
        }
        QCOMPARE(ring.heldCount(), std::size_t{1000});
        QCOMPARE(ring.size(), std::size_t{1000});
        QCOMPARE(ring.sample(0).x(), 4.0);
        QRectF all = ring.boundingRect();
        QCOMPARE(all.top(), -42.0);
        QCOMPARE(all.bottom(), 99.0);
        // A slice without the outliers: its own range, computed from blocks and edges.
        ring.setVisibleRange(4.2, 4.4);
        // About 201 points inside plus one each side.
        QVERIFY2(ring.size() >= 202 && ring.size() <= 204,
                 qPrintable(QString::number(ring.size())));
        QVERIFY(ring.sample(0).x() < 4.2);
        QVERIFY(ring.sample(ring.size() - 1).x() > 4.4);
        double minY = 1e9;
        double maxY = -1e9;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            minY = std::min(minY, ring.sample(i).y());
            maxY = std::max(maxY, ring.sample(i).y());
        }
        const QRectF slice = ring.boundingRect();
        QCOMPARE(slice.top(), minY);
        QCOMPARE(slice.bottom(), maxY);
        QCOMPARE(ring.valueNear(4.3004, 0.01), std::sin(4300 * 0.01));
        QVERIFY(std::isnan(ring.valueNear(3.0, 0.01)));  // dropped
        ring.clearVisibleRange();
        QCOMPARE(ring.size(), std::size_t{1000});
        ring.clear();
        QCOMPARE(ring.size(), std::size_t{0});
        QVERIFY(!ring.boundingRect().isValid());
    }
};

QTEST_MAIN(TestPlots)
#include "test_plots.moc"
