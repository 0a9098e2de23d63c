#include "ui/SessionHost.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QMetaObject>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>

#include "ui/records/SessionMetrics.h"

namespace softcpm {

namespace {

constexpr double kPeriodS = 0.001;
/// Lock-step: ticks run between two heartbeats and GUI ring drains (far below the ring's
/// 16 s and the supervisor's 1 s heartbeat timeout).
constexpr std::uint64_t kLockStepChunk = 250;
/// Lock-step: engine time of one frame at most; a longer GUI stall is not caught up.
constexpr double kMaxFrameS = 1.0;

}  // namespace

SessionHost::SessionHost(RigFactory& factory, SessionHostOptions options, QObject* parent)
    : QObject(parent), m_factory(factory), m_options(options) {
    // For queued connections and QSignalSpy.
    qRegisterMetaType<softcpm::SessionState>("softcpm::SessionState");
    qRegisterMetaType<softcpm::SessionStatus>("softcpm::SessionStatus");
    qRegisterMetaType<softcpm::SessionEvent>("softcpm::SessionEvent");
    m_timer.setInterval(std::max(1, 1000 / std::max(1, m_options.refreshHz)));
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SessionHost::refresh);
}

SessionHost::~SessionHost() {
    m_timer.stop();
    if (running()) {
        m_runner->emergencyStopNow();  // the valves hold before the loop stops
        endSession();
    }
    m_runner.reset();  // a session still preparing: joined and dropped
}

void SessionHost::setRecords(RecordStore* store, std::optional<DatabaseLocation> location) {
    m_records = store;
    m_location = store ? std::move(location) : std::nullopt;
}

void SessionHost::setLockStepSpeed(double speed) {
    if (std::isfinite(speed) && speed > 0.0) {
        m_options.lockStepSpeed = speed;
    }
}

bool SessionHost::start(const SessionRequest& request, const User& user, qint64 patientId,
                        std::optional<PlanProposal> planProposal) {
    if (m_phase == HostPhase::Preparing || m_phase == HostPhase::Running) {
        return false;
    }
    m_request = request;
    m_user = user;
    m_patientId = patientId;
    m_planProposal = std::move(planProposal);
    m_sessionId = 0;
    m_state = SessionState::Idle;
    m_leftIdle = false;
    m_elapsedS = 0.0;
    m_metrics = SessionMetrics();
    m_finalRecorderStats.reset();
    m_lastError.clear();
    m_auditFailureShown = false;
    m_phase = HostPhase::Preparing;
    emit preparing();
    SessionRunnerOptions options;
    options.realTime = !m_options.lockStep;
    options.requireHeartbeat = true;  // the GUI beats every frame; a frozen GUI is a fault
    if (m_options.lockStep) {
        // Virtual time: how long a device call takes on the wall clock means nothing here,
        // and the GUI thread that runs the ticks may be preempted on a loaded machine.
        options.minDeviceTimeoutS = 1.0;
    }
    m_runner = std::make_unique<SessionRunner>(m_factory, options);
    connect(m_runner.get(), &SessionRunner::prepared, this, &SessionHost::onPrepared);
    m_runner->prepareInBackground(request);
    return true;
}

void SessionHost::failStart(const QString& reason) {
    m_lastError = reason;
    m_phase = HostPhase::Idle;
    emit startFailed(reason);
}

void SessionHost::onPrepared(const QString& error) {
    if (m_phase != HostPhase::Preparing) {
        return;
    }
    if (!error.isEmpty()) {
        failStart(error);
        return;
    }
    std::optional<SessionRecordsTarget> records;
    if (m_records && m_location) {
        records = SessionRecordsTarget{m_records, *m_location, m_user, m_patientId, m_planProposal};
    }
    if (!m_runner->start(std::move(records))) {
        failStart(m_runner->error());
        return;
    }
    m_sessionId = m_runner->sessionId();
    m_lastError = m_runner->warning();  // real-time scheduling refused: shown, not fatal
    m_phase = HostPhase::Running;
    m_wall.start();
    m_timer.start();
    emit started();
}

bool SessionHost::post(SessionCommand command) {
    return running() && m_phase == HostPhase::Running && m_runner->engine().post(command);
}

bool SessionHost::pause() { return post(SessionCommand::Pause); }
bool SessionHost::resume() { return post(SessionCommand::Resume); }
bool SessionHost::stop() { return post(SessionCommand::Stop); }
bool SessionHost::emergencyStop() { return post(SessionCommand::EmergencyStop); }
bool SessionHost::acknowledge() { return post(SessionCommand::Acknowledge); }

QString SessionHost::applyLiveGain(const QString& name, double value, const User& user) {
    if (!running() || m_phase != HostPhase::Running) {
        return tr("No session is running.");
    }
    if (!user.active || static_cast<int>(user.role) < static_cast<int>(Role::Engineer)) {
        return tr("Changing gains needs the engineer role.");
    }
    const std::string key = name.toStdString();
    const std::string refused = m_runner->engine().requestParameterChange(key, value);
    if (!refused.empty()) {
        return QString::fromStdString(refused);
    }
    if (SessionRecorder* recorder = m_runner->recorder()) {
        // Written by the recorder's thread once the engine reports the change in effect, with
        // the old and new value from its event: a slow database never stalls this thread.
        const std::vector<ParameterSpec>& specs = m_runner->controller().parameterSpecs();
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&](const ParameterSpec& s) { return s.name == key; });
        LiveGainChange change;
        change.actor = user;
        change.controllerKind = m_request.controllerKind;
        change.parameter = name;
        change.channel = static_cast<std::uint8_t>(spec - specs.begin());
        recorder->auditLiveGainChange(change);
    }
    return {};
}

