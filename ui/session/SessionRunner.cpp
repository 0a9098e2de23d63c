#include "ui/session/SessionRunner.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QMetaObject>
#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <utility>

#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"

namespace softcpm {

namespace {

constexpr double kPeriodS = 0.001;

QString fromStd(const std::string& text) { return QString::fromStdString(text); }

}  // namespace

SessionRunner::SessionRunner(RigFactory& factory, SessionRunnerOptions options, QObject* parent)
    : QObject(parent), m_factory(factory), m_options(options) {
    m_engineConfig.periodS = kPeriodS;
    m_engineConfig.cpu = options.cpu;
}

SessionRunner::~SessionRunner() {
    joinWorker();
    if (isRunning()) {
        emergencyStopNow();
        finish();
    }
    // A prepared session that never started: the engine goes before the device it borrows,
    // which its handle's destructor then deactivates and cleans up.
    m_engine.reset();
}

void SessionRunner::joinWorker() {
    if (m_worker.joinable()) {
        m_worker.join();
    }
}

bool SessionRunner::failPrepare(const QString& reason) {
    m_error = reason;
    m_engine.reset();
    if (m_rig.device) {
        m_rig.device->deactivate();
    }
    return false;
}

bool SessionRunner::prepare(const SessionRequest& request) {
    m_request = request;
    try {
        const std::string invalid = CpmSession::describe(request.session);
        if (!invalid.empty()) {
            throw std::invalid_argument(invalid);
        }
        m_rig = m_factory.makeRig(request);
        std::string error;
        if (!m_rig.device->configure(&error)) {
            m_deviceError = error;
            return failPrepare(tr("Device configuration failed: %1").arg(fromStd(error)));
        }
        if (!m_rig.device->activate(&error)) {
            m_deviceError = error;
            return failPrepare(tr("Device activation failed: %1").arg(fromStd(error)));
        }
        m_session = std::make_unique<CpmSession>(request.session);
        SupervisorLimits limits = m_rig.limits;
        if (m_options.requireHeartbeat) {
            limits.heartbeatRequired = true;
        }
        limits.deviceTimeoutS = std::max(limits.deviceTimeoutS, m_options.minDeviceTimeoutS);
        m_supervisor = std::make_unique<SafetySupervisor>(limits);
        m_engine = std::make_unique<ControlEngine>(*m_rig.device, *m_rig.controller, *m_session,
                                                   *m_supervisor, *m_rig.load, m_engineConfig);
    } catch (const std::exception& e) {
        return failPrepare(fromStd(e.what()));
    }
    return true;
}

void SessionRunner::prepareInBackground(const SessionRequest& request) {
    joinWorker();
    m_worker = std::thread([this, request] {
        prepare(request);
        QMetaObject::invokeMethod(
            this,
            [this] {
                joinWorker();  // what the worker wrote is now visible here
                emit prepared(isPrepared() ? QString() : m_error);
            },
            Qt::QueuedConnection);
    });
}

bool SessionRunner::failStart(const QString& reason) {
    m_error = reason;
    if (m_engine) {
        m_engine->stop();
    }
    m_recorder.reset();
    if (m_records && m_sessionId != 0) {
        try {
            m_records->store->addSessionNote(m_sessionId, 0.0, QStringLiteral("start_failed"),
                                             reason);
            m_records->store->finishSession(m_sessionId, SessionStatus::Aborted, QJsonObject{});
        } catch (const std::exception&) {
            // The database is what failed; the start failure is the message that matters.
        }
    }
    if (m_rig.device) {
        m_rig.device->deactivate();
    }
    m_finished = true;
    return false;
}

bool SessionRunner::start(std::optional<SessionRecordsTarget> records) {
    if (!isPrepared() || m_started) {
        m_error = tr("No session is prepared.");
        return false;
    }
    m_started = true;
    m_records = std::move(records);
    if (m_records) {
        SessionRecord record;
        record.patientId = m_records->patientId;
        record.userId = m_records->user.id;
        record.device = fromStd(m_rig.device->name());
        record.simulation = m_rig.device->isSimulation();
        record.station = Database::stationName();
        record.cpmSettings = cpmSettingsToJson(m_request.session);
        if (!m_request.jointSide.isEmpty()) {
            record.cpmSettings.insert(QStringLiteral("joint_side"), m_request.jointSide);
        }
        record.controllerKind = m_request.controllerKind;
        record.gains = controllerGainsToJson(*m_rig.controller);
        record.gainSetName = m_request.gainSetName;
        record.calibration = m_rig.calibration;
        record.programVersion = QCoreApplication::applicationVersion();
        if (m_records->planProposal) {
            SessionPlanStep step;
            step.proposal = *m_records->planProposal;
            step.accepted = PlanSettings{m_request.session.lowerDeg, m_request.session.upperDeg,
                                         m_request.session.speedDegPerS};
            record.planStep = step;
        }
        try {
            m_sessionId = m_records->store->beginSession(m_records->user, record);
        } catch (const std::exception& e) {
            m_startRefused = dynamic_cast<const PermissionDenied*>(&e) != nullptr ||
                             dynamic_cast<const InvalidRecord*>(&e) != nullptr;
            return failStart(tr("The session cannot be recorded: %1").arg(fromStd(e.what())));
        }
        m_recorder = std::make_unique<SessionRecorder>(m_records->location, m_sessionId,
                                                       m_engine->loggerRing(),
                                                       m_engine->eventRing(), m_options.recorder);
        if (m_options.realTime) {
            QString error;
            if (!m_recorder->start(&error)) {
                return failStart(tr("The session cannot be recorded: %1").arg(error));
            }
        }
    }
    if (m_options.requireHeartbeat) {
        m_engine->heartbeat();
    }
    m_engine->post(SessionCommand::Start);
    if (m_options.realTime) {
        std::string warning;
        if (!m_engine->start(&warning)) {
            return failStart(tr("The control loop cannot start: %1").arg(fromStd(warning)));
        }
        m_warning = fromStd(warning);  // real-time scheduling refused: shown, not fatal
    }
    return true;
}

void SessionRunner::advanceLockStep(std::uint64_t ticks) {
    m_engine->heartbeat();
    m_engine->runTicks(ticks);
    drainRecorder();
}

void SessionRunner::drainRecorder() {
    if (m_recorder && !m_options.realTime) {
        m_recorder->drainOnce();  // a failure shows in failed()
    }
}

bool SessionRunner::addNote(double timeS, const QString& kind, const QString& detail) {
    if (!m_records || m_sessionId == 0) {
        return false;
    }
    try {
        m_records->store->addSessionNote(m_sessionId, timeS, kind, detail);
        return true;
    } catch (const std::exception&) {
        return false;  // the database that failed may refuse the note too; the shell shows it
    }
}

bool SessionRunner::watchRecorder() {
    if (!m_recorder || m_recordingFailed || !m_recorder->failed()) {
        return false;
    }
    m_recordingFailed = true;
    m_recordingFailure = m_recorder->failure();
    m_engine->post(SessionCommand::EmergencyStop);
    m_failureNoted =
        addNote(m_engine->timeS(), QStringLiteral("recording_failed"), m_recordingFailure);
    emit recordingFailed(m_recordingFailure);
    return true;
}

void SessionRunner::emergencyStopNow() {
    if (!isRunning()) {
        return;
    }
    m_engine->post(SessionCommand::EmergencyStop);
    if (m_options.realTime) {
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
    } else {
        m_engine->runTicks(2);
    }
}

SessionOutcome SessionRunner::finish(const std::vector<SessionNote>& notes) {
    SessionOutcome outcome;
    if (!isRunning()) {
        return outcome;
    }
    m_finished = true;
    m_engine->stop();
    m_rig.device->deactivate();
    if (!m_recorder) {
        return outcome;
    }
    outcome.recorded = true;
    outcome.recorderStats = m_recorder->finish();
    watchRecorder();  // a failure in the last batch
    outcome.metrics = m_recorder->metrics();
    outcome.status = m_recordingFailed ? SessionStatus::Aborted
                                       : sessionStatusFor(outcome.metrics, m_request.session);
    if (m_recordingFailed && !m_failureNoted) {
        // The database refused the note while it failed; it may take it now.
        m_failureNoted =
            addNote(m_engine->timeS(), QStringLiteral("recording_failed"), m_recordingFailure);
    }
    try {
        for (const SessionNote& note : notes) {
            m_records->store->addSessionNote(m_sessionId, note.timeS, note.kind, note.detail);
        }
        m_records->store->finishSession(m_sessionId, outcome.status, outcome.metrics.toJson());
    } catch (const std::exception& e) {
        outcome.closeError =
            tr("The session record could not be closed: %1").arg(fromStd(e.what()));
    }
    return outcome;
}

}  // namespace softcpm
