#include "ui/SessionSetupPage.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonValue>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/CpmSession.h"
#include "ui/AppContext.h"
#include "ui/MotionPreview.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

/// Order of the fields on the form: the first problem in this order is the one Start shows.
const QStringList kFieldOrder = {
    QStringLiteral("user"),       QStringLiteral("patientCombo"), QStringLiteral("lowerAngle"),
    QStringLiteral("upperAngle"), QStringLiteral("speed"),        QStringLiteral("pauseLower"),
    QStringLiteral("pauseUpper"), QStringLiteral("cycles"),       QStringLiteral("duration"),
    QStringLiteral("warmup"),     QStringLiteral("restAngle"),    QStringLiteral("session")};

const QString kProblemStyle = QStringLiteral("color: #b00020;");
const QString kWarningStyle = QStringLiteral("color: #8a5a00;");

QString num(double value) {
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value, 'g', 6);
}

QString deg(double value) { return SessionSetupPage::tr("%1°").arg(num(value)); }

QDoubleSpinBox* makeDoubleSpin(const QString& name, double lo, double hi, int decimals, double step,
                               double value) {
    auto* spin = new QDoubleSpinBox();
    spin->setObjectName(name);
    // Wider than allowed on purpose: an out-of-range value is shown with its reason instead of
    // being clamped silently.
    spin->setRange(lo, hi);
    spin->setDecimals(decimals);
    spin->setSingleStep(step);
    spin->setValue(value);
    spin->setAccelerated(true);
    return spin;
}

QSpinBox* makeSpin(const QString& name, int lo, int hi, int value) {
    auto* spin = new QSpinBox();
    spin->setObjectName(name);
    spin->setRange(lo, hi);
    spin->setValue(value);
    spin->setAccelerated(true);
    return spin;
}

QLabel* makeReason(const QString& name) {
    auto* label = new QLabel();
    label->setObjectName(name);
    label->setWordWrap(true);
    label->setStyleSheet(kProblemStyle);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setMinimumWidth(label->fontMetrics().horizontalAdvance(QLatin1Char('M')) * 10);
    return label;
}

}  // namespace

SessionSetupPage::SessionSetupPage(AppContext& context, QWidget* parent)
    : QWidget(parent), m_ctx(context) {
    buildUi();
    retranslateUi();

    SessionHost& host = m_ctx.session();
    connect(&host, &SessionHost::preparing, this, &SessionSetupPage::onSessionPhaseChanged);
    connect(&host, &SessionHost::started, this, &SessionSetupPage::onSessionPhaseChanged);
    connect(&host, &SessionHost::stateChanged, this, &SessionSetupPage::onSessionPhaseChanged);
    connect(&host, &SessionHost::ended, this, &SessionSetupPage::onSessionPhaseChanged);
    connect(&host, &SessionHost::startFailed, this, [this](const QString& reason) {
        onSessionPhaseChanged();
        m_summary->setStyleSheet(kProblemStyle);
        m_summary->setText(tr("The session could not start: %1").arg(reason));
    });
    connect(&m_ctx, &AppContext::userChanged, this, &SessionSetupPage::revalidate);
    connect(&m_ctx, &AppContext::patientChanged, this, [this] {
        if (!m_updating && m_ctx.patientId() != selectedPatientId()) {
            selectPatient(m_ctx.patientId());
        }
    });

    reloadPatients();
    if (m_ctx.patientId() != 0) {
        selectPatient(m_ctx.patientId());
    }
    onPatientChosen();
}

