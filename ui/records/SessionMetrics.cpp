#include "ui/records/SessionMetrics.h"

#include <QJsonValue>
#include <QString>
#include <algorithm>
#include <cmath>

namespace softcpm {

namespace {

/// Slack when comparing the Running time with a timed plan: the session itself ends the
/// profile within a tick of the planned time.
constexpr double kPlannedTimeSlackS = 0.01;

QJsonValue numberOrNull(bool have, double value) {
    return have && std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

}  // namespace

void SessionMetrics::add(const EngineSample& sample) {
    const ClosedLoopSample& s = sample.loop;
    const double dt = m_haveTime ? std::max(0.0, s.timeS - m_lastTimeS) : 0.0;
    if (!m_haveTime) {
        m_firstTimeS = s.timeS;
        m_haveTime = true;
    }
    m_lastTimeS = s.timeS;
    ++m_samples;
    m_finalState = sample.state;
    m_cyclesDone = std::max(m_cyclesDone, sample.cyclesDone);
    if (sample.state == SessionState::Done || sample.state == SessionState::SafeStop) {
        m_endState = sample.state;
        m_haveEndState = true;
    }
    if (sample.state != SessionState::Running) {
        return;
    }
    ++m_runningSamples;
    m_runningS += dt;
    if (std::isfinite(s.angleDeg)) {
        if (!m_haveAngle) {
            m_minAngle = m_maxAngle = s.angleDeg;
            m_haveAngle = true;
        }
        m_minAngle = std::min(m_minAngle, s.angleDeg);
        m_maxAngle = std::max(m_maxAngle, s.angleDeg);
    }
    if (std::isfinite(s.errorDeg)) {
        m_sumSquaredError += s.errorDeg * s.errorDeg;
        m_maxAbsError = std::max(m_maxAbsError, std::abs(s.errorDeg));
        ++m_errorSamples;
    }
    if (std::isfinite(sample.loadTorqueNm)) {
        const double load = std::abs(sample.loadTorqueNm);
        m_peakLoad = std::max(m_peakLoad, load);
        m_sumAbsLoad += load;
        ++m_loadSamples;
    }
}

void SessionMetrics::addEvent(const SessionEvent& event) {
    const bool patientStopJustBefore = m_patientStopJustNow && event.timeS == m_patientStopTimeS;
    m_patientStopJustNow = false;
    switch (event.kind) {
        case EventKind::Fault:
            ++m_faults;
            break;
        case EventKind::PatientStop:
            ++m_patientStops;
            m_patientStopJustNow = true;
            m_patientStopTimeS = event.timeS;
            break;
        case EventKind::ReverseOnLoad:
            ++m_reverseOnLoad;
            break;
        case EventKind::StateChanged:
            if (event.fromState == SessionState::Running &&
                event.toState == SessionState::Finishing) {
                // The session queues the patient stop and its Finishing transition on the
                // same tick, one after the other.
                if (patientStopJustBefore) {
                    m_stoppedByPatient = true;
                } else {
                    m_reachedFinishingFromRunning = true;
                }
            }
            if (event.toState == SessionState::Checks) {
                // A new run of the state machine in the same recording: judge the last one.
                m_reachedFinishingFromRunning = false;
                m_stoppedByPatient = false;
            }
            break;
        default:
            break;
    }
}

SessionState SessionMetrics::endState() const { return m_haveEndState ? m_endState : m_finalState; }

double SessionMetrics::rmsErrorDeg() const {
    return m_errorSamples > 0 ? std::sqrt(m_sumSquaredError / static_cast<double>(m_errorSamples))
                              : 0.0;
}

bool SessionMetrics::completedProfile() const {
    return m_reachedFinishingFromRunning && !m_stoppedByPatient;
}

QJsonObject SessionMetrics::toJson() const {
    const bool ran = m_runningSamples > 0;
    return QJsonObject{
        {QStringLiteral("samples"), static_cast<double>(m_samples)},
        {QStringLiteral("duration_s"), m_haveTime ? m_lastTimeS - m_firstTimeS : 0.0},
        {QStringLiteral("running_s"), m_runningS},
        {QStringLiteral("cycles_done"), m_cyclesDone},
        {QStringLiteral("min_angle_deg"), numberOrNull(m_haveAngle, m_minAngle)},
        {QStringLiteral("max_angle_deg"), numberOrNull(m_haveAngle, m_maxAngle)},
        {QStringLiteral("range_reached_deg"), numberOrNull(m_haveAngle, m_maxAngle - m_minAngle)},
        {QStringLiteral("rms_error_deg"), numberOrNull(m_errorSamples > 0, rmsErrorDeg())},
        {QStringLiteral("max_abs_error_deg"), numberOrNull(m_errorSamples > 0, m_maxAbsError)},
        {QStringLiteral("peak_load_nm"), numberOrNull(ran && m_loadSamples > 0, m_peakLoad)},
        {QStringLiteral("mean_abs_load_nm"),
         numberOrNull(m_loadSamples > 0, m_sumAbsLoad / static_cast<double>(std::max<std::uint64_t>(
                                                            1, m_loadSamples)))},
        {QStringLiteral("reverse_on_load_count"), m_reverseOnLoad},
        {QStringLiteral("patient_stops"), m_patientStops},
        {QStringLiteral("faults"), m_faults},
        {QStringLiteral("final_state"), QString::fromLatin1(sessionStateName(endState()))},
    };
}

SessionStatus sessionStatusFor(const SessionMetrics& metrics, const CpmSessionConfig& planned) {
    switch (metrics.endState()) {
        case SessionState::SafeStop:
            return SessionStatus::Aborted;
        case SessionState::Done: {
            const bool planReached =
                planned.cycles > 0 ? metrics.cyclesDone() >= planned.cycles
                                   : metrics.runningS() >= planned.durationS - kPlannedTimeSlackS;
            return planReached && metrics.completedProfile() ? SessionStatus::Completed
                                                             : SessionStatus::Stopped;
        }
        default:
            return SessionStatus::Stopped;
    }
}

}  // namespace softcpm
