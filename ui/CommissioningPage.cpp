#include "ui/CommissioningPage.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <stdexcept>

#include "ui/AppContext.h"
#include "ui/BodePlot.h"
#include "ui/IdentificationWizard.h"
#include "ui/MarginWarning.h"
#include "ui/SessionHost.h"
#include "ui/WhatIfPanel.h"

namespace softcpm {

namespace {

enum ResultColumn { KindColumn, PhaseColumn, GainColumn, CrossoverColumn, ParametersColumn };
enum SetColumn {
    SetKindColumn,
    SetNameColumn,
    SetPhaseColumn,
    SetGainColumn,
    SetCrossoverColumn,
    SetSavedColumn
};

QString fixed(double value, int decimals) { return QString::number(value, 'f', decimals); }

QTableWidgetItem* item(const QString& text) {
    auto* i = new QTableWidgetItem(text);
    i->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return i;
}

QJsonObject plantJson(const LoopPlant& p) {
    return {{QStringLiteral("b_deg_per_s2_per_bar"), p.gainDegPerS2PerBar},
            {QStringLiteral("damping_per_s"), p.dampingPerS},
            {QStringLiteral("spring_per_s2"), p.springPerS2},
            {QStringLiteral("valve_time_constant_s"), p.valveTimeConstantS},
            {QStringLiteral("valve_dead_time_s"), p.valveDeadTimeS},
            {QStringLiteral("sample_period_s"), p.samplePeriodS}};
}

}  // namespace

CommissioningPage::CommissioningPage(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("commissioningTabs"));

    // --- Model and tuning ---
    m_tuningTab = new QWidget;
    m_modelBox = new QGroupBox(m_tuningTab);
    m_modelSummary = new QLabel(m_modelBox);
    m_modelSummary->setObjectName(QStringLiteral("modelSummary"));
    m_modelSummary->setWordWrap(true);
    m_modelSummary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_identifyButton = new QPushButton(m_modelBox);
    m_identifyButton->setObjectName(QStringLiteral("identifyMachine"));
    m_loadModelButton = new QPushButton(m_modelBox);
    m_loadModelButton->setObjectName(QStringLiteral("loadModelFile"));
    m_storedModelButton = new QPushButton(m_modelBox);
    m_storedModelButton->setObjectName(QStringLiteral("useStoredModel"));
    auto* modelButtons = new QHBoxLayout;
    modelButtons->addWidget(m_identifyButton);
    modelButtons->addWidget(m_loadModelButton);
    modelButtons->addWidget(m_storedModelButton);
    modelButtons->addStretch(1);
    auto* modelLayout = new QVBoxLayout(m_modelBox);
    modelLayout->addWidget(m_modelSummary);
    modelLayout->addLayout(modelButtons);