void SessionSetupPage::buildUi() {
    // --- patient ---
    m_patientBox = new QGroupBox();
    m_searchLabel = new QLabel();
    m_search = new QLineEdit();
    m_search->setObjectName(QStringLiteral("patientSearch"));
    m_search->setClearButtonEnabled(true);
    m_searchLabel->setBuddy(m_search);
    m_patientLabel = new QLabel();
    m_patientCombo = new QComboBox();
    m_patientCombo->setObjectName(QStringLiteral("patientCombo"));
    m_patientCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_patientCombo->setMinimumContentsLength(16);
    m_patientLabel->setBuddy(m_patientCombo);
    m_patientInfo = new QLabel();
    m_patientInfo->setObjectName(QStringLiteral("patientInfo"));
    m_patientInfo->setWordWrap(true);
    m_patientInfo->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_patientReason = makeReason(QStringLiteral("patientComboReason"));
    m_sideLabel = new QLabel();
    m_side = new QComboBox();
    m_side->setObjectName(QStringLiteral("side"));
    m_side->addItem(QString(), QStringLiteral("left"));
    m_side->addItem(QString(), QStringLiteral("right"));
    m_sideLabel->setBuddy(m_side);

    auto* patientGrid = new QGridLayout(m_patientBox);
    patientGrid->addWidget(m_searchLabel, 0, 0);
    patientGrid->addWidget(m_search, 0, 1);
    patientGrid->addWidget(m_patientLabel, 1, 0);
    patientGrid->addWidget(m_patientCombo, 1, 1);
    patientGrid->addWidget(m_patientReason, 1, 2);
    patientGrid->addWidget(m_patientInfo, 2, 1, 1, 2);
    patientGrid->addWidget(m_sideLabel, 3, 0);
    patientGrid->addWidget(m_side, 3, 1);
    patientGrid->setColumnStretch(1, 1);
    patientGrid->setColumnStretch(2, 1);

    // --- therapy plan (shown when the prescription has one) ---
    m_planBox = new QGroupBox();
    m_planBox->setObjectName(QStringLiteral("planBox"));
    m_planInfo = new QLabel();
    m_planInfo->setObjectName(QStringLiteral("planInfo"));
    m_planInfo->setWordWrap(true);
    m_planInfo->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_planStatus = new QLabel();
    m_planStatus->setObjectName(QStringLiteral("planStatus"));
    m_planStatus->setWordWrap(true);
    m_planApply = new QPushButton();
    m_planApply->setObjectName(QStringLiteral("planApply"));
    auto* planGrid = new QGridLayout(m_planBox);
    planGrid->addWidget(m_planInfo, 0, 0, 1, 2);
    planGrid->addWidget(m_planStatus, 1, 0);
    planGrid->addWidget(m_planApply, 1, 1, Qt::AlignRight | Qt::AlignTop);
    planGrid->setColumnStretch(0, 1);
    m_planBox->setVisible(false);

    // --- motion ---
    m_motionBox = new QGroupBox();
    m_lowerLabel = new QLabel();
    m_lower = makeDoubleSpin(QStringLiteral("lowerAngle"), -180, 180, 1, 1, -20);
    m_lowerReason = makeReason(QStringLiteral("lowerAngleReason"));
    m_upperLabel = new QLabel();
    m_upper = makeDoubleSpin(QStringLiteral("upperAngle"), -180, 180, 1, 1, 20);
    m_upperReason = makeReason(QStringLiteral("upperAngleReason"));
    m_speedLabel = new QLabel();
    m_speed = makeDoubleSpin(QStringLiteral("speed"), 0, 999, 1, 0.5, 5);
    m_speedReason = makeReason(QStringLiteral("speedReason"));
    m_pauseLowerLabel = new QLabel();
    m_pauseLower = makeDoubleSpin(QStringLiteral("pauseLower"), 0, 9999, 1, 0.5, 1);
    m_pauseLowerReason = makeReason(QStringLiteral("pauseLowerReason"));
    m_pauseUpperLabel = new QLabel();
    m_pauseUpper = makeDoubleSpin(QStringLiteral("pauseUpper"), 0, 9999, 1, 0.5, 1);
    m_pauseUpperReason = makeReason(QStringLiteral("pauseUpperReason"));
    m_byCycles = new QRadioButton();
    m_byCycles->setObjectName(QStringLiteral("byCycles"));
    m_byCycles->setChecked(true);
    m_cycles = makeSpin(QStringLiteral("cycles"), 0, 9999999, 10);
    m_cyclesReason = makeReason(QStringLiteral("cyclesReason"));
    m_byDuration = new QRadioButton();
    m_byDuration->setObjectName(QStringLiteral("byDuration"));
    m_duration = makeDoubleSpin(QStringLiteral("duration"), 0, 99999, 1, 1, 30);
    m_durationReason = makeReason(QStringLiteral("durationReason"));
    auto* modeGroup = new QButtonGroup(this);
    modeGroup->addButton(m_byCycles);
    modeGroup->addButton(m_byDuration);
    m_warmupLabel = new QLabel();
    m_warmup = makeSpin(QStringLiteral("warmup"), 0, 999, 0);
    m_warmupReason = makeReason(QStringLiteral("warmupReason"));
    m_restEnabled = new QCheckBox();
    m_restEnabled->setObjectName(QStringLiteral("restEnabled"));
    m_rest = makeDoubleSpin(QStringLiteral("restAngle"), -180, 180, 1, 1, 0);
    m_restReason = makeReason(QStringLiteral("restAngleReason"));
    m_lowerLabel->setBuddy(m_lower);
    m_upperLabel->setBuddy(m_upper);
    m_speedLabel->setBuddy(m_speed);
    m_pauseLowerLabel->setBuddy(m_pauseLower);
    m_pauseUpperLabel->setBuddy(m_pauseUpper);
    m_warmupLabel->setBuddy(m_warmup);

    // The motion on the left, its length and rest on the right: in one column the planned-motion
    // plot below would not fit on the page even at 1680x1050.
    auto* grid = new QGridLayout(m_motionBox);
    int row = 0;
    int gridColumn = 0;
    const auto addRow = [&](QWidget* label, QWidget* field, QLabel* reason) {
        grid->addWidget(label, row, gridColumn);
        grid->addWidget(field, row, gridColumn + 1);
        grid->addWidget(reason, row, gridColumn + 2);
        ++row;
    };
    addRow(m_lowerLabel, m_lower, m_lowerReason);
    addRow(m_upperLabel, m_upper, m_upperReason);
    addRow(m_speedLabel, m_speed, m_speedReason);
    addRow(m_pauseLowerLabel, m_pauseLower, m_pauseLowerReason);
    addRow(m_pauseUpperLabel, m_pauseUpper, m_pauseUpperReason);
    row = 0;
    gridColumn = 3;
    addRow(m_byCycles, m_cycles, m_cyclesReason);
    addRow(m_byDuration, m_duration, m_durationReason);
    addRow(m_warmupLabel, m_warmup, m_warmupReason);
    addRow(m_restEnabled, m_rest, m_restReason);
    grid->setColumnStretch(2, 1);
    grid->setColumnStretch(5, 1);

    // --- presets ---
    m_presetBox = new QGroupBox();
    m_presetCombo = new QComboBox();
    m_presetCombo->setObjectName(QStringLiteral("presetCombo"));
    m_presetCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_presetCombo->setMinimumContentsLength(8);
    m_presetLoad = new QPushButton();
    m_presetLoad->setObjectName(QStringLiteral("presetLoad"));
    m_presetDelete = new QPushButton();
    m_presetDelete->setObjectName(QStringLiteral("presetDelete"));
    m_presetNameLabel = new QLabel();
    m_presetName = new QLineEdit();
    m_presetName->setObjectName(QStringLiteral("presetName"));
    m_presetName->setMaxLength(100);
    m_presetNameLabel->setBuddy(m_presetName);
    m_presetSave = new QPushButton();
    m_presetSave->setObjectName(QStringLiteral("presetSave"));
    m_presetStatus = new QLabel();
    m_presetStatus->setObjectName(QStringLiteral("presetStatus"));
    m_presetStatus->setWordWrap(true);
    auto* presetGrid = new QGridLayout(m_presetBox);
    // One row (choose, load, delete | name, save): the page must fit a 1050-line screen unscrolled.
    presetGrid->addWidget(m_presetCombo, 0, 0);
    presetGrid->addWidget(m_presetLoad, 0, 1);
    presetGrid->addWidget(m_presetDelete, 0, 2);
    presetGrid->addWidget(m_presetNameLabel, 0, 3);
    presetGrid->addWidget(m_presetName, 0, 4);
    presetGrid->addWidget(m_presetSave, 0, 5);
    presetGrid->addWidget(m_presetStatus, 1, 0, 1, 6);
    presetGrid->setColumnStretch(0, 1);
    presetGrid->setColumnStretch(4, 1);

    // --- preview, summary, start ---
    m_preview = new MotionPreview();
    m_preview->setObjectName(QStringLiteral("motionPreview"));
    // Tall enough for its axes and titles: on a short screen the page scrolls instead of
    // squeezing the plot until its labels are cut.
    m_preview->setMinimumHeight(fontMetrics().height() * 8);
    m_summary = new QLabel();
    m_summary->setObjectName(QStringLiteral("setupSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_start = new QPushButton();
    m_start->setObjectName(QStringLiteral("startButton"));
    m_start->setDefault(true);
    QFont startFont = m_start->font();
    startFont.setBold(true);
    startFont.setPointSizeF(startFont.pointSizeF() * 1.2);
    m_start->setFont(startFont);
    m_start->setMinimumHeight(fontMetrics().height() * 2 + 8);

    auto* content = new QWidget();
    auto* column = new QVBoxLayout(content);
    column->setContentsMargins(9, 4, 9, 4);  // every line counts on a 1050-line screen
    column->addWidget(m_patientBox);
    column->addWidget(m_planBox);
    column->addWidget(m_motionBox);
    column->addWidget(m_presetBox);
    column->addWidget(m_preview, 1);
    auto* scroll = new QScrollArea();
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll, 1);
    auto* bottom = new QVBoxLayout();
    bottom->setContentsMargins(9, 0, 9, 9);
    bottom->addWidget(m_summary);
    bottom->addWidget(m_start);
    layout->addLayout(bottom);

    // Tab order follows the form from top to bottom.
    QWidget* order[] = {m_search,     m_patientCombo, m_side,       m_planApply,    m_lower,
                        m_upper,      m_speed,        m_pauseLower, m_pauseUpper,   m_byCycles,
                        m_cycles,     m_byDuration,   m_duration,   m_warmup,       m_restEnabled,
                        m_rest,       m_presetCombo,  m_presetLoad, m_presetDelete, m_presetName,
                        m_presetSave, m_start};
    for (std::size_t i = 1; i < std::size(order); ++i) {
        setTabOrder(order[i - 1], order[i]);
    }

    // Live validation on every edit.
    for (QDoubleSpinBox* spin :
         {m_lower, m_upper, m_speed, m_pauseLower, m_pauseUpper, m_duration, m_rest}) {
        connect(spin, &QDoubleSpinBox::valueChanged, this, &SessionSetupPage::revalidate);
    }
    for (QSpinBox* spin : {m_cycles, m_warmup}) {
        connect(spin, &QSpinBox::valueChanged, this, &SessionSetupPage::revalidate);
    }
    connect(m_byCycles, &QRadioButton::toggled, this, &SessionSetupPage::revalidate);
    connect(m_restEnabled, &QCheckBox::toggled, this, &SessionSetupPage::revalidate);
    connect(m_search, &QLineEdit::textChanged, this, &SessionSetupPage::reloadPatients);
    connect(m_patientCombo, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            onPatientChosen();
        }
    });
    connect(m_presetCombo, &QComboBox::currentIndexChanged, this, &SessionSetupPage::revalidate);
    connect(m_presetName, &QLineEdit::textChanged, this, &SessionSetupPage::revalidate);
    connect(m_planApply, &QPushButton::clicked, this, &SessionSetupPage::applyPlanProposal);
    connect(m_presetSave, &QPushButton::clicked, this, &SessionSetupPage::savePreset);
    connect(m_presetLoad, &QPushButton::clicked, this, &SessionSetupPage::loadPreset);
    connect(m_presetDelete, &QPushButton::clicked, this, &SessionSetupPage::deletePreset);
    connect(m_start, &QPushButton::clicked, this, &SessionSetupPage::startSession);
}

