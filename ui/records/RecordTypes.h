#pragma once
/// @file RecordTypes.h
/// Plain data of the clinic's records: users, patients, prescriptions, presets, gain sets,
/// sessions and the audit trail. Any thread (values only).

#include <QDate>
#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>
#include <string>

namespace softcpm {

/// What a user may do. Each role includes the one before it.
/// Therapist: patients, prescriptions, presets, sessions. Engineer: also tuning, gain sets,
/// calibration, devices, simulation. Administrator: also users.
enum class Role { Therapist = 0, Engineer = 1, Administrator = 2 };

/// "therapist", "engineer", "administrator". Any thread.
QString roleName(Role role);
/// Inverse of roleName(); nullopt for anything else. Any thread.
std::optional<Role> roleFromName(const QString& name);

/// UTC timestamp as stored in the database: ISO-8601 with milliseconds and "Z"
/// ("2026-12-12T15:04:05.123Z"). Any thread.
QString toDbTimestamp(const QDateTime& time);
/// Inverse of toDbTimestamp() (UTC); invalid for an empty or malformed text. Any thread.
QDateTime fromDbTimestamp(const QString& text);
/// A date as stored in the database ("yyyy-MM-dd"). Any thread.
QString toDbDate(const QDate& date);
QDate fromDbDate(const QString& text);

/// A records failure the user must see: the message names what and why (no SQL).
class RecordsError : public std::runtime_error {
public:
    explicit RecordsError(const QString& message) : std::runtime_error(message.toStdString()) {}
    QString message() const { return QString::fromStdString(what()); }
};

/// The acting user's role does not allow the change. The message says which role is needed.
class PermissionDenied : public RecordsError {
public:
    using RecordsError::RecordsError;
};

/// A value failed validation; the message names the field and the allowed range.
class InvalidRecord : public RecordsError {
public:
    using RecordsError::RecordsError;
};

/// A sign-in refused without checking the password because this login failed too often in a
/// row (RecordStore::authenticate); retryAfterMs says when the next attempt is taken.
class LoginThrottled : public RecordsError {
public:
    LoginThrottled(const QString& message, qint64 retryAfterMs)
        : RecordsError(message), m_retryAfterMs(retryAfterMs) {}
    qint64 retryAfterMs() const { return m_retryAfterMs; }

private:
    qint64 m_retryAfterMs;
};

/// Failed sign-ins in a row for one login name (known or not), as an administrator sees them.
struct LoginFailures {
    QString login;
    int failures = 0;       ///< in a row, since the last successful sign-in or unlock
    QDateTime lastFailure;  ///< UTC
    QString station;        ///< where the last one came from (Database::stationName())
    QDateTime nextAttempt;  ///< UTC; the next attempt waits until then (invalid: no wait)
};

struct User {
    qint64 id = 0;
    QString login;     ///< unique, 1..64 characters [A-Za-z0-9._-]
    QString fullName;  ///< 1..200 characters
    Role role = Role::Therapist;
    bool active = true;
};

struct Patient {
    qint64 id = 0;
    QString recordNumber;  ///< unique, 1..64 characters
    QString name;          ///< 1..200 characters
    QDate dateOfBirth;     ///< valid, not in the future
    QString joint;         ///< "knee", "elbow", "ankle", "wrist", "shoulder", "hip"
    QString side;          ///< "left" or "right"
    QString notes;         ///< free text, up to 10000 characters
};

/// The range and speed a clinician prescribed, valid from a date; the newest one whose
/// validFrom is not in the future applies.
struct Prescription {
    qint64 id = 0;
    qint64 patientId = 0;
    double lowerDeg = -30.0;        ///< -40..40
    double upperDeg = 30.0;         ///< -40..40, at least 5 above lowerDeg
    double maxSpeedDegPerS = 10.0;  ///< 0.5..60
    double sessionMinutes = 30.0;   ///< prescribed time per session, 1..600
    QDate validFrom;                ///< valid date
    QString notes;
    qint64 createdBy = 0;  ///< user id (set by the store)
    QDateTime createdAt;   ///< UTC (set by the store)
};

/// A prescription's therapy plan: the course starts at a range and speed and progresses,
/// session by session, towards a goal range and speed, all inside the prescription
/// (TherapyPlan.h has the rule that proposes each session). At most one plan per prescription;
/// setting it again replaces it (audited).
struct TherapyPlan {
    qint64 id = 0;
    qint64 prescriptionId = 0;
    double startLowerDeg = -10.0;     ///< the first session's range, inside the goal range
    double startUpperDeg = 10.0;      ///< at least CpmSession::kMinSpanDeg above startLowerDeg
    double startSpeedDegPerS = 5.0;   ///< the first session's speed, 0.5..goalSpeedDegPerS
    double goalLowerDeg = -30.0;      ///< >= the prescription's lower limit
    double goalUpperDeg = 30.0;       ///< <= the prescription's upper limit
    double goalSpeedDegPerS = 10.0;   ///< <= the prescription's maximum speed
    double rangeStepDeg = 5.0;        ///< each end widens this much a session, 0..20
    double speedStepDegPerS = 1.0;    ///< the speed rises this much a session, 0..20
    bool holdOnReverseOnLoad = true;  ///< repeat the last settings after a reverse-on-load
    bool holdOnPatientStop = true;    ///< ... after a patient stop
    bool holdOnIncomplete = true;     ///< ... after a session that did not complete
    qint64 createdBy = 0;             ///< user id (set by the store)
    QDateTime createdAt;              ///< UTC (set by the store)
};

/// The range and speed of one session under a plan (deg, deg/s).
struct PlanSettings {
    double lowerDeg = 0.0;
    double upperDeg = 0.0;
    double speedDegPerS = 0.0;
    /// Equal to 0.05 deg and 0.05 deg/s (the proposal is rounded to 0.1).
    bool sameAs(const PlanSettings& other) const;
};

/// What a plan proposes for the next session (proposeNextSession()). Any thread (values).
struct PlanProposal {
    qint64 planId = 0;
    int step = 1;   ///< 1 for the first session; +1 for each session that progressed
    int steps = 1;  ///< step + the sessions still needed to reach the goal from this one
    PlanSettings settings;
    /// "first" (no session of this plan yet), "advance" (progressed from the last session),
    /// "hold" (the last session's settings again, holdReasons say why), "goal" (the goal was
    /// reached: repeated).
    QString basis;
    /// Why it holds: "reverse_on_load", "patient_stop", "not_completed" (the status was not
    /// completed).
    QStringList holdReasons;
    qint64 basedOnSessionId = 0;  ///< the session whose recorded results it used (0: first)
};

/// A session's place in its plan as recorded with the session (sessions.plan_json): the
/// proposal and what the therapist accepted.
struct SessionPlanStep {
    PlanProposal proposal;
    PlanSettings accepted;
    bool changed() const { return !accepted.sameAs(proposal.settings); }
    /// {"plan_id", "step", "steps", "basis", "hold_reasons", "based_on_session",
    ///  "proposed": {"lower_deg", "upper_deg", "speed_deg_per_s"}, "accepted": {...},
    ///  "changed"}
    QJsonObject toJson() const;
    /// nullopt for {} (a session without a plan) or a malformed object.
    static std::optional<SessionPlanStep> fromJson(const QJsonObject& json);
};

/// Named CPM settings of one patient (lower/upper angle, speed, pauses, cycles or duration,
/// warm-up...), as a JSON object the session setup page writes and reads.
struct CpmPreset {
    qint64 id = 0;
    qint64 patientId = 0;
    QString name;  ///< 1..100 characters, unique per patient (saving again replaces it)
    QJsonObject settings;
};

/// What the tuning with margins predicted for a gain set (docs/commissioning.md).
struct GainSetMargins {
    double phaseMarginDeg = 0.0;
    double gainMarginDb = 0.0;
    double crossoverHz = 0.0;
    double targetPhaseMarginDeg = 35.0;
    double targetGainMarginDb = 6.0;
    QJsonObject plant;  ///< the loop plant the margins were computed on
    QDateTime tunedAt;  ///< UTC; set by the store when saved
};

/// Named controller gains: {"sigma": 60, "eta": 800, ...} for one controller kind.
struct GainSet {
    qint64 id = 0;
    QString name;            ///< 1..100 characters, unique per controller kind
    QString controllerKind;  ///< "ASTFC", "FSMC", "PID"
    QJsonObject parameters;
    qint64 createdBy = 0;
    QDateTime createdAt;
    /// From the tuning with margins; unset for a set saved by hand (saving one by hand over a
    /// tuned set drops its margins, which no longer hold).
    std::optional<GainSetMargins> margins;
};

/// How a session ended. Running while it is recorded; Interrupted when the program died.
enum class SessionStatus { Running, Completed, Stopped, Aborted, Interrupted };
/// "running", "completed", "stopped", "aborted", "interrupted". Any thread.
QString sessionStatusName(SessionStatus status);
std::optional<SessionStatus> sessionStatusFromName(const QString& name);

struct SessionRecord {
    qint64 id = 0;
    qint64 patientId = 0;  ///< 0: no patient (simulation training)
    qint64 userId = 0;
    QString device;  ///< JointDevice::name(), e.g. "SIMULATION"
    bool simulation = false;
    QString station;          ///< host name of the machine that ran it
    QJsonObject cpmSettings;  ///< the CpmSessionConfig, every field
    QString controllerKind;
    QJsonObject gains;        ///< every controller parameter at the start
    QString gainSetName;      ///< empty when not from a named set
    QJsonObject calibration;  ///< the device calibration used ({} for a simulation)
    QString programVersion;
    QDateTime startedAt;  ///< UTC
    QDateTime endedAt;    ///< UTC; invalid while running
    SessionStatus status = SessionStatus::Running;
    QJsonObject metrics;     ///< see SessionMetrics::toJson()
    qint64 sampleCount = 0;  ///< samples committed
    /// The plan step this session was (proposal and accepted settings); nullopt: no plan.
    std::optional<SessionPlanStep> planStep;
};

struct AuditEntry {
    qint64 id = 0;
    QDateTime at;  ///< UTC
    qint64 userId = 0;
    QString login;
    /// "patient", "prescription", "plan" (a therapy plan set or replaced, entityId = the plan),
    /// "plan_step" (a proposal accepted or changed, entityId = the session), "preset", "gain_set"
    /// (a named set, entityId = its id; also its use for the next session), "gains" (a single
    /// change, entityId = session or 0; also a confirmed low-margin warning), "identified_model"
    /// (a model stored in the device file), "calibration", "user", "login" (a failed or
    /// throttled sign-in, an unlock, a hash upgrade; entityId = the user or 0)
    QString entity;
    qint64 entityId = 0;
    QString field;     ///< which field, e.g. "name", "sigma"
    QString oldValue;  ///< empty for a creation
    QString newValue;
};

}  // namespace softcpm