bool SessionHost::injectFault(InjectedFault fault, double parameter) {
    if (!running() || !m_runner->device().isSimulation()) {
        return false;
    }
    return m_runner->engine().injectFault(fault, parameter);
}

bool SessionHost::injectTorque(double torqueNm) {
    if (!running() || !m_runner->device().isSimulation()) {
        return false;
    }
    return m_runner->engine().injectTrainingTorque(torqueNm);
}

void SessionHost::advance(double simulatedS) {
    if (!running() || !m_options.lockStep || !(simulatedS > 0.0)) {
        return;
    }
    auto remaining = static_cast<std::uint64_t>(std::llround(simulatedS / kPeriodS));
    const auto perFrame = static_cast<std::uint64_t>(std::llround(kMaxFrameS / kPeriodS));
    while (remaining > 0 && running()) {
        const std::uint64_t n = std::min(remaining, perFrame);
        runLockStep(n);
        remaining -= n;
        processFrame();
    }
    m_wall.restart();
}

void SessionHost::refresh() {
    if (!running()) {
        m_timer.stop();
        return;
    }
    if (m_options.lockStep) {
        const double wallS = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9;
        m_wall.restart();
        const double engineS = std::min(wallS, kMaxFrameS) * m_options.lockStepSpeed;
        runLockStep(static_cast<std::uint64_t>(std::llround(engineS / kPeriodS)));
    }
    processFrame();
}

void SessionHost::runLockStep(std::uint64_t ticks) {
    while (ticks > 0) {
        const std::uint64_t n = std::min(ticks, kLockStepChunk);
        m_runner->advanceLockStep(n);
        ticks -= n;
        drainGui();
    }
}

void SessionHost::drainGui() {
    SpscRing<EngineSample>& ring = m_runner->engine().guiRing();
    EngineSample sample;
    while (ring.tryPop(sample)) {
        m_frame.push_back(sample);
    }
}

void SessionHost::processFrame() {
    if (!running()) {
        return;
    }
    ControlEngine& engine = m_runner->engine();
    engine.heartbeat();
    drainGui();

    const SessionState before = m_state;
    for (const EngineSample& s : m_frame) {
        m_metrics.add(s);  // cycles and range reached, for the progress panel
        m_state = s.state;
        m_elapsedS = s.loop.timeS;
        if (s.state != SessionState::Idle) {
            m_leftIdle = true;
        }
    }
    if (!m_frame.empty()) {
        emit samplesArrived(m_frame);
    }
    m_frame.clear();

    SessionEvent event;
    while (running() && engine.guiEventRing().tryPop(event)) {
        m_metrics.addEvent(event);
        emit eventArrived(event);
    }
    if (!running()) {
        return;  // a receiver ended the session (the host's destructor never runs here)
    }
    if (m_state != before) {
        emit stateChanged(m_state);
    }

    const SessionRecorder* recorder = m_runner->recorder();
    if (recorder && !m_auditFailureShown) {
        if (const QString why = recorder->auditFailure(); !why.isEmpty()) {
            m_auditFailureShown = true;
            m_lastError = tr("The gain change was applied but not recorded: %1").arg(why);
        }
    }
    if (m_runner->watchRecorder()) {  // emergency stop posted, cause noted in the record
        const QString cause = m_runner->recordingFailure();
        m_lastError = tr("Recording failed: %1").arg(cause);
        emit recordingFailed(cause);
    }

    if (m_state == SessionState::Done) {
        endSession();
    } else if (m_leftIdle && m_state == SessionState::Idle) {
        endSession();  // acknowledged after a safe stop: aborted
    }
    emit frame();
}

void SessionHost::endSession() {
    if (!running()) {
        return;
    }
    m_timer.stop();
    const SessionOutcome outcome = m_runner->finish();
    ControlEngine& engine = m_runner->engine();
    m_elapsedS = engine.timeS();
    EngineSample sample;
    while (engine.guiRing().tryPop(sample)) {
        m_metrics.add(sample);  // the last ticks, e.g. the destructor's emergency stop
    }
    SessionEvent event;
    while (engine.guiEventRing().tryPop(event)) {
        m_metrics.addEvent(event);
    }
    SessionStatus status = sessionStatusFor(m_metrics, m_request.session);
    if (outcome.recorded) {
        m_finalRecorderStats = outcome.recorderStats;
        status = outcome.status;
        if (!outcome.closeError.isEmpty()) {
            m_lastError = outcome.closeError;
        }
    }
    m_runner.reset();
    m_phase = HostPhase::Ended;
    emit ended(status);
}

HostPhase SessionHost::phase() const { return m_phase; }
SessionState SessionHost::state() const { return m_state; }
bool SessionHost::isSimulation() const { return m_factory.isSimulation(); }
QString SessionHost::deviceName() const { return m_factory.deviceName(); }

EngineStats SessionHost::stats() const {
    return running() ? m_runner->engine().stats() : EngineStats{};
}

qint64 SessionHost::sessionId() const { return m_sessionId; }
const SessionRequest& SessionHost::request() const { return m_request; }

const Controller* SessionHost::controller() const {
    return running() ? &m_runner->controller() : nullptr;
}

double SessionHost::elapsedS() const { return running() ? m_runner->engine().timeS() : m_elapsedS; }

int SessionHost::cyclesDone() const { return m_metrics.cyclesDone(); }
double SessionHost::rangeReachedLowDeg() const { return m_metrics.minAngleDeg(); }
double SessionHost::rangeReachedHighDeg() const { return m_metrics.maxAngleDeg(); }

std::optional<RecorderStats> SessionHost::recorderStats() const {
    if (running() && m_runner->recorder()) {
        return m_runner->recorder()->stats();
    }
    return m_finalRecorderStats;
}

QString SessionHost::lastError() const { return m_lastError; }

}  // namespace softcpm
