#include "ui/TrainingPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "ui/AppContext.h"
#include "ui/SessionHost.h"
#include "ui/session/RigFactory.h"

namespace softcpm {

namespace {

constexpr TrainingAction kActions[] = {
    TrainingAction::TorquePulse,   TrainingAction::AngleStuck, TrainingAction::AngleOutOfRange,
    TrainingAction::AngleOffset,   TrainingAction::ValveStuck, TrainingAction::ValveLeak,
    TrainingAction::PressureSpike, TrainingAction::DaqLoss,    TrainingAction::PatientStop,
    TrainingAction::ClearFault,
};

constexpr int kPatientStopPressMs = 300;  ///< how long the simulated button is held

QString seconds(double s) { return QString::number(s, 'f', 3); }

}  // namespace

TrainingPanel::TrainingPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    m_simulationOnly = new QLabel(this);
    m_simulationOnly->setWordWrap(true);
    m_simulationOnly->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));

    m_patientLabel = new QLabel(this);
    m_patientCombo = new QComboBox(this);
    m_patientCombo->setObjectName(QStringLiteral("simulatedPatient"));
    for (const QString& id : kSimulatedPatients) {
        m_patientCombo->addItem(id, id);
    }
    m_patientLabel->setBuddy(m_patientCombo);
    m_patientHelp = new QLabel(this);
    m_patientHelp->setWordWrap(true);

    m_injectBox = new QGroupBox(this);
    m_torqueLabel = new QLabel(m_injectBox);
    m_torque = new QDoubleSpinBox(m_injectBox);
    m_torque->setObjectName(QStringLiteral("pulseTorque"));
    m_torque->setRange(-10.0, 10.0);
    m_torque->setDecimals(1);
    m_torque->setValue(3.0);
    m_torque->setSuffix(QStringLiteral(" N\u00b7m"));
    m_torqueLabel->setBuddy(m_torque);
    m_durationLabel = new QLabel(m_injectBox);
    m_duration = new QDoubleSpinBox(m_injectBox);
    m_duration->setObjectName(QStringLiteral("pulseDuration"));
    m_duration->setRange(0.1, 10.0);
    m_duration->setDecimals(1);
    m_duration->setValue(1.0);
    m_duration->setSuffix(QStringLiteral(" s"));
    m_durationLabel->setBuddy(m_duration);
    m_offsetLabel = new QLabel(m_injectBox);
    m_offset = new QDoubleSpinBox(m_injectBox);
    m_offset->setObjectName(QStringLiteral("angleOffset"));
    m_offset->setRange(-30.0, 30.0);
    m_offset->setDecimals(1);
    m_offset->setValue(8.0);
    m_offset->setSuffix(QStringLiteral(" deg"));
    m_offsetLabel->setBuddy(m_offset);

    auto* parameters = new QFormLayout;
    parameters->addRow(m_torqueLabel, m_torque);
    parameters->addRow(m_durationLabel, m_duration);
    parameters->addRow(m_offsetLabel, m_offset);
    auto* buttonGrid = new QGridLayout;
    int index = 0;
    for (TrainingAction action : kActions) {
        auto* button = new QPushButton(m_injectBox);
        button->setObjectName(QStringLiteral("inject%1").arg(static_cast<int>(action)));
        connect(button, &QPushButton::clicked, this, [this, action] { inject(action); });
        m_buttons.insert(action, button);
        buttonGrid->addWidget(button, index / 2, index % 2);
        ++index;
    }
    m_buttons[TrainingAction::ClearFault]->setStyleSheet(QStringLiteral("font-weight: bold;"));
    auto* injectLayout = new QVBoxLayout(m_injectBox);
    injectLayout->addLayout(parameters);
    injectLayout->addLayout(buttonGrid);

    m_logLabel = new QLabel(this);
    m_logView = new QPlainTextEdit(this);
    m_logView->setObjectName(QStringLiteral("trainingLog"));
    m_logView->setReadOnly(true);
    m_logView->setMaximumBlockCount(2000);
    m_logLabel->setBuddy(m_logView);

    auto* patientRow = new QFormLayout;
    patientRow->addRow(m_patientLabel, m_patientCombo);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_simulationOnly);
    layout->addLayout(patientRow);
    layout->addWidget(m_patientHelp);
    layout->addWidget(m_injectBox);
    layout->addWidget(m_logLabel);
    layout->addWidget(m_logView, 1);

    m_pulseTimer = new QTimer(this);
    m_pulseTimer->setSingleShot(true);
    connect(m_pulseTimer, &QTimer::timeout, this, [this] {
        if (m_context.session().injectTorque(0.0)) {
            addLog(tr("torque pulse ended"));
        }
    });
    m_stopButtonTimer = new QTimer(this);
    m_stopButtonTimer->setSingleShot(true);
    m_stopButtonTimer->setInterval(kPatientStopPressMs);
    connect(m_stopButtonTimer, &QTimer::timeout, this, [this] {
        if (m_armed == InjectedFault::PatientStop) {
            armFault(InjectedFault::None, 0.0);
            addLog(tr("patient released the stop button"));
        }
    });

    const QString stored = m_context.settings()
                               .value(QLatin1String(kPatientSettingsKey), QStringLiteral("typical"))
                               .toString();
    setPatient(kSimulatedPatients.contains(stored) ? stored : QStringLiteral("typical"));
    connect(m_patientCombo, &QComboBox::currentIndexChanged, this, [this] {
        const QString id = patient();
        m_context.settings().setValue(QLatin1String(kPatientSettingsKey), id);
        addLog(tr("simulated patient for the next session: %1").arg(patientLabel(id)));
        retranslateUi();
    });

    SessionHost& host = m_context.session();
    connect(&host, &SessionHost::eventArrived, this, &TrainingPanel::onEvent);
    connect(&host, &SessionHost::started, this, [this] {
        m_armed = InjectedFault::None;
        m_injectedAtS = -1.0;
        addLog(tr("session started (simulated patient: %1)")
                   .arg(patientLabel(m_context.session().request().simulatedPatient)));
        refreshEnabled();
    });
    connect(&host, &SessionHost::ended, this, [this] {
        m_pulseTimer->stop();
        m_stopButtonTimer->stop();
        m_armed = InjectedFault::None;
        addLog(tr("session ended"));
        refreshEnabled();
    });
    retranslateUi();
    refreshEnabled();
}

