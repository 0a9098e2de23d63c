#include "ui/CalibrationWizard.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QWizardPage>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <thread>

#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/CalibrationMode.h"
#include "devices/ControlEngine.h"
#include "ui/AppContext.h"
#include "ui/GatedWizardPage.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

void refreshPage(QWizardPage* page) { GatedWizardPage::refresh(page); }

LinearCalibration& channelOf(JointCalibration& c, CalibrationChannel channel) {
    switch (channel) {
        case CalibrationChannel::PressureA:
            return c.pressureA;
        case CalibrationChannel::PressureB:
            return c.pressureB;
        case CalibrationChannel::Angle:
        default:
            return c.angle;
    }
}

QJsonObject toJson(const LinearCalibration& c) {
    return QJsonObject{{QStringLiteral("gain"), c.gain}, {QStringLiteral("offset"), c.offset}};
}

QString number(double v) { return QString::number(v, 'g', 7); }

/// Calibration drives no CPM session, so the patient's torque plays no part.
class NoLoad final : public LoadEstimator {
public:
    double loadTorqueNm(double, double, double) const noexcept override { return 0.0; }
};

}  // namespace

/// The calibration device under the engine. Members are destroyed bottom-up: the engine before
/// what it borrows.
struct CalibrationWizard::Rig {
    std::unique_ptr<DeviceHandle> device;    ///< no read or write: only the engine drives it
    std::unique_ptr<Controller> controller;  ///< the engine needs one; calibration never uses it
    NoLoad load;
    std::unique_ptr<CpmSession> session;  ///< stays Idle: the mode drives
    std::unique_ptr<SafetySupervisor> supervisor;
    CalibrationMode mode;
    std::unique_ptr<ControlEngine> engine;
    bool activated = false;
    bool lockStep = false;  ///< a simulator that advances per write: the wizard's timer steps it
};

