#include "ui/SessionHost.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QMetaObject>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>

#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionMetrics.h"

namespace softcpm {

namespace {

constexpr double kPeriodS = 0.001;
/// Lock-step: ticks run between two heartbeats and GUI ring drains (far below the ring's
/// 16 s and the supervisor's 1 s heartbeat timeout).
constexpr std::uint64_t kLockStepChunk = 250;
/// Lock-step: engine time of one frame at most; a longer GUI stall is not caught up.
constexpr double kMaxFrameS = 1.0;

QString fromStd(const std::string& text) { return QString::fromStdString(text); }

}  // namespace

/// Built on the worker thread: the rig with its device configured and activated, and the
/// session objects around it (nothing runs yet).
struct SessionHost::Prepared {
    SessionRig rig;
    std::unique_ptr<CpmSession> session;
    std::unique_ptr<SafetySupervisor> supervisor;
    std::unique_ptr<ControlEngine> engine;
    bool activated = false;
    QString error;

    void deactivate() noexcept {
        if (activated && rig.device) {
            rig.device->deactivate();
            activated = false;
        }
    }
};

/// One session from start to end. Members are destroyed bottom-up: the recorder and the engine
/// before what they borrow.
struct SessionHost::Active {
    std::unique_ptr<Prepared> parts;
    std::unique_ptr<SessionRecorder> recorder;
    bool realTime = false;