void SessionSetupPage::retranslateUi() {
    m_patientBox->setTitle(tr("Patient"));
    m_searchLabel->setText(tr("Searc&h:"));
    m_search->setPlaceholderText(tr("record number or name"));
    m_search->setAccessibleName(tr("Search patients"));
    m_patientLabel->setText(tr("&Patient:"));
    m_patientCombo->setAccessibleName(tr("Patient"));
    m_patientCombo->setToolTip(
        tr("The patient on the machine. Without a patient a session may "
           "only run on a simulated device (training)."));
    if (m_patientCombo->count() > 0) {
        m_patientCombo->setItemText(0, tr("No patient (simulation training)"));
    }
    m_sideLabel->setText(tr("Joint si&de:"));
    m_side->setItemText(0, tr("Left"));
    m_side->setItemText(1, tr("Right"));
    m_side->setAccessibleName(tr("Joint side"));

    m_planBox->setTitle(tr("Therapy plan"));
    m_planApply->setText(tr("Use the plan's &proposal"));
    m_planApply->setAccessibleName(tr("Put the plan's proposed range and speed into the fields"));
    m_planApply->setToolTip(
        tr("The range and speed the plan proposes for this session, from the last session's "
           "recorded results. Start records the proposal and what you accepted."));

    m_motionBox->setTitle(tr("CPM motion"));
    m_lowerLabel->setText(tr("&Lower angle:"));
    m_upperLabel->setText(tr("&Upper angle:"));
    m_speedLabel->setText(tr("&Speed:"));
    m_pauseLowerLabel->setText(tr("Pause at lo&wer end:"));
    m_pauseUpperLabel->setText(tr("Pause at upp&er end:"));
    m_byCycles->setText(tr("C&ycles:"));
    m_byDuration->setText(tr("Dura&tion:"));
    m_warmupLabel->setText(tr("&Warm-up cycles:"));
    m_restEnabled->setText(tr("&Rest angle:"));
    m_lower->setSuffix(tr(" °"));
    m_upper->setSuffix(tr(" °"));
    m_rest->setSuffix(tr(" °"));
    m_speed->setSuffix(tr(" deg/s"));
    m_pauseLower->setSuffix(tr(" s"));
    m_pauseUpper->setSuffix(tr(" s"));
    m_duration->setSuffix(tr(" min"));
    m_lower->setAccessibleName(tr("Lower angle in degrees"));
    m_upper->setAccessibleName(tr("Upper angle in degrees"));
    m_speed->setAccessibleName(tr("Speed in degrees per second"));
    m_pauseLower->setAccessibleName(tr("Pause at the lower end in seconds"));
    m_pauseUpper->setAccessibleName(tr("Pause at the upper end in seconds"));
    m_byCycles->setAccessibleName(tr("Run for a number of cycles"));
    m_cycles->setAccessibleName(tr("Number of cycles"));
    m_byDuration->setAccessibleName(tr("Run for a duration"));
    m_duration->setAccessibleName(tr("Duration in minutes"));
    m_warmup->setAccessibleName(tr("Warm-up cycles"));
    m_restEnabled->setAccessibleName(tr("Set a rest angle"));
    m_rest->setAccessibleName(tr("Rest angle in degrees"));
    m_lower->setToolTip(
        tr("Where each cycle turns at the bottom; inside the machine's range and "
           "the prescription."));
    m_upper->setToolTip(tr("Where each cycle turns at the top; at least %1 above the lower angle.")
                            .arg(deg(CpmSession::kMinSpanDeg)));
    m_speed->setToolTip(
        tr("Cruise speed of each stroke, %1–%2 deg/s and at most the "
           "prescribed maximum.")
            .arg(num(CpmSession::kMinSpeedDegPerS), num(CpmSession::kMaxSpeedDegPerS)));
    m_pauseLower->setToolTip(tr("Rest at the lower end at the start of every cycle, 0–%1 s.")
                                 .arg(num(CpmSession::kMaxPauseS)));
    m_pauseUpper->setToolTip(tr("Rest at the upper end, 0–%1 s.").arg(num(CpmSession::kMaxPauseS)));
    m_cycles->setToolTip(tr("Number of cycles, 1–%1.").arg(CpmSession::kMaxCycles));
    m_duration->setToolTip(tr("Run time in minutes; the cycle in progress is completed."));
    m_warmup->setToolTip(tr("Cycles over which the range widens from the centre to the full "
                            "range, 0–%1.")
                             .arg(CpmSession::kMaxWarmupCycles));
    m_rest->setToolTip(
        tr("Where the joint goes before the start and after the end. Unset: 0° "
           "(or the nearest allowed angle)."));

    m_presetBox->setTitle(tr("Presets of this patient"));
    m_presetCombo->setAccessibleName(tr("Saved presets"));
    m_presetLoad->setText(tr("L&oad"));
    m_presetLoad->setAccessibleName(tr("Load the chosen preset"));
    m_presetDelete->setText(tr("Dele&te"));
    m_presetDelete->setAccessibleName(tr("Delete the chosen preset"));
    m_presetNameLabel->setText(tr("&Name:"));
    m_presetName->setAccessibleName(tr("Name of the preset to save"));
    m_presetName->setPlaceholderText(tr("e.g. week 2, gentle"));
    m_presetSave->setText(tr("Sa&ve preset"));
    m_presetSave->setAccessibleName(tr("Save the fields as a preset"));

    m_start->setText(tr("&Start session"));
    m_start->setAccessibleName(tr("Start session"));
    m_summary->setAccessibleName(tr("Setup status"));
    updatePatientInfo();
    updatePlanInfo();
    revalidate();
}

void SessionSetupPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void SessionSetupPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (sessionActive()) {
        return;  // the settings of the running session stay as they are
    }
    const qint64 before = selectedPatientId();
    reloadPatients();  // another page may have added or changed patients...
    RecordStore* store = m_ctx.records();
    if (store != nullptr && before != 0 && selectedPatientId() == before) {
        try {  // ...or the prescription; the fields stay, they are checked against it
            m_patient = store->patient(before);
            m_prescription = store->currentPrescription(before);
        } catch (const RecordsError&) {
            return;  // keep what was read before
        }
        // A session recorded since changes the plan's proposal: the fields take the new one.
        const std::optional<PlanProposal> previous = m_planProposal;
        readPlanProposal();
        const bool newProposal =
            m_planProposal && (!previous || previous->planId != m_planProposal->planId ||
                               previous->basedOnSessionId != m_planProposal->basedOnSessionId);
        updatePatientInfo();
        if (newProposal) {
            applyPlanProposal();  // revalidates
        } else {
            updatePlanInfo();
            revalidate();
        }
    }
}

// --- patients ---------------------------------------------------------------------------

qint64 SessionSetupPage::selectedPatientId() const {
    return m_patientCombo->currentIndex() < 0 ? 0 : m_patientCombo->currentData().toLongLong();
}

void SessionSetupPage::reloadPatients() {
    const qint64 previous = selectedPatientId();
    std::vector<Patient> list;
    QString error;
    if (RecordStore* store = m_ctx.records()) {
        try {
            list = store->patients(m_search->text().trimmed());
        } catch (const RecordsError& e) {
            error = e.message();
        }
    }
    {
        m_updating = true;
        const QSignalBlocker blocker(m_patientCombo);
        m_patientCombo->clear();
        m_patientCombo->addItem(tr("No patient (simulation training)"), qint64(0));
        int keep = -1;
        for (const Patient& p : list) {
            m_patientCombo->addItem(
                tr("%1 · %2 · %3 %4").arg(p.recordNumber, p.name, p.joint, p.side), p.id);
            if (p.id == previous) {
                keep = m_patientCombo->count() - 1;
            }
        }
        // A search that does not match the chosen patient picks its first match.
        if (keep < 0) {
            keep = list.empty() || m_search->text().trimmed().isEmpty() ? 0 : 1;
        }
        m_patientCombo->setCurrentIndex(keep);
        m_updating = false;
    }
    if (!error.isEmpty()) {
        m_patientReason->setText(tr("The patient list could not be read: %1").arg(error));
    }
    if (selectedPatientId() != previous) {
        onPatientChosen();
    }
}

bool SessionSetupPage::selectPatient(qint64 patientId) {
    int index = m_patientCombo->findData(patientId);
    if (index < 0 && !m_search->text().isEmpty()) {
        const QSignalBlocker blocker(m_search);
        m_search->clear();
        reloadPatients();
        index = m_patientCombo->findData(patientId);
    }
    if (index < 0) {
        return false;
    }
    if (index != m_patientCombo->currentIndex()) {
        m_patientCombo->setCurrentIndex(index);  // onPatientChosen() via the signal
    } else if (m_ctx.patientId() != patientId) {
        onPatientChosen();
    }
    return true;
}

void SessionSetupPage::onPatientChosen() {
    const qint64 id = selectedPatientId();
    m_patient.reset();
    m_prescription.reset();
    QString error;
    if (RecordStore* store = m_ctx.records(); store != nullptr && id != 0) {
        try {
            m_patient = store->patient(id);
            m_prescription = store->currentPrescription(id);
        } catch (const RecordsError& e) {
            error = e.message();
        }
    }
    if (m_patient) {
        const int side = m_side->findData(m_patient->side);
        if (side >= 0) {
            m_side->setCurrentIndex(side);
        }
    }
    readPlanProposal();
    if (m_prescription) {
        // Start from the prescription: its full range and at most its speed and time; with a
        // therapy plan, from the plan's proposal for this session.
        m_updating = true;
        m_lower->setValue(m_prescription->lowerDeg);
        m_upper->setValue(m_prescription->upperDeg);
        m_speed->setValue(std::min(m_speed->value(), m_prescription->maxSpeedDegPerS));
        m_duration->setValue(m_prescription->sessionMinutes);
        if (m_planProposal) {
            m_lower->setValue(m_planProposal->settings.lowerDeg);
            m_upper->setValue(m_planProposal->settings.upperDeg);
            m_speed->setValue(m_planProposal->settings.speedDegPerS);
        }
        m_updating = false;
    }
    if (m_ctx.patientId() != id) {
        m_updating = true;
        m_ctx.setPatientId(id);
        m_updating = false;
    }
    updatePatientInfo();
    if (!error.isEmpty()) {
        m_patientInfo->setText(tr("The patient's record could not be read: %1").arg(error));
    }
    m_presetStatus->clear();
    reloadPresets();
    updatePlanInfo();
    revalidate();
}

// --- therapy plan -------------------------------------------------------------------------

void SessionSetupPage::readPlanProposal() {
    m_planProposal.reset();
    m_planError.clear();
    RecordStore* store = m_ctx.records();
    const qint64 id = selectedPatientId();
    if (store == nullptr || id == 0 || !m_prescription) {
        return;
    }
    try {
        m_planProposal = store->nextPlanProposal(id);
    } catch (const RecordsError& e) {
        m_planError = e.message();
    }
}

