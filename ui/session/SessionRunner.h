#pragma once
/// @file SessionRunner.h
/// The one runner of a CPM session, used by the GUI's SessionHost and by softcpm-cli session:
/// it builds the rig through the RigFactory, configures and activates the device (off the
/// GUI thread when asked), builds the session, the supervisor and the engine, begins the
/// record, starts the recorder and the engine, watches the recorder (a failed write: emergency
/// stop, the cause noted in the record), and finishes: engine stopped, device deactivated,
/// record closed with its status and metrics, or closed as aborted with the cause when the
/// start failed. What the shells add is their own: the GUI's frames and widgets, the CLI's
/// script, files and exit code.
///
/// One runner runs one session: prepare() (or prepareInBackground()), start(), then the shell
/// drives or watches the engine, then finish(). Owner thread (the thread that created it)
/// unless a method says otherwise.

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/ControlEngine.h"
#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SessionMetrics.h"
#include "ui/records/SessionRecorder.h"
#include "ui/session/RigFactory.h"

namespace softcpm {

class RecordStore;

struct SessionRunnerOptions {
    /// The engine's own 1 kHz thread and the recorder's writer thread. False: virtual time,
    /// the shell steps the engine (runTicks, advanceLockStep) and the recorder (drainRecorder).
    bool realTime = true;
    /// The shell sends heartbeats (the GUI every frame); a silent shell is a fault.
    bool requireHeartbeat = false;
    /// The supervisor's device timeout is at least this (s). The GUI's lock-step sets 1 s: how
    /// long a call takes on the wall clock means nothing in virtual time.
    double minDeviceTimeoutS = 0.0;
    int cpu = -1;              ///< real time: pin the engine's thread to this CPU (-1: any)
    RecorderOptions recorder;  ///< the recorder's settings (tests: a full disk)
};

/// Where and as whom a session is recorded.
struct SessionRecordsTarget {
    RecordStore* store = nullptr;  ///< used on the owner thread only
    DatabaseLocation location;     ///< the recorder opens its own connection here
    User user;
    qint64 patientId = 0;  ///< 0: no patient (simulation only)
    /// The therapy plan's proposal this session answers (RecordStore::nextPlanProposal); the
    /// runner records it with the session's own range and speed as what was accepted.
    std::optional<PlanProposal> planProposal;
};

/// A note the shell adds to the record when it closes (e.g. the CLI's run cap).
struct SessionNote {
    double timeS = 0.0;
    QString kind;
    QString detail;
};

/// How a session ended, as finish() closed it.
struct SessionOutcome {
    bool recorded = false;
    SessionStatus status = SessionStatus::Aborted;  ///< recorded only
    SessionMetrics metrics;                         ///< the recorder's (recorded only)
    RecorderStats recorderStats;                    ///< recorded only
    QString closeError;  ///< the record could not be closed (empty: closed)
};

class SessionRunner final : public QObject {
    Q_OBJECT

public:
    SessionRunner(RigFactory& factory, SessionRunnerOptions options, QObject* parent = nullptr);
    /// A prepared session is dropped (device deactivated); a started one is emergency-stopped
    /// and finished.
    ~SessionRunner() override;

    /// Builds the rig (RigFactory::makeRig), configures and activates the device, builds the
    /// session, supervisor and engine. Nothing runs yet. False with error() (and deviceError()
    /// when the device refused). Once per runner. Any thread, but not alongside other calls.
    bool prepare(const SessionRequest& request);
    /// prepare() on a worker thread (a network device may take a second to connect); emits
    /// prepared() on the owner thread when done.
    void prepareInBackground(const SessionRequest& request);

    /// After a successful prepare(): begins the record (when @p records is given), starts the
    /// recorder, posts Start and starts the engine. False with error() when any step fails:
    /// the record is then closed as aborted with the cause noted, the device deactivated.
    /// warning() holds a real-time scheduling warning (not fatal).
    bool start(std::optional<SessionRecordsTarget> records);