CalibrationWizard::CalibrationWizard(AppContext& context, QWidget* parent)
    : QWizard(parent), m_context(context) {
    setWizardStyle(QWizard::ClassicStyle);
    setMinimumSize(720, 440);
    setOption(QWizard::NoBackButtonOnLastPage, false);
    m_timer = new QTimer(this);
    m_timer->setInterval(kCapturePeriodMs);
    connect(m_timer, &QTimer::timeout, this, &CalibrationWizard::onTimer);

    // --- channel page --------------------------------------------------------------------
    m_channelPage = new GatedWizardPage([this] { return m_refusal.isEmpty(); });
    m_channelIntro = new QLabel;
    m_channelIntro->setWordWrap(true);
    m_refusalLabel = new QLabel;
    m_refusalLabel->setObjectName(QStringLiteral("calibrationRefusal"));
    m_refusalLabel->setWordWrap(true);
    m_refusalLabel->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    m_angleButton = new QRadioButton;
    m_pressureAButton = new QRadioButton;
    m_pressureBButton = new QRadioButton;
    m_channelGroup = new QButtonGroup(this);
    m_channelGroup->addButton(m_angleButton, static_cast<int>(CalibrationChannel::Angle));
    m_channelGroup->addButton(m_pressureAButton, static_cast<int>(CalibrationChannel::PressureA));
    m_channelGroup->addButton(m_pressureBButton, static_cast<int>(CalibrationChannel::PressureB));
    m_angleButton->setChecked(true);
    m_currentCalibration = new QLabel;
    m_currentCalibration->setWordWrap(true);
    auto* channelLayout = new QVBoxLayout(m_channelPage);
    channelLayout->addWidget(m_channelIntro);
    channelLayout->addWidget(m_angleButton);
    channelLayout->addWidget(m_pressureAButton);
    channelLayout->addWidget(m_pressureBButton);
    channelLayout->addWidget(m_currentCalibration);
    channelLayout->addStretch(1);
    channelLayout->addWidget(m_refusalLabel);
    connect(m_channelGroup, &QButtonGroup::idToggled, this, [this](int id, bool checked) {
        if (checked) {
            setChannel(static_cast<CalibrationChannel>(id));
        }
    });
    setPage(ChannelPageId, m_channelPage);

    // --- the two points ---------------------------------------------------------------------
    for (int index : {1, 2}) {
        PointWidgets& p = point(index);
        p.page = new GatedWizardPage([this, index] {
            return m_refusal.isEmpty() && point(index).raw.has_value() && !isCapturing();
        });
        p.instructions = new QLabel;
        p.instructions->setWordWrap(true);
        p.valueLabel = new QLabel;
        p.value = new QDoubleSpinBox;
        p.value->setObjectName(QStringLiteral("knownValue%1").arg(index));
        p.value->setDecimals(3);
        p.valueLabel->setBuddy(p.value);
        p.capture = new QPushButton;
        p.capture->setObjectName(QStringLiteral("capture%1").arg(index));
        p.progress = new QProgressBar;
        p.progress->setRange(0, kCaptureSamples);
        p.progress->setValue(0);
        p.result = new QLabel;
        p.result->setObjectName(QStringLiteral("captureResult%1").arg(index));
        p.result->setWordWrap(true);
        auto* form = new QFormLayout;
        form->addRow(p.valueLabel, p.value);
        auto* layout = new QVBoxLayout(p.page);
        layout->addWidget(p.instructions);
        layout->addLayout(form);
        layout->addWidget(p.capture);
        layout->addWidget(p.progress);
        layout->addWidget(p.result);
        layout->addStretch(1);
        connect(p.capture, &QPushButton::clicked, this, [this, index] { startCapture(index); });
        // A changed reference value invalidates nothing captured, but the result changes.
        connect(p.value, &QDoubleSpinBox::valueChanged, this, [this] { updateResult(); });
        setPage(index == 1 ? FirstPointPageId : SecondPointPageId, p.page);
    }

    // --- result ------------------------------------------------------------------------------
    m_resultPage =
        new GatedWizardPage([this] { return m_refusal.isEmpty() && newCalibration().has_value(); });
    m_resultPage->setFinalPage(true);
    m_resultLabel = new QLabel;
    m_resultLabel->setObjectName(QStringLiteral("calibrationResult"));
    m_resultLabel->setWordWrap(true);
    m_resultLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* resultLayout = new QVBoxLayout(m_resultPage);
    resultLayout->addWidget(m_resultLabel);
    resultLayout->addStretch(1);
    setPage(ResultPageId, m_resultPage);

    // --- side widget: live reading and valve drive ------------------------------------------
    auto* side = new QWidget;
    m_liveLabel = new QLabel(side);
    m_liveLabel->setObjectName(QStringLiteral("liveRaw"));
    m_liveLabel->setWordWrap(true);
    m_liveLabel->setMinimumWidth(200);
    m_driveCheck = new QCheckBox(side);
    m_driveCheck->setObjectName(QStringLiteral("driveValves"));
    m_driveALabel = new QLabel(side);
    m_driveA = new QDoubleSpinBox(side);
    m_driveBLabel = new QLabel(side);
    m_driveB = new QDoubleSpinBox(side);
    for (QDoubleSpinBox* box : {m_driveA, m_driveB}) {
        box->setRange(0.0, 6.0);
        box->setDecimals(2);
        box->setSingleStep(0.1);
        box->setValue(2.94);
        box->setSuffix(QStringLiteral(" bar"));
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
            setValveDrive(m_driveCheck->isChecked(), m_driveA->value(), m_driveB->value());
        });
    }
    m_driveALabel->setBuddy(m_driveA);
    m_driveBLabel->setBuddy(m_driveB);
    connect(m_driveCheck, &QCheckBox::toggled, this,
            [this](bool on) { setValveDrive(on, m_driveA->value(), m_driveB->value()); });
    auto* sideLayout = new QFormLayout(side);
    sideLayout->addRow(m_liveLabel);
    sideLayout->addRow(m_driveCheck);
    sideLayout->addRow(m_driveALabel, m_driveA);
    sideLayout->addRow(m_driveBLabel, m_driveB);
    setSideWidget(side);

    connect(this, &QWizard::currentIdChanged, this, [this](int id) {
        if (id == ResultPageId) {
            updateResult();
        }
    });
    connect(&m_context.session(), &SessionHost::preparing, this, [this] {
        refuse(tr("A session is starting: calibration stopped and the device released."));
    });

    m_oldCalibration = m_context.factory().calibration();
    retranslateUi();
    if (!m_context.can(Role::Engineer)) {
        refuse(tr("Calibration needs the engineer role."));
    } else if (m_context.session().phase() == HostPhase::Running ||
               m_context.session().phase() == HostPhase::Preparing) {
        refuse(tr("A session is running: calibrate when it has ended (the device is in use)."));
    } else {
        openDevice();
    }
    setChannel(CalibrationChannel::Angle);
}

