#include "ui/TuningPanel.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/AppContext.h"
#include "ui/GainMargins.h"
#include "ui/MarginWarning.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

enum Column { NameColumn, ValueColumn, UnitColumn, RangeColumn, LiveColumn, ColumnCount };

const QColor kPendingColor(255, 236, 153);

/// Decimals that show the smallest meaningful magnitude of a parameter (its lower bound or
/// default, whichever is smaller and non-zero) with two significant digits.
int decimalsFor(const ParameterSpec& spec) {
    double magnitude = std::numeric_limits<double>::infinity();
    for (double v : {spec.minValue, spec.defaultValue}) {
        if (v != 0.0 && std::isfinite(v)) {
            magnitude = std::min(magnitude, std::abs(v));
        }
    }
    if (!std::isfinite(magnitude)) {
        return 3;
    }
    return std::clamp(2 - static_cast<int>(std::floor(std::log10(magnitude))), 1, 6);
}

double finiteOr(double value, double fallback) { return std::isfinite(value) ? value : fallback; }

QString number(double value) { return QString::number(value, 'g', 8); }

double valueOf(const QAbstractSpinBox* editor) {
    if (const auto* d = qobject_cast<const QDoubleSpinBox*>(editor)) {
        return d->value();
    }
    if (const auto* i = qobject_cast<const QSpinBox*>(editor)) {
        return i->value();
    }
    return std::numeric_limits<double>::quiet_NaN();
}

void setValueOf(QAbstractSpinBox* editor, double value) {
    if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
        d->setValue(value);  // QDoubleSpinBox bounds it to its range
    } else if (auto* i = qobject_cast<QSpinBox*>(editor)) {
        const double bounded = std::clamp(std::round(value), static_cast<double>(i->minimum()),
                                          static_cast<double>(i->maximum()));
        i->setValue(static_cast<int>(bounded));
    }
}

