#include "ui/WhatIfPanel.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QVector>
#include <algorithm>
#include <stdexcept>

#include "ui/AppContext.h"
#include "ui/PlotCurves.h"
#include "ui/records/SessionExport.h"

namespace softcpm {

namespace {

constexpr std::size_t kMaxPlotPoints = 4000;
constexpr std::size_t kMinRunningSamples = 1000;

/// Every n-th point, so that a long session stays at most kMaxPlotPoints per curve.
void setDecimated(QwtPlotCurve* curve, const std::vector<double>& t, const std::vector<double>& y) {
    const std::size_t step =
        std::max<std::size_t>(1, (t.size() + kMaxPlotPoints - 1) / kMaxPlotPoints);
    QVector<double> x;
    QVector<double> v;
    for (std::size_t i = 0; i < t.size() && i < y.size(); i += step) {
        x.append(t[i]);
        v.append(y[i]);
    }
    curve->setSamples(x, v);
}

}  // namespace

std::optional<RecordedMotion> WhatIfPanel::motionFromSamples(
    const std::vector<RecordedSample>& samples, QString* problem) {
    RecordedMotion motion;
    for (const RecordedSample& s : samples) {
        if (s.state == QLatin1String("running")) {
            motion.timeS.push_back(s.timeS);
            motion.referenceDeg.push_back(s.referenceDeg);
            motion.angleDeg.push_back(s.angleDeg);
        }
    }
    if (motion.timeS.size() < kMinRunningSamples) {
        if (problem != nullptr) {
            *problem = QCoreApplication::translate(
                           "softcpm::WhatIfPanel",
                           "fewer than %1 samples in the running state (%2): a session's "
                           "samples.csv from softcpm-cli session, an export, or a recorded "
                           "session")
                           .arg(kMinRunningSamples)
                           .arg(motion.timeS.size());
        }
        return std::nullopt;
    }
    motion.samplePeriodS =
        (motion.timeS.back() - motion.timeS.front()) / double(motion.timeS.size() - 1);
    if (!(motion.samplePeriodS > 1e-4 && motion.samplePeriodS < 0.011)) {
        if (problem != nullptr) {
            *problem = QCoreApplication::translate(
                "softcpm::WhatIfPanel",
                "the running samples are not evenly spaced at 0.1 to 10 ms");
        }
        return std::nullopt;
    }
    return motion;
}

WhatIfPanel::WhatIfPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    m_sessionLabel = new QLabel(this);
    m_sessions = new QComboBox(this);
    m_sessions->setObjectName(QStringLiteral("whatIfSessions"));
    m_sessions->setMinimumContentsLength(28);
    m_sessions->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_sessionLabel->setBuddy(m_sessions);
    m_loadSessionButton = new QPushButton(this);
    m_loadSessionButton->setObjectName(QStringLiteral("whatIfLoadSession"));
    m_loadFileButton = new QPushButton(this);
    m_loadFileButton->setObjectName(QStringLiteral("whatIfLoadFile"));
    m_motionLabel = new QLabel(this);
    m_motionLabel->setObjectName(QStringLiteral("whatIfMotion"));
    m_motionLabel->setWordWrap(true);
    m_setLabel = new QLabel(this);
    m_sets = new QComboBox(this);
    m_sets->setObjectName(QStringLiteral("whatIfGainSet"));
    m_sets->setMinimumContentsLength(24);
    m_sets->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_setLabel->setBuddy(m_sets);
    m_replayButton = new QPushButton(this);
    m_replayButton->setObjectName(QStringLiteral("whatIfReplay"));

