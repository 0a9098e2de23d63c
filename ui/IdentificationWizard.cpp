#include "ui/IdentificationWizard.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QVector>
#include <algorithm>
#include <cmath>

#include "ui/AppContext.h"
#include "ui/GatedWizardPage.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

QString number(double value, int decimals) {
    return std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("-");
}

QwtPlot* makePlot(QWidget* parent, QwtPlotCurve** measured, QwtPlotCurve** model,
                  QwtPlotMarker** heldOut) {
    auto* plot = new QwtPlot(parent);
    plot->setCanvasBackground(Qt::white);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::SolidLine);
    grid->attach(plot);
    plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    plot->setMinimumHeight(140);
    *measured = new QwtPlotCurve;
    (*measured)->setPen(QColor(31, 119, 180), 1.4);
    (*measured)->attach(plot);
    *model = new QwtPlotCurve;
    (*model)->setPen(QColor(214, 39, 40), 1.4, Qt::DashLine);
    (*model)->attach(plot);
    *heldOut = new QwtPlotMarker;
    (*heldOut)->setLineStyle(QwtPlotMarker::VLine);
    (*heldOut)->setLinePen(QColor(90, 90, 90), 1.0, Qt::DotLine);
    (*heldOut)->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    (*heldOut)->attach(plot);
    return plot;
}

void plotTrace(const FitTrace& trace, QwtPlot* plot, QwtPlotCurve* measured, QwtPlotCurve* model,
               QwtPlotMarker* heldOut) {
    QVector<double> t(trace.timeS.begin(), trace.timeS.end());
    QVector<double> m(trace.measured.begin(), trace.measured.end());
    QVector<double> f(trace.model.begin(), trace.model.end());
    measured->setSamples(t, m);
    model->setSamples(t, f);
    heldOut->setVisible(trace.heldOutFrom < trace.timeS.size());
    if (trace.heldOutFrom < trace.timeS.size()) {
        heldOut->setXValue(trace.timeS[trace.heldOutFrom]);
    }
    plot->replot();
}

}  // namespace