/// Equal as the editor shows them (a spin box rounds to its decimals).
bool sameValue(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

TuningPanel::TuningPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    m_kindLabel = new QLabel(this);
    m_kindCombo = new QComboBox(this);
    m_kindCombo->setObjectName(QStringLiteral("controllerKind"));
    m_kindCombo->addItems(m_context.factory().controllerKinds());
    m_kindLabel->setBuddy(m_kindCombo);
    m_roleLabel = new QLabel(this);
    m_roleLabel->setWordWrap(true);

    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(QStringLiteral("parameterTable"));
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(RangeColumn, QHeaderView::Stretch);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setTabKeyNavigation(false);  // Tab moves between the value editors

    m_applyLiveButton = new QPushButton(this);
    m_applyLiveButton->setObjectName(QStringLiteral("applyLive"));
    m_nextSessionButton = new QPushButton(this);
    m_nextSessionButton->setObjectName(QStringLiteral("useForNextSession"));
    m_revertButton = new QPushButton(this);
    m_revertButton->setObjectName(QStringLiteral("revert"));
    m_defaultsButton = new QPushButton(this);
    m_defaultsButton->setObjectName(QStringLiteral("defaults"));

    m_setNameLabel = new QLabel(this);
    m_setNameEdit = new QLineEdit(this);
    m_setNameEdit->setObjectName(QStringLiteral("gainSetName"));
    m_setNameEdit->setMaxLength(100);
    m_setNameLabel->setBuddy(m_setNameEdit);
    m_saveSetButton = new QPushButton(this);
    m_saveSetButton->setObjectName(QStringLiteral("saveGainSet"));
    m_loadLabel = new QLabel(this);
    m_loadCombo = new QComboBox(this);
    m_loadCombo->setObjectName(QStringLiteral("gainSets"));
    m_loadCombo->setMinimumContentsLength(16);
    m_loadLabel->setBuddy(m_loadCombo);
    m_loadButton = new QPushButton(this);
    m_loadButton->setObjectName(QStringLiteral("loadGainSet"));

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("tuningStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_margins = new QLabel(this);
    m_margins->setObjectName(QStringLiteral("predictedMargins"));
    m_margins->setWordWrap(true);

    auto* top = new QHBoxLayout;
    top->addWidget(m_kindLabel);
    top->addWidget(m_kindCombo);
    top->addStretch(1);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_applyLiveButton);
    buttons->addWidget(m_nextSessionButton);
    buttons->addWidget(m_revertButton);
    buttons->addWidget(m_defaultsButton);
    buttons->addStretch(1);

    auto* sets = new QHBoxLayout;
    sets->addWidget(m_setNameLabel);
    sets->addWidget(m_setNameEdit, 1);
    sets->addWidget(m_saveSetButton);
    sets->addSpacing(16);
    sets->addWidget(m_loadLabel);
    sets->addWidget(m_loadCombo, 1);
    sets->addWidget(m_loadButton);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_roleLabel);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_margins);
    layout->addLayout(buttons);
    layout->addLayout(sets);
    layout->addWidget(m_status);

    connect(m_kindCombo, &QComboBox::currentTextChanged, this, [this] {
        m_loadedSetName.clear();
        rebuildTable();
    });
    connect(m_applyLiveButton, &QPushButton::clicked, this, &TuningPanel::applyLive);
    connect(m_nextSessionButton, &QPushButton::clicked, this, &TuningPanel::useForNextSession);
    connect(m_revertButton, &QPushButton::clicked, this, &TuningPanel::revert);
    connect(m_defaultsButton, &QPushButton::clicked, this, &TuningPanel::restoreDefaults);
    connect(m_saveSetButton, &QPushButton::clicked, this,
            [this] { saveGainSet(m_setNameEdit->text()); });
    connect(m_loadButton, &QPushButton::clicked, this,
            [this] { loadGainSet(m_loadCombo->currentText()); });

    SessionHost& host = m_context.session();
    connect(&host, &SessionHost::started, this, [this] {
        m_appliedLive.clear();
        refreshInEffect();
        refreshEnabled();
    });
    connect(&host, &SessionHost::ended, this, [this] {
        m_appliedLive.clear();
        refreshInEffect();
        refreshEnabled();
    });
    connect(&host, &SessionHost::stateChanged, this, [this] { refreshEnabled(); });
    // The value in effect is what the engine reports applied, not what this panel asked for.
    connect(&host, &SessionHost::eventArrived, this, [this](const SessionEvent& event) {
        const Controller* controller = m_context.session().controller();
        if (event.kind != EventKind::ParameterChanged || controller == nullptr ||
            event.channel >= controller->parameterSpecs().size()) {
            return;
        }
        m_appliedLive[QString::fromStdString(controller->parameterSpecs()[event.channel].name)] =
            event.value;
        refreshInEffect();
    });
    connect(&m_context, &AppContext::userChanged, this, [this] { refreshEnabled(); });
    connect(&m_context, &AppContext::controllerChanged, this, [this] { refreshInEffect(); });
    connect(&m_context, &AppContext::identifiedModelChanged, this,
            [this] { refreshPredictedMargins(); });

    const int index = m_kindCombo->findText(m_context.controllerKind());
    if (index >= 0) {
        m_kindCombo->setCurrentIndex(index);
    }
    retranslateUi();
    rebuildTable();
}

QString TuningPanel::controllerKind() const { return m_kindCombo->currentText(); }

void TuningPanel::setControllerKind(const QString& kind) {
    const int index = m_kindCombo->findText(kind);
    if (index >= 0) {
        m_kindCombo->setCurrentIndex(index);
    }
}