    ControlEngine& engine() { return *parts->engine; }
};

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
    joinWorker();
    if (m_prepared) {
        m_prepared->deactivate();
        m_prepared.reset();
    }
    if (m_active) {
        // Emergency stop first: the valves hold before the loop stops.
        m_active->engine().post(SessionCommand::EmergencyStop);
        if (m_active->realTime) {
            std::this_thread::sleep_for(std::chrono::milliseconds(3));
        } else {
            m_active->engine().runTicks(2);
        }
        endSession();
    }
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

bool SessionHost::start(const SessionRequest& request, const User& user, qint64 patientId) {
    if (m_phase == HostPhase::Preparing || m_phase == HostPhase::Running) {
        return false;
    }
    joinWorker();
    m_request = request;
    m_user = user;
    m_patientId = patientId;
    m_sessionId = 0;
    m_state = SessionState::Idle;
    m_leftIdle = false;
    m_recordingFailed = false;
    m_elapsedS = 0.0;
    m_metrics = SessionMetrics();
    m_finalRecorderStats.reset();
    m_lastError.clear();
    m_auditFailureShown = false;
    m_phase = HostPhase::Preparing;
    emit preparing();
    // A network device may take a second to connect: off the GUI thread.
    m_worker = std::thread(&SessionHost::prepare, this, request);
    return true;
}

void SessionHost::prepare(SessionRequest request) {
    auto p = std::make_unique<Prepared>();
    try {
        const std::string invalid = CpmSession::validate(request.session);
        if (!invalid.empty()) {
            throw std::invalid_argument(invalid);
        }
        p->rig = m_factory.makeRig(request);
        std::string error;
        if (!p->rig.device->configure(&error)) {
            throw std::runtime_error(
                tr("Device configuration failed: %1").arg(fromStd(error)).toStdString());
        }
        if (!p->rig.device->activate(&error)) {
            throw std::runtime_error(
                tr("Device activation failed: %1").arg(fromStd(error)).toStdString());
        }
        p->activated = true;
        p->session = std::make_unique<CpmSession>(request.session);
        SupervisorLimits limits = p->rig.limits;
        limits.heartbeatRequired = true;  // the GUI beats every frame; a frozen GUI is a fault
        if (m_options.lockStep) {
            // Virtual time: how long a device call takes on the wall clock means nothing here,
            // and the GUI thread that runs the ticks may be preempted on a loaded machine.
            limits.deviceTimeoutS = std::max(limits.deviceTimeoutS, 1.0);
        }
        p->supervisor = std::make_unique<SafetySupervisor>(limits);
        EngineConfig config;
        config.periodS = kPeriodS;
        p->engine = std::make_unique<ControlEngine>(*p->rig.device, *p->rig.controller, *p->session,
                                                    *p->supervisor, *p->rig.load, config);
    } catch (const std::exception& e) {
        p->error = fromStd(e.what());
        p->engine.reset();
        p->deactivate();
    }
    {
        const std::lock_guard<std::mutex> lock(m_preparedMutex);
        m_prepared = std::move(p);
    }
    QMetaObject::invokeMethod(this, &SessionHost::onPrepared, Qt::QueuedConnection);
}

void SessionHost::joinWorker() {
    if (m_worker.joinable()) {
        m_worker.join();
    }
}

void SessionHost::failStart(const QString& reason) {
    m_lastError = reason;
    m_phase = HostPhase::Idle;
    emit startFailed(reason);
}

void SessionHost::onPrepared() {
    joinWorker();
    std::unique_ptr<Prepared> p;
    {
        const std::lock_guard<std::mutex> lock(m_preparedMutex);
        p = std::move(m_prepared);
    }
    if (!p || m_phase != HostPhase::Preparing) {
        return;
    }
    if (!p->error.isEmpty()) {
        failStart(p->error);
        return;
    }
    auto active = std::make_unique<Active>();
    active->realTime = !m_options.lockStep;
    ControlEngine& engine = *p->engine;
    if (m_records && m_location) {
        SessionRecord record;
        record.patientId = m_patientId;
        record.userId = m_user.id;
        record.device = QString::fromStdString(p->rig.device->name());
        record.simulation = p->rig.device->isSimulation();
        record.station = Database::stationName();
        record.cpmSettings = cpmSettingsToJson(m_request.session);
        if (!m_request.jointSide.isEmpty()) {
            record.cpmSettings.insert(QStringLiteral("joint_side"), m_request.jointSide);
        }
        record.controllerKind = m_request.controllerKind;
        record.gains = controllerGainsToJson(*p->rig.controller);
        record.gainSetName = m_request.gainSetName;
        record.calibration = p->rig.calibration;
        record.programVersion = QCoreApplication::applicationVersion();
        try {
            m_sessionId = m_records->beginSession(m_user, record);
        } catch (const std::exception& e) {
            p->engine.reset();
            p->deactivate();
            failStart(tr("The session cannot be recorded: %1").arg(fromStd(e.what())));
            return;
        }
        active->recorder = std::make_unique<SessionRecorder>(
            *m_location, m_sessionId, engine.loggerRing(), engine.eventRing());
        if (active->realTime) {
            QString error;
            if (!active->recorder->start(&error)) {
                active->recorder.reset();
                m_records->finishSession(m_sessionId, SessionStatus::Aborted, QJsonObject{});
                p->engine.reset();
                p->deactivate();
                failStart(tr("The session cannot be recorded: %1").arg(error));
                return;
            }
        }
    }
    active->parts = std::move(p);
    m_active = std::move(active);

    if (m_active->realTime) {
        std::string warning;
        if (!engine.start(&warning)) {
            const QString reason = fromStd(warning);
            endSession();
            m_phase = HostPhase::Idle;
            failStart(tr("The control loop cannot start: %1").arg(reason));
            return;
        }
        if (!warning.empty()) {
            m_lastError = fromStd(warning);  // real-time scheduling refused: shown, not fatal
        }
    }
    engine.heartbeat();
    engine.post(SessionCommand::Start);
    m_phase = HostPhase::Running;
    m_wall.start();
    m_timer.start();
    emit started();
}

bool SessionHost::post(SessionCommand command) {
    return m_active && m_phase == HostPhase::Running && m_active->engine().post(command);
}

bool SessionHost::pause() { return post(SessionCommand::Pause); }
bool SessionHost::resume() { return post(SessionCommand::Resume); }
bool SessionHost::stop() { return post(SessionCommand::Stop); }
bool SessionHost::emergencyStop() { return post(SessionCommand::EmergencyStop); }
bool SessionHost::acknowledge() { return post(SessionCommand::Acknowledge); }

QString SessionHost::applyLiveGain(const QString& name, double value, const User& user) {
    if (!m_active || m_phase != HostPhase::Running) {
        return tr("No session is running.");
    }
    if (!user.active || static_cast<int>(user.role) < static_cast<int>(Role::Engineer)) {
        return tr("Changing gains needs the engineer role.");
    }
    const std::string key = name.toStdString();
    const std::string refused = m_active->engine().requestParameterChange(key, value);
    if (!refused.empty()) {
        return fromStd(refused);
    }
    if (m_active->recorder) {
        // Written by the recorder's thread once the engine reports the change in effect, with
        // the old and new value from its event: a slow database never stalls this thread.
        const std::vector<ParameterSpec>& specs = m_active->parts->rig.controller->parameterSpecs();
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&](const ParameterSpec& s) { return s.name == key; });
        LiveGainChange change;
        change.actor = user;
        change.controllerKind = m_request.controllerKind;
        change.parameter = name;
        change.channel = static_cast<std::uint8_t>(spec - specs.begin());
        m_active->recorder->auditLiveGainChange(change);
    }
    return {};
}

bool SessionHost::injectFault(InjectedFault fault, double parameter) {
    if (!m_active || !m_active->parts->rig.device->isSimulation()) {
        return false;
    }
    return m_active->engine().injectFault(fault, parameter);
}

bool SessionHost::injectTorque(double torqueNm) {
    if (!m_active || !m_active->parts->rig.device->isSimulation()) {
        return false;
    }
    return m_active->engine().injectTrainingTorque(torqueNm);
}