IdentificationWizard::IdentificationWizard(AppContext& context, QWidget* parent)
    : QWizard(parent), m_context(context) {
    setObjectName(QStringLiteral("identificationWizard"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage, true);
    setOption(QWizard::NoBackButtonOnStartPage, true);

    // Safety.
    m_safetyPage = new GatedWizardPage([this] { return refusal().isEmpty(); });
    m_safetyText = new QLabel(m_safetyPage);
    m_safetyText->setWordWrap(true);
    m_anglesLabel = new QLabel(m_safetyPage);
    m_angles = new QLineEdit(m_safetyPage);
    m_angles->setObjectName(QStringLiteral("identificationAngles"));
    m_anglesLabel->setBuddy(m_angles);
    {
        QStringList angles;
        for (double a : m_context.factory().identificationConfig().plan.anglesDeg) {
            angles << QString::number(a, 'g', 6);
        }
        m_angles->setText(angles.join(QStringLiteral(", ")));
    }
    m_noPatient = new QCheckBox(m_safetyPage);
    m_noPatient->setObjectName(QStringLiteral("noPatientAttached"));
    m_refusalLabel = new QLabel(m_safetyPage);
    m_refusalLabel->setObjectName(QStringLiteral("identificationRefusal"));
    m_refusalLabel->setWordWrap(true);
    m_refusalLabel->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    auto* angles = new QHBoxLayout;
    angles->addWidget(m_anglesLabel);
    angles->addWidget(m_angles, 1);
    auto* safety = new QVBoxLayout(m_safetyPage);
    safety->addWidget(m_safetyText);
    safety->addLayout(angles);
    safety->addWidget(m_noPatient);
    safety->addWidget(m_refusalLabel);
    safety->addStretch(1);
    setPage(SafetyPageId, m_safetyPage);

    // Run.
    m_runPage = new GatedWizardPage([this] {
        return !isRunning() && m_outcome.has_value() &&
               (m_outcome->status == IdentificationStatus::Identified ||
                m_outcome->status == IdentificationStatus::Refused);
    });
    m_runText = new QLabel(m_runPage);
    m_runText->setWordWrap(true);
    m_progress = new QProgressBar(m_runPage);
    m_progress->setObjectName(QStringLiteral("identificationProgress"));
    m_progress->setRange(0, 100);
    m_cancelButton = new QPushButton(m_runPage);
    m_cancelButton->setObjectName(QStringLiteral("cancelIdentification"));
    m_runStatus = new QLabel(m_runPage);
    m_runStatus->setObjectName(QStringLiteral("identificationStatus"));
    m_runStatus->setWordWrap(true);
    m_runStatus->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* progress = new QHBoxLayout;
    progress->addWidget(m_progress, 1);
    progress->addWidget(m_cancelButton);
    auto* run = new QVBoxLayout(m_runPage);
    run->addWidget(m_runText);
    run->addLayout(progress);
    run->addWidget(m_runStatus);
    run->addStretch(1);
    setPage(RunPageId, m_runPage);

    // Result.
    m_resultPage = new GatedWizardPage([this] { return m_outcome.has_value(); });
    m_resultPage->setFinalPage(true);
    m_verdict = new QLabel(m_resultPage);
    m_verdict->setObjectName(QStringLiteral("identificationVerdict"));
    m_verdict->setWordWrap(true);
    m_fits = new QTableWidget(0, 5, m_resultPage);
    m_fits->setObjectName(QStringLiteral("identificationFits"));
    m_fits->verticalHeader()->setVisible(false);
    m_fits->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_fits->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_fits->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_valvePlot = makePlot(m_resultPage, &m_valveMeasured, &m_valveModel, &m_valveHeldOut);
    m_valvePlot->setObjectName(QStringLiteral("valveFitPlot"));
    m_accelerationPlot = makePlot(m_resultPage, &m_accelerationMeasured, &m_accelerationModel,
                                  &m_accelerationHeldOut);
    m_accelerationPlot->setObjectName(QStringLiteral("accelerationFitPlot"));
    // The fit uses only the samples where the joint slides: dots, because the times between
    // them (where friction held the joint) have nothing to join.
    for (QwtPlotCurve* curve : {m_accelerationMeasured, m_accelerationModel}) {
        curve->setStyle(QwtPlotCurve::Dots);
        curve->setPen(curve->pen().color(), 2.0);
    }
    auto* plots = new QHBoxLayout;
    plots->addWidget(m_valvePlot, 1);
    plots->addWidget(m_accelerationPlot, 1);
    auto* result = new QVBoxLayout(m_resultPage);
    result->addWidget(m_verdict);
    result->addWidget(m_fits);
    result->addLayout(plots, 1);
    setPage(ResultPageId, m_resultPage);
    setStartId(SafetyPageId);

    m_progressTimer.setInterval(50);
    connect(&m_progressTimer, &QTimer::timeout, this, [this] {
        if (m_progressPermille) {
            m_progress->setValue(m_progressPermille->load() / 10);
        }
    });
    connect(m_cancelButton, &QPushButton::clicked, this, &IdentificationWizard::cancelRun);
    connect(m_noPatient, &QCheckBox::toggled, this, [this] { refreshRefusal(); });
    connect(m_angles, &QLineEdit::textChanged, this, [this] { refreshRefusal(); });
    connect(this, &QWizard::currentIdChanged, this, [this](int id) {
        if (id == RunPageId && !isRunning() && !m_outcome) {
            startRun();
        }
        if (id == ResultPageId) {
            showResult();
        }
    });
    resize(900, 680);
    retranslateUi();
    refreshRefusal();
}

IdentificationWizard::~IdentificationWizard() {
    if (m_cancel) {
        m_cancel->store(true);
    }
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

IdentificationRunConfig IdentificationWizard::configFromPage(QString* problem) const {
    IdentificationRunConfig config = m_context.factory().identificationConfig();
    std::vector<double> angles;
    for (const QString& part : m_angles->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double a = part.trimmed().toDouble(&ok);
        if (!ok) {
            if (problem != nullptr) {
                *problem =
                    tr("Holding angles: \"%1\" is not a number (give 3 to 9 ascending angles "
                       "in deg, e.g. -15, 0, 15).")
                        .arg(part.trimmed());
            }
            return config;
        }
        angles.push_back(a);
    }
    config.plan.anglesDeg = angles;
    if (const std::string why = checkIdentificationRun(config);
        !why.empty() && problem != nullptr) {
        *problem = tr("Refused: %1.").arg(QString::fromStdString(why));
    }
    return config;
}

QString IdentificationWizard::refusal() const { return m_refusal; }

void IdentificationWizard::refreshRefusal() {
    QString why;
    const HostPhase phase = m_context.session().phase();
    if (!m_context.can(Role::Engineer)) {
        why = tr("Identification needs the engineer role.");
    } else if (phase == HostPhase::Running || phase == HostPhase::Preparing) {
        why =
            tr("A session is running: identification needs the machine. Stop the session "
               "first.");
    } else if (const QString device = m_context.factory().identificationRefusal();
               !device.isEmpty()) {
        why = device;
    } else {
        configFromPage(&why);
        if (why.isEmpty() && !m_noPatient->isChecked()) {
            why = tr("Confirm that no patient is attached to the machine.");
        }
    }
    m_refusal = why;
    m_refusalLabel->setText(why);
    m_noPatient->setEnabled(m_context.can(Role::Engineer));
    GatedWizardPage::refresh(m_safetyPage);
}

void IdentificationWizard::setNoPatientAttached(bool confirmed) {
    m_noPatient->setChecked(confirmed);
}

void IdentificationWizard::setAnglesText(const QString& text) { m_angles->setText(text); }

int IdentificationWizard::progressPercent() const { return m_progress->value(); }

QString IdentificationWizard::statusText() const { return m_status; }

bool IdentificationWizard::startRun() {
    refreshRefusal();
    if (!m_refusal.isEmpty()) {
        m_status = m_refusal;
        m_runStatus->setText(m_status);
        return false;
    }
    if (isRunning()) {
        return false;
    }
    QString problem;
    const IdentificationRunConfig config = configFromPage(&problem);
    m_outcome.reset();
    m_stored = false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_progressPermille = std::make_shared<std::atomic<int>>(0);
    m_progress->setValue(0);
    m_progressTimer.start();
    auto cancel = m_cancel;
    auto progress = m_progressPermille;
    RigFactory& factory = m_context.factory();
    m_thread = std::thread([this, &factory, config, cancel, progress] {
        std::optional<IdentificationRunOutcome> outcome;
        QString error;
        try {
            outcome = factory.identify(
                config,
                [progress](double f) {
                    progress->store(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * 1000)));
                },
                cancel.get());
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        // The wizard joins this thread before it goes, so it is alive for the queued call.
        QMetaObject::invokeMethod(
            this,
            [this, outcome = std::move(outcome), error]() mutable {
                finishRun(std::move(outcome), error);
            },
            Qt::QueuedConnection);
    });
    m_status =
        tr("Identifying: the joint moves between the holding angles with a small "
           "excitation; the supervisor watches every tick.");
    m_runStatus->setText(m_status);
    m_runStatus->setStyleSheet(QString());
    m_cancelButton->setEnabled(true);
    button(QWizard::BackButton)->setEnabled(false);
    GatedWizardPage::refresh(m_runPage);
    return true;
}

void IdentificationWizard::cancelRun() {
    if (m_cancel && isRunning()) {
        m_cancel->store(true);
        m_status = tr("Cancelling: the session stops and ramps down to the safe state...");
        m_runStatus->setText(m_status);
    }
}

void IdentificationWizard::finishRun(std::optional<IdentificationRunOutcome> outcome,
                                     QString error) {
    if (m_thread.joinable()) {
        m_thread.join();
    }
    m_progressTimer.stop();
    m_cancelButton->setEnabled(false);
    m_outcome = std::move(outcome);
    bool bad = true;
    if (!m_outcome) {
        m_status = tr("The identification could not start: %1. Nothing was stored.").arg(error);
    } else {
        const QString message = QString::fromStdString(m_outcome->message);
        switch (m_outcome->status) {
            case IdentificationStatus::Identified:
                m_progress->setValue(100);
                m_status = tr("Identified in %1 s of machine time. Next shows the fits.")
                               .arg(m_outcome->machineTimeS, 0, 'f', 1);
                bad = false;
                break;
            case IdentificationStatus::Refused:
                m_progress->setValue(100);
                m_status = tr("The run completed but a fit is below its quality: %1. Next shows "
                              "the fits; nothing will be stored.")
                               .arg(message);
                break;
            case IdentificationStatus::Fault:
                m_status = tr("Stopped by a fault: %1").arg(message);
                break;
            case IdentificationStatus::Cancelled:
                m_status =
                    tr("Cancelled: the session stopped and ramped down to the safe state. "
                       "Nothing was stored.");
                break;
        }
    }
    m_runStatus->setText(m_status);
    m_runStatus->setStyleSheet(bad ? QStringLiteral("color: #b00020;") : QString());
    if (button(QWizard::BackButton) != nullptr) {
        button(QWizard::BackButton)->setEnabled(true);
    }
    GatedWizardPage::refresh(m_runPage);
    emit runFinished();
    if (m_closeWhenStopped) {
        QWizard::done(QDialog::Rejected);
    }
}

void IdentificationWizard::showResult() {
    if (!m_outcome) {
        return;
    }
    const IdentificationResult& r = m_outcome->result;
    const IdentifiedModel& m = r.model;
    const IdentificationCriteria criteria;
    struct Row {
        QString quantity, value, uncertainty, vaf, required;
    };
    const std::vector<Row> rows{
        {tr("Valve time constant (ms)"), number(m.valveTimeConstantS.value * 1e3, 2),
         number(m.valveTimeConstantS.uncertainty * 1e3, 2), number(m.valveVafPercent, 1),
         number(criteria.minValveVafPercent, 0)},
        {tr("Valve dead time (ms)"), number(m.valveDeadTimeS.value * 1e3, 3),
         number(m.valveDeadTimeS.uncertainty * 1e3, 3), number(m.valveVafPercent, 1),
         number(criteria.minValveVafPercent, 0)},
        {tr("Control gain b (deg/s^2/bar)"), number(m.controlGain.value, 0),
         number(m.controlGain.uncertainty, 0), number(m.controlGainVafPercent, 1),
         number(criteria.minControlGainVafPercent, 0)},
        {tr("Holding dp at 0 deg (bar)"),
         m.staticMap.coefficients.empty() ? QStringLiteral("-")
                                          : number(m.staticMap.holdBar(0.0), 3),
         QStringLiteral("-"), number(m.staticMap.vafPercent, 1),
         number(criteria.minStaticMapVafPercent, 0)},
        {tr("Stiffness at 0 deg (bar/deg)"),
         m.staticMap.coefficients.empty() ? QStringLiteral("-")
                                          : number(m.staticMap.slopeBarPerDeg(0.0), 4),
         QStringLiteral("-"), number(m.staticMap.vafPercent, 1),
         number(criteria.minStaticMapVafPercent, 0)},
        {tr("Friction (bar of dp)"), number(m.staticMap.frictionBar.value, 3),
         number(m.staticMap.frictionBar.uncertainty, 3), QStringLiteral("-"), QStringLiteral("-")},
    };
    m_fits->setRowCount(static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const QString cells[] = {rows[i].quantity, rows[i].value, rows[i].uncertainty, rows[i].vaf,
                                 rows[i].required};
        for (int c = 0; c < 5; ++c) {
            m_fits->setItem(static_cast<int>(i), c, new QTableWidgetItem(cells[c]));
        }
    }
    m_fits->resizeRowsToContents();
    int height = m_fits->horizontalHeader()->sizeHint().height() + 2 * m_fits->frameWidth();
    for (int row = 0; row < m_fits->rowCount(); ++row) {
        height += m_fits->rowHeight(row);
    }
    m_fits->setFixedHeight(height);  // every row visible, no scroll bar
    plotTrace(r.valveTrace, m_valvePlot, m_valveMeasured, m_valveModel, m_valveHeldOut);
    plotTrace(r.accelerationTrace, m_accelerationPlot, m_accelerationMeasured, m_accelerationModel,
              m_accelerationHeldOut);
    retranslateUi();
}

bool IdentificationWizard::storeModel() {
    if (!m_outcome || m_outcome->status != IdentificationStatus::Identified ||
        !m_outcome->result.accepted) {
        m_status = m_outcome
                       ? tr("Nothing stored: %1").arg(QString::fromStdString(m_outcome->message))
                       : tr("Nothing stored: no identification has run.");
        return false;
    }
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        m_status = tr("Storing the model needs the engineer role.");
        return false;
    }
    if (m_stored) {
        return true;
    }
    const IdentifiedModel& m = m_outcome->result.model;
    const QString before =
        m_context.identifiedModel()
            ? QStringLiteral("tau %1 ms, D %2 ms, b %3 deg/s^2/bar")
                  .arg(number(m_context.identifiedModel()->valveTimeConstantS.value * 1e3, 2),
                       number(m_context.identifiedModel()->valveDeadTimeS.value * 1e3, 2),
                       number(m_context.identifiedModel()->controlGain.value, 0))
            : QString();
    const QString after =
        QStringLiteral(
            "tau %1 +/- %2 ms, D %3 +/- %4 ms (VAF %5 %), b %6 +/- %7 deg/s^2/bar "
            "(VAF %8 %), static map VAF %9 %")
            .arg(number(m.valveTimeConstantS.value * 1e3, 2),
                 number(m.valveTimeConstantS.uncertainty * 1e3, 2),
                 number(m.valveDeadTimeS.value * 1e3, 2),
                 number(m.valveDeadTimeS.uncertainty * 1e3, 2), number(m.valveVafPercent, 1),
                 number(m.controlGain.value, 0), number(m.controlGain.uncertainty, 0),
                 number(m.controlGainVafPercent, 1), number(m.staticMap.vafPercent, 1));
    // The audit row first: a model that cannot be audited is not stored.
    if (RecordStore* store = m_context.records()) {
        try {
            store->recordCommissioning(*m_context.user(), QStringLiteral("identified_model"), 0,
                                       m_context.factory().deviceName() + QStringLiteral(" -> ") +
                                           m_context.factory().calibrationPath(),
                                       before, after);
        } catch (const RecordsError& e) {
            m_status = tr("Not stored: the audit log could not be written: %1").arg(e.message());
            return false;
        }
    }
    const QString error = m_context.factory().storeIdentifiedModel(m, m_outcome->machineTimeS);
    if (!error.isEmpty()) {
        m_status = tr("Not stored: %1").arg(error);
        return false;
    }
    m_stored = true;
    m_context.reloadIdentifiedModel();
    m_status = tr("Model stored in %1.").arg(m_context.factory().calibrationPath());
    return true;
}