bool SessionSetupPage::followsPlanProposal() const {
    if (!m_planProposal) {
        return false;
    }
    const PlanSettings fields{m_lower->value(), m_upper->value(), m_speed->value()};
    return fields.sameAs(m_planProposal->settings);
}

bool SessionSetupPage::applyPlanProposal() {
    if (!m_planProposal || sessionActive()) {
        return false;
    }
    m_updating = true;
    m_lower->setValue(m_planProposal->settings.lowerDeg);
    m_upper->setValue(m_planProposal->settings.upperDeg);
    m_speed->setValue(m_planProposal->settings.speedDegPerS);
    m_updating = false;
    updatePlanInfo();
    revalidate();
    return true;
}

void SessionSetupPage::updatePlanInfo() {
    if (m_planBox == nullptr) {
        return;
    }
    m_planBox->setVisible(m_planProposal.has_value() || !m_planError.isEmpty());
    if (!m_planError.isEmpty()) {
        m_planInfo->setText(tr("The therapy plan could not be read: %1").arg(m_planError));
        m_planStatus->clear();
        m_planApply->setEnabled(false);
        return;
    }
    if (!m_planProposal) {
        return;
    }
    const PlanProposal& p = *m_planProposal;
    QString basis;
    if (p.basis == QLatin1String("first")) {
        basis = tr("the first session of the plan: its start settings");
    } else if (p.basis == QLatin1String("advance")) {
        basis = tr("widened from the range session %1 reached").arg(p.basedOnSessionId);
    } else if (p.basis == QLatin1String("goal")) {
        basis = tr("the goal is reached: its settings again");
    } else {
        QStringList reasons;
        for (const QString& reason : p.holdReasons) {
            reasons << (reason == QLatin1String("reverse_on_load") ? tr("reverse on load")
                        : reason == QLatin1String("patient_stop")  ? tr("a patient stop")
                                                                   : tr("it did not complete"));
        }
        basis = tr("held at the settings of session %1 (%2)")
                    .arg(p.basedOnSessionId)
                    .arg(reasons.join(QLatin1String(", ")));
    }
    m_planInfo->setText(tr("Plan step %1 of %2: range %3 to %4, %5 deg/s; %6.")
                            .arg(p.step)
                            .arg(p.steps)
                            .arg(deg(p.settings.lowerDeg), deg(p.settings.upperDeg),
                                 num(p.settings.speedDegPerS), basis));
    const bool follows = followsPlanProposal();
    m_planStatus->setStyleSheet(follows ? QString() : kWarningStyle);
    m_planStatus->setText(follows ? tr("The fields hold the proposal: Start accepts it.")
                                  : tr("Changed from the proposal: Start records the change "
                                       "with the proposal in the audit log."));
    m_planApply->setEnabled(!follows && !sessionActive());
}

void SessionSetupPage::updatePatientInfo() {
    if (!m_patient) {
        m_patientInfo->setText(m_ctx.factory().isSimulation()
                                   ? tr("Training on the simulated joint: the machine's range "
                                        "applies instead of a prescription.")
                                   : tr("Choose the patient on the machine."));
        return;
    }
    QString text =
        tr("Record %1, %2, %3 %4.")
            .arg(m_patient->recordNumber, m_patient->name, m_patient->side, m_patient->joint);
    if (m_prescription) {
        text += QLatin1Char(' ') +
                tr("Prescription from %1: %2 to %3, at most %4 deg/s, %5 min per session.")
                    .arg(QLocale().toString(m_prescription->validFrom, QLocale::ShortFormat),
                         deg(m_prescription->lowerDeg), deg(m_prescription->upperDeg),
                         num(m_prescription->maxSpeedDegPerS), num(m_prescription->sessionMinutes));
    } else {
        text += QLatin1Char(' ') + tr("No prescription is valid today.");
    }
    m_patientInfo->setText(text);
}

// --- validation -------------------------------------------------------------------------

double SessionSetupPage::allowedLowerDeg() const {
    const double m = m_ctx.factory().machineLimitDeg();
    return m_prescription ? std::max(-m, m_prescription->lowerDeg) : -m;
}

double SessionSetupPage::allowedUpperDeg() const {
    const double m = m_ctx.factory().machineLimitDeg();
    return m_prescription ? std::min(m, m_prescription->upperDeg) : m;
}

double SessionSetupPage::allowedMaxSpeed() const {
    return m_prescription ? std::min(CpmSession::kMaxSpeedDegPerS, m_prescription->maxSpeedDegPerS)
                          : CpmSession::kMaxSpeedDegPerS;
}

bool SessionSetupPage::sessionActive() const {
    const HostPhase phase = m_ctx.session().phase();
    return phase == HostPhase::Preparing || phase == HostPhase::Running;
}

CpmSessionConfig SessionSetupPage::config() const {
    CpmSessionConfig c;
    const double m = m_ctx.factory().machineLimitDeg();
    c.machineLimitDeg = m;
    if (m_prescription) {
        c.prescribedLowerDeg = m_prescription->lowerDeg;
        c.prescribedUpperDeg = m_prescription->upperDeg;
        c.prescribedMaxSpeedDegPerS = m_prescription->maxSpeedDegPerS;
    } else {
        // Training without a patient: the machine's range and speed are the only limits.
        c.prescribedLowerDeg = -m;
        c.prescribedUpperDeg = m;
        c.prescribedMaxSpeedDegPerS = CpmSession::kMaxSpeedDegPerS;
    }
    c.lowerDeg = m_lower->value();
    c.upperDeg = m_upper->value();
    c.speedDegPerS = m_speed->value();
    c.pauseLowerS = m_pauseLower->value();
    c.pauseUpperS = m_pauseUpper->value();
    c.cycles = m_byCycles->isChecked() ? m_cycles->value() : 0;
    c.durationS = m_byDuration->isChecked() ? m_duration->value() * 60.0 : 0.0;
    c.warmupCycles = m_warmup->value();
    const double lo = allowedLowerDeg();
    const double hi = allowedUpperDeg();
    c.restAngleDeg =
        m_restEnabled->isChecked() ? m_rest->value() : (lo <= hi ? std::clamp(0.0, lo, hi) : 0.0);
    c.approachSpeedDegPerS = std::min(c.approachSpeedDegPerS, allowedMaxSpeed());
    return c;
}

void SessionSetupPage::setReason(QLabel* label, const QString& text, bool warning) {
    label->setStyleSheet(warning ? kWarningStyle : kProblemStyle);
    label->setText(text);
    label->setAccessibleName(text);
    if (QWidget* field = label->buddy()) {
        field->setAccessibleDescription(text);
    }
}

