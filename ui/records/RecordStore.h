#pragma once
/// @file RecordStore.h
/// Everything that reads and changes the clinic's records except the 1 kHz samples (those go
/// through SessionRecorder). Every change is checked against the acting user's role here, in
/// the code that changes data, and every change to patients, prescriptions, presets, gains,
/// calibration and users is written to the append-only audit log in the same transaction.
/// All SQL uses bound parameters.
///
/// Thread: the thread that owns the Database.

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"

namespace softcpm {

class RecordStore {
public:
    explicit RecordStore(Database& db);

    // --- users and login ----------------------------------------------------------------
    /// True once any user exists (the first start asks for an administrator). Owner thread.
    bool hasUsers();
    /// Creates the first administrator; refused (PermissionDenied) once any user exists.
    /// Password: at least 8 characters. Owner thread.
    User createFirstAdministrator(const QString& login, const QString& fullName,
                                  const QString& password);
    /// The active user with these credentials, or nullopt (wrong login, wrong password or
    /// inactive: the same answer for all three). PBKDF2-HMAC-SHA256, per-user random salt,
    /// PasswordHasher::kIterations for new hashes; a hash made with fewer is verified at its own
    /// count and replaced on success (audited). Every failure is audited (entity "login", the
    /// login tried, the time and the station) and counted per login name in the database, so
    /// that every process and station sees it; from kLoginFailuresBeforeDelay failures in a row
    /// on, the next attempt for that login is taken only after loginDelayMs(): earlier ones
    /// throw LoginThrottled without checking the password (audited too). A success resets the
    /// count. Owner thread; blocks for the PBKDF2 (no sleeping: the caller waits).
    std::optional<User> authenticate(const QString& login, const QString& password);
    /// Failed sign-ins in a row that start to delay the next attempt.
    static constexpr int kLoginFailuresBeforeDelay = 5;
    /// The longest wait between two attempts, ms.
    static constexpr qint64 kMaxLoginDelayMs = 30000;
    /// The wait before the next attempt after @p failures in a row: 0 below
    /// kLoginFailuresBeforeDelay, then 1 s, 2 s, 4 s, ... up to kMaxLoginDelayMs. Any thread.
    static qint64 loginDelayMs(int failures);
    /// Logins with failed sign-ins in a row, most recent first. Administrator only.
    std::vector<LoginFailures> loginFailures(const User& actor);
    /// Clears the count (and the wait) of @p login. Administrator only; audited; InvalidRecord
    /// when that login has no failures on record.
    void clearLoginFailures(const User& actor, const QString& login);
    /// Administrator only. Throws InvalidRecord (duplicate login, bad field), PermissionDenied.
    User createUser(const User& actor, const QString& login, const QString& fullName, Role role,
                    const QString& password);
    /// Administrator only; an administrator cannot demote or deactivate the last active
    /// administrator. Audited.
    void setUserRole(const User& actor, qint64 userId, Role role);
    void setUserActive(const User& actor, qint64 userId, bool active);
    /// Administrator for anyone, or the user for themself. Audited (values not stored).
    void setPassword(const User& actor, qint64 userId, const QString& newPassword);
    std::vector<User> users();
    std::optional<User> user(qint64 id);

    // --- patients and prescriptions (therapist and up) -------------------------------------
    /// Returns the new id. Throws InvalidRecord (field and range named), PermissionDenied.
    qint64 addPatient(const User& actor, const Patient& patient);
    /// Audits each changed field with old and new value.
    void updatePatient(const User& actor, const Patient& patient);
    /// Patients whose record number or name contains @p filter (case-insensitive), by name.
    std::vector<Patient> patients(const QString& filter = QString());
    std::optional<Patient> patient(qint64 id);
    std::optional<Patient> patientByRecordNumber(const QString& recordNumber);

    qint64 addPrescription(const User& actor, const Prescription& prescription);
    /// The newest prescription valid today, or nullopt.
    std::optional<Prescription> currentPrescription(qint64 patientId);
    /// Newest first.
    std::vector<Prescription> prescriptions(qint64 patientId);

    /// The prescription with this id, or nullopt.
    std::optional<Prescription> prescription(qint64 id);

    /// Sets the therapy plan of a prescription, replacing the one it has (audited per field:
    /// old and new). Therapist and up. Throws InvalidRecord naming the field and the limit
    /// when the plan would leave the prescription (validateTherapyPlan()); nothing is written
    /// then. Returns the plan's id.
    qint64 setTherapyPlan(const User& actor, const TherapyPlan& plan);
    /// The plan of a prescription, or nullopt.
    std::optional<TherapyPlan> therapyPlan(qint64 prescriptionId);
    std::optional<TherapyPlan> therapyPlanById(qint64 planId);
    /// What the plan of the patient's current prescription proposes for the next session, from
    /// the recorded results of the plan's last finished session; nullopt when the current
    /// prescription has no plan (or there is none).
    std::optional<PlanProposal> nextPlanProposal(qint64 patientId);