    m_tuneBox = new QGroupBox(m_tuningTab);
    m_phaseLabel = new QLabel(m_tuneBox);
    m_phaseTarget = new QDoubleSpinBox(m_tuneBox);
    m_phaseTarget->setObjectName(QStringLiteral("phaseMarginTarget"));
    m_phaseTarget->setRange(20.0, 80.0);
    m_phaseTarget->setDecimals(1);
    m_phaseTarget->setValue(35.0);
    m_phaseTarget->setSuffix(QStringLiteral(" deg"));
    m_phaseLabel->setBuddy(m_phaseTarget);
    m_gainLabel = new QLabel(m_tuneBox);
    m_gainTarget = new QDoubleSpinBox(m_tuneBox);
    m_gainTarget->setObjectName(QStringLiteral("gainMarginTarget"));
    m_gainTarget->setRange(3.0, 30.0);
    m_gainTarget->setDecimals(1);
    m_gainTarget->setValue(6.0);
    m_gainTarget->setSuffix(QStringLiteral(" dB"));
    m_gainLabel->setBuddy(m_gainTarget);
    m_periodLabel = new QLabel(m_tuneBox);
    m_period = new QDoubleSpinBox(m_tuneBox);
    m_period->setObjectName(QStringLiteral("referencePeriod"));
    m_period->setRange(0.5, 3600.0);
    m_period->setDecimals(1);
    m_period->setValue(5.0);
    m_period->setSuffix(QStringLiteral(" s"));
    m_periodLabel->setBuddy(m_period);
    m_tuneButton = new QPushButton(m_tuneBox);
    m_tuneButton->setObjectName(QStringLiteral("tune"));
    m_cancelButton = new QPushButton(m_tuneBox);
    m_cancelButton->setObjectName(QStringLiteral("cancelTuning"));
    m_progress = new QProgressBar(m_tuneBox);
    m_progress->setObjectName(QStringLiteral("tuningProgress"));
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    auto* targets = new QHBoxLayout;
    targets->addWidget(m_phaseLabel);
    targets->addWidget(m_phaseTarget);
    targets->addSpacing(8);
    targets->addWidget(m_gainLabel);
    targets->addWidget(m_gainTarget);
    targets->addSpacing(8);
    targets->addWidget(m_periodLabel);
    targets->addWidget(m_period);
    targets->addStretch(1);
    auto* run = new QHBoxLayout;
    run->addWidget(m_tuneButton);
    run->addWidget(m_cancelButton);
    run->addWidget(m_progress, 1);
    m_results = new QTableWidget(0, 5, m_tuneBox);
    m_results->setObjectName(QStringLiteral("tuningResults"));
    m_results->verticalHeader()->setVisible(false);
    m_results->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_results->setSelectionMode(QAbstractItemView::SingleSelection);
    m_results->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_results->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_results->horizontalHeader()->setSectionResizeMode(ParametersColumn, QHeaderView::Stretch);
    m_results->setWordWrap(false);
    m_results->setMinimumHeight(110);
    m_setNameLabel = new QLabel(m_tuneBox);
    m_setName = new QLineEdit(m_tuneBox);
    m_setName->setObjectName(QStringLiteral("tunedSetName"));
    m_setName->setMaxLength(100);
    m_setNameLabel->setBuddy(m_setName);
    m_saveButton = new QPushButton(m_tuneBox);
    m_saveButton->setObjectName(QStringLiteral("saveTunedSet"));
    auto* save = new QHBoxLayout;
    save->addWidget(m_setNameLabel);
    save->addWidget(m_setName, 1);
    save->addWidget(m_saveButton);
    auto* tuneLayout = new QVBoxLayout(m_tuneBox);
    tuneLayout->addLayout(targets);
    tuneLayout->addLayout(run);
    tuneLayout->addWidget(m_results, 1);
    tuneLayout->addLayout(save);