std::size_t IdentificationWizard::valvePlotPoints() const { return m_valveMeasured->dataSize(); }

QString IdentificationWizard::fitTableText() const {
    QStringList lines;
    for (int r = 0; r < m_fits->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < m_fits->columnCount(); ++c) {
            cells << (m_fits->item(r, c) ? m_fits->item(r, c)->text() : QString());
        }
        lines << cells.join(QStringLiteral(" | "));
    }
    return lines.join(QLatin1Char('\n'));
}

int IdentificationWizard::nextId() const {
    switch (currentId()) {
        case SafetyPageId:
            return RunPageId;
        case RunPageId:
            return ResultPageId;
        default:
            return -1;
    }
}

bool IdentificationWizard::validateCurrentPage() {
    if (currentId() == SafetyPageId) {
        refreshRefusal();
        return m_refusal.isEmpty();
    }
    if (currentId() == ResultPageId) {
        if (!m_outcome || m_outcome->status != IdentificationStatus::Identified) {
            return true;  // Close: nothing to store
        }
        const bool ok = storeModel();
        m_verdict->setText(m_status);
        return ok;
    }
    return QWizard::validateCurrentPage();
}

void IdentificationWizard::done(int result) {
    if (isRunning()) {
        // Closing mid-run: stop through the session (safe state), close when it has ended.
        m_closeWhenStopped = true;
        cancelRun();
        return;
    }
    QWizard::done(result);
}