    /// Saves (or replaces by name) a CPM preset of a patient. Audited.
    qint64 savePreset(const User& actor, const CpmPreset& preset);
    void deletePreset(const User& actor, qint64 presetId);
    std::vector<CpmPreset> presets(qint64 patientId);

    // --- engineering (engineer and up) ------------------------------------------------------
    /// Saves (or replaces by name and kind) a named gain set. Audited per parameter.
    qint64 saveGainSet(const User& actor, const GainSet& gains);
    std::vector<GainSet> gainSets(const QString& controllerKind = QString());
    /// A gain changed live or for the next session: who, when, old and new (audit log;
    /// entity "gains", field "KIND.parameter (live)" or "(next session)", entityId = the session or
    /// 0).
    void recordGainChange(const User& actor, qint64 sessionId, const QString& controllerKind,
                          const QString& parameter, double oldValue, double newValue, bool live);
    /// Audits a commissioning action (docs/commissioning.md), engineer and up: @p entity
    /// "gain_set" (a set used for the next session, entityId = the set), "gains" (a gain
    /// change confirmed against a low-margin warning) or "identified_model" (a model stored in
    /// the machine's device file, entityId 0). Throws PermissionDenied, InvalidRecord.
    void recordCommissioning(const User& actor, const QString& entity, qint64 entityId,
                             const QString& field, const QString& oldValue,
                             const QString& newValue);
    /// A calibration change of one channel ("angle", "pressure_a", ...): old and new
    /// {"gain":..,"offset":..} as JSON text. Audited.
    void recordCalibrationChange(const User& actor, const QString& channel,
                                 const QJsonObject& oldValue, const QJsonObject& newValue);

    // --- sessions -------------------------------------------------------------------------
    /// Inserts a session with status Running and startedAt now; returns its id. With a plan
    /// step (SessionRecord::planStep, whose plan must be one of the patient's), the proposal
    /// and the accepted settings are stored with the session and audited in the same
    /// transaction (entity "plan_step", field "accepted" or "changed", old value the proposal,
    /// new value what was accepted). Therapist and
    /// up; a simulation with patientId 0 (training) is allowed for any role... except that
    /// a session on a real device needs a patient. Throws InvalidRecord, PermissionDenied.
    qint64 beginSession(const User& actor, const SessionRecord& session);
    /// Sets the end time (now), final status and metrics. Owner thread.
    void finishSession(qint64 sessionId, SessionStatus status, const QJsonObject& metrics);
    /// Adds an event that does not come from the engine (e.g. "recording failed: disk full",
    /// "parameter sigma 60 -> 80 by anna"), at session time @p timeS.
    void addSessionNote(qint64 sessionId, double timeS, const QString& kind, const QString& detail);
    std::optional<SessionRecord> session(qint64 id);
    /// A patient's sessions, oldest first (the progress view); patientId 0: training sessions.
    std::vector<SessionRecord> sessions(qint64 patientId);
    /// Every session, newest first, at most @p limit.
    std::vector<SessionRecord> recentSessions(int limit = 200);

    // --- audit ----------------------------------------------------------------------------
    /// Newest first; administrator and engineer may read all, a therapist the entries of
    /// patients/prescriptions/presets. Throws PermissionDenied.
    std::vector<AuditEntry> auditLog(const User& actor, int limit = 1000);
    /// Writes one audit row (inside the caller's transaction, if any): for changes made by
    /// code outside this class, e.g. archiving (SessionArchive.h). Owner thread.
    void recordAudit(const User& actor, const QString& entity, qint64 entityId,
                     const QString& field, const QString& oldValue, const QString& newValue);
    /// The actor as stored now; throws PermissionDenied unless active with at least @p needed
    /// (@p what names the action in the message). Owner thread.
    User verifiedUser(const User& actor, Role needed, const QString& what);

private:
    /// Throws InvalidRecord unless @p planId is a plan of a prescription of @p patientId.
    void requirePlanOfPatient(qint64 planId, qint64 patientId);

    Database& m_db;
};

/// Throws PermissionDenied unless @p actor is active and has at least @p needed; @p what names
/// the action for the message ("changing gains needs the engineer role"). Any thread.
void requireRole(const User& actor, Role needed, const QString& what);

}  // namespace softcpm