    m_bode = new BodePlot(m_tuningTab);
    m_bode->setObjectName(QStringLiteral("bodePlot"));
    auto* left = new QWidget(m_tuningTab);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_modelBox);
    leftLayout->addWidget(m_tuneBox, 1);
    // The controls scroll rather than push the window past a 1366x768 screen.
    auto* leftScroll = new QScrollArea(m_tuningTab);
    leftScroll->setWidgetResizable(true);
    leftScroll->setFrameShape(QFrame::NoFrame);
    leftScroll->setWidget(left);
    auto* split = new QSplitter(Qt::Horizontal, m_tuningTab);
    split->setChildrenCollapsible(false);
    split->addWidget(leftScroll);
    split->addWidget(m_bode);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    auto* tuningLayout = new QVBoxLayout(m_tuningTab);
    tuningLayout->addWidget(split);

    // --- Gain sets ---
    m_setsTab = new QWidget;
    m_sets = new QTableWidget(0, 6, m_setsTab);
    m_sets->setObjectName(QStringLiteral("gainSetTable"));
    m_sets->verticalHeader()->setVisible(false);
    m_sets->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_sets->setSelectionMode(QAbstractItemView::SingleSelection);
    m_sets->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_sets->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_sets->horizontalHeader()->setSectionResizeMode(SetNameColumn, QHeaderView::Stretch);
    m_useSetButton = new QPushButton(m_setsTab);
    m_useSetButton->setObjectName(QStringLiteral("useGainSet"));
    m_setsHint = new QLabel(m_setsTab);
    m_setsHint->setWordWrap(true);
    auto* setButtons = new QHBoxLayout;
    setButtons->addWidget(m_useSetButton);
    setButtons->addWidget(m_setsHint, 1);
    auto* setsLayout = new QVBoxLayout(m_setsTab);
    setsLayout->addWidget(m_sets, 1);
    setsLayout->addLayout(setButtons);

    // --- What-if ---
    m_whatIf = new WhatIfPanel(m_context);
    m_whatIf->setObjectName(QStringLiteral("whatIfPanel"));

    m_tabs->addTab(m_tuningTab, QString());
    m_tabs->addTab(m_setsTab, QString());
    m_tabs->addTab(m_whatIf, QString());

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("commissioningStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_status);

    m_progressTimer.setInterval(50);
    connect(&m_progressTimer, &QTimer::timeout, this, [this] {
        if (m_progressPermille) {
            m_progress->setValue(m_progressPermille->load() / 10);
        }
    });
    connect(m_identifyButton, &QPushButton::clicked, this,
            &CommissioningPage::openIdentificationWizard);
    connect(m_loadModelButton, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Load an identified model"), QString(),
                                         tr("Identified model or device file (*.json)"));
        if (!path.isEmpty()) {
            loadModelFile(path);
        }
    });
    connect(m_storedModelButton, &QPushButton::clicked, this, [this] {
        m_context.reloadIdentifiedModel();
        showStatus(m_context.identifiedModel() ? tr("Using the model stored for this machine.")
                                               : m_context.identifiedModelSource(),
                   !m_context.identifiedModel());
    });
    connect(m_tuneButton, &QPushButton::clicked, this, [this] { startTuning(); });
    connect(m_cancelButton, &QPushButton::clicked, this, &CommissioningPage::cancelTuning);
    connect(m_results, &QTableWidget::itemSelectionChanged, this, [this] {
        const int row = m_results->currentRow();
        if (row >= 0 && row < static_cast<int>(m_tuned.size())) {
            selectController(QString::fromStdString(m_tuned[row].kind));
        }
    });
    connect(m_saveButton, &QPushButton::clicked, this, [this] {
        const int row = m_results->currentRow();
        if (row < 0 || row >= static_cast<int>(m_tuned.size())) {
            showStatus(tr("Choose a tuned controller in the table first."), true);
            return;
        }
        saveTunedGainSet(QString::fromStdString(m_tuned[row].kind), m_setName->text());
    });
    connect(m_useSetButton, &QPushButton::clicked, this, [this] {
        const int row = m_sets->currentRow();
        if (row < 0) {
            showStatus(tr("Choose a gain set in the table first."), true);
            return;
        }
        useGainSet(m_sets->item(row, SetKindColumn)->text(),
                   m_sets->item(row, SetNameColumn)->text());
    });
    connect(&m_context, &AppContext::identifiedModelChanged, this, [this] {
        m_tuned.clear();
        refreshModel();
        refreshResults();
        refreshEnabled();
    });
    connect(&m_context, &AppContext::userChanged, this, [this] {
        refreshEnabled();
        refreshGainSets();
    });
    SessionHost& host = m_context.session();
    connect(&host, &SessionHost::stateChanged, this, [this] { refreshEnabled(); });
    connect(&host, &SessionHost::started, this, [this] { refreshEnabled(); });
    connect(&host, &SessionHost::ended, this, [this] { refreshEnabled(); });

    retranslateUi();
    refreshModel();
    refreshResults();
    refreshGainSets();
    refreshEnabled();
}

CommissioningPage::~CommissioningPage() {
    if (m_cancel) {
        m_cancel->store(true);
    }
    if (m_tuneThread.joinable()) {
        m_tuneThread.join();
    }
}

void CommissioningPage::setTargets(double phaseMarginDeg, double gainMarginDb,
                                   double referencePeriodS) {
    m_phaseTarget->setValue(phaseMarginDeg);
    m_gainTarget->setValue(gainMarginDb);
    m_period->setValue(referencePeriodS);
}

QString CommissioningPage::statusText() const { return m_status->text(); }

int CommissioningPage::tuningProgressPercent() const { return m_progress->value(); }

int CommissioningPage::gainSetRowCount() const { return m_sets->rowCount(); }