    m_plot = new QwtPlot(this);
    m_plot->setObjectName(QStringLiteral("whatIfPlot"));
    m_plot->setCanvasBackground(Qt::white);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::SolidLine);
    grid->attach(m_plot);
    m_plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    m_plot->setMinimumHeight(140);
    m_reference = addAntialiasedCurve(m_plot, QColor(120, 120, 120), 1.2, Qt::DashLine);
    m_recorded = addAntialiasedCurve(m_plot, QColor(31, 119, 180), 1.6, Qt::SolidLine);
    m_replay = addAntialiasedCurve(m_plot, QColor(214, 39, 40), 1.6, Qt::SolidLine);

    m_metrics = new QTableWidget(2, 3, this);
    m_metrics->setObjectName(QStringLiteral("whatIfMetrics"));
    m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_metrics->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_metrics->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_metrics->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) {
            m_metrics->setItem(r, c, new QTableWidgetItem(QStringLiteral("-")));
        }
    }
    m_metrics->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_metrics->resizeRowsToContents();
    m_metrics->setFixedHeight(m_metrics->horizontalHeader()->sizeHint().height() +
                              m_metrics->rowHeight(0) + m_metrics->rowHeight(1) +
                              2 * m_metrics->frameWidth());
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("whatIfStatus"));
    m_status->setWordWrap(true);

    auto* source = new QHBoxLayout;
    source->addWidget(m_sessionLabel);
    source->addWidget(m_sessions, 1);
    source->addWidget(m_loadSessionButton);
    source->addWidget(m_loadFileButton);
    auto* candidate = new QHBoxLayout;
    candidate->addWidget(m_setLabel);
    candidate->addWidget(m_sets, 1);
    candidate->addWidget(m_replayButton);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(source);
    layout->addWidget(m_motionLabel);
    layout->addLayout(candidate);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_metrics);
    layout->addWidget(m_status);

    connect(m_loadSessionButton, &QPushButton::clicked, this, [this] {
        const qint64 id = m_sessions->currentData().toLongLong();
        if (id > 0) {
            loadSession(id);
        }
    });
    connect(m_loadFileButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Recorded samples"), QString(),
                                                          tr("Samples (*.csv)"));
        if (!path.isEmpty()) {
            loadSamplesFile(path);
        }
    });
    connect(m_replayButton, &QPushButton::clicked, this, [this] {
        const QStringList key = m_sets->currentData().toStringList();
        if (key.size() == 2) {
            startReplay(key[0], key[1]);
        } else {
            showStatus(tr("Choose a gain set to replay."), true);
        }
    });
    connect(&m_context, &AppContext::identifiedModelChanged, this, [this] { refreshEnabled(); });
    connect(&m_context, &AppContext::userChanged, this, [this] {
        refreshSessions();
        refreshGainSets();
    });
    retranslateUi();
    refreshSessions();
    refreshGainSets();
    refreshEnabled();
}