void IdentificationWizard::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWizard::changeEvent(event);
}

void IdentificationWizard::retranslateUi() {
    setWindowTitle(tr("Identify the machine"));
    const IdentificationRunConfig config = m_context.factory().identificationConfig();
    m_safetyPage->setTitle(tr("Before the identification"));
    m_safetyText->setText(
        tr("The identification moves the joint between holding angles with a small pressure "
           "excitation and a slow sweep, for about a minute of machine time, under the safety "
           "supervisor (machine range +/- %1 deg, pressures, speed). No patient may be attached: "
           "the excitation is not a therapy motion. The result is stored for this machine (%2) "
           "only when every fit meets its quality.")
            .arg(config.machineLimitDeg, 0, 'f', 0)
            .arg(m_context.factory().deviceName()));
    m_anglesLabel->setText(tr("&Holding angles (deg):"));
    m_noPatient->setText(tr("&No patient is attached to the machine"));
    m_runPage->setTitle(tr("Identification running"));
    m_runText->setText(
        tr("Cancel stops the session and ramps the joint down to the safe state; "
           "nothing is stored."));
    m_cancelButton->setText(tr("&Cancel run"));
    m_progress->setAccessibleName(tr("Identification progress"));
    m_resultPage->setTitle(tr("Fit results"));
    m_fits->setHorizontalHeaderLabels({tr("Quantity"), tr("Value"), tr("Uncertainty (1 s.e.)"),
                                       tr("VAF on held-out data (%)"), tr("Required VAF (%)")});
    const bool accepted = m_outcome && m_outcome->status == IdentificationStatus::Identified;
    if (m_outcome) {
        m_verdict->setText(
            accepted ? tr("Every fit meets its quality. Finish stores the model in the device "
                          "file of this machine (audited).")
                     : tr("Refused: %1").arg(QString::fromStdString(m_outcome->message)));
        m_verdict->setStyleSheet(accepted ? QString()
                                          : QStringLiteral("color: #b00020; font-weight: bold;"));
    }
    setButtonText(QWizard::FinishButton, accepted ? tr("&Store model") : tr("&Close"));
    m_valvePlot->setTitle(tr("Valve: pressure of muscle a"));
    m_valvePlot->setAxisTitle(QwtAxis::YLeft, tr("bar"));
    m_valvePlot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_valveMeasured->setTitle(tr("measured"));
    m_valveModel->setTitle(tr("model"));
    m_valveHeldOut->setLabel(QwtText(tr("held out")));
    m_accelerationPlot->setTitle(tr("Joint: acceleration while sliding"));
    m_accelerationPlot->setAxisTitle(QwtAxis::YLeft, tr("deg/s^2"));
    m_accelerationPlot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_accelerationMeasured->setTitle(tr("measured"));
    m_accelerationModel->setTitle(tr("model"));
    m_accelerationHeldOut->setLabel(QwtText(tr("held out")));
}

}  // namespace softcpm
