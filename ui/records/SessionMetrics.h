#pragma once
/// @file SessionMetrics.h
/// The figures a clinician reads after a session, accumulated sample by sample (by the writer
/// thread, so the GUI and the CLI get the same numbers).

#include <QJsonObject>
#include <cstdint>

#include "core/SafetyTypes.h"
#include "devices/ControlEngine.h"

namespace softcpm {

/// Accumulates over the samples of one session. Thread: the one that calls add().
class SessionMetrics {
public:
    void add(const EngineSample& sample);
    void addEvent(const SessionEvent& event);

    /// {"samples", "duration_s", "running_s", "cycles_done", "min_angle_deg",
    ///  "max_angle_deg", "range_reached_deg", "rms_error_deg", "max_abs_error_deg",
    ///  "peak_load_nm", "mean_abs_load_nm", "reverse_on_load_count", "patient_stops",
    ///  "faults", "final_state"} -- angles and errors over the Running state only.
    QJsonObject toJson() const;

    std::uint64_t samples() const { return m_samples; }
    SessionState finalState() const { return m_finalState; }
    /// True when the profile ran to its end (the state machine reached Finishing from Running
    /// without a Stop, patient stop or fault).
    bool completedProfile() const;

private:
    std::uint64_t m_samples = 0;
    std::uint64_t m_runningSamples = 0;
    double m_lastTimeS = 0.0;
    double m_minAngle = 0.0, m_maxAngle = 0.0;
    bool m_haveAngle = false;
    double m_sumSquaredError = 0.0;
    double m_maxAbsError = 0.0;
    double m_peakLoad = 0.0;
    double m_sumAbsLoad = 0.0;
    int m_cyclesDone = 0;
    int m_reverseOnLoad = 0;
    int m_patientStops = 0;
    int m_faults = 0;
    int m_stopCommands = 0;
    bool m_reachedFinishingFromRunning = false;
    SessionState m_finalState = SessionState::Idle;
};

}  // namespace softcpm