WhatIfPanel::~WhatIfPanel() {
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

void WhatIfPanel::showStatus(const QString& text, bool error) {
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

QString WhatIfPanel::statusText() const { return m_status->text(); }

std::size_t WhatIfPanel::recordedPointCount() const { return m_recorded->dataSize(); }
std::size_t WhatIfPanel::replayPointCount() const { return m_replay->dataSize(); }

QString WhatIfPanel::metricText(int row, int column) const {
    const QTableWidgetItem* i = m_metrics->item(row, column);
    return i == nullptr ? QString() : i->text();
}

void WhatIfPanel::refreshSessions() {
    const qint64 current = m_sessions->currentData().toLongLong();
    m_sessions->clear();
    RecordStore* store = m_context.records();
    if (store != nullptr && m_context.can(Role::Engineer)) {
        try {
            for (const SessionRecord& s : store->recentSessions(200)) {
                if (s.sampleCount < static_cast<qint64>(kMinRunningSamples)) {
                    continue;
                }
                m_sessions->addItem(
                    tr("#%1 %2, %3, %4 samples")
                        .arg(s.id)
                        .arg(s.startedAt.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                             s.controllerKind)
                        .arg(s.sampleCount),
                    s.id);
            }
        } catch (const RecordsError& e) {
            showStatus(tr("Cannot read the sessions: %1").arg(e.message()), true);
        }
    }
    const int index = m_sessions->findData(current);
    if (index >= 0) {
        m_sessions->setCurrentIndex(index);
    }
    refreshEnabled();
}

void WhatIfPanel::refreshGainSets() {
    const QVariant current = m_sets->currentData();
    m_sets->clear();
    RecordStore* store = m_context.records();
    if (store != nullptr && m_context.can(Role::Engineer)) {
        try {
            for (const GainSet& s : store->gainSets()) {
                m_sets->addItem(QStringLiteral("%1: %2").arg(s.controllerKind, s.name),
                                QStringList{s.controllerKind, s.name});
            }
        } catch (const RecordsError& e) {
            showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        }
    }
    const int index = m_sets->findData(current);
    if (index >= 0) {
        m_sets->setCurrentIndex(index);
    }
    refreshEnabled();
}

void WhatIfPanel::refreshEnabled() {
    const bool engineer = m_context.can(Role::Engineer);
    const bool busy = isReplaying();
    m_loadSessionButton->setEnabled(engineer && !busy && m_sessions->count() > 0);
    m_loadFileButton->setEnabled(engineer && !busy);
    m_replayButton->setEnabled(engineer && !busy && m_motion.has_value() && m_sets->count() > 0 &&
                               m_context.identifiedModel().has_value());
}

bool WhatIfPanel::loadSamplesFile(const QString& path) {
    std::vector<RecordedSample> samples;
    try {
        samples = importSamplesCsv(path);
    } catch (const RecordsError& e) {
        showStatus(tr("Samples not loaded: %1").arg(e.message()), true);
        return false;
    }
    QString problem;
    std::optional<RecordedMotion> motion = motionFromSamples(samples, &problem);
    if (!motion) {
        showStatus(tr("Samples not loaded: %1: %2").arg(path, problem), true);
        return false;
    }
    setMotion(std::move(*motion), path);
    return true;
}

bool WhatIfPanel::loadSession(qint64 sessionId) {
    Database* db = m_context.database();
    if (db == nullptr) {
        showStatus(tr("No records database is open."), true);
        return false;
    }
    std::vector<RecordedSample> samples;
    try {
        samples = loadSamples(*db, sessionId);
    } catch (const RecordsError& e) {
        showStatus(tr("Session #%1 not loaded: %2").arg(sessionId).arg(e.message()), true);
        return false;
    }
    QString problem;
    std::optional<RecordedMotion> motion = motionFromSamples(samples, &problem);
    if (!motion) {
        showStatus(tr("Session #%1 not loaded: %2").arg(sessionId).arg(problem), true);
        return false;
    }
    setMotion(std::move(*motion), tr("session #%1").arg(sessionId));
    return true;
}

void WhatIfPanel::setMotion(RecordedMotion motion, const QString& source) {
    m_motion = std::move(motion);
    m_motionSource = source;
    m_result.reset();
    m_replay->setSamples(QVector<double>{}, QVector<double>{});
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) {
            m_metrics->item(r, c)->setText(QStringLiteral("-"));
        }
    }
    plotMotion();
    retranslateUi();
    showStatus(tr("Motion loaded; choose a candidate gain set and replay it."), false);
    refreshEnabled();
}

void WhatIfPanel::plotMotion() {
    if (!m_motion) {
        return;
    }
    setDecimated(m_reference, m_motion->timeS, m_motion->referenceDeg);
    setDecimated(m_recorded, m_motion->timeS, m_motion->angleDeg);
    if (m_result) {
        setDecimated(m_replay, m_motion->timeS, m_result->replayAngleDeg);
    }
    m_plot->replot();
}