int TuningPanel::rowOf(const QString& name) const {
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        if (QString::fromStdString(m_specs[i].name) == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

double TuningPanel::editedValue(const QString& name) const {
    const int row = rowOf(name);
    return row < 0 ? std::numeric_limits<double>::quiet_NaN() : valueOf(m_editors[row]);
}

void TuningPanel::setEditedValue(const QString& name, double value) {
    const int row = rowOf(name);
    if (row >= 0) {
        setValueOf(m_editors[row], value);
    }
}

double TuningPanel::valueInEffect(const QString& name) const {
    const auto it = m_inEffect.find(name);
    return it == m_inEffect.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

bool TuningPanel::isPending(const QString& name) const {
    return !sameValue(editedValue(name), valueInEffect(name));
}

QString TuningPanel::statusText() const { return m_status->text(); }

bool TuningPanel::anyPending() const {
    for (const ParameterSpec& spec : m_specs) {
        if (isPending(QString::fromStdString(spec.name))) {
            return true;
        }
    }
    return false;
}

std::map<QString, double> TuningPanel::editedValues() const {
    std::map<QString, double> values;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        values[QString::fromStdString(m_specs[i].name)] = valueOf(m_editors[i]);
    }
    return values;
}

void TuningPanel::rebuildTable() {
    m_specs.clear();
    m_editors.clear();
    m_table->setRowCount(0);
    const QString kind = controllerKind();
    if (kind.isEmpty()) {
        return;
    }
    try {
        m_specs = m_context.factory().makeController(kind)->parameterSpecs();
    } catch (const std::exception& e) {
        showStatus(
            tr("Cannot list the parameters of %1: %2").arg(kind, QString::fromUtf8(e.what())),
            true);
        return;
    }
    m_table->setRowCount(static_cast<int>(m_specs.size()));
    QWidget* previous = m_kindCombo;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const ParameterSpec& spec = m_specs[i];
        const int row = static_cast<int>(i);
        const double lo = finiteOr(spec.minValue, -1e12);
        const double hi = finiteOr(spec.maxValue, 1e12);
        QAbstractSpinBox* editor = nullptr;
        if (spec.isInteger) {
            auto* box = new QSpinBox(m_table);
            box->setRange(static_cast<int>(std::ceil(std::max(lo, -2e9))),
                          static_cast<int>(std::floor(std::min(hi, 2e9))));
            box->setValue(static_cast<int>(std::lround(spec.defaultValue)));
            connect(box, &QSpinBox::valueChanged, this, [this] {
                m_loadedSetName.clear();
                refreshHighlight();
            });
            editor = box;
        } else {
            auto* box = new QDoubleSpinBox(m_table);
            box->setDecimals(decimalsFor(spec));
            box->setRange(lo, hi);
            box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
            box->setValue(spec.defaultValue);
            connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
                m_loadedSetName.clear();
                refreshHighlight();
            });
            editor = box;
        }
        editor->setObjectName(QStringLiteral("value_") + QString::fromStdString(spec.name));
        editor->setKeyboardTracking(false);  // one change per finished entry, not per digit
        editor->setAccessibleName(QString::fromStdString(spec.name));
        editor->setAccessibleDescription(QString::fromStdString(spec.description));
        m_table->setCellWidget(row, ValueColumn, editor);
        m_editors.push_back(editor);
        for (int column : {NameColumn, UnitColumn, RangeColumn, LiveColumn}) {
            m_table->setItem(row, column, new QTableWidgetItem);
        }
        m_table->item(row, NameColumn)->setText(QString::fromStdString(spec.name));
        m_table->item(row, UnitColumn)->setText(QString::fromStdString(spec.unit));
        setTabOrder(previous, editor);
        previous = editor;
    }
    setTabOrder(previous, m_applyLiveButton);
    m_table->resizeColumnToContents(ValueColumn);
    m_table->setColumnWidth(ValueColumn, std::max(m_table->columnWidth(ValueColumn), 140));
    retranslateUi();  // range, live and tooltip texts of the new rows
    refreshInEffect();
    // The editors start at the values in effect, not at the defaults.
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        setValueOf(m_editors[i], m_inEffect[QString::fromStdString(m_specs[i].name)]);
    }
    m_loadedSetName = m_context.gainSetName(kind);
    refreshHighlight();
    refreshGainSets();
    refreshEnabled();
}