void CommissioningPage::showStatus(const QString& text, bool error) {
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

bool CommissioningPage::startTuning() {
    if (!m_context.can(Role::Engineer)) {
        showStatus(tr("Tuning needs the engineer role."), true);
        return false;
    }
    if (isTuning()) {
        showStatus(tr("A tuning is already running."), true);
        return false;
    }
    const std::optional<IdentifiedModel>& model = m_context.identifiedModel();
    if (!model) {
        showStatus(tr("No identified model: identify the machine or load a model file first."),
                   true);
        return false;
    }
    m_tuned.clear();
    refreshResults();
    m_tunedPlant = loopPlantFrom(*model);
    m_tunedTargets.minPhaseMarginDeg = m_phaseTarget->value();
    m_tunedTargets.minGainMarginDb = m_gainTarget->value();
    m_tunedTargets.referencePeriodS = m_period->value();
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_progressPermille = std::make_shared<std::atomic<int>>(0);
    m_progress->setValue(0);
    m_progressTimer.start();
    const LoopPlant plant = m_tunedPlant;
    const TuningTargets targets = m_tunedTargets;
    auto cancel = m_cancel;
    auto progress = m_progressPermille;
    m_tuneThread = std::thread([this, plant, targets, cancel, progress] {
        std::vector<TunedGains> gains;
        QString error;
        try {
            gains = tuneControllers(plant, targets, [&](double fraction) {
                progress->store(static_cast<int>(std::lround(fraction * 1000.0)));
                return !cancel->load();
            });
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const bool cancelled = cancel->load();
        // Back on the GUI thread; the page joins this thread before it goes, so it is alive.
        QMetaObject::invokeMethod(
            this,
            [this, gains = std::move(gains), error, cancelled]() mutable {
                finishTuning(std::move(gains), error, cancelled);
            },
            Qt::QueuedConnection);
    });
    showStatus(tr("Tuning the ASTFC, PID and FSMC on the identified model..."), false);
    refreshEnabled();
    return true;
}

void CommissioningPage::cancelTuning() {
    if (m_cancel) {
        m_cancel->store(true);
    }
}

void CommissioningPage::finishTuning(std::vector<TunedGains> gains, QString error, bool cancelled) {
    if (m_tuneThread.joinable()) {
        m_tuneThread.join();
    }
    m_progressTimer.stop();
    bool ok = false;
    if (cancelled) {
        m_tuned.clear();
        m_progress->setValue(0);
        showStatus(tr("Tuning cancelled; nothing changed."), false);
    } else if (!error.isEmpty()) {
        m_tuned.clear();
        showStatus(tr("Tuning refused: %1").arg(error), true);
    } else {
        m_tuned = std::move(gains);
        m_progress->setValue(100);
        ok = !m_tuned.empty();
        showStatus(tr("Tuned for a phase margin of at least %1 deg and a gain margin of at least "
                      "%2 dB. Choose a controller to see its loop, then save it as a gain set.")
                       .arg(m_tunedTargets.minPhaseMarginDeg, 0, 'f', 1)
                       .arg(m_tunedTargets.minGainMarginDb, 0, 'f', 1),
                   false);
    }
    refreshResults();
    if (ok) {
        m_results->selectRow(0);
    }
    refreshEnabled();
    emit tuningFinished(ok);
}

void CommissioningPage::selectController(const QString& kind) {
    for (std::size_t i = 0; i < m_tuned.size(); ++i) {
        if (QString::fromStdString(m_tuned[i].kind) == kind) {
            m_bode->setLoop(m_tunedPlant, m_tuned[i].linear, m_tuned[i].margins, kind);
            if (m_results->currentRow() != static_cast<int>(i)) {
                m_results->selectRow(static_cast<int>(i));
            }
            return;
        }
    }
}

std::optional<GainSet> CommissioningPage::findGainSet(const QString& kind, const QString& name) {
    RecordStore* store = m_context.records();
    if (store == nullptr) {
        return std::nullopt;
    }
    for (const GainSet& set : store->gainSets(kind)) {
        if (set.name == name) {
            return set;
        }
    }
    return std::nullopt;
}

bool CommissioningPage::saveTunedGainSet(const QString& kind, const QString& rawName) {
    const QString name = rawName.trimmed();
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        showStatus(tr("Saving gain sets needs the engineer role."), true);
        return false;
    }
    RecordStore* store = m_context.records();
    if (store == nullptr) {
        showStatus(tr("No records database: gain sets cannot be saved."), true);
        return false;
    }
    if (name.isEmpty() || name.size() > 100) {
        showStatus(tr("Gain set name: 1 to 100 characters."), true);
        return false;
    }
    const TunedGains* tuned = nullptr;
    for (const TunedGains& g : m_tuned) {
        if (QString::fromStdString(g.kind) == kind) {
            tuned = &g;
        }
    }
    if (tuned == nullptr) {
        showStatus(tr("Nothing tuned for %1: tune first.").arg(kind), true);
        return false;
    }
    GainSet set;
    set.name = name;
    set.controllerKind = kind;
    for (const auto& [parameter, value] : tuned->parameters) {
        set.parameters.insert(QString::fromStdString(parameter), value);
    }
    GainSetMargins margins;
    margins.phaseMarginDeg = tuned->margins.phaseMarginDeg;
    margins.gainMarginDb = tuned->margins.gainMarginDb;
    margins.crossoverHz = tuned->margins.crossoverHz;
    margins.targetPhaseMarginDeg = m_tunedTargets.minPhaseMarginDeg;
    margins.targetGainMarginDb = m_tunedTargets.minGainMarginDb;
    margins.plant = plantJson(m_tunedPlant);
    set.margins = margins;
    try {
        store->saveGainSet(*m_context.user(), set);
    } catch (const RecordsError& e) {
        showStatus(tr("Gain set not saved: %1").arg(e.message()), true);
        return false;
    }
    refreshGainSets();
    showStatus(tr("Gain set \"%1\" saved for %2 with its predicted margins (phase %3 deg, gain "
                  "%4 dB).")
                   .arg(name, kind)
                   .arg(margins.phaseMarginDeg, 0, 'f', 1)
                   .arg(margins.gainMarginDb, 0, 'f', 1),
               false);
    return true;
}

bool CommissioningPage::useGainSet(const QString& kind, const QString& name) {
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        showStatus(tr("Changing gains needs the engineer role."), true);
        return false;
    }
    std::optional<GainSet> set;
    try {
        set = findGainSet(kind, name);
    } catch (const RecordsError& e) {
        showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        return false;
    }
    if (!set) {
        showStatus(tr("There is no %1 gain set \"%2\".").arg(kind, name), true);
        return false;
    }
    std::vector<ParameterSpec> specs;
    try {
        if (auto controller = m_context.factory().makeController(kind)) {
            specs = controller->parameterSpecs();
        }
    } catch (const std::exception&) {
    }
    std::map<QString, double> values;
    for (auto it = set->parameters.begin(); it != set->parameters.end(); ++it) {
        values[it.key()] = it.value().toDouble();
    }
    QString note;
    if (!set->margins && !confirmPredictedMargins(this, m_context, kind, specs, values, 0, &note)) {
        showStatus(note, true);
        return false;
    }
    QJsonObject gains;
    for (auto it = set->parameters.begin(); it != set->parameters.end(); ++it) {
        gains.insert(it.key(), it.value());
    }
    const QString previous = m_context.controllerKind() + QLatin1Char(' ') +
                             m_context.gainSetName(m_context.controllerKind());
    try {
        m_context.records()->recordCommissioning(
            *m_context.user(), QStringLiteral("gain_set"), set->id,
            QStringLiteral("used for the next session"), previous.trimmed(),
            kind + QLatin1Char(' ') + name);
    } catch (const RecordsError& e) {
        showStatus(tr("Not applied: the audit log could not be written: %1").arg(e.message()),
                   true);
        return false;
    }
    m_context.setControllerKind(kind);
    m_context.setNextSessionGains(kind, gains, name);
    showStatus(tr("The next session uses the %1 controller with gain set \"%2\".").arg(kind, name) +
                   (note.isEmpty() ? QString() : QLatin1Char(' ') + note),
               false);
    return true;
}

