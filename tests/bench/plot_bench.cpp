// GUI plot benchmarks (issue 4, part 2), offscreen. Numbers go to docs/benchmarks.md, "GUI plots".
//
//   BM_PanelReplot/0/1 full replot of the PlotPanel's clinician plots (angle + reference,
//                      error, 4 pressures, control) holding a 30 s window of 1 kHz data,
//                      1600x1000 pixels; median and p90 ms per replot as counters
//   BM_PanelReplot/1/1 the same with the engineer plots (s +/- phi, f_hat, activation strip)
//   BM_PanelReplot/N/0 the same drawing every visible point (no per-pixel-column decimation)
//   BM_PanelCanvasDraw/N/D  the plots' drawing alone: drawCanvas() of each visible plot into
//                      an image of its canvas size, without the window system's paint and flush
//   BM_PanelFrame/N    one 30 Hz frame: append 33 samples and refresh (N = 1: engineer plots)
//   BM_Session/30      a 30-minute session of 1 kHz data fed in 33-sample frames as fast as
//                      it goes: RSS (/proc/self/statm) every 5 minutes of session time and the
//                      median frame cost per 5-minute segment, so growth would show
//
// Run: QT_QPA_PLATFORM=offscreen softcpm_plot_bench (the program sets offscreen if unset).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <qwt_plot_canvas.h>
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QWindow>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/FuzzySurface13.h"
#include "ui/AppContext.h"
#include "ui/LivePlot.h"
#include "ui/PlotPanel.h"
#include "ui/RingSeriesData.h"
#include "ui/SessionHost.h"

#include "../StubRigFactory.h"

using namespace softcpm;

namespace {

/// Synthetic tick @p k at 1 kHz: a CPM sine with ripple, noise-like error, pressures, internals.
EngineSample syntheticSample(std::uint64_t k) {
    EngineSample s;
    s.sequence = k;
    const double t = static_cast<double>(k) * 0.001;
    ClosedLoopSample& l = s.loop;
    l.timeS = t;
    l.referenceDeg = 30.0 * std::sin(2.0 * M_PI * 0.05 * t);
    // A fast ripple so the filter cannot collapse the curves to a few pixels per column.
    l.angleDeg = l.referenceDeg + 0.8 * std::sin(2.0 * M_PI * 7.0 * t) +
                 0.3 * std::sin(2.0 * M_PI * 31.0 * t);
    l.errorDeg = l.angleDeg - l.referenceDeg;
    l.controlBar =
        1.5 * std::sin(2.0 * M_PI * 0.05 * t + 0.3) + 0.2 * std::sin(2.0 * M_PI * 11 * t);
    l.commandABar = 2.94 + l.controlBar;
    l.commandBBar = 2.94 - l.controlBar;
    l.pressureABar = l.commandABar - 0.05 * std::sin(2.0 * M_PI * 5.0 * t);
    l.pressureBBar = l.commandBBar + 0.05 * std::sin(2.0 * M_PI * 5.0 * t);
    l.slidingVariable = 2.5 * std::sin(2.0 * M_PI * 0.2 * t) + 0.3 * std::sin(2.0 * M_PI * 13 * t);
    l.fHat = 40.0 * std::cos(2.0 * M_PI * 0.05 * t);
    s.internals.boundaryLayer = 1.0;
    FuzzySurface13::Vector xi{};
    FuzzySurface13::activations(l.slidingVariable, xi);
    for (int j = 0; j < kFuzzySetCount; ++j) {
        s.internals.activations[static_cast<std::size_t>(j)] = static_cast<float>(xi[j]);
    }
    return s;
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

double percentile(std::vector<double> values, double p) {
    if (values.empty()) {
        return 0.0;
    }
    const auto index = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                     values.end());
    return values[index];
}

/// A shown PlotPanel of 1600x1000 with a 30 s window; the engineer plots on request.
struct Fixture {
    std::unique_ptr<AppContext> ctx;
    std::unique_ptr<PlotPanel> panel;
    std::uint64_t next = 0;

    explicit Fixture(bool engineer) {
        ctx = std::make_unique<AppContext>(nullptr,
                                           std::make_unique<test_support::StubRigFactory>(), true);
        if (engineer) {
            User user;
            user.id = 1;
            user.login = QStringLiteral("engineer");
            user.role = Role::Engineer;
            ctx->setUser(user);
        }
        panel = std::make_unique<PlotPanel>(*ctx);
        panel->resize(1600, 1000);
        panel->setWindowS(30.0);
        panel->setEngineerCurvesVisible(engineer);
        panel->show();
        // Painting happens only once the window is exposed.
        for (int i = 0; i < 200 && !(panel->windowHandle() && panel->windowHandle()->isExposed());
             ++i) {
            QApplication::processEvents(QEventLoop::AllEvents, 10);
        }
        QApplication::processEvents();
    }