std::pair<QString, QString> SessionSetupPage::reasonOf(const CpmSessionIssue& issue,
                                                       const CpmSessionConfig& c) const {
    using F = CpmSessionField;
    using L = CpmSessionLimit;
    const double m = c.machineLimitDeg;
    // The bound the value breaks: the upper one when above it, else the lower (also for NaN).
    const bool above = issue.value > issue.max;
    const bool byPrescription = (above ? issue.maxFrom : issue.minFrom) == L::Prescription;
    const bool span = issue.rule == CpmSessionRule::MinSpan;
    switch (issue.field) {
        case F::Lower:
            if (!byPrescription) {
                return {QStringLiteral("lowerAngle"),
                        tr("Lower angle %1 is outside the machine's range %2 to %3")
                            .arg(deg(issue.value), deg(-m), deg(m))};
            }
            return {QStringLiteral("lowerAngle"),
                    above ? tr("Lower angle %1 exceeds the prescription's upper angle %2")
                                .arg(deg(issue.value), deg(issue.max))
                          : tr("Lower angle %1 is below the prescription's %2")
                                .arg(deg(issue.value), deg(issue.min))};
        case F::Upper:
            if (span) {
                return {QStringLiteral("upperAngle"),
                        tr("Upper angle %1 must be at least %2 above the lower angle %3")
                            .arg(deg(issue.value), deg(CpmSession::kMinSpanDeg), deg(issue.other))};
            }
            if (!byPrescription) {
                return {QStringLiteral("upperAngle"),
                        tr("Upper angle %1 is outside the machine's range %2 to %3")
                            .arg(deg(issue.value), deg(-m), deg(m))};
            }
            return {QStringLiteral("upperAngle"),
                    above ? tr("Upper angle %1 exceeds the prescription's %2")
                                .arg(deg(issue.value), deg(issue.max))
                          : tr("Upper angle %1 is below the prescription's lower angle %2")
                                .arg(deg(issue.value), deg(issue.min))};
        case F::RestAngle:
            return {QStringLiteral("restAngle"),
                    byPrescription ? tr("Rest angle %1 is outside the prescription's %2 to %3")
                                         .arg(deg(issue.value), deg(c.prescribedLowerDeg),
                                              deg(c.prescribedUpperDeg))
                                   : tr("Rest angle %1 is outside the machine's range %2 to %3")
                                         .arg(deg(issue.value), deg(-m), deg(m))};
        case F::Speed:
            return {QStringLiteral("speed"),
                    byPrescription
                        ? tr("Speed %1 deg/s exceeds the prescription's maximum of %2 deg/s")
                              .arg(num(issue.value), num(issue.max))
                        : tr("Speed must be %1–%2 deg/s").arg(num(issue.min), num(issue.max))};
        case F::PauseLower:
            return {
                QStringLiteral("pauseLower"),
                tr("Pause at the lower end must be %1–%2 s").arg(num(issue.min), num(issue.max))};
        case F::PauseUpper:
            return {
                QStringLiteral("pauseUpper"),
                tr("Pause at the upper end must be %1–%2 s").arg(num(issue.min), num(issue.max))};
        case F::Cycles:
            // The engine's 0 means "run for a duration", the other radio button: 1 is this
            // field's minimum.
            return {QStringLiteral("cycles"), tr("Cycles must be 1–%1").arg(num(issue.max))};
        case F::Duration:
            // Neither cycles nor a duration (the page sets only the one chosen): the chosen
            // field is at 0.
            if (issue.rule == CpmSessionRule::CyclesOrDuration && m_byCycles->isChecked()) {
                return {QStringLiteral("cycles"),
                        tr("Cycles must be 1–%1").arg(num(CpmSession::kMaxCycles))};
            }
            return {
                QStringLiteral("duration"),
                tr("Duration must be more than 0 and at most %1 min").arg(num(issue.max / 60.0))};
        case F::Warmup:
            return {QStringLiteral("warmup"),
                    tr("Warm-up must be %1–%2 cycles").arg(num(issue.min), num(issue.max))};
        case F::MachineLimit:
            return {QStringLiteral("session"),
                    tr("This machine's range limit %1 is outside %2 to %3")
                        .arg(deg(issue.value), deg(issue.min), deg(issue.max))};
        case F::PrescribedLower:
            return {QStringLiteral("session"),
                    tr("The prescription's lower angle %1 is outside this machine's range %2 to %3")
                        .arg(deg(issue.value), deg(issue.min), deg(issue.max))};
        case F::PrescribedUpper:
            if (span) {
                return {QStringLiteral("session"),
                        tr("The prescription's range %1 to %2 is narrower than %3")
                            .arg(deg(issue.other), deg(issue.value), deg(CpmSession::kMinSpanDeg))};
            }
            return {QStringLiteral("session"),
                    tr("The prescription's upper angle %1 is outside this machine's range %2 to %3")
                        .arg(deg(issue.value), deg(issue.min), deg(issue.max))};
        case F::PrescribedMaxSpeed:
            return {QStringLiteral("session"),
                    tr("The prescription's maximum speed %1 deg/s is outside %2–%3 deg/s")
                        .arg(num(issue.value), num(issue.min), num(issue.max))};
        default:
            // Settings the page does not show (their defaults are valid): the engine's own
            // words, for whoever changed them.
            return {QStringLiteral("session"),
                    tr("The session settings are invalid: %1")
                        .arg(QString::fromStdString(CpmSession::message(issue, c)))};
    }
}