void TuningPanel::refreshInEffect() {
    m_inEffect.clear();
    for (const auto& spec : m_specs) {
        m_inEffect[QString::fromStdString(spec.name)] = spec.defaultValue;
    }
    const QString kind = controllerKind();
    SessionHost& host = m_context.session();
    const bool sessionOfThisKind =
        (host.phase() == HostPhase::Running || host.phase() == HostPhase::Preparing) &&
        host.request().controllerKind == kind;
    if (sessionOfThisKind) {
        for (const auto& [name, value] : host.request().gains) {
            const QString key = QString::fromStdString(name);
            if (m_inEffect.count(key) != 0) {
                m_inEffect[key] = value;
            }
        }
        for (const auto& [name, value] : m_appliedLive) {
            m_inEffect[name] = value;
        }
    } else {
        const QJsonObject gains = m_context.nextSessionGains(kind);
        for (auto it = gains.begin(); it != gains.end(); ++it) {
            if (m_inEffect.count(it.key()) != 0 && it.value().isDouble()) {
                m_inEffect[it.key()] = it.value().toDouble();
            }
        }
    }
    refreshHighlight();
}

void TuningPanel::refreshHighlight() {
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const int row = static_cast<int>(i);
        const QString name = QString::fromStdString(m_specs[i].name);
        const bool pending = isPending(name);
        for (int column : {NameColumn, UnitColumn, RangeColumn, LiveColumn}) {
            if (QTableWidgetItem* item = m_table->item(row, column)) {
                item->setBackground(pending ? QBrush(kPendingColor) : QBrush());
                QFont font = item->font();
                font.setBold(pending);
                item->setFont(font);
            }
        }
        m_editors[i]->setStyleSheet(pending ? QStringLiteral("background-color: #ffec99;")
                                            : QString());
        m_editors[i]->setProperty("pending", pending);
    }
    refreshPredictedMargins();
}

void TuningPanel::refreshPredictedMargins() {
    const std::optional<IdentifiedModel>& model = m_context.identifiedModel();
    if (!model) {
        m_margins->setText(tr("Predicted margins: no identified model (Commissioning page)."));
        m_margins->setStyleSheet(QString());
        return;
    }
    const std::optional<LoopMargins> margins =
        predictedMargins(*model, controllerKind(), m_specs, editedValues());
    if (!margins) {
        m_margins->setText(QString());
        return;
    }
    const bool low = margins->phaseMarginDeg < kMinManualPhaseMarginDeg;
    m_margins->setText(
        tr("Predicted with the identified model: phase margin %1 deg, gain margin %2 dB at "
           "%3 Hz%4")
            .arg(margins->phaseMarginDeg, 0, 'f', 1)
            .arg(margins->gainMarginDb, 0, 'f', 1)
            .arg(margins->crossoverHz, 0, 'f', 2)
            .arg(low ? tr(" (below %1 deg: applying asks for confirmation)")
                           .arg(kMinManualPhaseMarginDeg, 0, 'f', 0)
                     : QString()));
    m_margins->setStyleSheet(low ? QStringLiteral("color: #b00020; font-weight: bold;")
                                 : QString());
}

QString TuningPanel::predictedMarginsText() const { return m_margins->text(); }

void TuningPanel::refreshEnabled() {
    const bool engineer = m_context.can(Role::Engineer);
    m_roleLabel->setVisible(!engineer);
    m_table->setEnabled(engineer);
    m_kindCombo->setEnabled(engineer);
    const bool running = m_context.session().phase() == HostPhase::Running;
    m_applyLiveButton->setEnabled(engineer && running);
    m_nextSessionButton->setEnabled(engineer);
    m_revertButton->setEnabled(engineer);
    m_defaultsButton->setEnabled(engineer);
    const bool haveRecords = m_context.records() != nullptr;
    m_setNameEdit->setEnabled(engineer && haveRecords);
    m_saveSetButton->setEnabled(engineer && haveRecords);
    m_loadCombo->setEnabled(engineer && haveRecords);
    m_loadButton->setEnabled(engineer && haveRecords && m_loadCombo->count() > 0);
}

