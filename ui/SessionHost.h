#pragma once
/// @file SessionHost.h
/// The GUI's shell over the SessionRunner (ui/session/SessionRunner.h), which builds the rig,
/// prepares the device off the GUI thread, records, starts and finishes the session exactly as
/// for softcpm-cli session. The host adds what the GUI needs: it feeds the widgets from the
/// engine's GUI rings with a 30 Hz timer (in lock-step virtual time for tests and screenshots
/// it also steps the engine), sends the heartbeat, ends the session when the engine reaches
/// Done or Idle again, and queues commands (pause, resume, stop, emergency stop, acknowledge),
/// live gain changes and training faults to the engine, applied at its next tick.
///
/// GUI thread only.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "core/SafetyTypes.h"
#include "devices/ControlEngine.h"
#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SessionMetrics.h"
#include "ui/records/SessionRecorder.h"
#include "ui/session/RigFactory.h"
#include "ui/session/SessionRunner.h"

namespace softcpm {

class RecordStore;

struct SessionHostOptions {
    bool lockStep = false;     ///< virtual time driven by the refresh timer (tests, screenshots)
    double lockStepSpeed = 1;  ///< lock-step: simulated seconds per wall second
    int refreshHz = 30;
};

/// What the host is doing, as the status bar shows it.
enum class HostPhase { Idle, Preparing, Running, Ended };

class SessionHost final : public QObject {
    Q_OBJECT

public:
    SessionHost(RigFactory& factory, SessionHostOptions options = {}, QObject* parent = nullptr);
    ~SessionHost() override;  ///< stops a running session safely (emergency stop, then stop)

    /// Records every session into @p store / @p location (nullptr: not recorded). GUI thread.
    void setRecords(RecordStore* store, std::optional<DatabaseLocation> location);

    /// Starts a session: returns at once; preparing() then started() or startFailed(reason).
    /// @p user and @p patientId go into the session record, and with them @p planProposal, the
    /// therapy plan's proposal the request answers (recorded and audited with the request's
    /// range and speed as what was accepted). False when one is running.
    bool start(const SessionRequest& request, const User& user, qint64 patientId,
               std::optional<PlanProposal> planProposal = std::nullopt);

    /// Queue a command for the engine's next tick. False when nothing runs or the queue is full.
    bool pause();
    bool resume();
    bool stop();
    bool emergencyStop();
    bool acknowledge();

    /// Changes a gain live (validated; applied at a tick boundary; audited with who and when).
    /// Empty when queued, else why not.
    QString applyLiveGain(const QString& name, double value, const User& user);
    /// Training: injects a device fault (simulation only). False on a real device.
    bool injectFault(InjectedFault fault, double parameter = 0.0);
    /// Training: an extra torque on the simulated joint (N*m, positive raises the limb) from
    /// its next tick on, until set to 0. False when nothing runs or on a real device.
    bool injectTorque(double torqueNm);

    /// Lock-step only: simulated seconds per wall second from now on (tests, screenshots).
    void setLockStepSpeed(double speed);
    /// Lock-step only: runs @p simulatedS of engine time now, delivering frames as the timer
    /// would (at most 1 s of engine time per frame). No-op when nothing runs.
    void advance(double simulatedS);

    HostPhase phase() const;
    SessionState state() const;  ///< of the newest sample seen
    bool isSimulation() const;
    /// True when sessions run in virtual time (tests, screenshots): no real-time figures.
    bool isLockStep() const { return m_options.lockStep; }
    QString deviceName() const;
    EngineStats stats() const;  ///< zeros when no engine
    qint64 sessionId() const;   ///< 0 when not recorded
    const SessionRequest& request() const;
    const Controller* controller() const;  ///< the running one, for the tuning panel
    double elapsedS() const;               ///< engine time
    int cyclesDone() const;
    double rangeReachedLowDeg() const;   ///< smallest angle while Running
    double rangeReachedHighDeg() const;  ///< largest angle while Running
    std::optional<RecorderStats> recorderStats() const;
    QString lastError() const;

signals:
    void preparing();
    void started();
    void startFailed(const QString& reason);
    /// New samples since the last frame, oldest first (at 30 Hz). Connect plots here.
    void samplesArrived(const std::vector<softcpm::EngineSample>& samples);
    /// Every engine event (state changes, faults, pauses, patient stops, parameter changes).
    void eventArrived(const softcpm::SessionEvent& event);
    void stateChanged(softcpm::SessionState state);
    /// Recording failed (disk full, database locked): the session was put in its safe state.
    void recordingFailed(const QString& cause);
    /// The engine stopped and the record was closed.
    void ended(softcpm::SessionStatus status);
    /// Once per frame after samples and events: status widgets refresh.
    void frame();

private:
    void onPrepared(const QString& error);
    void failStart(const QString& reason);
    void refresh();
    void runLockStep(std::uint64_t ticks);
    void drainGui();
    void processFrame();
    /// Finishes the runner (engine stopped, record closed), takes the last samples and events.
    void endSession();
    bool post(SessionCommand command);
    bool running() const { return m_runner && m_runner->isRunning(); }

    RigFactory& m_factory;
    SessionHostOptions m_options;
    RecordStore* m_records = nullptr;
    std::optional<DatabaseLocation> m_location;
    QTimer m_timer;
    QElapsedTimer m_wall;  // lock-step: wall time since the last frame

    /// This session's runner; kept after a failed start (it has closed everything) until the
    /// next start, since it may be the sender of the signal being handled.
    std::unique_ptr<SessionRunner> m_runner;
    HostPhase m_phase = HostPhase::Idle;
    SessionState m_state = SessionState::Idle;
    bool m_leftIdle = false;  // the session has been beyond Idle (so Idle again means ended)
    SessionRequest m_request;
    User m_user;
    qint64 m_patientId = 0;
    std::optional<PlanProposal> m_planProposal;
    qint64 m_sessionId = 0;
    std::vector<EngineSample> m_frame;  // reused every frame
    bool m_auditFailureShown = false;
    double m_elapsedS = 0.0;
    /// From the GUI ring: progress, and the status when nothing is recorded (the recorder
    /// computes the same from the logger ring for the record).
    SessionMetrics m_metrics;
    std::optional<RecorderStats> m_finalRecorderStats;
    QString m_lastError;
};

}  // namespace softcpm
