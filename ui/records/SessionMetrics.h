#pragma once
/// @file SessionMetrics.h
/// The figures a clinician reads after a session, accumulated sample by sample (by the writer
/// thread, so the GUI and the CLI get the same numbers).

#include <QJsonObject>
#include <cstdint>

#include "core/CpmSession.h"
#include "core/SafetyTypes.h"
#include "core/EngineSample.h"
#include "ui/records/RecordTypes.h"

namespace softcpm {

/// Accumulates over the samples of one session. Thread: the one that calls add().
class SessionMetrics {
public:
    void add(const EngineSample& sample);
    void addEvent(const SessionEvent& event);

    /// {"samples", "duration_s", "running_s", "cycles_done", "min_angle_deg",
    ///  "max_angle_deg", "range_reached_deg", "rms_error_deg", "max_abs_error_deg",
    ///  "peak_load_nm", "mean_abs_load_nm", "reverse_on_load_count", "patient_stops",
    ///  "faults", "final_state"} -- angles, errors and loads over the Running state only
    /// (null when the session never ran); duration_s from the first to the last sample,
    /// running_s the time spent Running (pauses excluded); faults counts Fault events,
    /// the operator's emergency stop included.
    QJsonObject toJson() const;

    std::uint64_t samples() const { return m_samples; }
    SessionState finalState() const { return m_finalState; }
    /// Done or SafeStop, whichever the session reached last; finalState() if it reached
    /// neither (an acknowledgement afterwards does not hide how the session ended).
    SessionState endState() const;
    int cyclesDone() const { return m_cyclesDone; }
    double runningS() const { return m_runningS; }
    double rangeReachedDeg() const { return m_haveAngle ? m_maxAngle - m_minAngle : 0.0; }
    /// Smallest and largest angle while Running (0 before Running). deg.
    double minAngleDeg() const { return m_haveAngle ? m_minAngle : 0.0; }
    double maxAngleDeg() const { return m_haveAngle ? m_maxAngle : 0.0; }
    double rmsErrorDeg() const;
    int faults() const { return m_faults; }
    int patientStops() const { return m_patientStops; }
    /// True when the state machine went from Running to Finishing other than by a patient
    /// stop or a fault. The events do not tell the end of the profile from the operator's Stop
    /// command; sessionStatusFor() compares the cycles (or time) with the plan for that.
    bool completedProfile() const;

private:
    std::uint64_t m_samples = 0;
    std::uint64_t m_runningSamples = 0;
    bool m_haveTime = false;
    double m_firstTimeS = 0.0;
    double m_lastTimeS = 0.0;
    double m_runningS = 0.0;
    double m_minAngle = 0.0, m_maxAngle = 0.0;
    bool m_haveAngle = false;
    double m_sumSquaredError = 0.0;
    std::uint64_t m_errorSamples = 0;
    double m_maxAbsError = 0.0;
    double m_peakLoad = 0.0;
    double m_sumAbsLoad = 0.0;
    std::uint64_t m_loadSamples = 0;
    int m_cyclesDone = 0;
    int m_reverseOnLoad = 0;
    int m_patientStops = 0;
    int m_faults = 0;
    bool m_patientStopJustNow = false;  ///< the last event was a patient stop
    double m_patientStopTimeS = 0.0;
    bool m_reachedFinishingFromRunning = false;
    bool m_stoppedByPatient = false;
    bool m_haveEndState = false;
    SessionState m_endState = SessionState::Idle;
    SessionState m_finalState = SessionState::Idle;
};

/// How a session that produced @p metrics under the plan @p planned ended: Completed when it
/// reached Done with the planned cycles done (or, for a timed profile, the planned Running
/// time reached), Stopped when it reached Done otherwise (the operator's Stop, the patient's
/// stop) or never reached Done nor SafeStop, Aborted when it ended in SafeStop (fault or
/// emergency stop). Any thread.
SessionStatus sessionStatusFor(const SessionMetrics& metrics, const CpmSessionConfig& planned);

}  // namespace softcpm