    /// Feeds @p count ticks in 33-sample frames (each frame refreshes the plots).
    void feed(std::uint64_t count, std::vector<double>* frameMs = nullptr) {
        std::vector<EngineSample> frame;
        frame.reserve(33);
        const std::uint64_t end = next + count;
        while (next < end) {
            frame.clear();
            for (int i = 0; i < 33 && next < end; ++i) {
                frame.push_back(syntheticSample(next++));
            }
            const auto start = std::chrono::steady_clock::now();
            panel->appendSamples(frame);
            QApplication::processEvents();  // paint, as the event loop does after a frame
            if (frameMs != nullptr) {
                frameMs->push_back(std::chrono::duration<double, std::milli>(
                                       std::chrono::steady_clock::now() - start)
                                       .count());
            }
        }
    }
};

/// Per-pixel-column decimation on or off in every plot of the panel.
void setDecimation(Fixture& fixture, bool on) {
    for (LivePlot* plot : fixture.panel->plots()) {
        plot->setDecimation(on);
    }
}

/// Fills the panel with 40 s of data (the 30 s window is full) in 1 s chunks.
void fillForty(Fixture& fixture) {
    std::vector<EngineSample> chunk;
    for (std::uint64_t k = 0; k < 40000; k += 1000) {
        chunk.clear();
        for (std::uint64_t i = k; i < k + 1000; ++i) {
            chunk.push_back(syntheticSample(i));
        }
        fixture.panel->appendSamples(chunk);
    }
    QApplication::processEvents();
}

double pointsInView(const PlotPanel& panel) {
    double points = 0;
    for (LivePlot* plot : panel.plots()) {
        if (!plot->isHidden()) {
            for (int c = 0; c < plot->curveCount(); ++c) {
                points += static_cast<double>(plot->curveData(c).size());
            }
        }
    }
    return points;
}

/// Full replot through the widget system: replot() of every plot, then the event loop paints
/// the canvases (Qwt's backing store) and flushes the window (offscreen platform).
void BM_PanelReplot(benchmark::State& state) {
    Fixture fixture(state.range(0) != 0);
    setDecimation(fixture, state.range(1) != 0);
    fillForty(fixture);
    std::vector<double> ms;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        fixture.panel->replotAll();
        QApplication::processEvents();  // the canvases paint on their update request
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    state.counters["median_ms"] = percentile(ms, 0.5);
    state.counters["p90_ms"] = percentile(ms, 0.9);
    state.counters["points_in_view"] = pointsInView(*fixture.panel);
}
/// The plots' own drawing: QwtPlot::drawCanvas() of every visible plot into an image of its
/// canvas size (what a canvas repaint draws), without the window system.
void BM_PanelCanvasDraw(benchmark::State& state) {
    Fixture fixture(state.range(0) != 0);
    setDecimation(fixture, state.range(1) != 0);
    fillForty(fixture);
    std::vector<std::pair<LivePlot*, QImage>> targets;
    for (LivePlot* plot : fixture.panel->plots()) {
        if (!plot->isHidden()) {
            targets.emplace_back(plot, QImage(plot->canvas()->size(), QImage::Format_RGB32));
        }
    }
    std::vector<double> ms;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        for (auto& [plot, image] : targets) {
            image.fill(Qt::white);
            QPainter painter(&image);
            plot->drawCanvas(&painter);
        }
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    state.counters["median_ms"] = percentile(ms, 0.5);
    state.counters["p90_ms"] = percentile(ms, 0.9);
    state.counters["points_in_view"] = pointsInView(*fixture.panel);
}
/// {engineer plots, decimation}: each panel decimated and not, measured in the same run.
void decimationPairs(benchmark::internal::Benchmark* b) {
    for (const int engineer : {0, 1}) {
        b->Args({engineer, 1})->Args({engineer, 0});
    }
    b->Unit(benchmark::kMillisecond)->MinTime(3.0);
}
BENCHMARK(BM_PanelCanvasDraw)->Apply(decimationPairs);
BENCHMARK(BM_PanelReplot)->Apply(decimationPairs);

void BM_PanelFrame(benchmark::State& state) {
    Fixture fixture(state.range(0) != 0);
    fixture.feed(35000);
    std::vector<double> ms;
    for (auto _ : state) {
        fixture.feed(33, &ms);
    }
    state.counters["median_ms"] = percentile(ms, 0.5);
    state.counters["p90_ms"] = percentile(ms, 0.9);
}
BENCHMARK(BM_PanelFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_Session(benchmark::State& state) {
    const auto minutes = static_cast<std::uint64_t>(state.range(0));
    for (auto _ : state) {
        Fixture fixture(true);  // every plot, the worst case
        state.counters["rss_MiB_0min"] = residentMiB();
        for (std::uint64_t segment = 0; segment * 5 < minutes; ++segment) {
            std::vector<double> ms;
            ms.reserve(9100);
            for (std::uint64_t second = 0; second < 300; ++second) {
                fixture.feed(1000, &ms);
                if (second % 5 == 0) {  // a pause or resume every 5 s: markers hit their bound
                    SessionEvent event;
                    event.timeS = static_cast<double>(fixture.next) * 0.001;
                    event.kind = (second % 10 == 0) ? EventKind::Paused : EventKind::Resumed;
                    fixture.panel->addEvent(event);
                }
            }
            const std::string end = std::to_string((segment + 1) * 5);
            state.counters["rss_MiB_" + end + "min"] = residentMiB();
            state.counters["frame_med_ms_to_" + end + "min"] = percentile(ms, 0.5);
            state.counters["frame_max_ms_to_" + end + "min"] = percentile(ms, 1.0);
        }
        state.counters["markers"] = static_cast<double>(fixture.panel->eventMarkerCount());
    }
}
BENCHMARK(BM_Session)->Arg(30)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