void TuningPanel::refreshGainSets() {
    const QString current = m_loadCombo->currentText();
    m_loadCombo->clear();
    if (RecordStore* store = m_context.records()) {
        try {
            for (const GainSet& set : store->gainSets(controllerKind())) {
                m_loadCombo->addItem(set.name);
            }
        } catch (const RecordsError& e) {
            showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        }
    }
    const int index = m_loadCombo->findText(current);
    if (index >= 0) {
        m_loadCombo->setCurrentIndex(index);
    }
    m_loadButton->setEnabled(m_context.can(Role::Engineer) && m_loadCombo->count() > 0);
}

void TuningPanel::showStatus(const QString& text, bool error) {
    m_statusIsError = error;
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

void TuningPanel::applyLive() {
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        showStatus(tr("Changing gains needs the engineer role."), true);
        return;
    }
    SessionHost& host = m_context.session();
    if (host.phase() != HostPhase::Running) {
        showStatus(tr("Apply live works only while a session runs; use \"Use for next session\" "
                      "instead."),
                   true);
        return;
    }
    if (host.request().controllerKind != controllerKind()) {
        showStatus(tr("The running session uses the %1 controller; choose %1 to tune it live.")
                       .arg(host.request().controllerKind),
                   true);
        return;
    }
    QString marginNote;
    if (anyPending() && !confirmPredictedMargins(this, m_context, controllerKind(), m_specs,
                                                 editedValues(), host.sessionId(), &marginNote)) {
        showStatus(marginNote, true);
        return;
    }
    QStringList applied;
    QStringList waiting;
    QStringList refused;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const QString name = QString::fromStdString(m_specs[i].name);
        if (!isPending(name)) {
            continue;
        }
        const double value = valueOf(m_editors[i]);
        if (!m_specs[i].liveTunable) {
            waiting << name;
            continue;
        }
        const QString why = host.applyLiveGain(name, value, *m_context.user());
        if (why.isEmpty()) {
            applied << QStringLiteral("%1 = %2").arg(name, number(value));
        } else {
            refused << why;
        }
    }
    refreshInEffect();
    QStringList lines;
    if (!applied.isEmpty()) {
        lines << tr("Applied live at the next tick: %1.").arg(applied.join(QStringLiteral(", ")));
    }
    if (!waiting.isEmpty()) {
        lines << tr("Cannot change during a session (takes effect with the next session): %1.")
                     .arg(waiting.join(QStringLiteral(", ")));
    }
    if (!refused.isEmpty()) {
        lines << tr("Refused: %1").arg(refused.join(QStringLiteral("; ")));
    }
    if (lines.isEmpty()) {
        lines << tr("Nothing to apply: every value equals the one in effect.");
    }
    showStatus(lines.join(QLatin1Char('\n')), !refused.isEmpty() || !waiting.isEmpty());
}