QString TrainingPanel::patient() const { return m_patientCombo->currentData().toString(); }

void TrainingPanel::setPatient(const QString& id) {
    const int index = m_patientCombo->findData(id);
    if (index >= 0) {
        m_patientCombo->setCurrentIndex(index);
    }
}

void TrainingPanel::setPulse(double torqueNm, double durationS) {
    m_torque->setValue(torqueNm);
    m_duration->setValue(durationS);
}

QString TrainingPanel::patientLabel(const QString& id) {
    if (id == QLatin1String("typical")) {
        return tr("typical limb");
    }
    if (id == QLatin1String("light")) {
        return tr("light limb");
    }
    if (id == QLatin1String("heavy")) {
        return tr("heavy limb");
    }
    if (id == QLatin1String("stiff")) {
        return tr("stiff joint");
    }
    if (id == QLatin1String("spastic")) {
        return tr("spastic (bursts)");
    }
    if (id == QLatin1String("resisting")) {
        return tr("resisting patient");
    }
    return id;
}

bool TrainingPanel::armFault(InjectedFault fault, double parameter) {
    if (!m_context.session().injectFault(fault, parameter)) {
        return false;
    }
    m_armed = fault;
    return true;
}

bool TrainingPanel::inject(TrainingAction action) {
    SessionHost& host = m_context.session();
    if (!m_context.factory().isSimulation() || !host.isSimulation()) {
        addLog(tr("refused: training injections work only on the simulated device"));
        return false;
    }
    if (host.phase() != HostPhase::Running) {
        addLog(tr("refused: start a session first"));
        return false;
    }
    bool ok = false;
    QString what = actionLabel(action).remove(QLatin1Char('&'));
    switch (action) {
        case TrainingAction::TorquePulse:
            ok = host.injectTorque(m_torque->value());
            if (ok) {
                m_pulseTimer->start(static_cast<int>(std::lround(m_duration->value() * 1000.0)));
                what = tr("torque pulse %1 N\u00b7m for %2 s")
                           .arg(m_torque->value())
                           .arg(m_duration->value());
            }
            break;
        case TrainingAction::AngleStuck:
            ok = armFault(InjectedFault::AngleStuck, 0.0);
            break;
        case TrainingAction::AngleOutOfRange:
            ok = armFault(InjectedFault::AngleOutOfRange, 0.0);
            break;
        case TrainingAction::AngleOffset:
            ok = armFault(InjectedFault::AngleOffset, m_offset->value());
            what = tr("angle sensor offset by %1 deg").arg(m_offset->value());
            break;
        case TrainingAction::ValveStuck:
            ok = armFault(InjectedFault::PressureAStuckValve, 0.0);
            break;
        case TrainingAction::ValveLeak:
            ok = armFault(InjectedFault::PressureALeak, 0.5);
            break;
        case TrainingAction::PressureSpike:
            ok = armFault(InjectedFault::PressureSpike, 0.0);
            break;
        case TrainingAction::DaqLoss:
            ok = armFault(InjectedFault::ReadError, 0.0);
            break;
        case TrainingAction::PatientStop:
            ok = armFault(InjectedFault::PatientStop, 0.0);
            if (ok) {
                m_stopButtonTimer->start();
            }
            break;
        case TrainingAction::ClearFault:
            m_pulseTimer->stop();
            m_stopButtonTimer->stop();
            host.injectTorque(0.0);
            ok = armFault(InjectedFault::None, 0.0);
            break;
    }
    if (!ok) {
        addLog(tr("refused: %1 could not be injected").arg(what));
        return false;
    }
    m_injectedAtS = action == TrainingAction::ClearFault ? -1.0 : host.elapsedS();
    addLog(tr("injected [t = %1 s]: %2. Expected: %3")
               .arg(seconds(host.elapsedS()), what, expectedReaction(action)));
    return true;
}

