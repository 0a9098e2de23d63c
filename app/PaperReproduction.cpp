#include "app/PaperReproduction.h"

#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <cmath>

#include "app/RunOutputs.h"
#include "app/ScenarioRunner.h"
#include "ui/TrackingPlotRenderer.h"

namespace softcpm {

namespace {

const std::vector<std::string> kControllers = {"ASTFC", "FSMC", "PID"};

QColor colourOf(const std::string& kind) {
    if (kind == "ASTFC") {
        return QColor(0, 114, 178);
    }
    if (kind == "FSMC") {
        return QColor(213, 94, 0);
    }
    return QColor(0, 158, 115);
}

QString fmt(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("n/a");
}

/// Index of the first cycle from which every later cycle meets both limits; -1 if never.
int cyclesToMeet(const RunMetrics& m, double p2pLimitPct, double lagLimitDeg) {
    int first = -1;
    for (const auto& c : m.cycles) {
        const bool ok =
            c.peakToPeakErrorPct <= p2pLimitPct && std::abs(c.phaseLagDeg) <= lagLimitDeg;
        if (ok && first < 0) {
            first = c.cycleIndex;
        } else if (!ok) {
            first = -1;
        }
    }
    return first;
}

struct ExperimentResult {
    PaperExperiment experiment;
    std::vector<std::pair<std::string, RunResult>> runs;
};

bool writePlots(const QString& outDir, const ExperimentResult& r, QString* error) {
    // Tracking: the last two cycles, where the learnt behaviour shows; error: the whole run.
    PlotSpec tracking{QStringLiteral("Tracking, %1 (last 10 s)").arg(r.experiment.name),
                      QStringLiteral("time [s]"),
                      QStringLiteral("angle [deg]"),
                      {}};
    PlotSpec errors{QStringLiteral("Tracking error, %1").arg(r.experiment.name),
                    QStringLiteral("time [s]"),
                    QStringLiteral("error [deg]"),
                    {}};
    PlotSpec pressures{QStringLiteral("ASTFC muscle pressures, %1").arg(r.experiment.name),
                       QStringLiteral("time [s]"),
                       QStringLiteral("pressure [bar]"),
                       {}};
    PlotCurve referenceCurve;
    for (const auto& [kind, run] : r.runs) {
        const auto& samples = run.run.samples;
        const double tEnd = samples.empty() ? 0.0 : samples.back().timeS;
        PlotCurve ref{QStringLiteral("reference"), {}, {}, Qt::black, 1.6, true};
        PlotCurve angle{QString::fromStdString(kind), {}, {}, colourOf(kind), 1.4, false};
        PlotCurve err{QString::fromStdString(kind), {}, {}, colourOf(kind), 1.0, false};
        PlotCurve pa{QStringLiteral("p_a"), {}, {}, QColor(204, 121, 167), 1.2, false};
        PlotCurve pb{QStringLiteral("p_b"), {}, {}, QColor(86, 180, 233), 1.2, false};
        for (const auto& s : samples) {
            if (s.timeS >= tEnd - 10.0) {
                ref.x.push_back(s.timeS);
                ref.y.push_back(s.referenceDeg);
                angle.x.push_back(s.timeS);
                angle.y.push_back(s.angleDeg);
            }
            err.x.push_back(s.timeS);
            err.y.push_back(s.errorDeg);
            pa.x.push_back(s.timeS);
            pa.y.push_back(s.pressureABar);
            pb.x.push_back(s.timeS);
            pb.y.push_back(s.pressureBBar);
        }
        for (PlotCurve* c : {&ref, &angle, &err, &pa, &pb}) {
            decimateCurve(*c, 4000);
        }
        if (referenceCurve.x.empty()) {
            referenceCurve = ref;
        }
        tracking.curves.push_back(angle);
        errors.curves.push_back(err);
        if (kind == "ASTFC") {
            pressures.curves.push_back(pa);
            pressures.curves.push_back(pb);
        }
    }
    tracking.curves.push_back(referenceCurve);  // drawn last, so the dashed line stays visible
    if (!QDir(outDir).mkpath(QStringLiteral("plots"))) {
        if (error != nullptr) {
            *error = QStringLiteral("%1/plots: cannot create the directory").arg(outDir);
        }
        return false;
    }
    const QString base = QDir(outDir).filePath(QStringLiteral("plots/") + r.experiment.name);
    return renderPlotsPng(base + QStringLiteral("_tracking.png"), {tracking}, QSize(1100, 420),
                          error) &&
           renderPlotsPng(base + QStringLiteral("_error.png"), {errors, pressures},
                          QSize(1100, 760), error);
}

}  // namespace

const std::vector<std::pair<std::string, double>>& referencePlantAstfcGains() {
    static const std::vector<std::pair<std::string, double>> gains = {
        {"mode", 0.0},
        {"slope_per_s", 60.0},
        {"robust_gain_deg_per_s2", 800.0},
        {"boundary_layer_deg_per_s", 20.0},
        {"nominal_gain_deg_per_s2_per_bar", 3327.0},
        {"fa_gain_per_s", 25.0},
        {"fa_harmonics", 6.0},
        {"fa_weight_limit_deg_per_s2", 20000.0},
        {"fa_leakage_per_s", 0.0},
        {"fuzzy_input_scale_s_per_deg", 0.1},
        {"fuzzy_gain_per_s2", 20.0},
        {"fuzzy_leakage_per_deg", 0.05},
        {"fuzzy_consequent_limit_deg_per_s2", 3000.0},
        {"velocity_bandwidth_hz", 150.0},
    };
    return gains;
}

Scenario paperScenario(const std::string& controllerKind, bool disturbance, double frequencyHz) {
    Scenario s;
    s.controllerKind = controllerKind;
    if (controllerKind == "ASTFC") {
        s.controllerParameters = referencePlantAstfcGains();
    }
    s.trajectoryKind = TrajectoryKind::Sine;
    s.sine.amplitudeDeg = 30.0;
    s.sine.frequencyHz = frequencyHz;
    s.sine.offsetDeg = 0.0;
    const double period = 1.0 / frequencyHz;
    s.durationS = 12.0 * period;
    s.sine.durationS = s.durationS;
    s.metricsStartS = kPaperLearningCycles * period;
    s.seed = 2026;
    s.disturbance.kind = disturbance ? DisturbanceKind::Paper : DisturbanceKind::None;
    return s;
}

bool reproducePaper(const QString& outDir, QString* error) {
    std::vector<ExperimentResult> results;
    for (const PaperExperiment& e : {PaperExperiment{QStringLiteral("no_disturbance"), false},
                                     PaperExperiment{QStringLiteral("disturbance"), true}}) {
        ExperimentResult r{e, {}};
        for (const auto& kind : kControllers) {
            r.runs.emplace_back(kind, runScenario(paperScenario(kind, e.disturbance)));
        }
        if (!writePlots(outDir, r, error)) {
            return false;
        }
        results.push_back(std::move(r));
    }

    // A sweep of the reference frequency with the disturbance on.
    const std::vector<double> sweepHz = {0.1, 0.2, 0.3, 0.5};
    QJsonArray sweepJson;
    QString sweepTable;
    QTextStream sweep(&sweepTable);
    sweep << "| frequency | ASTFC p2p | ASTFC lag | FSMC p2p | FSMC lag | PID p2p | PID lag |\n"
          << "|---|---|---|---|---|---|---|\n";
    for (double hz : sweepHz) {
        sweep << "| " << hz << " Hz ";
        QJsonObject point{{QStringLiteral("frequency_hz"), hz}};
        for (const auto& kind : kControllers) {
            const RunResult run = runScenario(paperScenario(kind, true, hz));
            sweep << "| " << fmt(run.metrics.whole.peakToPeakErrorPct, 3) << " % | "
                  << fmt(run.metrics.whole.phaseLagDeg, 3) << " deg ";
            point[QString::fromStdString(kind)] = metricsToJson(run.metrics.whole);
        }
        sweep << "|\n";
        sweepJson.append(point);
    }

    // metrics.json
    QJsonArray experiments;
    for (const auto& r : results) {
        QJsonObject controllers;
        for (const auto& [kind, run] : r.runs) {
            QJsonObject m = runMetricsToJson(run.metrics);
            m[QStringLiteral("command_ripple_bar")] =
                commandRippleBar(run.run.samples, run.metrics.whole.tStartS);
            controllers[QString::fromStdString(kind)] = m;
        }
        experiments.append(QJsonObject{{QStringLiteral("name"), r.experiment.name},
                                       {QStringLiteral("disturbance"), r.experiment.disturbance},
                                       {QStringLiteral("controllers"), controllers}});
    }
    const QJsonObject metricsJson{
        {QStringLiteral("reference"), QStringLiteral("sine, 30 deg amplitude, 0.2 Hz, 12 cycles")},
        {QStringLiteral("learning_cycles_excluded"), kPaperLearningCycles},
        {QStringLiteral("experiments"), experiments},
        {QStringLiteral("frequency_sweep_with_disturbance"), sweepJson}};
    if (!writeFileAtomically(QDir(outDir).filePath(QStringLiteral("metrics.json")),
                             QJsonDocument(metricsJson).toJson(QJsonDocument::Indented), error)) {
        return false;
    }

    // results.md
    QString md;
    QTextStream out(&md);
    const Scenario example = paperScenario("ASTFC", true);
    out << "# Reproduction of the paper's experiments\n\n"
        << "Written by `softcpm-cli reproduce-paper --out DIR`; every number below comes from "
           "that run. Reference plant (docs/plant.md); the ASTFC runs the paper's law (mode 0) "
           "with the gains tuned on this plant (`referencePlantAstfcGains()`, the defaults "
           "before the robust defaults of docs/controller.md), the FSMC and the PID their "
           "default gains; 1 kHz, seed "
        << example.seed << ".\n\n"
        << "Reference: sine of 30 deg amplitude at 0.2 Hz about 0 deg for 12 cycles (60 s). The "
           "paper does not give its amplitude and frequency; this is a typical CPM wave. "
           "Whole-run figures are over cycles "
        << kPaperLearningCycles << " to 11 (the first " << kPaperLearningCycles
        << " cycles are left to the Fourier approximation to learn; per-cycle figures show the "
           "learning). Peak-to-peak error and phase lag of the whole run are those of the worst "
           "of these cycles, measured on the sensed angle. Command ripple is the RMS of the "
           "control "
           "pressure minus its 50 ms moving average over the same cycles: what the valves turn "
           "into buzzing rather than motion (mostly angle-sensor noise through the velocity "
           "observer).\n\n"
        << "The disturbance is the `paper` profile of docs/plant.md (the shape of the paper's "
           "Figure 9 is lost): smooth 2 N*m cylinder pulses every 10 s on a 1 N*m, 0.05 Hz "
           "wave.\n\n";
    const char* paperTable[2][2] = {{"lost from the text", "1.75 % / 0.16 deg"},
                                    {"1.1 % / 0.13 deg", "3.3 % / 0.18 deg"}};
    for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& r = results[i];
        out << "## "
            << (r.experiment.disturbance ? "With disturbance (paper Table 3)"
                                         : "Without disturbance (paper Table 2)")
            << "\n\n"
            << "| controller | peak-to-peak error | phase lag | phase lag | RMS error | max abs "
               "error "
               "| command ripple | paper (p2p / lag) | cycles to <= 0.5 % and <= 0.1 deg |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
        for (const auto& [kind, run] : r.runs) {
            const TrackingMetrics& w = run.metrics.whole;
            const QString paper = kind == "ASTFC"  ? QString::fromLatin1(paperTable[i][0])
                                  : kind == "FSMC" ? QString::fromLatin1(paperTable[i][1])
                                                   : QStringLiteral("not in the paper");
            const int learnt = cyclesToMeet(run.metrics, 0.5, 0.1);
            out << "| " << QString::fromStdString(kind) << " | " << fmt(w.peakToPeakErrorPct, 3)
                << " % | " << fmt(w.phaseLagDeg, 4) << " deg | " << fmt(w.phaseLagMs, 2) << " ms | "
                << fmt(w.rmsErrorDeg, 4) << " deg | " << fmt(w.maxAbsErrorDeg, 4) << " deg | "
                << fmt(commandRippleBar(run.run.samples, run.metrics.whole.tStartS), 3) << " bar | "
                << paper << " | "
                << (learnt < 0 ? QStringLiteral("not met")
                               : QStringLiteral("from cycle %1").arg(learnt))
                << " |\n";
        }
        out << "\nPer cycle (peak-to-peak error % / phase lag deg):\n\n| cycle |";
        for (const auto& [kind, run] : r.runs) {
            out << " " << QString::fromStdString(kind) << " |";
        }
        out << "\n|---|";
        for (std::size_t k = 0; k < r.runs.size(); ++k) {
            out << "---|";
        }
        out << "\n";
        const std::size_t cycles = r.runs.front().second.metrics.cycles.size();
        for (std::size_t c = 0; c < cycles; ++c) {
            out << "| " << c << " |";
            for (const auto& [kind, run] : r.runs) {
                const auto& m = run.metrics.cycles[c];
                out << " " << fmt(m.peakToPeakErrorPct, 3) << " / " << fmt(m.phaseLagDeg, 4)
                    << " |";
            }
            out << "\n";
        }
        out << "\n![tracking](plots/" << r.experiment.name << "_tracking.png)\n\n![error](plots/"
            << r.experiment.name << "_error.png)\n\n";
    }
    out << "## Frequency sweep (30 deg amplitude, with disturbance)\n\n" << sweepTable << "\n";
    out.flush();
    return writeFileAtomically(QDir(outDir).filePath(QStringLiteral("results.md")), md.toUtf8(),
                               error);
}

}  // namespace softcpm