void TuningPanel::useForNextSession() {
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        showStatus(tr("Changing gains needs the engineer role."), true);
        return;
    }
    const QString kind = controllerKind();
    QString marginNote;
    if (anyPending() &&
        !confirmPredictedMargins(this, m_context, kind, m_specs, editedValues(), 0, &marginNote)) {
        showStatus(marginNote, true);
        return;
    }
    std::map<QString, double> previous;
    for (const auto& spec : m_specs) {
        previous[QString::fromStdString(spec.name)] = spec.defaultValue;
    }
    const QJsonObject old = m_context.nextSessionGains(kind);
    for (auto it = old.begin(); it != old.end(); ++it) {
        if (previous.count(it.key()) != 0) {
            previous[it.key()] = it.value().toDouble();
        }
    }
    QJsonObject gains;
    std::vector<std::pair<QString, double>> changed;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const QString name = QString::fromStdString(m_specs[i].name);
        const double value = valueOf(m_editors[i]);
        if (!sameValue(value, m_specs[i].defaultValue)) {
            gains.insert(name, value);
        }
        if (!sameValue(value, previous[name])) {
            changed.emplace_back(name, value);
        }
    }
    const QString setName = m_loadedSetName;
    m_context.setControllerKind(kind);
    m_context.setNextSessionGains(kind, gains, setName);
    QString auditProblem;
    if (RecordStore* store = m_context.records()) {
        try {
            for (const auto& [name, value] : changed) {
                store->recordGainChange(*m_context.user(), 0, kind, name, previous[name], value,
                                        false);
            }
        } catch (const RecordsError& e) {
            auditProblem = e.message();
        }
    }
    m_loadedSetName = setName;
    refreshInEffect();
    if (!auditProblem.isEmpty()) {
        showStatus(tr("The next session uses these gains, but the audit log could not be "
                      "written: %1")
                       .arg(auditProblem),
                   true);
    } else if (changed.empty()) {
        showStatus(tr("The next session uses the %1 controller with these gains (no value "
                      "changed).")
                       .arg(kind),
                   false);
    } else {
        showStatus(tr("The next session uses the %1 controller with %n changed value(s).", "",
                      static_cast<int>(changed.size()))
                       .arg(kind),
                   false);
    }
}

void TuningPanel::revert() {
    refreshInEffect();
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        setValueOf(m_editors[i], m_inEffect[QString::fromStdString(m_specs[i].name)]);
    }
    refreshHighlight();
    showStatus(tr("Reverted to the values in effect."), false);
}

void TuningPanel::restoreDefaults() {
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        setValueOf(m_editors[i], m_specs[i].defaultValue);
    }
    refreshHighlight();
    showStatus(tr("Default values in the editors; apply them or use them for the next session."),
               false);
}

bool TuningPanel::saveGainSet(const QString& rawName) {
    const QString name = rawName.trimmed();
    if (!m_context.can(Role::Engineer) || !m_context.user()) {
        showStatus(tr("Saving gain sets needs the engineer role."), true);
        return false;
    }
    if (name.isEmpty() || name.size() > 100) {
        showStatus(tr("Gain set name: 1 to 100 characters."), true);
        return false;
    }
    RecordStore* store = m_context.records();
    if (store == nullptr) {
        showStatus(tr("No records database: gain sets cannot be saved."), true);
        return false;
    }
    GainSet set;
    set.name = name;
    set.controllerKind = controllerKind();
    for (const auto& [parameter, value] : editedValues()) {
        set.parameters.insert(parameter, value);
    }
    try {
        store->saveGainSet(*m_context.user(), set);
    } catch (const RecordsError& e) {
        showStatus(tr("Gain set not saved: %1").arg(e.message()), true);
        return false;
    }
    refreshGainSets();
    m_loadCombo->setCurrentIndex(m_loadCombo->findText(name));
    showStatus(tr("Gain set \"%1\" saved for %2.").arg(name, set.controllerKind), false);
    return true;
}

bool TuningPanel::loadGainSet(const QString& name) {
    RecordStore* store = m_context.records();
    if (store == nullptr || name.isEmpty()) {
        showStatus(tr("Choose a gain set to load."), true);
        return false;
    }
    std::optional<GainSet> found;
    try {
        for (const GainSet& set : store->gainSets(controllerKind())) {
            if (set.name == name) {
                found = set;
            }
        }
    } catch (const RecordsError& e) {
        showStatus(tr("Cannot read the gain sets: %1").arg(e.message()), true);
        return false;
    }
    if (!found) {
        showStatus(tr("There is no %1 gain set \"%2\".").arg(controllerKind(), name), true);
        return false;
    }
    QStringList unknown;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        setValueOf(m_editors[i], m_specs[i].defaultValue);
    }
    for (auto it = found->parameters.begin(); it != found->parameters.end(); ++it) {
        if (rowOf(it.key()) < 0) {
            unknown << it.key();
        } else {
            setEditedValue(it.key(), it.value().toDouble());
        }
    }
    m_loadedSetName = name;
    refreshHighlight();
    QString text =
        tr("Gain set \"%1\" loaded; apply it live or use it for the next session.").arg(name);
    if (!unknown.isEmpty()) {
        text += QLatin1Char(' ') +
                tr("Ignored unknown parameters: %1.").arg(unknown.join(QStringLiteral(", ")));
    }
    showStatus(text, !unknown.isEmpty());
    return true;
}

void TuningPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void TuningPanel::retranslateUi() {
    m_kindLabel->setText(tr("&Controller:"));
    m_kindCombo->setAccessibleName(tr("Controller kind"));
    m_roleLabel->setText(
        tr("Tuning needs the engineer role: log in as an engineer to change "
           "gains."));
    m_table->setHorizontalHeaderLabels(
        {tr("Parameter"), tr("Value"), tr("Unit"), tr("Allowed range"), tr("Live")});
    m_table->setAccessibleName(tr("Controller parameters"));
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const ParameterSpec& spec = m_specs[i];
        const int row = static_cast<int>(i);
        const QString unit = QString::fromStdString(spec.unit);
        const QString range = tr("%1 to %2").arg(number(spec.minValue), number(spec.maxValue));
        m_table->item(row, RangeColumn)->setText(range);
        m_table->item(row, LiveColumn)->setText(spec.liveTunable ? tr("live") : tr("next session"));
        const QString tip =
            QStringLiteral("<b>%1</b> [%2]<br>%3<br>%4<br>%5<br><i>%6</i>")
                .arg(QString::fromStdString(spec.name).toHtmlEscaped(), unit.toHtmlEscaped(),
                     QString::fromStdString(spec.description).toHtmlEscaped(),
                     tr("Allowed: %1 %2; default %3 %2.")
                         .arg(range, unit, number(spec.defaultValue))
                         .toHtmlEscaped(),
                     spec.liveTunable ? tr("Can be changed live during a session.")
                                      : tr("Takes effect with the next session only."),
                     tr("Source: %1").arg(QString::fromStdString(spec.source)).toHtmlEscaped());
        for (int column : {NameColumn, UnitColumn, RangeColumn, LiveColumn}) {
            m_table->item(row, column)->setToolTip(tip);
        }
        m_editors[i]->setToolTip(tip);
        m_editors[i]->setAccessibleDescription(QString::fromStdString(spec.description));
    }
    m_applyLiveButton->setText(tr("&Apply live"));
    m_applyLiveButton->setToolTip(
        tr("Sends the changed live parameters to the running session; each takes effect at the "
           "next 1 ms tick and is recorded with your name and the time."));
    m_applyLiveButton->setAccessibleName(tr("Apply live"));
    m_nextSessionButton->setText(tr("Use for &next session"));
    m_nextSessionButton->setAccessibleName(tr("Use for next session"));
    m_nextSessionButton->setToolTip(
        tr("The next session starts with this controller and these "
           "values; the change is recorded in the audit log."));
    m_revertButton->setText(tr("&Revert"));
    m_revertButton->setAccessibleName(tr("Revert"));
    m_revertButton->setToolTip(tr("Puts the values in effect back into the editors."));
    m_defaultsButton->setText(tr("&Defaults"));
    m_defaultsButton->setAccessibleName(tr("Defaults"));
    m_defaultsButton->setToolTip(tr("Puts the controller's default values into the editors."));
    m_setNameLabel->setText(tr("Gain set &name:"));
    m_setNameEdit->setAccessibleName(tr("Gain set name"));
    m_setNameEdit->setPlaceholderText(tr("1 to 100 characters"));
    m_saveSetButton->setText(tr("&Save gain set"));
    m_saveSetButton->setAccessibleName(tr("Save gain set"));
    m_loadLabel->setText(tr("Sa&ved sets:"));
    m_loadCombo->setAccessibleName(tr("Saved gain sets"));
    m_loadButton->setText(tr("&Load"));
    m_loadButton->setAccessibleName(tr("Load gain set"));
    m_status->setAccessibleName(tr("Tuning status"));
}

}  // namespace softcpm