void CommissioningPage::openIdentificationWizard() {
    if (!m_context.can(Role::Engineer)) {
        showStatus(tr("Identification needs the engineer role."), true);
        return;
    }
    if (m_wizard) {
        m_wizard->raise();
        m_wizard->activateWindow();
        return;
    }
    auto* wizard = new IdentificationWizard(m_context, this);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    m_wizard = wizard;
    wizard->open();
}

bool CommissioningPage::loadModelFile(const QString& path) {
    QString error;
    std::optional<IdentifiedModel> model = m_context.factory().readIdentifiedModel(path, &error);
    if (!model) {
        showStatus(tr("Model not loaded: %1").arg(error), true);
        return false;
    }
    m_context.setIdentifiedModel(std::move(model), path);
    showStatus(tr("Model loaded from %1 (for tuning and what-if; the machine's stored model is "
                  "unchanged).")
                   .arg(path),
               false);
    return true;
}

void CommissioningPage::refreshModel() {
    const std::optional<IdentifiedModel>& model = m_context.identifiedModel();
    if (!model) {
        m_modelSummary->setText(
            tr("No identified model. %1").arg(m_context.identifiedModelSource()));
        return;
    }
    const IdentifiedModel& m = *model;
    m_modelSummary->setText(
        tr("Valve time constant %1 +/- %2 ms, dead time %3 +/- %4 ms (VAF %5 %)<br>"
           "Control gain b %6 +/- %7 deg/s^2/bar (VAF %8 %)<br>"
           "Holding map VAF %9 %, friction %10 bar<br><i>From %11</i>")
            .arg(fixed(m.valveTimeConstantS.value * 1e3, 2),
                 fixed(m.valveTimeConstantS.uncertainty * 1e3, 2),
                 fixed(m.valveDeadTimeS.value * 1e3, 2),
                 fixed(m.valveDeadTimeS.uncertainty * 1e3, 2), fixed(m.valveVafPercent, 1),
                 fixed(m.controlGain.value, 0), fixed(m.controlGain.uncertainty, 0),
                 fixed(m.controlGainVafPercent, 1), fixed(m.staticMap.vafPercent, 1))
            .arg(fixed(m.staticMap.frictionBar.value, 3),
                 m_context.identifiedModelSource().toHtmlEscaped()));
}