void SessionSetupPage::revalidate() {
    if (m_updating || m_start == nullptr) {
        return;
    }
    m_problems.clear();
    m_warnings.clear();
    const qint64 patientId = selectedPatientId();

    if (!m_ctx.user()) {
        m_problems[QStringLiteral("user")] = tr("Log in to start a session.");
    }
    if (patientId == 0 && !m_ctx.factory().isSimulation()) {
        m_problems[QStringLiteral("patientCombo")] =
            tr("Choose a patient: only a simulated device may run without one (training).");
    } else if (patientId != 0 && !m_prescription) {
        m_problems[QStringLiteral("patientCombo")] =
            tr("This patient has no prescription valid today: a clinician must prescribe the "
               "range and speed first.");
    }

    // The session's rules are the engine's: each of its problems next to its field, in the
    // page's words.
    const CpmSessionConfig c = config();
    const std::vector<CpmSessionIssue> issues = CpmSession::check(c);
    const bool fieldsValid = issues.empty();
    for (const CpmSessionIssue& issue : issues) {
        const auto [key, text] = reasonOf(issue, c);
        if (!m_problems.contains(key)) {
            m_problems.insert(key, text);
        }
    }
    if (!m_problems.contains(QStringLiteral("warmup")) && m_byCycles->isChecked() &&
        m_warmup->value() > 0 && m_warmup->value() >= m_cycles->value()) {
        m_warnings[QStringLiteral("warmup")] =
            tr("Every cycle is a warm-up cycle: the full range is never reached");
    }
    if (fieldsValid) {
        m_preview->setConfig(c);
        if (m_prescription) {
            const double planned = m_preview->planned().runningS;
            const double allowedS = m_prescription->sessionMinutes * 60.0;
            if (planned > allowedS + 0.5) {
                m_warnings[m_byCycles->isChecked() ? QStringLiteral("cycles")
                                                   : QStringLiteral("duration")] =
                    tr("Planned %1 exceeds the prescribed %2 min per session")
                        .arg(formatDuration(planned), num(m_prescription->sessionMinutes));
            }
        }
    } else {
        m_preview->showInvalid(tr("fix the fields marked in red."));
    }

    // Show each reason next to its field.
    const std::pair<QString, QLabel*> reasons[] = {
        {QStringLiteral("patientCombo"), m_patientReason},
        {QStringLiteral("lowerAngle"), m_lowerReason},
        {QStringLiteral("upperAngle"), m_upperReason},
        {QStringLiteral("speed"), m_speedReason},
        {QStringLiteral("pauseLower"), m_pauseLowerReason},
        {QStringLiteral("pauseUpper"), m_pauseUpperReason},
        {QStringLiteral("cycles"), m_cyclesReason},
        {QStringLiteral("duration"), m_durationReason},
        {QStringLiteral("warmup"), m_warmupReason},
        {QStringLiteral("restAngle"), m_restReason}};
    const std::pair<QLabel*, QWidget*> buddies[] = {
        {m_patientReason, m_patientCombo},  {m_lowerReason, m_lower},
        {m_upperReason, m_upper},           {m_speedReason, m_speed},
        {m_pauseLowerReason, m_pauseLower}, {m_pauseUpperReason, m_pauseUpper},
        {m_cyclesReason, m_cycles},         {m_durationReason, m_duration},
        {m_warmupReason, m_warmup},         {m_restReason, m_rest}};
    for (const auto& [label, field] : buddies) {
        label->setBuddy(field);
    }
    for (const auto& [key, label] : reasons) {
        if (m_problems.contains(key)) {
            setReason(label, m_problems.value(key));
        } else {
            setReason(label, m_warnings.value(key), true);
        }
    }

    updatePlanInfo();

    // Enable what may be changed now.
    const bool active = sessionActive();
    setEditable(!active);
    m_cycles->setEnabled(!active && m_byCycles->isChecked());
    m_duration->setEnabled(!active && m_byDuration->isChecked());
    m_rest->setEnabled(!active && m_restEnabled->isChecked());
    const bool canPreset = !active && patientId != 0 && m_ctx.user() && m_ctx.records();
    m_presetSave->setEnabled(canPreset && !m_presetName->text().trimmed().isEmpty());
    m_presetLoad->setEnabled(canPreset && m_presetCombo->currentIndex() >= 0);
    m_presetDelete->setEnabled(canPreset && m_presetCombo->currentIndex() >= 0);

    // Start, its tooltip and the summary.
    const bool valid = m_problems.isEmpty();
    m_start->setEnabled(valid && !active);
    if (active) {
        m_start->setToolTip(tr("A session is in progress."));
        m_summary->setStyleSheet(QString());
        m_summary->setText(tr("A session is in progress: the settings are read-only."));
    } else if (!valid) {
        m_start->setToolTip(firstProblem());
        m_summary->setStyleSheet(kProblemStyle);
        m_summary->setText(tr("%n problem(s) to fix before the start. First: %1", nullptr,
                              static_cast<int>(m_problems.size()))
                               .arg(firstProblem()));
    } else {
        const PlannedSession& p = m_preview->planned();
        QString text =
            tr("Ready: %n cycle(s), about %1.", nullptr, p.cycles).arg(formatDuration(p.totalS()));
        if (patientId == 0) {
            text += QLatin1Char(' ') + tr("Training without a patient (simulated joint).");
        }
        for (const QString& warning : m_warnings) {
            text += QLatin1Char(' ') + tr("Note: %1.").arg(warning);
        }
        m_start->setToolTip(tr("Start the session with these settings."));
        m_summary->setStyleSheet(m_warnings.isEmpty() ? QString() : kWarningStyle);
        m_summary->setText(text);
    }
    m_start->setAccessibleDescription(m_start->toolTip());
}

QString SessionSetupPage::firstProblem() const {
    for (const QString& key : kFieldOrder) {
        if (m_problems.contains(key)) {
            return m_problems.value(key);
        }
    }
    return m_problems.isEmpty() ? QString() : m_problems.first();
}

void SessionSetupPage::setEditable(bool editable) {
    for (QAbstractSpinBox* spin : std::initializer_list<QAbstractSpinBox*>{
             m_lower, m_upper, m_speed, m_pauseLower, m_pauseUpper, m_cycles, m_duration, m_warmup,
             m_rest}) {
        spin->setReadOnly(!editable);
    }
    m_search->setReadOnly(!editable);
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_patientCombo, m_side, m_byCycles, m_byDuration,
                                         m_restEnabled, m_presetCombo, m_presetName}) {
        w->setEnabled(editable);
    }
}

void SessionSetupPage::onSessionPhaseChanged() {
    if (!sessionActive() && m_planProposal) {
        // The session just recorded is the plan's last one now: propose the next.
        const std::optional<PlanProposal> previous = m_planProposal;
        readPlanProposal();
        if (m_planProposal && previous->basedOnSessionId != m_planProposal->basedOnSessionId) {
            applyPlanProposal();
            return;
        }
    }
    revalidate();
}

// --- request and start ------------------------------------------------------------------

SessionRequest SessionSetupPage::request() const {
    SessionRequest r;
    r.session = config();
    r.controllerKind = m_ctx.controllerKind();
    const QJsonObject gains = m_ctx.nextSessionGains(r.controllerKind);
    for (auto it = gains.begin(); it != gains.end(); ++it) {
        if (it.value().isDouble()) {
            r.gains.emplace_back(it.key().toStdString(), it.value().toDouble());
        }
    }
    r.gainSetName = m_ctx.gainSetName(r.controllerKind);
    r.jointSide = m_side->currentData().toString();
    const QString patient = m_ctx.settings().value(QStringLiteral("training/patient")).toString();
    r.simulatedPatient = kSimulatedPatients.contains(patient) ? patient : QStringLiteral("typical");
    return r;
}