bool WhatIfPanel::startReplay(const QString& kind, const QString& gainSetName) {
    if (!m_context.can(Role::Engineer)) {
        showStatus(tr("The what-if replay needs the engineer role."), true);
        return false;
    }
    if (isReplaying()) {
        showStatus(tr("A replay is already running."), true);
        return false;
    }
    if (!m_motion) {
        showStatus(tr("Load a recorded session or a samples.csv first."), true);
        return false;
    }
    const std::optional<IdentifiedModel>& model = m_context.identifiedModel();
    if (!model) {
        showStatus(tr("No identified model: the replay runs on the identified plant."), true);
        return false;
    }
    RecordStore* store = m_context.records();
    std::optional<GainSet> set;
    try {
        if (store != nullptr) {
            for (const GainSet& s : store->gainSets(kind)) {
                if (s.name == gainSetName) {
                    set = s;
                }
            }
        }
    } catch (const RecordsError& e) {
        showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        return false;
    }
    if (!set) {
        showStatus(tr("There is no %1 gain set \"%2\".").arg(kind, gainSetName), true);
        return false;
    }
    std::vector<std::pair<std::string, double>> parameters;
    for (auto it = set->parameters.begin(); it != set->parameters.end(); ++it) {
        parameters.emplace_back(it.key().toStdString(), it.value().toDouble());
    }
    m_candidate = kind + QLatin1Char(' ') + gainSetName;
    const RecordedMotion motion = *m_motion;
    const IdentifiedModel identified = *model;
    const std::string controller = kind.toStdString();
    const double periodS = motion.timeS.back() - motion.timeS.front();
    m_thread = std::thread([this, motion, identified, controller, parameters, periodS] {
        std::optional<WhatIfResult> result;
        QString error;
        try {
            result = replayWhatIf(motion, identified, controller, parameters, periodS);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this, [this, result, error] { finishReplay(result, error); }, Qt::QueuedConnection);
    });
    showStatus(tr("Replaying %1 on the identified plant...").arg(m_candidate), false);
    refreshEnabled();
    return true;
}

void WhatIfPanel::finishReplay(std::optional<WhatIfResult> result, QString error) {
    if (m_thread.joinable()) {
        m_thread.join();
    }
    m_result = std::move(result);
    if (!m_result) {
        showStatus(tr("Replay failed: %1").arg(error), true);
        refreshEnabled();
        emit replayFinished(false);
        return;
    }
    const ReplayFigures* rows[] = {&m_result->recorded, &m_result->replay};
    for (int r = 0; r < 2; ++r) {
        m_metrics->item(r, 0)->setText(QString::number(rows[r]->rmsErrorDeg, 'f', 4));
        m_metrics->item(r, 1)->setText(QString::number(rows[r]->p95AbsErrorDeg, 'f', 4));
        m_metrics->item(r, 2)->setText(QString::number(rows[r]->maxAbsErrorDeg, 'f', 4));
    }
    plotMotion();
    retranslateUi();
    showStatus(tr("Replayed %1: RMS error %2 deg on the identified plant against %3 deg "
                  "recorded. A replay is a simulation of the identified model, not a promise.")
                   .arg(m_candidate)
                   .arg(m_result->replay.rmsErrorDeg, 0, 'f', 3)
                   .arg(m_result->recorded.rmsErrorDeg, 0, 'f', 3),
               false);
    refreshEnabled();
    emit replayFinished(true);
}

void WhatIfPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void WhatIfPanel::retranslateUi() {
    m_sessionLabel->setText(tr("Recorded &session:"));
    m_loadSessionButton->setText(tr("&Load session"));
    m_loadFileButton->setText(tr("samples.&csv..."));
    m_loadFileButton->setToolTip(tr("The samples.csv of softcpm-cli session or of an export."));
    m_setLabel->setText(tr("Candidate &gain set:"));
    m_replayButton->setText(tr("&Replay"));
    m_motionLabel->setText(
        m_motion ? tr("Motion: %1, %2 s of running samples at %3 ms.")
                       .arg(m_motionSource)
                       .arg(m_motion->timeS.back() - m_motion->timeS.front(), 0, 'f', 1)
                       .arg(m_motion->samplePeriodS * 1e3, 0, 'f', 2)
                 : tr("No motion loaded: choose a recorded session or a samples.csv."));
    m_plot->setAxisTitle(QwtAxis::YLeft, tr("Angle (deg)"));
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_plot->setAccessibleName(tr("What-if angles"));
    m_reference->setTitle(tr("reference"));
    m_recorded->setTitle(tr("recorded"));
    m_replay->setTitle(m_candidate.isEmpty() ? tr("what-if") : tr("what-if: %1").arg(m_candidate));
    m_metrics->setHorizontalHeaderLabels(
        {tr("RMS error (deg)"), tr("95 % of abs error (deg)"), tr("Max abs error (deg)")});
    m_metrics->setVerticalHeaderLabels({tr("Recorded"), m_candidate.isEmpty()
                                                            ? tr("What-if")
                                                            : tr("What-if: %1").arg(m_candidate)});
    m_metrics->setAccessibleName(tr("What-if figures"));
}

}  // namespace softcpm