void CommissioningPage::refreshResults() {
    m_results->setRowCount(static_cast<int>(m_tuned.size()));
    for (std::size_t i = 0; i < m_tuned.size(); ++i) {
        const TunedGains& g = m_tuned[i];
        const int row = static_cast<int>(i);
        QStringList parameters;
        for (const auto& [name, value] : g.parameters) {
            parameters << QStringLiteral("%1 = %2").arg(QString::fromStdString(name),
                                                        QString::number(value, 'g', 4));
        }
        m_results->setItem(row, KindColumn, item(QString::fromStdString(g.kind)));
        m_results->setItem(row, PhaseColumn, item(fixed(g.margins.phaseMarginDeg, 1)));
        m_results->setItem(row, GainColumn, item(fixed(g.margins.gainMarginDb, 1)));
        m_results->setItem(row, CrossoverColumn, item(fixed(g.margins.crossoverHz, 2)));
        m_results->setItem(row, ParametersColumn, item(parameters.join(QStringLiteral(", "))));
        m_results->item(row, ParametersColumn)->setToolTip(parameters.join(QLatin1Char('\n')));
    }
    if (m_tuned.empty()) {
        m_bode->clear();
    }
}

void CommissioningPage::refreshGainSets() {
    m_sets->setRowCount(0);
    RecordStore* store = m_context.records();
    if (store == nullptr || !m_context.can(Role::Engineer)) {
        return;
    }
    std::vector<GainSet> sets;
    try {
        sets = store->gainSets();
    } catch (const RecordsError& e) {
        showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        return;
    }
    m_sets->setRowCount(static_cast<int>(sets.size()));
    for (std::size_t i = 0; i < sets.size(); ++i) {
        const GainSet& s = sets[i];
        const int row = static_cast<int>(i);
        m_sets->setItem(row, SetKindColumn, item(s.controllerKind));
        m_sets->setItem(row, SetNameColumn, item(s.name));
        m_sets->setItem(row, SetPhaseColumn,
                        item(s.margins ? fixed(s.margins->phaseMarginDeg, 1) : tr("not tuned")));
        m_sets->setItem(row, SetGainColumn,
                        item(s.margins ? fixed(s.margins->gainMarginDb, 1) : QString()));
        m_sets->setItem(row, SetCrossoverColumn,
                        item(s.margins ? fixed(s.margins->crossoverHz, 2) : QString()));
        m_sets->setItem(
            row, SetSavedColumn,
            item(s.createdAt.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))));
    }
    m_whatIf->refreshGainSets();
}