void TrainingPanel::onEvent(const softcpm::SessionEvent& event) {
    QString text;
    switch (event.kind) {
        case EventKind::StateChanged:
            text = tr("state %1 \u2192 %2")
                       .arg(QString::fromLatin1(sessionStateName(event.fromState)),
                            QString::fromLatin1(sessionStateName(event.toState)));
            break;
        case EventKind::Fault:
            text = tr("fault %1 (value %2, limit %3)")
                       .arg(QString::fromLatin1(faultKindName(event.fault)))
                       .arg(event.value, 0, 'g', 4)
                       .arg(event.limit, 0, 'g', 4);
            break;
        case EventKind::ReverseOnLoad:
            text = tr("reverse on load: the patient resisted with %1 N\u00b7m (threshold %2)")
                       .arg(event.value, 0, 'f', 2)
                       .arg(event.limit, 0, 'f', 2);
            break;
        case EventKind::PatientStop:
            text = tr("patient stop button");
            break;
        default:
            text = QString::fromLatin1(eventKindName(event.kind));
            break;
    }
    if (m_injectedAtS >= 0.0 &&
        (event.kind == EventKind::Fault || event.kind == EventKind::ReverseOnLoad ||
         event.kind == EventKind::PatientStop ||
         (event.kind == EventKind::StateChanged && event.toState == SessionState::SafeStop))) {
        // The GUI knew the engine time only to a frame: the delay is approximate.
        text += tr(" \u2014 %1 s after the injection")
                    .arg(seconds(std::max(0.0, event.timeS - m_injectedAtS)));
    }
    addLog(tr("machine [t = %1 s]: %2").arg(seconds(event.timeS), text));
}

void TrainingPanel::addLog(const QString& line) {
    m_log << line;
    m_logView->appendPlainText(line);
}

void TrainingPanel::refreshEnabled() {
    const bool simulation = m_context.factory().isSimulation();
    const bool running = m_context.session().phase() == HostPhase::Running;
    m_simulationOnly->setVisible(!simulation);
    m_patientCombo->setEnabled(simulation);
    for (QPushButton* button : m_buttons) {
        button->setEnabled(simulation && running);
    }
}

QString TrainingPanel::actionLabel(TrainingAction action) const {
    switch (action) {
        case TrainingAction::TorquePulse:
            return tr("&Disturbance torque pulse");
        case TrainingAction::AngleStuck:
            return tr("Angle sensor &stuck");
        case TrainingAction::AngleOutOfRange:
            return tr("Angle sensor &out of range");
        case TrainingAction::AngleOffset:
            return tr("Angle sensor o&ffset");
        case TrainingAction::ValveStuck:
            return tr("&Valve a stuck");
        case TrainingAction::ValveLeak:
            return tr("Muscle a &leak");
        case TrainingAction::PressureSpike:
            return tr("&Pressure spike");
        case TrainingAction::DaqLoss:
            return tr("DA&Q loss (read errors)");
        case TrainingAction::PatientStop:
            return tr("Patient s&top button");
        case TrainingAction::ClearFault:
            return tr("&Clear fault");
    }
    return {};
}