CalibrationWizard::~CalibrationWizard() { closeDevice(); }

void CalibrationWizard::openDevice() {
    auto rig = std::make_unique<Rig>();
    std::string error;
    try {
        RigFactory& factory = m_context.factory();
        rig->device = factory.makeCalibrationDevice();
        if (!rig->device || !rig->device->configure(&error) || !rig->device->activate(&error)) {
            refuse(tr("The device cannot be opened: %1").arg(QString::fromStdString(error)));
            return;
        }
        rig->activated = true;
        rig->lockStep = rig->device->advancesPerWrite();
        const double machine = factory.machineLimitDeg();
        CpmSessionConfig idle;
        idle.machineLimitDeg = machine;
        idle.prescribedLowerDeg = -machine;
        idle.prescribedUpperDeg = machine;
        idle.lowerDeg = -0.5 * machine;
        idle.upperDeg = 0.5 * machine;
        rig->session = std::make_unique<CpmSession>(idle);
        SupervisorLimits limits;
        limits.machineLimitDeg = machine;
        limits.prescribedLowerDeg = -machine;
        limits.prescribedUpperDeg = machine;
        limits.maxPressureBar = idle.supplyPressureBar + 0.4;
        limits.maxConsecutiveWriteErrors = 3;  // as in a session: a networked device may lose one
        // Real time: this wizard's timer beats; a frozen GUI is a fault. Lock-step: the timer
        // runs the ticks itself, and wall-clock call times mean nothing.
        limits.heartbeatRequired = !rig->lockStep;
        if (rig->lockStep) {
            limits.deviceTimeoutS = 1.0;
        }
        rig->supervisor = std::make_unique<SafetySupervisor>(limits);
        rig->controller = factory.makeController(factory.controllerKinds().value(0));
        rig->engine = std::make_unique<ControlEngine>(*rig->device, *rig->controller, *rig->session,
                                                      *rig->supervisor, rig->load, EngineConfig{});
    } catch (const std::exception& e) {
        if (rig->activated) {
            rig->device->deactivate();
        }
        refuse(tr("The device cannot be opened: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    ControlEngine& engine = *rig->engine;
    engine.heartbeat();
    engine.requestMode(&rig->mode, CalibrationMode::holdArgs());
    if (!rig->lockStep) {
        std::string warning;
        engine.start(&warning);  // refused real-time scheduling: calibration runs anyway
    }
    m_rig = std::move(rig);
    m_active = true;
    // The first raw reading tells whether the device has a raw side at all.
    bool fresh = false;
    for (int i = 0; i < 100 && !fresh && m_active; ++i) {
        if (m_rig->lockStep) {
            m_rig->engine->runTicks(1);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        followEngine(&fresh);
    }
    if (!m_active) {
        return;  // refused by followEngine()
    }
    if (!fresh) {
        refuse(tr("%1 has no raw analog inputs to calibrate.")
                   .arg(QString::fromStdString(m_rig->device->name())));
        closeDevice();
        return;
    }
    m_timer->start();
}

void CalibrationWizard::closeDevice() {
    m_timer->stop();
    m_capturePoint = 0;
    m_driving = false;
    if (m_rig) {
        if (m_rig->engine) {
            m_rig->engine->requestMode(nullptr);
            if (m_rig->lockStep) {
                m_rig->engine->runTicks(1);
            }
            m_rig->engine->stop();
            m_rig->engine.reset();
        }
        if (m_rig->activated) {
            m_rig->device->deactivate();  // the device's own safe outputs
        }
    }
    m_active = false;
    m_rig.reset();
}

bool CalibrationWizard::followEngine(bool* freshRaw) {
    ControlEngine& engine = *m_rig->engine;
    JointRawReading raw;
    while (m_rig->mode.rawRing().tryPop(raw)) {
        m_latestRaw = raw;
        *freshRaw = true;
    }
    EngineSample sample;
    while (engine.guiRing().tryPop(sample)) {
    }
    SessionEvent event;
    std::optional<SessionEvent> fault;
    while (engine.guiEventRing().tryPop(event)) {
        if (event.kind == EventKind::Fault && !fault) {
            fault = event;
        }
    }
    if (!fault) {
        return true;
    }
    m_lastError =
        tr("Safety stop during calibration: %1 (value %2, limit %3). The valves are "
           "in the safe state; check the machine, then open the wizard again.")
            .arg(QString::fromLatin1(faultKindName(fault->fault)),
                 QString::number(fault->value, 'g', 4), QString::number(fault->limit, 'g', 4));
    if (m_capturePoint != 0) {
        finishCapture(false);
    }
    refuse(m_lastError);
    m_liveLabel->setText(m_lastError);
    closeDevice();
    return false;
}

void CalibrationWizard::refuse(const QString& reason) {
    m_refusal = reason;
    m_refusalLabel->setText(reason);
    m_refusalLabel->setVisible(!reason.isEmpty());
    if (!reason.isEmpty()) {
        closeDevice();
        for (int index : {1, 2}) {
            point(index).capture->setEnabled(false);
        }
        m_driveCheck->setEnabled(false);
    }
    for (QWizardPage* page : {m_channelPage, m_first.page, m_second.page, m_resultPage}) {
        refreshPage(page);
    }
    updateLive();
}

QString CalibrationWizard::channelKey(CalibrationChannel channel) {
    switch (channel) {
        case CalibrationChannel::PressureA:
            return QStringLiteral("pressure_a");
        case CalibrationChannel::PressureB:
            return QStringLiteral("pressure_b");
        case CalibrationChannel::Angle:
        default:
            return QStringLiteral("angle");
    }
}

void CalibrationWizard::setChannel(CalibrationChannel channel) {
    const bool changed = channel != m_channel;
    m_channel = channel;
    if (QAbstractButton* button = m_channelGroup->button(static_cast<int>(channel))) {
        button->setChecked(true);
    }
    if (changed) {
        m_capturePoint = 0;
        for (int index : {1, 2}) {
            point(index).raw.reset();
            point(index).progress->setValue(0);
            point(index).result->clear();
        }
    }
    const bool angle = channel == CalibrationChannel::Angle;
    for (int index : {1, 2}) {
        QDoubleSpinBox* box = point(index).value;
        box->setRange(angle ? -180.0 : 0.0, angle ? 180.0 : 10.0);
        box->setSuffix(QLatin1Char(' ') + unit());
        if (changed || box->value() == 0.0) {
            box->setValue(angle ? (index == 1 ? 0.0 : 20.0) : (index == 1 ? 1.0 : 4.0));
        }
    }
    updateChannelTexts();
    updateResult();
    for (QWizardPage* page : {m_first.page, m_second.page}) {
        refreshPage(page);
    }
}

QString CalibrationWizard::unit() const {
    return m_channel == CalibrationChannel::Angle ? QStringLiteral("deg") : QStringLiteral("bar");
}

void CalibrationWizard::setKnownValue(int index, double value) {
    if (index == 1 || index == 2) {
        point(index).value->setValue(value);
    }
}

double CalibrationWizard::knownValue(int index) const {
    return (index == 1 || index == 2) ? point(index).value->value() : std::nan("");
}

std::optional<double> CalibrationWizard::capturedRaw(int index) const {
    return (index == 1 || index == 2) ? point(index).raw : std::nullopt;
}

void CalibrationWizard::startCapture(int index) {
    if ((index != 1 && index != 2) || !m_refusal.isEmpty() || !m_active) {
        return;
    }
    m_capturePoint = index;
    m_captureCount = 0;
    m_captureSum = 0.0;
    m_captureSumSquares = 0.0;
    PointWidgets& p = point(index);
    p.raw.reset();
    p.progress->setValue(0);
    p.result->setText(tr("Capturing: keep the channel still..."));
    p.capture->setEnabled(false);
    refreshPage(p.page);
}

void CalibrationWizard::setValveDrive(bool enabled, double pressureABar, double pressureBBar) {
    m_driving = enabled && m_active;
    if (m_active) {
        m_rig->engine->requestMode(
            &m_rig->mode, m_driving ? CalibrationMode::driveArgs(pressureABar, pressureBBar)
                                    : CalibrationMode::holdArgs());
    }
    if (m_driveCheck->isChecked() != enabled) {
        const QSignalBlocker block(m_driveCheck);
        m_driveCheck->setChecked(enabled);
    }
    if (std::abs(m_driveA->value() - pressureABar) > 1e-9 ||
        std::abs(m_driveB->value() - pressureBBar) > 1e-9) {
        const QSignalBlocker blockA(m_driveA);
        const QSignalBlocker blockB(m_driveB);
        m_driveA->setValue(pressureABar);
        m_driveB->setValue(pressureBBar);
    }
}

double CalibrationWizard::rawOf(const JointRawReading& raw) const {
    switch (m_channel) {
        case CalibrationChannel::PressureA:
            return raw.pressureAVolts;
        case CalibrationChannel::PressureB:
            return raw.pressureBVolts;
        case CalibrationChannel::Angle:
        default:
            return raw.angleVolts;
    }
}

void CalibrationWizard::onTimer() {
    if (!m_active || !m_rig) {
        return;
    }
    if (m_rig->lockStep) {
        m_rig->engine->runTicks(kCapturePeriodMs);  // 1 ms ticks: the simulator in real time
    } else {
        m_rig->engine->heartbeat();
    }
    bool fresh = false;
    if (!followEngine(&fresh)) {
        return;
    }
    ++m_tick;
    if (m_capturePoint != 0) {
        if (!fresh || !std::isfinite(rawOf(m_latestRaw))) {
            m_lastError = tr("The device gave no raw reading; the capture was abandoned.");
            finishCapture(false);
            return;
        }
        const double v = rawOf(m_latestRaw);
        m_captureSum += v;
        m_captureSumSquares += v * v;
        ++m_captureCount;
        point(m_capturePoint).progress->setValue(m_captureCount);
        if (m_captureCount >= kCaptureSamples) {
            finishCapture(true);
        }
    }
    if (m_tick % 5 == 0) {
        updateLive();
    }
}

void CalibrationWizard::finishCapture(bool ok) {
    const int index = m_capturePoint;
    m_capturePoint = 0;
    if (index == 0) {
        return;
    }
    PointWidgets& p = point(index);
    p.capture->setEnabled(m_refusal.isEmpty());
    if (ok) {
        const double n = m_captureCount;
        const double mean = m_captureSum / n;
        const double variance = std::max(0.0, m_captureSumSquares / n - mean * mean);
        p.raw = mean;
        p.result->setText(tr("Captured %1 V (mean of %2 readings, spread %3 V) at %4 %5.")
                              .arg(QString::number(mean, 'f', 5))
                              .arg(m_captureCount)
                              .arg(QString::number(std::sqrt(variance), 'f', 5))
                              .arg(number(p.value->value()), unit()));
    } else {
        p.raw.reset();
        p.result->setText(m_lastError);
    }
    refreshPage(p.page);
    updateResult();
    emit captureFinished(index, ok);
}

void CalibrationWizard::updateLive() {
    if (!m_active || !m_rig) {
        m_liveLabel->setText(tr("Device: not open"));
        return;
    }
    const double volts = rawOf(m_latestRaw);
    const double physical = oldCalibration().toPhysical(volts);
    m_liveLabel->setText(
        tr("Now: %1 V\n(%2 %3 with the calibration in use)")
            .arg(QString::number(volts, 'f', 4), QString::number(physical, 'f', 3), unit()));
}

LinearCalibration CalibrationWizard::oldCalibration() const {
    JointCalibration copy = m_oldCalibration;
    return channelOf(copy, m_channel);
}

QString CalibrationWizard::computeCalibration(LinearCalibration& out) const {
    if (!m_first.raw || !m_second.raw) {
        return tr("Capture both points first.");
    }
    const std::string problem = LinearCalibration::fromTwoPoints(
        *m_first.raw, m_first.value->value(), *m_second.raw, m_second.value->value(), out);
    if (!problem.empty()) {
        return tr("No calibration from these points: %1.").arg(QString::fromStdString(problem));
    }
    const double separation = std::abs(*m_second.raw - *m_first.raw);
    if (separation < kMinRawSeparationV) {
        return tr("No calibration from these points: the two raw readings differ by only %1 V; "
                  "at least %2 V are needed for an accurate line. Move the channel further "
                  "between the points.")
            .arg(QString::number(separation, 'f', 4))
            .arg(kMinRawSeparationV);
    }
    return {};
}

std::optional<LinearCalibration> CalibrationWizard::newCalibration() const {
    LinearCalibration out;
    if (!computeCalibration(out).isEmpty()) {
        return std::nullopt;
    }
    return out;
}

void CalibrationWizard::updateResult() {
    m_resultProblem.clear();
    const LinearCalibration old = oldCalibration();
    QString text = tr("<b>Channel:</b> %1<br><b>In use:</b> %2 = %3 \u00d7 V %4 %5")
                       .arg(channelKey(m_channel), unit(), number(old.gain),
                            old.offset < 0 ? QStringLiteral("\u2212") : QStringLiteral("+"),
                            number(std::abs(old.offset)));
    {
        LinearCalibration out;
        m_resultProblem = computeCalibration(out);
        if (m_resultProblem.isEmpty()) {
            text += tr("<br><b>New:</b> %1 = %2 \u00d7 V %3 %4")
                        .arg(unit(), number(out.gain),
                             out.offset < 0 ? QStringLiteral("\u2212") : QStringLiteral("+"),
                             number(std::abs(out.offset)));
            text += tr("<br>At point 1 (%1 V) the old calibration reads %2 %3, the new %4 %3.")
                        .arg(QString::number(*m_first.raw, 'f', 4),
                             QString::number(old.toPhysical(*m_first.raw), 'f', 3), unit(),
                             QString::number(out.toPhysical(*m_first.raw), 'f', 3));
            text += QStringLiteral("<br><br>") +
                    tr("Finish saves it to %1 and records the change in the audit log.")
                        .arg(m_context.factory().calibrationPath().toHtmlEscaped());
        }
    }
    if (!m_resultProblem.isEmpty()) {
        text += QStringLiteral("<br><br><span style='color:#b00020'><b>%1</b></span>")
                    .arg(m_resultProblem.toHtmlEscaped());
    }
    m_resultLabel->setText(text);
    refreshPage(m_resultPage);
}

bool CalibrationWizard::save() {
    m_lastError.clear();
    if (!m_refusal.isEmpty()) {
        m_lastError = m_refusal;
        return false;
    }
    const std::optional<LinearCalibration> fresh = newCalibration();
    if (!fresh) {
        m_lastError =
            m_resultProblem.isEmpty() ? tr("Capture both points first.") : m_resultProblem;
        return false;
    }
    JointCalibration updated = m_context.factory().calibration();
    const LinearCalibration old = channelOf(updated, m_channel);
    channelOf(updated, m_channel) = *fresh;
    const QString problem = m_context.factory().saveCalibration(updated);
    if (!problem.isEmpty()) {
        m_lastError = tr("The calibration was not saved: %1").arg(problem);
        return false;
    }
    m_oldCalibration = updated;
    if (RecordStore* store = m_context.records(); store != nullptr && m_context.user()) {
        try {
            store->recordCalibrationChange(*m_context.user(), channelKey(m_channel), toJson(old),
                                           toJson(*fresh));
        } catch (const std::exception& e) {
            m_lastError = tr("The calibration was saved, but the audit log could not be "
                             "written: %1")
                              .arg(QString::fromUtf8(e.what()));
        }
    }
    return true;
}

bool CalibrationWizard::validateCurrentPage() {
    if (currentId() == ResultPageId) {
        if (!save()) {
            m_resultLabel->setText(
                m_resultLabel->text() +
                QStringLiteral("<br><span style='color:#b00020'><b>%1</b></span>")
                    .arg(m_lastError.toHtmlEscaped()));
            return false;
        }
    }
    return QWizard::validateCurrentPage();
}

void CalibrationWizard::done(int result) {
    closeDevice();
    QWizard::done(result);
}

void CalibrationWizard::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWizard::changeEvent(event);
}

void CalibrationWizard::updateChannelTexts() {
    const LinearCalibration old = oldCalibration();
    m_currentCalibration->setText(tr("In use for %1: %2 = %3 \u00d7 V + %4 (from %5)")
                                      .arg(channelKey(m_channel), unit(), number(old.gain),
                                           number(old.offset),
                                           m_context.factory().calibrationPath()));
    const bool angle = m_channel == CalibrationChannel::Angle;
    for (int index : {1, 2}) {
        PointWidgets& p = point(index);
        p.instructions->setText(
            angle ? tr("Point %1: bring the joint to a known angle (measure it with a "
                       "goniometer), type it, keep the joint still and press Capture.")
                        .arg(index)
                  : tr("Point %1: bring the muscle to a known pressure (read it on a reference "
                       "gauge), type it and press Capture.")
                        .arg(index));
        p.valueLabel->setText(angle ? tr("Known &angle:") : tr("Known &pressure:"));
        p.value->setAccessibleName(tr("Known value of point %1").arg(index));
    }
}

void CalibrationWizard::retranslateUi() {
    setWindowTitle(tr("Calibration"));
    setButtonText(QWizard::FinishButton, tr("&Save"));
    m_channelPage->setTitle(tr("Choose the channel"));
    m_channelIntro->setText(
        tr("Two-point calibration: the channel is brought to two known "
           "values and the raw volts are recorded at each. Take the patient "
           "off the machine first."));
    m_angleButton->setText(tr("&Angle (potentiometer)"));
    m_pressureAButton->setText(tr("Pressure of muscle &a"));
    m_pressureBButton->setText(tr("Pressure of muscle &b"));
    m_angleButton->setAccessibleName(tr("Angle channel"));
    m_pressureAButton->setAccessibleName(tr("Pressure a channel"));
    m_pressureBButton->setAccessibleName(tr("Pressure b channel"));
    m_first.page->setTitle(tr("First point"));
    m_second.page->setTitle(tr("Second point"));
    for (int index : {1, 2}) {
        point(index).capture->setText(tr("&Capture (0.5 s)"));
        point(index).capture->setAccessibleName(tr("Capture point %1").arg(index));
        point(index).progress->setAccessibleName(tr("Capture progress"));
    }
    m_resultPage->setTitle(tr("Result"));
    m_driveCheck->setText(tr("&Hold valve commands"));
    m_driveCheck->setToolTip(
        tr("Writes these two valve pressures continuously, to move the "
           "joint to a new angle or set a muscle pressure. Released when "
           "unticked or when the wizard closes."));
    m_driveCheck->setAccessibleName(tr("Hold valve commands"));
    m_driveALabel->setText(tr("Valve a:"));
    m_driveBLabel->setText(tr("Valve b:"));
    m_driveA->setAccessibleName(tr("Valve a command"));
    m_driveB->setAccessibleName(tr("Valve b command"));
    m_refusalLabel->setVisible(!m_refusal.isEmpty());
    updateChannelTexts();
    updateResult();
    updateLive();
}

}  // namespace softcpm