void CommissioningPage::refreshEnabled() {
    const bool engineer = m_context.can(Role::Engineer);
    const HostPhase phase = m_context.session().phase();
    const bool sessionRunning = phase == HostPhase::Running || phase == HostPhase::Preparing;
    const bool tuning = isTuning();
    const bool haveRecords = m_context.records() != nullptr;
    m_identifyButton->setEnabled(engineer && !sessionRunning);
    m_loadModelButton->setEnabled(engineer && !tuning);
    m_storedModelButton->setEnabled(engineer && !tuning);
    m_tuneButton->setEnabled(engineer && !tuning && m_context.identifiedModel().has_value());
    m_cancelButton->setEnabled(tuning);
    m_saveButton->setEnabled(engineer && haveRecords && !m_tuned.empty());
    m_setName->setEnabled(engineer && haveRecords && !m_tuned.empty());
    m_useSetButton->setEnabled(engineer && haveRecords && !sessionRunning);
}

void CommissioningPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void CommissioningPage::retranslateUi() {
    m_tabs->setTabText(m_tabs->indexOf(m_tuningTab), tr("Model and tuning"));
    m_tabs->setTabText(m_tabs->indexOf(m_setsTab), tr("Gain sets"));
    m_tabs->setTabText(m_tabs->indexOf(m_whatIf), tr("What-if"));
    m_modelBox->setTitle(tr("Identified model of this machine"));
    m_identifyButton->setText(tr("&Identify the machine..."));
    m_identifyButton->setToolTip(
        tr("Runs the identification (about a minute, no patient attached) and stores the model "
           "in the machine's device file."));
    m_loadModelButton->setText(tr("Load model &file..."));
    m_loadModelButton->setToolTip(
        tr("A model.json from softcpm-cli identify, or another "
           "machine's device file."));
    m_storedModelButton->setText(tr("Use &stored model"));
    m_tuneBox->setTitle(tr("Tuning with margins"));
    m_phaseLabel->setText(tr("&Phase margin at least:"));
    m_gainLabel->setText(tr("&Gain margin at least:"));
    m_periodLabel->setText(tr("Motion &period:"));
    m_period->setToolTip(
        tr("Period of the motion the ASTFC's Fourier terms learn; it sets how "
           "many harmonics stay below a fifth of the crossover."));
    m_tuneButton->setText(tr("&Tune"));
    m_cancelButton->setText(tr("&Cancel"));
    m_progress->setAccessibleName(tr("Tuning progress"));
    m_results->setHorizontalHeaderLabels({tr("Controller"), tr("Phase margin (deg)"),
                                          tr("Gain margin (dB)"), tr("Crossover (Hz)"),
                                          tr("Parameters")});
    m_results->setAccessibleName(tr("Tuned gains"));
    m_setNameLabel->setText(tr("Gain set &name:"));
    m_setName->setPlaceholderText(tr("1 to 100 characters"));
    m_saveButton->setText(tr("Save as gain &set"));
    m_saveButton->setToolTip(
        tr("Saves the chosen controller's tuned gains with their predicted "
           "margins in the records (audited)."));
    m_sets->setHorizontalHeaderLabels({tr("Controller"), tr("Name"), tr("Phase margin (deg)"),
                                       tr("Gain margin (dB)"), tr("Crossover (Hz)"), tr("Saved")});
    m_sets->setAccessibleName(tr("Saved gain sets"));
    m_useSetButton->setText(tr("&Use for next session"));
    m_setsHint->setText(
        tr("The next session starts with the chosen set (recorded in the audit "
           "log). A set saved by hand has no predicted margins: it is checked "
           "on the identified model first. Replay it on the What-if tab before "
           "using it."));
    m_status->setAccessibleName(tr("Commissioning status"));
    refreshModel();
    refreshGainSets();
}

}  // namespace softcpm