bool SessionSetupPage::startSession() {
    revalidate();
    if (!isValid() || sessionActive() || !m_ctx.user()) {
        return false;
    }
    const bool ok =
        m_ctx.session().start(request(), *m_ctx.user(), selectedPatientId(), m_planProposal);
    revalidate();
    if (!ok) {
        m_summary->setStyleSheet(kProblemStyle);
        const QString why = m_ctx.session().lastError();
        m_summary->setText(why.isEmpty() ? tr("The session could not start: another one is "
                                              "running.")
                                         : tr("The session could not start: %1").arg(why));
    }
    return ok;
}

// --- presets ----------------------------------------------------------------------------

QJsonObject SessionSetupPage::presetSettings() const {
    QJsonObject o;
    o[QStringLiteral("lower_deg")] = m_lower->value();
    o[QStringLiteral("upper_deg")] = m_upper->value();
    o[QStringLiteral("speed_deg_per_s")] = m_speed->value();
    o[QStringLiteral("pause_lower_s")] = m_pauseLower->value();
    o[QStringLiteral("pause_upper_s")] = m_pauseUpper->value();
    o[QStringLiteral("mode")] =
        m_byCycles->isChecked() ? QStringLiteral("cycles") : QStringLiteral("duration");
    o[QStringLiteral("cycles")] = m_cycles->value();
    o[QStringLiteral("duration_min")] = m_duration->value();
    o[QStringLiteral("warmup_cycles")] = m_warmup->value();
    o[QStringLiteral("rest_angle_set")] = m_restEnabled->isChecked();
    o[QStringLiteral("rest_angle_deg")] = m_rest->value();
    o[QStringLiteral("side")] = m_side->currentData().toString();
    return o;
}

void SessionSetupPage::applyPresetSettings(const QJsonObject& o) {
    m_updating = true;
    const auto setDouble = [&o](QDoubleSpinBox* spin, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isDouble()) {
            spin->setValue(v.toDouble());
        }
    };
    const auto setInt = [&o](QSpinBox* spin, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isDouble()) {
            spin->setValue(static_cast<int>(std::lround(v.toDouble())));
        }
    };
    setDouble(m_lower, "lower_deg");
    setDouble(m_upper, "upper_deg");
    setDouble(m_speed, "speed_deg_per_s");
    setDouble(m_pauseLower, "pause_lower_s");
    setDouble(m_pauseUpper, "pause_upper_s");
    setInt(m_cycles, "cycles");
    setDouble(m_duration, "duration_min");
    setInt(m_warmup, "warmup_cycles");
    setDouble(m_rest, "rest_angle_deg");
    const QString mode = o.value(QLatin1String("mode")).toString();
    if (mode == QLatin1String("cycles")) {
        m_byCycles->setChecked(true);
    } else if (mode == QLatin1String("duration")) {
        m_byDuration->setChecked(true);
    }
    if (o.value(QLatin1String("rest_angle_set")).isBool()) {
        m_restEnabled->setChecked(o.value(QLatin1String("rest_angle_set")).toBool());
    }
    const int side = m_side->findData(o.value(QLatin1String("side")).toString());
    if (side >= 0) {
        m_side->setCurrentIndex(side);
    }
    m_updating = false;
    revalidate();
}

void SessionSetupPage::reloadPresets() {
    const QString previous = m_presetCombo->currentText();
    const QSignalBlocker blocker(m_presetCombo);
    m_presetCombo->clear();
    const qint64 id = selectedPatientId();
    if (RecordStore* store = m_ctx.records(); store != nullptr && id != 0) {
        try {
            for (const CpmPreset& p : store->presets(id)) {
                m_presetCombo->addItem(p.name, p.id);
            }
        } catch (const RecordsError& e) {
            m_presetStatus->setStyleSheet(kProblemStyle);
            m_presetStatus->setText(tr("The presets could not be read: %1").arg(e.message()));
        }
    }
    const int keep = m_presetCombo->findText(previous);
    m_presetCombo->setCurrentIndex(keep >= 0 ? keep : (m_presetCombo->count() > 0 ? 0 : -1));
}

void SessionSetupPage::savePreset() {
    RecordStore* store = m_ctx.records();
    const qint64 id = selectedPatientId();
    const QString name = m_presetName->text().trimmed();
    if (store == nullptr || id == 0 || !m_ctx.user()) {
        return;
    }
    if (name.isEmpty() || name.size() > 100) {
        m_presetStatus->setStyleSheet(kProblemStyle);
        m_presetStatus->setText(tr("Preset name: 1–100 characters."));
        return;
    }
    CpmPreset preset;
    preset.patientId = id;
    preset.name = name;
    preset.settings = presetSettings();
    try {
        store->savePreset(*m_ctx.user(), preset);
    } catch (const RecordsError& e) {
        m_presetStatus->setStyleSheet(kProblemStyle);
        m_presetStatus->setText(tr("The preset was not saved: %1").arg(e.message()));
        return;
    }
    reloadPresets();
    m_presetCombo->setCurrentIndex(m_presetCombo->findText(name));
    m_presetStatus->setStyleSheet(QString());
    m_presetStatus->setText(tr("Preset “%1” saved.").arg(name));
    revalidate();
}

void SessionSetupPage::loadPreset() {
    RecordStore* store = m_ctx.records();
    const qint64 presetId = m_presetCombo->currentData().toLongLong();
    if (store == nullptr || m_presetCombo->currentIndex() < 0) {
        return;
    }
    try {
        for (const CpmPreset& p : store->presets(selectedPatientId())) {
            if (p.id == presetId) {
                applyPresetSettings(p.settings);
                m_presetName->setText(p.name);
                m_presetStatus->setStyleSheet(QString());
                m_presetStatus->setText(tr("Preset “%1” loaded.").arg(p.name));
                return;
            }
        }
        m_presetStatus->setStyleSheet(kProblemStyle);
        m_presetStatus->setText(tr("The preset no longer exists."));
        reloadPresets();
    } catch (const RecordsError& e) {
        m_presetStatus->setStyleSheet(kProblemStyle);
        m_presetStatus->setText(tr("The preset could not be read: %1").arg(e.message()));
    }
}

void SessionSetupPage::deletePreset() {
    RecordStore* store = m_ctx.records();
    if (store == nullptr || !m_ctx.user() || m_presetCombo->currentIndex() < 0) {
        return;
    }
    const QString name = m_presetCombo->currentText();
    try {
        store->deletePreset(*m_ctx.user(), m_presetCombo->currentData().toLongLong());
    } catch (const RecordsError& e) {
        m_presetStatus->setStyleSheet(kProblemStyle);
        m_presetStatus->setText(tr("The preset was not deleted: %1").arg(e.message()));
        return;
    }
    reloadPresets();
    m_presetStatus->setStyleSheet(QString());
    m_presetStatus->setText(tr("Preset “%1” deleted.").arg(name));
    revalidate();
}

}  // namespace softcpm