void SessionHost::advance(double simulatedS) {
    if (!m_active || m_active->realTime || !(simulatedS > 0.0)) {
        return;
    }
    auto remaining = static_cast<std::uint64_t>(std::llround(simulatedS / kPeriodS));
    const auto perFrame = static_cast<std::uint64_t>(std::llround(kMaxFrameS / kPeriodS));
    while (remaining > 0 && m_active) {
        const std::uint64_t n = std::min(remaining, perFrame);
        runLockStep(n);
        remaining -= n;
        processFrame();
    }
    m_wall.restart();
}

void SessionHost::refresh() {
    if (!m_active) {
        m_timer.stop();
        return;
    }
    if (!m_active->realTime) {
        const double wallS = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9;
        m_wall.restart();
        const double engineS = std::min(wallS, kMaxFrameS) * m_options.lockStepSpeed;
        runLockStep(static_cast<std::uint64_t>(std::llround(engineS / kPeriodS)));
    }
    processFrame();
}

void SessionHost::runLockStep(std::uint64_t ticks) {
    ControlEngine& engine = m_active->engine();
    while (ticks > 0) {
        const std::uint64_t n = std::min(ticks, kLockStepChunk);
        engine.heartbeat();
        engine.runTicks(n);
        ticks -= n;
        drainGui();
        if (m_active->recorder) {
            m_active->recorder->drainOnce();  // failure shows in failed()
        }
    }
}

void SessionHost::drainGui() {
    SpscRing<EngineSample>& ring = m_active->engine().guiRing();
    EngineSample sample;
    while (ring.tryPop(sample)) {
        m_frame.push_back(sample);
    }
}

void SessionHost::processFrame() {
    if (!m_active) {
        return;
    }
    ControlEngine& engine = m_active->engine();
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
    while (m_active && engine.guiEventRing().tryPop(event)) {
        m_metrics.addEvent(event);
        emit eventArrived(event);
    }
    if (!m_active) {
        return;  // a receiver ended the session (the host's destructor never runs here)
    }
    if (m_state != before) {
        emit stateChanged(m_state);
    }

    if (m_active->recorder && !m_auditFailureShown) {
        if (const QString why = m_active->recorder->auditFailure(); !why.isEmpty()) {
            m_auditFailureShown = true;
            m_lastError = tr("The gain change was applied but not recorded: %1").arg(why);
        }
    }
    if (m_active->recorder && m_active->recorder->failed() && !m_recordingFailed) {
        m_recordingFailed = true;
        engine.post(SessionCommand::EmergencyStop);
        const QString cause = m_active->recorder->failure();
        m_lastError = tr("Recording failed: %1").arg(cause);
        if (m_records && m_sessionId != 0) {
            try {
                m_records->addSessionNote(m_sessionId, m_elapsedS,
                                          QStringLiteral("recording_failed"), cause);
            } catch (const std::exception&) {
                // The database is what failed; the message on screen is what matters now.
            }
        }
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
    if (!m_active) {
        return;
    }
    m_timer.stop();
    std::unique_ptr<Active> active = std::move(m_active);
    ControlEngine& engine = active->engine();
    engine.stop();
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
    if (active->recorder) {
        m_finalRecorderStats = active->recorder->finish();
        const SessionMetrics metrics = active->recorder->metrics();
        status = sessionStatusFor(metrics, m_request.session);
        if (m_records && m_sessionId != 0) {
            try {
                m_records->finishSession(m_sessionId, status, metrics.toJson());
            } catch (const std::exception& e) {
                m_lastError =
                    tr("The session record could not be closed: %1").arg(fromStd(e.what()));
            }
        }
    }
    active->parts->deactivate();
    active.reset();
    m_phase = HostPhase::Ended;
    emit ended(status);
}

HostPhase SessionHost::phase() const { return m_phase; }
SessionState SessionHost::state() const { return m_state; }
bool SessionHost::isSimulation() const { return m_factory.isSimulation(); }
QString SessionHost::deviceName() const { return m_factory.deviceName(); }

EngineStats SessionHost::stats() const {
    return m_active ? m_active->parts->engine->stats() : EngineStats{};
}

qint64 SessionHost::sessionId() const { return m_sessionId; }
const SessionRequest& SessionHost::request() const { return m_request; }

const Controller* SessionHost::controller() const {
    return m_active ? m_active->parts->rig.controller.get() : nullptr;
}

double SessionHost::elapsedS() const {
    return m_active ? m_active->parts->engine->timeS() : m_elapsedS;
}

int SessionHost::cyclesDone() const { return m_metrics.cyclesDone(); }
double SessionHost::rangeReachedLowDeg() const { return m_metrics.minAngleDeg(); }
double SessionHost::rangeReachedHighDeg() const { return m_metrics.maxAngleDeg(); }

std::optional<RecorderStats> SessionHost::recorderStats() const {
    if (m_active && m_active->recorder) {
        return m_active->recorder->stats();
    }
    return m_finalRecorderStats;
}

QString SessionHost::lastError() const { return m_lastError; }

}  // namespace softcpm