QString TrainingPanel::expectedReaction(TrainingAction action) const {
    switch (action) {
        case TrainingAction::TorquePulse:
            return tr(
                "the controller rejects the push and keeps tracking; a pulse against the "
                "motion beyond the reverse-on-load threshold (3 N\u00b7m by default) "
                "turns the stroke around.");
        case TrainingAction::AngleStuck:
            return tr(
                "the supervisor detects the frozen reading (sensor_stuck) within 0.1 s of "
                "the reference moving and stops safely: valves hold, the limb stays put.");
        case TrainingAction::AngleOutOfRange:
            return tr(
                "the supervisor stops safely on the same tick (sensor_out_of_range, within "
                "1 ms): valves hold.");
        case TrainingAction::AngleOffset:
            return tr(
                "nothing can detect this from the angle alone: the controller follows the "
                "wrong reading, so the real joint is off by the offset; the range check "
                "stops the session if the reading leaves the prescribed range. Only "
                "calibration finds it.");
        case TrainingAction::ValveStuck:
            return tr(
                "the measured pressure stops following the command; the supervisor stops "
                "safely within 0.3 s (pressure_not_following).");
        case TrainingAction::ValveLeak:
            return tr(
                "muscle a's pressure falls to half; the supervisor stops safely within "
                "0.3 s (pressure_not_following).");
        case TrainingAction::PressureSpike:
            return tr(
                "the supervisor stops safely on the same tick (pressure_limit): both "
                "valves are equalised at p0.");
        case TrainingAction::DaqLoss:
            return tr(
                "three failed reads in a row (3 ms): the supervisor stops safely "
                "(device_read_error) and the valves hold their last commands.");
        case TrainingAction::PatientStop:
            return tr("the session stops (or reverses, as set for this session) at once.");
        case TrainingAction::ClearFault:
            return tr("the device works normally again; a safe stop stays until acknowledged.");
    }
    return {};
}

void TrainingPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void TrainingPanel::retranslateUi() {
    m_simulationOnly->setText(
        tr("Training mode needs the simulated device: start SoftCPM in "
           "simulation to practise the safety reactions."));
    m_patientLabel->setText(tr("Simulated &patient (next session):"));
    m_patientCombo->setAccessibleName(tr("Simulated patient"));
    for (int i = 0; i < m_patientCombo->count(); ++i) {
        m_patientCombo->setItemText(i, patientLabel(m_patientCombo->itemData(i).toString()));
    }
    const QString id = patient();
    QString help;
    if (id == QLatin1String("light")) {
        help = tr("A light limb (60 % of the reference mass): the controller still tracks.");
    } else if (id == QLatin1String("heavy")) {
        help = tr("A heavy limb (160 %): more pressure difference to hold it; still tracked.");
    } else if (id == QLatin1String("stiff")) {
        help = tr("A stiff joint: much more friction and damping; tracking lags a little.");
    } else if (id == QLatin1String("spastic")) {
        help =
            tr("Spastic bursts push the limb down for 1.5 s every 6 s; watch the error and "
               "the controller's reaction.");
    } else if (id == QLatin1String("resisting")) {
        help = tr("The patient holds the limb down: upward strokes trigger reverse-on-load.");
    } else {
        help = tr("The reference limb of the simulator.");
    }
    m_patientHelp->setText(help);
    m_patientCombo->setToolTip(help);
    m_injectBox->setTitle(tr("Inject during the run"));
    m_torqueLabel->setText(tr("Pulse &torque:"));
    m_torque->setAccessibleName(tr("Pulse torque"));
    m_torque->setToolTip(tr("Positive raises the limb; -10 to 10 N\u00b7m."));
    m_durationLabel->setText(tr("Pulse d&uration:"));
    m_duration->setAccessibleName(tr("Pulse duration"));
    m_offsetLabel->setText(tr("Angle off&set:"));
    m_offset->setAccessibleName(tr("Angle offset"));
    for (auto it = m_buttons.begin(); it != m_buttons.end(); ++it) {
        it.value()->setText(actionLabel(it.key()));
        it.value()->setAccessibleName(actionLabel(it.key()).remove(QLatin1Char('&')));
        it.value()->setToolTip(tr("Expected: %1").arg(expectedReaction(it.key())));
    }
    m_logLabel->setText(tr("What was injected and what the machine did:"));
    m_logView->setAccessibleName(tr("Training log"));
}

}  // namespace softcpm