    /// Virtual time: a heartbeat, @p ticks engine ticks, then one recorder batch.
    void advanceLockStep(std::uint64_t ticks);
    /// Virtual time: the recorder commits what the engine logged (one batch). No-op in real
    /// time (the recorder's thread does it) and when not recorded.
    void drainRecorder();
    /// Checks the recorder: true the first time a write failed. The engine has then been told
    /// to emergency-stop and the cause noted in the record (when the database still takes it);
    /// recordingFailure() says why and recordingFailed() is emitted. A note the database did
    /// not take then is tried again by finish().
    bool watchRecorder();
    /// Posts an emergency stop and lets it act (real time: 3 ms; virtual time: 2 ticks), so the
    /// valves hold before the loop stops.
    void emergencyStopNow();

    /// Stops the engine, deactivates the device, finishes the recorder and closes the record:
    /// aborted when the recording failed, else the status its metrics give, with @p notes
    /// added first. The engine and its rings stay readable until the runner is destroyed.
    /// Once, after a successful start().
    SessionOutcome finish(const std::vector<SessionNote>& notes = {});

    bool isPrepared() const { return m_engine != nullptr; }
    bool isRunning() const { return m_started && !m_finished; }
    QString error() const { return m_error; }
    /// The device's own words when configure or activate failed (empty otherwise).
    const std::string& deviceError() const { return m_deviceError; }
    /// start() failed because the records refused the session (permission, invalid record),
    /// not because something broke.
    bool startRefused() const { return m_startRefused; }
    QString warning() const { return m_warning; }
    bool recordingHasFailed() const { return m_recordingFailed; }
    QString recordingFailure() const { return m_recordingFailure; }

    /// The parts, after a successful prepare(). The engine's producer calls (post, heartbeat,
    /// inject...) and the GUI rings are the shell's; the logger and event rings belong to the
    /// recorder when recorded.
    ControlEngine& engine() { return *m_engine; }
    const ControlEngine& engine() const { return *m_engine; }
    CpmSession& session() { return *m_session; }
    const Controller& controller() const { return *m_rig.controller; }
    const DeviceHandle& device() const { return *m_rig.device; }
    const SessionRequest& request() const { return m_request; }
    const EngineConfig& engineConfig() const { return m_engineConfig; }
    SessionRecorder* recorder() { return m_recorder.get(); }
    const SessionRecorder* recorder() const { return m_recorder.get(); }
    qint64 sessionId() const { return m_sessionId; }

signals:
    /// prepareInBackground() is done: @p error empty, or why not.
    void prepared(const QString& error);
    /// The recording failed (watchRecorder()): the session was put in its safe state.
    void recordingFailed(const QString& cause);

private:
    bool failPrepare(const QString& reason);
    bool failStart(const QString& reason);
    bool addNote(double timeS, const QString& kind, const QString& detail);
    void joinWorker();

    RigFactory& m_factory;
    SessionRunnerOptions m_options;
    SessionRequest m_request;
    EngineConfig m_engineConfig;
    std::thread m_worker;

    // Destroyed bottom-up: the recorder and the engine before what they borrow.
    SessionRig m_rig;
    std::unique_ptr<CpmSession> m_session;
    std::unique_ptr<SafetySupervisor> m_supervisor;
    std::unique_ptr<ControlEngine> m_engine;
    std::unique_ptr<SessionRecorder> m_recorder;

    std::optional<SessionRecordsTarget> m_records;
    qint64 m_sessionId = 0;
    bool m_started = false;
    bool m_finished = false;
    bool m_startRefused = false;
    bool m_recordingFailed = false;
    QString m_recordingFailure;
    bool m_failureNoted = false;  // the recording_failed note is in the record
    QString m_error;
    std::string m_deviceError;
    QString m_warning;
};

}  // namespace softcpm
