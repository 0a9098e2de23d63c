#include "ui/records/RecordStore.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "ui/records/PasswordHasher.h"
#include "ui/records/Schema.h"
#include "ui/records/TherapyPlan.h"

namespace softcpm {

namespace {

QString nowText() { return toDbTimestamp(QDateTime::currentDateTimeUtc()); }

QString jsonText(const QJsonObject& object) {
    return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

QJsonObject jsonObject(const QString& text) {
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

/// Qt binds a null QString as SQL NULL; the text columns are NOT NULL DEFAULT ''.
QVariant text(const QString& value) {
    return value.isNull() ? QVariant(QString("")) : QVariant(value);
}

QString numberText(double value) { return QString::number(value, 'g', 15); }

QString jsonValueText(const QJsonValue& value) {
    switch (value.type()) {
        case QJsonValue::Double:
            return numberText(value.toDouble());
        case QJsonValue::Bool:
            return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        case QJsonValue::String:
            return value.toString();
        case QJsonValue::Null:
        case QJsonValue::Undefined:
            return QString();
        case QJsonValue::Array:
            return QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
        case QJsonValue::Object:
            return jsonText(value.toObject());
    }
    return QString();
}

// --- validation ---------------------------------------------------------------------------------

void requireLength(const QString& field, const QString& value, int minLength, int maxLength) {
    const auto length = value.size();
    if (length < minLength || length > maxLength) {
        if (minLength > 0) {
            throw InvalidRecord(
                QCoreApplication::translate("softcpm::Records",
                                            "%1 must be %2 to %3 characters long (it has %4).")
                    .arg(field)
                    .arg(minLength)
                    .arg(maxLength)
                    .arg(length));
        }
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 may have at most %2 characters (it has %3).")
                .arg(field)
                .arg(maxLength)
                .arg(length));
    }
}

void requireRange(const QString& field, double value, double low, double high,
                  const QString& unit) {
    if (!std::isfinite(value) || value < low || value > high) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 must be between %2 and %3 %4 (got %5).")
                .arg(field, numberText(low), numberText(high), unit, numberText(value)));
    }
}

void validateLogin(const QString& login) {
    static const QRegularExpression pattern(QStringLiteral("^[A-Za-z0-9._-]{1,64}$"));
    if (!pattern.match(login).hasMatch()) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "Login must be 1 to 64 characters of A-Z, a-z, 0-9, '.', '_' or "
                                "'-' (got \"%1\").")
                                .arg(login.left(80)));
    }
}

void validatePassword(const QString& password) {
    if (password.size() < 8 || password.size() > 1024) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Password must be 8 to 1024 characters long (it has %1).")
                .arg(password.size()));
    }
}

const QStringList& knownJoints() {
    static const QStringList joints{QStringLiteral("knee"),     QStringLiteral("elbow"),
                                    QStringLiteral("ankle"),    QStringLiteral("wrist"),
                                    QStringLiteral("shoulder"), QStringLiteral("hip")};
    return joints;
}

Patient normalised(const Patient& input) {
    Patient p = input;
    p.recordNumber = p.recordNumber.trimmed();
    p.name = p.name.trimmed();
    p.joint = p.joint.trimmed().toLower();
    p.side = p.side.trimmed().toLower();
    requireLength(QCoreApplication::translate("softcpm::Records", "Record number"), p.recordNumber,
                  1, 64);
    requireLength(QCoreApplication::translate("softcpm::Records", "Name"), p.name, 1, 200);
    if (!p.dateOfBirth.isValid() || p.dateOfBirth > QDate::currentDate() ||
        p.dateOfBirth < QDate(1900, 1, 1)) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "Date of birth must be a valid date between 1900-01-01 and today "
                                "(got \"%1\").")
                                .arg(p.dateOfBirth.isValid() ? toDbDate(p.dateOfBirth)
                                                             : QCoreApplication::translate(
                                                                   "softcpm::Records", "invalid")));
    }
    if (!knownJoints().contains(p.joint)) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "Joint must be one of %1 (got \"%2\").")
                .arg(knownJoints().join(QLatin1String(", ")), p.joint.left(40)));
    }
    if (p.side != QLatin1String("left") && p.side != QLatin1String("right")) {
        throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                        "Side must be left or right (got \"%1\").")
                                .arg(p.side.left(40)));
    }
    requireLength(QCoreApplication::translate("softcpm::Records", "Notes"), p.notes, 0, 10000);
    return p;
}

void validatePrescription(const Prescription& p) {
    const QString deg = QStringLiteral("°");
    requireRange(QCoreApplication::translate("softcpm::Records", "Lower limit"), p.lowerDeg, -40.0,
                 40.0, deg);
    requireRange(QCoreApplication::translate("softcpm::Records", "Upper limit"), p.upperDeg, -40.0,
                 40.0, deg);
    if (p.upperDeg < p.lowerDeg + 5.0) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "Upper limit must be at least 5 ° above the lower limit (lower %1 "
                                "°, upper %2 °).")
                                .arg(numberText(p.lowerDeg), numberText(p.upperDeg)));
    }
    requireRange(QCoreApplication::translate("softcpm::Records", "Maximum speed"),
                 p.maxSpeedDegPerS, 0.5, 60.0, QStringLiteral("°/s"));
    requireRange(QCoreApplication::translate("softcpm::Records", "Session time"), p.sessionMinutes,
                 1.0, 600.0, QCoreApplication::translate("softcpm::Records", "minutes"));
    if (!p.validFrom.isValid()) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "Valid from must be a valid date."));
    }
    requireLength(QCoreApplication::translate("softcpm::Records", "Notes"), p.notes, 0, 10000);
}

// --- rows ---------------------------------------------------------------------------------------

const char* const kUserColumns = "id, login, full_name, role, active";

User userFromRow(const QSqlQuery& q) {
    User u;
    u.id = q.value(0).toLongLong();
    u.login = q.value(1).toString();
    u.fullName = q.value(2).toString();
    u.role = roleFromName(q.value(3).toString()).value_or(Role::Therapist);
    u.active = q.value(4).toInt() != 0;
    return u;
}

const char* const kPatientColumns = "id, record_number, name, date_of_birth, joint, side, notes";

Patient patientFromRow(const QSqlQuery& q) {
    Patient p;
    p.id = q.value(0).toLongLong();
    p.recordNumber = q.value(1).toString();
    p.name = q.value(2).toString();
    p.dateOfBirth = fromDbDate(q.value(3).toString());
    p.joint = q.value(4).toString();
    p.side = q.value(5).toString();
    p.notes = q.value(6).toString();
    return p;
}

const char* const kPrescriptionColumns =
    "id, patient_id, lower_deg, upper_deg, max_speed_deg_per_s, session_minutes, valid_from,"
    " notes, created_by, created_at";

Prescription prescriptionFromRow(const QSqlQuery& q) {
    Prescription p;
    p.id = q.value(0).toLongLong();
    p.patientId = q.value(1).toLongLong();
    p.lowerDeg = q.value(2).toDouble();
    p.upperDeg = q.value(3).toDouble();
    p.maxSpeedDegPerS = q.value(4).toDouble();
    p.sessionMinutes = q.value(5).toDouble();
    p.validFrom = fromDbDate(q.value(6).toString());
    p.notes = q.value(7).toString();
    p.createdBy = q.value(8).toLongLong();
    p.createdAt = fromDbTimestamp(q.value(9).toString());
    return p;
}

const char* const kSessionColumns =
    "id, patient_id, user_id, device, simulation, station, cpm_settings_json, controller_kind,"
    " gains_json, gain_set_name, calibration_json, program_version, started_at, ended_at, status,"
    " metrics_json, sample_count, plan_json";

SessionRecord sessionFromRow(const QSqlQuery& q) {
    SessionRecord s;
    s.id = q.value(0).toLongLong();
    s.patientId = q.value(1).isNull() ? 0 : q.value(1).toLongLong();
    s.userId = q.value(2).toLongLong();
    s.device = q.value(3).toString();
    s.simulation = q.value(4).toInt() != 0;
    s.station = q.value(5).toString();
    s.cpmSettings = jsonObject(q.value(6).toString());
    s.controllerKind = q.value(7).toString();
    s.gains = jsonObject(q.value(8).toString());
    s.gainSetName = q.value(9).toString();
    s.calibration = jsonObject(q.value(10).toString());
    s.programVersion = q.value(11).toString();
    s.startedAt = fromDbTimestamp(q.value(12).toString());
    s.endedAt = q.value(13).isNull() ? QDateTime() : fromDbTimestamp(q.value(13).toString());
    s.status = sessionStatusFromName(q.value(14).toString()).value_or(SessionStatus::Running);
    s.metrics = jsonObject(q.value(15).toString());
    s.sampleCount = q.value(16).toLongLong();
    s.planStep = SessionPlanStep::fromJson(jsonObject(q.value(17).toString()));
    return s;
}

const char* const kPlanColumns =
    "id, prescription_id, start_lower_deg, start_upper_deg, start_speed_deg_per_s,"
    " goal_lower_deg, goal_upper_deg, goal_speed_deg_per_s, range_step_deg,"
    " speed_step_deg_per_s, hold_on_reverse_on_load, hold_on_patient_stop, hold_on_incomplete,"
    " created_by, created_at";

TherapyPlan planFromRow(const QSqlQuery& q) {
    TherapyPlan p;
    p.id = q.value(0).toLongLong();
    p.prescriptionId = q.value(1).toLongLong();
    p.startLowerDeg = q.value(2).toDouble();
    p.startUpperDeg = q.value(3).toDouble();
    p.startSpeedDegPerS = q.value(4).toDouble();
    p.goalLowerDeg = q.value(5).toDouble();
    p.goalUpperDeg = q.value(6).toDouble();
    p.goalSpeedDegPerS = q.value(7).toDouble();
    p.rangeStepDeg = q.value(8).toDouble();
    p.speedStepDegPerS = q.value(9).toDouble();
    p.holdOnReverseOnLoad = q.value(10).toInt() != 0;
    p.holdOnPatientStop = q.value(11).toInt() != 0;
    p.holdOnIncomplete = q.value(12).toInt() != 0;
    p.createdBy = q.value(13).toLongLong();
    p.createdAt = fromDbTimestamp(q.value(14).toString());
    return p;
}

/// The plan's values by column name, for binding and for the audit rows.
std::vector<std::pair<QString, QString>> planFields(const TherapyPlan& p) {
    auto flag = [](bool b) { return b ? QStringLiteral("true") : QStringLiteral("false"); };
    return {
        {QStringLiteral("start_lower_deg"), numberText(p.startLowerDeg)},
        {QStringLiteral("start_upper_deg"), numberText(p.startUpperDeg)},
        {QStringLiteral("start_speed_deg_per_s"), numberText(p.startSpeedDegPerS)},
        {QStringLiteral("goal_lower_deg"), numberText(p.goalLowerDeg)},
        {QStringLiteral("goal_upper_deg"), numberText(p.goalUpperDeg)},
        {QStringLiteral("goal_speed_deg_per_s"), numberText(p.goalSpeedDegPerS)},
        {QStringLiteral("range_step_deg"), numberText(p.rangeStepDeg)},
        {QStringLiteral("speed_step_deg_per_s"), numberText(p.speedStepDegPerS)},
        {QStringLiteral("hold_on_reverse_on_load"), flag(p.holdOnReverseOnLoad)},
        {QStringLiteral("hold_on_patient_stop"), flag(p.holdOnPatientStop)},
        {QStringLiteral("hold_on_incomplete"), flag(p.holdOnIncomplete)},
    };
}

/// Binds the columns of planFields(), in its order.
void bindPlanValues(QSqlQuery& query, const TherapyPlan& p) {
    for (double value : {p.startLowerDeg, p.startUpperDeg, p.startSpeedDegPerS, p.goalLowerDeg,
                         p.goalUpperDeg, p.goalSpeedDegPerS, p.rangeStepDeg, p.speedStepDegPerS}) {
        query.addBindValue(value);
    }
    for (bool flag : {p.holdOnReverseOnLoad, p.holdOnPatientStop, p.holdOnIncomplete}) {
        query.addBindValue(flag ? 1 : 0);
    }
}

/// Runs a prepared SELECT with @p binds and maps each row.
template <typename T, typename Map>
std::vector<T> selectAll(Database& db, const QString& sql, const QVariantList& binds, Map map,
                         const QString& what) {
    QSqlQuery query = prepareSql(db.sql(), sql, what);
    for (const QVariant& value : binds) query.addBindValue(value);
    execPrepared(query, what);
    std::vector<T> rows;
    while (query.next()) rows.push_back(map(query));
    query.finish();
    return rows;
}

template <typename T, typename Map>
std::optional<T> selectOne(Database& db, const QString& sql, const QVariantList& binds, Map map,
                           const QString& what) {
    auto rows = selectAll<T>(db, sql, binds, map, what);
    if (rows.empty()) return std::nullopt;
    return rows.front();
}

void audit(Database& db, const User& actor, const QString& entity, qint64 entityId,
           const QString& field, const QString& oldValue, const QString& newValue) {
    const QString what = QCoreApplication::translate("softcpm::Records", "writing the audit log");
    QSqlQuery query = prepareSql(db.sql(),
                                 QStringLiteral("INSERT INTO audit_log (at, user_id, login, entity,"
                                                " entity_id, field, old_value, new_value)"
                                                " VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
                                 what);
    query.addBindValue(nowText());
    query.addBindValue(actor.id > 0 ? QVariant(actor.id) : sqlNull());
    query.addBindValue(text(actor.login));
    query.addBindValue(entity);
    query.addBindValue(entityId);
    query.addBindValue(text(field));
    query.addBindValue(text(oldValue));
    query.addBindValue(text(newValue));
    execPrepared(query, what);
    query.finish();
}

std::optional<User> loadUser(Database& db, qint64 id) {
    return selectOne<User>(
        db, QStringLiteral("SELECT %1 FROM users WHERE id = ?").arg(QLatin1String(kUserColumns)),
        {id}, userFromRow, QCoreApplication::translate("softcpm::Records", "reading users"));
}

/// The user with @p id; InvalidRecord when there is none.
User existingUser(Database& db, qint64 id) {
    std::optional<User> user = loadUser(db, id);
    if (!user) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no user with id %1.")
                .arg(id));
    }
    return *user;
}

/// The actor as the database knows it now (role and active flag), so a stale or forged User
/// value cannot do more than the stored account allows.
User verifiedActor(Database& db, const User& actor, Role needed, const QString& what) {
    std::optional<User> stored = actor.id > 0 ? loadUser(db, actor.id) : std::nullopt;
    if (!stored || stored->login != actor.login) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 needs a signed-in user (\"%2\" is not a known user).")
                .arg(what, actor.login.left(64)));
    }
    requireRole(*stored, needed, what);
    return *stored;
}

int activeAdministratorCount(Database& db) {
    QSqlQuery query = execSql(db.sql(),
                              QStringLiteral("SELECT count(*) FROM users WHERE role ="
                                             " 'administrator' AND active = 1"),
                              QCoreApplication::translate("softcpm::Records", "reading users"));
    const int count = query.next() ? query.value(0).toInt() : 0;
    query.finish();
    return count;
}

bool exists(Database& db, const QString& sql, const QVariantList& binds) {
    return selectOne<bool>(
               db, sql, binds, [](const QSqlQuery&) { return true; },
               QCoreApplication::translate("softcpm::Records", "reading the records"))
        .has_value();
}

void requirePatient(Database& db, qint64 patientId) {
    if (patientId <= 0 ||
        !exists(db, QStringLiteral("SELECT 1 FROM patients WHERE id = ?"), {patientId})) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no patient with id %1.")
                .arg(patientId));
    }
}

qint64 insertUser(Database& db, const QString& login, const QString& fullName, Role role,
                  const QString& passwordHash) {
    const QString what = QCoreApplication::translate("softcpm::Records", "saving the user");
    QSqlQuery query =
        prepareSql(db.sql(),
                   QStringLiteral("INSERT INTO users (login, full_name, role, password_hash,"
                                  " active, created_at) VALUES (?, ?, ?, ?, 1, ?)") +
                       returningId(db.isPostgres()),
                   what);
    query.addBindValue(login);
    query.addBindValue(fullName);
    query.addBindValue(roleName(role));
    query.addBindValue(passwordHash);
    query.addBindValue(nowText());
    return execInsert(query, db.isPostgres(), what);
}

void auditNewUser(Database& db, const User& actor, const User& user) {
    audit(db, actor, QStringLiteral("user"), user.id, QStringLiteral("login"), {}, user.login);
    audit(db, actor, QStringLiteral("user"), user.id, QStringLiteral("full_name"), {},
          user.fullName);
    audit(db, actor, QStringLiteral("user"), user.id, QStringLiteral("role"), {},
          roleName(user.role));
    audit(db, actor, QStringLiteral("user"), user.id, QStringLiteral("active"), {},
          QStringLiteral("true"));
}

QString boolText(bool value) { return value ? QStringLiteral("true") : QStringLiteral("false"); }

}  // namespace

void requireRole(const User& actor, Role needed, const QString& what) {
    if (!actor.active) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 needs an active user; %2 is deactivated.")
                .arg(what, actor.login));
    }
    if (static_cast<int>(actor.role) < static_cast<int>(needed)) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records", "%1 needs the %2 role (%3 is %4).")
                .arg(what, roleName(needed), actor.login, roleName(actor.role)));
    }
}

RecordStore::RecordStore(Database& db) : m_db(db) {}

// --- users ------------------------------------------------------------------------------------

bool RecordStore::hasUsers() {
    return exists(m_db, QStringLiteral("SELECT 1 FROM users LIMIT 1"), {});
}

User RecordStore::createFirstAdministrator(const QString& login, const QString& fullName,
                                           const QString& password) {
    User user;
    user.login = login.trimmed();
    user.fullName = fullName.trimmed();
    user.role = Role::Administrator;
    validateLogin(user.login);
    requireLength(QCoreApplication::translate("softcpm::Records", "Full name"), user.fullName, 1,
                  200);
    validatePassword(password);
    const QString hash = PasswordHasher::hash(password);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "creating the administrator"));
    if (hasUsers()) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records",
                                        "The first administrator exists already; further users are "
                                        "created by an administrator."));
    }
    user.id = insertUser(m_db, user.login, user.fullName, user.role, hash);
    auditNewUser(m_db, user, user);
    transaction.commit();
    return user;
}

namespace {

/// The login name as counted and audited: what was typed, trimmed, cut to the longest valid
/// login so that a huge input is not stored.
QString attemptedLogin(const QString& login) { return login.trimmed().left(64); }

struct FailureRow {
    int failures = 0;
    qint64 nextAttemptMs = 0;
};

std::optional<FailureRow> failureRow(Database& db, const QString& login) {
    return selectOne<FailureRow>(
        db, QStringLiteral("SELECT failures, next_attempt_ms FROM login_failures WHERE login = ?"),
        {login},
        [](const QSqlQuery& q) {
            return FailureRow{q.value(0).toInt(), q.value(1).toLongLong()};
        },
        QCoreApplication::translate("softcpm::Records", "reading failed sign-ins"));
}

void deleteFailureRow(Database& db, const QString& login, const QString& what) {
    QSqlQuery reset =
        prepareSql(db.sql(), QStringLiteral("DELETE FROM login_failures WHERE login = ?"), what);
    reset.addBindValue(login);
    execPrepared(reset, what);
    reset.finish();
}

/// The audit row of a sign-in event: the acting "user" is the login tried (with its id when
/// such a user exists).
void auditLogin(Database& db, qint64 userId, const QString& login, const QString& field,
                const QString& oldValue, const QString& newValue) {
    User who;
    who.id = userId;
    who.login = login;
    audit(db, who, QStringLiteral("login"), userId, field, oldValue, newValue);
}

}  // namespace

qint64 RecordStore::loginDelayMs(int failures) {
    if (failures < kLoginFailuresBeforeDelay) return 0;
    const int doublings = std::min(failures - kLoginFailuresBeforeDelay, 15);
    return std::min<qint64>(kMaxLoginDelayMs, qint64{1000} << doublings);
}

std::optional<User> RecordStore::authenticate(const QString& login, const QString& password) {
    const QString what = QCoreApplication::translate("softcpm::Records", "signing in");
    const QString key = attemptedLogin(login);
    const QString station = Database::stationName();

    // A throttled login: take this attempt only when its wait is over, and claim the slot in
    // the same statement (as if the attempt fails), so that parallel processes cannot try at
    // once. A stored time further ahead than the longest wait (another station's clock) counts
    // as over.
    if (const std::optional<FailureRow> row = failureRow(m_db, key);
        row && row->failures >= kLoginFailuresBeforeDelay) {
        const qint64 now = QDateTime::currentMSecsSinceEpoch();
        QSqlQuery claim = prepareSql(
            m_db.sql(),
            QStringLiteral("UPDATE login_failures SET next_attempt_ms = ? WHERE login = ? AND"
                           " (next_attempt_ms <= ? OR next_attempt_ms > ?)"),
            what);
        claim.addBindValue(now + loginDelayMs(row->failures + 1));
        claim.addBindValue(key);
        claim.addBindValue(now);
        claim.addBindValue(now + kMaxLoginDelayMs);
        execPrepared(claim, what);
        const bool claimed = claim.numRowsAffected() > 0;
        claim.finish();
        if (!claimed) {
            const qint64 waitMs = std::clamp<qint64>(row->nextAttemptMs - now, 1, kMaxLoginDelayMs);
            auditLogin(
                m_db, 0, key, QStringLiteral("refused_waiting"), {},
                QStringLiteral("%1 failures in a row; station %2").arg(row->failures).arg(station));
            throw LoginThrottled(
                QCoreApplication::translate("softcpm::Records",
                                            "%n failed sign-in(s) in a row for \"%1\": the next "
                                            "attempt is taken in %2 s.",
                                            nullptr, row->failures)
                    .arg(key)
                    .arg((waitMs + 999) / 1000),
                waitMs);
        }
    }

    QSqlQuery query =
        prepareSql(m_db.sql(),
                   QStringLiteral("SELECT %1, password_hash FROM users WHERE login = ?")
                       .arg(QLatin1String(kUserColumns)),
                   what);
    query.addBindValue(login.trimmed());
    execPrepared(query, what);
    std::optional<User> user;
    QString stored;
    if (query.next()) {
        user = userFromRow(query);
        stored = query.value(5).toString();
    }
    query.finish();
    bool matches = false;
    if (user) {
        matches = PasswordHasher::verify(password, stored);
    } else {
        PasswordHasher::burnVerifyTime(password);
    }
    const qint64 userId = user ? user->id : 0;

    if (!matches || !user->active) {
        SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
        const std::optional<FailureRow> row = failureRow(m_db, key);
        const int failures = (row ? row->failures : 0) + 1;
        const qint64 delay = loginDelayMs(failures);
        const qint64 next = delay > 0 ? QDateTime::currentMSecsSinceEpoch() + delay : 0;
        QSqlQuery count = prepareSql(
            m_db.sql(),
            row ? QStringLiteral("UPDATE login_failures SET failures = ?, last_failure_at = ?,"
                                 " station = ?, next_attempt_ms = ? WHERE login = ?")
                : QStringLiteral("INSERT INTO login_failures (failures, last_failure_at, station,"
                                 " next_attempt_ms, login) VALUES (?, ?, ?, ?, ?)"),
            what);
        count.addBindValue(failures);
        count.addBindValue(nowText());
        count.addBindValue(station);
        count.addBindValue(next);
        count.addBindValue(key);
        execPrepared(count, what);
        count.finish();
        auditLogin(m_db, userId, key, QStringLiteral("failed"), {},
                   QStringLiteral("failure %1 in a row; station %2").arg(failures).arg(station));
        transaction.commit();
        return std::nullopt;
    }

    const bool upgrade = PasswordHasher::needsUpgrade(stored);
    // Slow: before the transaction, so that no write lock is held during the PBKDF2.
    const QString upgraded = upgrade ? PasswordHasher::hash(password) : QString();
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    if (const std::optional<FailureRow> row = failureRow(m_db, key)) {
        deleteFailureRow(m_db, key, what);
        auditLogin(m_db, userId, key, QStringLiteral("failures_reset"),
                   QStringLiteral("%1 failures in a row").arg(row->failures),
                   QStringLiteral("signed in; station %1").arg(station));
    }
    if (upgrade) {
        // Only if no one changed the password meanwhile.
        QSqlQuery update = prepareSql(
            m_db.sql(),
            QStringLiteral("UPDATE users SET password_hash = ? WHERE id = ? AND password_hash = ?"),
            what);
        update.addBindValue(upgraded);
        update.addBindValue(userId);
        update.addBindValue(stored);
        execPrepared(update, what);
        const bool changed = update.numRowsAffected() > 0;
        update.finish();
        if (changed) {
            auditLogin(m_db, userId, key, QStringLiteral("password_hash_iterations"),
                       QString::number(PasswordHasher::storedIterations(stored)),
                       QString::number(PasswordHasher::storedIterations(upgraded)));
        }
    }
    transaction.commit();
    return user;
}

std::vector<LoginFailures> RecordStore::loginFailures(const User& actor) {
    verifiedActor(m_db, actor, Role::Administrator,
                  QCoreApplication::translate("softcpm::Records", "Reading failed sign-ins"));
    const QString what = QCoreApplication::translate("softcpm::Records", "reading failed sign-ins");
    QSqlQuery query = execSql(m_db.sql(),
                              QStringLiteral("SELECT login, failures, last_failure_at, station,"
                                             " next_attempt_ms FROM login_failures"
                                             " ORDER BY last_failure_at DESC, login"),
                              what);
    std::vector<LoginFailures> out;
    while (query.next()) {
        LoginFailures f;
        f.login = query.value(0).toString();
        f.failures = query.value(1).toInt();
        f.lastFailure = fromDbTimestamp(query.value(2).toString());
        f.station = query.value(3).toString();
        const qint64 next = query.value(4).toLongLong();
        if (next > 0) f.nextAttempt = QDateTime::fromMSecsSinceEpoch(next, Qt::UTC);
        out.push_back(f);
    }
    query.finish();
    return out;
}

void RecordStore::clearLoginFailures(const User& actor, const QString& login) {
    const User admin =
        verifiedActor(m_db, actor, Role::Administrator,
                      QCoreApplication::translate("softcpm::Records", "Clearing failed sign-ins"));
    const QString what =
        QCoreApplication::translate("softcpm::Records", "clearing failed sign-ins");
    const QString key = attemptedLogin(login);
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    const std::optional<FailureRow> row = failureRow(m_db, key);
    if (!row) {
        throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                        "\"%1\" has no failed sign-ins on record.")
                                .arg(key));
    }
    deleteFailureRow(m_db, key, what);
    const std::optional<qint64> userId = selectOne<qint64>(
        m_db, QStringLiteral("SELECT id FROM users WHERE login = ?"), {key},
        [](const QSqlQuery& q) { return q.value(0).toLongLong(); }, what);
    audit(m_db, admin, QStringLiteral("login"), userId.value_or(0), QStringLiteral("unlocked"),
          QStringLiteral("%1 failures in a row (%2)").arg(row->failures).arg(key),
          QStringLiteral("0"));
    transaction.commit();
}

User RecordStore::createUser(const User& actor, const QString& login, const QString& fullName,
                             Role role, const QString& password) {
    const User admin =
        verifiedActor(m_db, actor, Role::Administrator,
                      QCoreApplication::translate("softcpm::Records", "Creating users"));
    User user;
    user.login = login.trimmed();
    user.fullName = fullName.trimmed();
    user.role = role;
    validateLogin(user.login);
    requireLength(QCoreApplication::translate("softcpm::Records", "Full name"), user.fullName, 1,
                  200);
    validatePassword(password);
    const QString hash = PasswordHasher::hash(password);  // slow: before taking the write lock
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "creating the user"));
    if (exists(m_db, QStringLiteral("SELECT 1 FROM users WHERE login = ?"), {user.login})) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Login \"%1\" is taken already; choose another.")
                .arg(user.login));
    }
    user.id = insertUser(m_db, user.login, user.fullName, user.role, hash);
    auditNewUser(m_db, admin, user);
    transaction.commit();
    return user;
}

void RecordStore::setUserRole(const User& actor, qint64 userId, Role role) {
    const User admin =
        verifiedActor(m_db, actor, Role::Administrator,
                      QCoreApplication::translate("softcpm::Records", "Changing user roles"));
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "changing the user's role"));
    const std::optional<User> target = existingUser(m_db, userId);
    if (target->role == role) {
        transaction.commit();
        return;
    }
    if (target->role == Role::Administrator && target->active &&
        activeAdministratorCount(m_db) <= 1) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 is the last active administrator; make another user "
                                        "administrator first.")
                .arg(target->login));
    }
    const QString what =
        QCoreApplication::translate("softcpm::Records", "changing the user's role");
    QSqlQuery query =
        prepareSql(m_db.sql(), QStringLiteral("UPDATE users SET role = ? WHERE id = ?"), what);
    query.addBindValue(roleName(role));
    query.addBindValue(userId);
    execPrepared(query, what);
    query.finish();
    audit(m_db, admin, QStringLiteral("user"), userId, QStringLiteral("role"),
          roleName(target->role), roleName(role));
    transaction.commit();
}

void RecordStore::setUserActive(const User& actor, qint64 userId, bool active) {
    const User admin = verifiedActor(m_db, actor, Role::Administrator,
                                     QCoreApplication::translate("softcpm::Records",
                                                                 "Activating or "
                                                                 "deactivating users"));
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "changing the user's state"));
    const std::optional<User> target = existingUser(m_db, userId);
    if (target->active == active) {
        transaction.commit();
        return;
    }
    if (!active && target->role == Role::Administrator && activeAdministratorCount(m_db) <= 1) {
        throw PermissionDenied(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 is the last active administrator and cannot be "
                                        "deactivated; make another user administrator first.")
                .arg(target->login));
    }
    const QString what =
        QCoreApplication::translate("softcpm::Records", "changing the user's state");
    QSqlQuery query =
        prepareSql(m_db.sql(), QStringLiteral("UPDATE users SET active = ? WHERE id = ?"), what);
    query.addBindValue(active ? 1 : 0);
    query.addBindValue(userId);
    execPrepared(query, what);
    query.finish();
    audit(m_db, admin, QStringLiteral("user"), userId, QStringLiteral("active"),
          boolText(target->active), boolText(active));
    transaction.commit();
}

void RecordStore::setPassword(const User& actor, qint64 userId, const QString& newPassword) {
    const bool self = actor.id == userId;
    const User verified = verifiedActor(
        m_db, actor, self ? Role::Therapist : Role::Administrator,
        self ? QCoreApplication::translate("softcpm::Records", "Changing your password")
             : QCoreApplication::translate("softcpm::Records", "Changing another user's password"));
    validatePassword(newPassword);
    const QString hash = PasswordHasher::hash(newPassword);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "changing the password"));
    existingUser(m_db, userId);
    const QString what = QCoreApplication::translate("softcpm::Records", "changing the password");
    QSqlQuery query = prepareSql(
        m_db.sql(), QStringLiteral("UPDATE users SET password_hash = ? WHERE id = ?"), what);
    query.addBindValue(hash);
    query.addBindValue(userId);
    execPrepared(query, what);
    query.finish();
    // The audit says that it changed, never the value.
    audit(m_db, verified, QStringLiteral("user"), userId, QStringLiteral("password"), {},
          QStringLiteral("(changed)"));
    transaction.commit();
}

std::vector<User> RecordStore::users() {
    return selectAll<User>(
        m_db,
        QStringLiteral("SELECT %1 FROM users ORDER BY login").arg(QLatin1String(kUserColumns)), {},
        userFromRow, QCoreApplication::translate("softcpm::Records", "reading users"));
}

std::optional<User> RecordStore::user(qint64 id) { return loadUser(m_db, id); }

// --- patients -----------------------------------------------------------------------------------

qint64 RecordStore::addPatient(const User& actor, const Patient& input) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Adding patients"));
    const Patient p = normalised(input);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "adding the patient"));
    if (exists(m_db, QStringLiteral("SELECT 1 FROM patients WHERE record_number = ?"),
               {p.recordNumber})) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Record number \"%1\" belongs to another patient already.")
                .arg(p.recordNumber));
    }
    const QString what = QCoreApplication::translate("softcpm::Records", "adding the patient");
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral("INSERT INTO patients (record_number, name, date_of_birth, joint, side,"
                       " notes, created_by, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)") +
            returningId(m_db.isPostgres()),
        what);
    query.addBindValue(p.recordNumber);
    query.addBindValue(p.name);
    query.addBindValue(toDbDate(p.dateOfBirth));
    query.addBindValue(p.joint);
    query.addBindValue(p.side);
    query.addBindValue(text(p.notes));
    query.addBindValue(verified.id);
    query.addBindValue(nowText());
    const qint64 id = execInsert(query, m_db.isPostgres(), what);
    const QString entity = QStringLiteral("patient");
    audit(m_db, verified, entity, id, QStringLiteral("record_number"), {}, p.recordNumber);
    audit(m_db, verified, entity, id, QStringLiteral("name"), {}, p.name);
    audit(m_db, verified, entity, id, QStringLiteral("date_of_birth"), {}, toDbDate(p.dateOfBirth));
    audit(m_db, verified, entity, id, QStringLiteral("joint"), {}, p.joint);
    audit(m_db, verified, entity, id, QStringLiteral("side"), {}, p.side);
    if (!p.notes.isEmpty()) audit(m_db, verified, entity, id, QStringLiteral("notes"), {}, p.notes);
    transaction.commit();
    return id;
}

void RecordStore::updatePatient(const User& actor, const Patient& input) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Changing patients"));
    const Patient p = normalised(input);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "changing the patient"));
    const std::optional<Patient> old = patient(p.id);
    if (!old)
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no patient with id %1.")
                .arg(p.id));
    if (exists(m_db, QStringLiteral("SELECT 1 FROM patients WHERE record_number = ? AND id <> ?"),
               {p.recordNumber, p.id})) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Record number \"%1\" belongs to another patient already.")
                .arg(p.recordNumber));
    }
    const QString what = QCoreApplication::translate("softcpm::Records", "changing the patient");
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral("UPDATE patients SET record_number = ?, name = ?, date_of_birth = ?,"
                       " joint = ?, side = ?, notes = ? WHERE id = ?"),
        what);
    query.addBindValue(p.recordNumber);
    query.addBindValue(p.name);
    query.addBindValue(toDbDate(p.dateOfBirth));
    query.addBindValue(p.joint);
    query.addBindValue(p.side);
    query.addBindValue(text(p.notes));
    query.addBindValue(p.id);
    execPrepared(query, what);
    query.finish();
    const QString entity = QStringLiteral("patient");
    auto changed = [&](const char* field, const QString& before, const QString& after) {
        if (before != after) {
            audit(m_db, verified, entity, p.id, QLatin1String(field), before, after);
        }
    };
    changed("record_number", old->recordNumber, p.recordNumber);
    changed("name", old->name, p.name);
    changed("date_of_birth", toDbDate(old->dateOfBirth), toDbDate(p.dateOfBirth));
    changed("joint", old->joint, p.joint);
    changed("side", old->side, p.side);
    changed("notes", old->notes, p.notes);
    transaction.commit();
}

std::vector<Patient> RecordStore::patients(const QString& filter) {
    std::vector<Patient> all = selectAll<Patient>(
        m_db, QStringLiteral("SELECT %1 FROM patients").arg(QLatin1String(kPatientColumns)), {},
        patientFromRow, QCoreApplication::translate("softcpm::Records", "reading patients"));
    // Filtered and sorted here rather than in SQL: Unicode-aware and identical on both engines.
    const QString needle = filter.trimmed();
    if (!needle.isEmpty()) {
        std::erase_if(all, [&](const Patient& p) {
            return !p.recordNumber.contains(needle, Qt::CaseInsensitive) &&
                   !p.name.contains(needle, Qt::CaseInsensitive);
        });
    }
    std::stable_sort(all.begin(), all.end(), [](const Patient& a, const Patient& b) {
        const int byName = a.name.compare(b.name, Qt::CaseInsensitive);
        return byName != 0 ? byName < 0 : a.id < b.id;
    });
    return all;
}

std::optional<Patient> RecordStore::patient(qint64 id) {
    return selectOne<Patient>(
        m_db,
        QStringLiteral("SELECT %1 FROM patients WHERE id = ?").arg(QLatin1String(kPatientColumns)),
        {id}, patientFromRow, QCoreApplication::translate("softcpm::Records", "reading patients"));
}

std::optional<Patient> RecordStore::patientByRecordNumber(const QString& recordNumber) {
    return selectOne<Patient>(m_db,
                              QStringLiteral("SELECT %1 FROM patients WHERE record_number = ?")
                                  .arg(QLatin1String(kPatientColumns)),
                              {recordNumber.trimmed()}, patientFromRow,
                              QCoreApplication::translate("softcpm::Records", "reading patients"));
}

// --- prescriptions ------------------------------------------------------------------------------

qint64 RecordStore::addPrescription(const User& actor, const Prescription& p) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Adding prescriptions"));
    validatePrescription(p);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "adding the prescription"));
    requirePatient(m_db, p.patientId);
    const QString what = QCoreApplication::translate("softcpm::Records", "adding the prescription");
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral("INSERT INTO prescriptions (patient_id, lower_deg, upper_deg,"
                       " max_speed_deg_per_s, session_minutes, valid_from, notes, created_by,"
                       " created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)") +
            returningId(m_db.isPostgres()),
        what);
    query.addBindValue(p.patientId);
    query.addBindValue(p.lowerDeg);
    query.addBindValue(p.upperDeg);
    query.addBindValue(p.maxSpeedDegPerS);
    query.addBindValue(p.sessionMinutes);
    query.addBindValue(toDbDate(p.validFrom));
    query.addBindValue(text(p.notes));
    query.addBindValue(verified.id);
    query.addBindValue(nowText());
    const qint64 id = execInsert(query, m_db.isPostgres(), what);
    const QString entity = QStringLiteral("prescription");
    audit(m_db, verified, entity, id, QStringLiteral("patient_id"), {},
          QString::number(p.patientId));
    audit(m_db, verified, entity, id, QStringLiteral("lower_deg"), {}, numberText(p.lowerDeg));
    audit(m_db, verified, entity, id, QStringLiteral("upper_deg"), {}, numberText(p.upperDeg));
    audit(m_db, verified, entity, id, QStringLiteral("max_speed_deg_per_s"), {},
          numberText(p.maxSpeedDegPerS));
    audit(m_db, verified, entity, id, QStringLiteral("session_minutes"), {},
          numberText(p.sessionMinutes));
    audit(m_db, verified, entity, id, QStringLiteral("valid_from"), {}, toDbDate(p.validFrom));
    if (!p.notes.isEmpty()) audit(m_db, verified, entity, id, QStringLiteral("notes"), {}, p.notes);
    transaction.commit();
    return id;
}

std::optional<Prescription> RecordStore::currentPrescription(qint64 patientId) {
    return selectOne<Prescription>(
        m_db,
        QStringLiteral("SELECT %1 FROM prescriptions WHERE patient_id = ? AND valid_from <= ?"
                       " ORDER BY valid_from DESC, id DESC LIMIT 1")
            .arg(QLatin1String(kPrescriptionColumns)),
        {patientId, toDbDate(QDate::currentDate())}, prescriptionFromRow,
        QCoreApplication::translate("softcpm::Records", "reading prescriptions"));
}

std::vector<Prescription> RecordStore::prescriptions(qint64 patientId) {
    return selectAll<Prescription>(
        m_db,
        QStringLiteral("SELECT %1 FROM prescriptions WHERE patient_id = ?"
                       " ORDER BY valid_from DESC, id DESC")
            .arg(QLatin1String(kPrescriptionColumns)),
        {patientId}, prescriptionFromRow,
        QCoreApplication::translate("softcpm::Records", "reading prescriptions"));
}

std::optional<Prescription> RecordStore::prescription(qint64 id) {
    return selectOne<Prescription>(
        m_db,
        QStringLiteral("SELECT %1 FROM prescriptions WHERE id = ?")
            .arg(QLatin1String(kPrescriptionColumns)),
        {id}, prescriptionFromRow,
        QCoreApplication::translate("softcpm::Records", "reading prescriptions"));
}

// --- therapy plans ------------------------------------------------------------------------------

qint64 RecordStore::setTherapyPlan(const User& actor, const TherapyPlan& plan) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Setting therapy plans"));
    const QString what =
        QCoreApplication::translate("softcpm::Records", "setting the therapy plan");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    const std::optional<Prescription> rx = prescription(plan.prescriptionId);
    if (!rx) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no prescription with id %1.")
                .arg(plan.prescriptionId));
    }
    validateTherapyPlan(plan, *rx);  // nothing is written when it leaves the prescription
    const std::optional<TherapyPlan> existing = therapyPlan(plan.prescriptionId);
    const auto fields = planFields(plan);
    qint64 id = 0;
    if (existing) {
        id = existing->id;
        QStringList assignments;
        for (const auto& field : fields) assignments << field.first + QStringLiteral(" = ?");
        QSqlQuery query = prepareSql(m_db.sql(),
                                     QStringLiteral("UPDATE therapy_plans SET %1 WHERE id = ?")
                                         .arg(assignments.join(QLatin1String(", "))),
                                     what);
        bindPlanValues(query, plan);
        query.addBindValue(id);
        execPrepared(query, what);
        query.finish();
        const auto before = planFields(*existing);
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (before[i].second != fields[i].second) {
                audit(m_db, verified, QStringLiteral("plan"), id, fields[i].first, before[i].second,
                      fields[i].second);
            }
        }
    } else {
        QStringList columns{QStringLiteral("prescription_id")};
        for (const auto& field : fields) columns << field.first;
        columns << QStringLiteral("created_by") << QStringLiteral("created_at");
        QStringList marks;
        for (int i = 0; i < columns.size(); ++i) marks << QStringLiteral("?");
        QSqlQuery query = prepareSql(
            m_db.sql(),
            QStringLiteral("INSERT INTO therapy_plans (%1) VALUES (%2)")
                    .arg(columns.join(QLatin1String(", ")), marks.join(QLatin1String(", "))) +
                returningId(m_db.isPostgres()),
            what);
        query.addBindValue(plan.prescriptionId);
        bindPlanValues(query, plan);
        query.addBindValue(verified.id);
        query.addBindValue(nowText());
        id = execInsert(query, m_db.isPostgres(), what);
        audit(m_db, verified, QStringLiteral("plan"), id, QStringLiteral("prescription_id"), {},
              QString::number(plan.prescriptionId));
        for (const auto& field : fields) {
            audit(m_db, verified, QStringLiteral("plan"), id, field.first, {}, field.second);
        }
    }
    transaction.commit();
    return id;
}

std::optional<TherapyPlan> RecordStore::therapyPlan(qint64 prescriptionId) {
    return selectOne<TherapyPlan>(
        m_db,
        QStringLiteral("SELECT %1 FROM therapy_plans WHERE prescription_id = ?")
            .arg(QLatin1String(kPlanColumns)),
        {prescriptionId}, planFromRow,
        QCoreApplication::translate("softcpm::Records", "reading therapy plans"));
}

std::optional<TherapyPlan> RecordStore::therapyPlanById(qint64 planId) {
    return selectOne<TherapyPlan>(
        m_db,
        QStringLiteral("SELECT %1 FROM therapy_plans WHERE id = ?")
            .arg(QLatin1String(kPlanColumns)),
        {planId}, planFromRow,
        QCoreApplication::translate("softcpm::Records", "reading therapy plans"));
}

std::optional<PlanProposal> RecordStore::nextPlanProposal(qint64 patientId) {
    const std::optional<Prescription> rx = currentPrescription(patientId);
    if (!rx) return std::nullopt;
    const std::optional<TherapyPlan> plan = therapyPlan(rx->id);
    if (!plan) return std::nullopt;
    return proposeNextSession(*plan, *rx, lastPlanSession(sessions(patientId), plan->id));
}

// --- presets ------------------------------------------------------------------------------------

qint64 RecordStore::savePreset(const User& actor, const CpmPreset& input) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Saving CPM presets"));
    const QString name = input.name.trimmed();
    requireLength(QCoreApplication::translate("softcpm::Records", "Preset name"), name, 1, 100);
    if (input.settings.isEmpty())
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "Preset settings are empty."));
    const QString settings = jsonText(input.settings);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "saving the preset"));
    requirePatient(m_db, input.patientId);
    const QString what = QCoreApplication::translate("softcpm::Records", "saving the preset");
    const QString entity = QStringLiteral("preset");
    struct Existing {
        qint64 id;
        QString settings;
    };
    const auto existing = selectOne<Existing>(
        m_db,
        QStringLiteral(
            "SELECT id, settings_json FROM cpm_presets WHERE patient_id = ? AND name = ?"),
        {input.patientId, name},
        [](const QSqlQuery& q) {
            return Existing{q.value(0).toLongLong(), q.value(1).toString()};
        },
        what);
    qint64 id = 0;
    if (existing) {
        id = existing->id;
        QSqlQuery query = prepareSql(
            m_db.sql(), QStringLiteral("UPDATE cpm_presets SET settings_json = ? WHERE id = ?"),
            what);
        query.addBindValue(settings);
        query.addBindValue(id);
        execPrepared(query, what);
        query.finish();
        if (existing->settings != settings) {
            audit(m_db, verified, entity, id, QStringLiteral("settings"), existing->settings,
                  settings);
        }
    } else {
        QSqlQuery query =
            prepareSql(m_db.sql(),
                       QStringLiteral("INSERT INTO cpm_presets (patient_id, name, settings_json)"
                                      " VALUES (?, ?, ?)") +
                           returningId(m_db.isPostgres()),
                       what);
        query.addBindValue(input.patientId);
        query.addBindValue(name);
        query.addBindValue(settings);
        id = execInsert(query, m_db.isPostgres(), what);
        audit(m_db, verified, entity, id, QStringLiteral("patient_id"), {},
              QString::number(input.patientId));
        audit(m_db, verified, entity, id, QStringLiteral("name"), {}, name);
        audit(m_db, verified, entity, id, QStringLiteral("settings"), {}, settings);
    }
    transaction.commit();
    return id;
}

void RecordStore::deletePreset(const User& actor, qint64 presetId) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Deleting CPM presets"));
    const QString what = QCoreApplication::translate("softcpm::Records", "deleting the preset");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    const auto existing = selectOne<CpmPreset>(
        m_db,
        QStringLiteral("SELECT id, patient_id, name, settings_json FROM cpm_presets WHERE id = ?"),
        {presetId},
        [](const QSqlQuery& q) {
            CpmPreset p;
            p.id = q.value(0).toLongLong();
            p.patientId = q.value(1).toLongLong();
            p.name = q.value(2).toString();
            p.settings = jsonObject(q.value(3).toString());
            return p;
        },
        what);
    if (!existing)
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no preset with id %1.")
                .arg(presetId));
    QSqlQuery query =
        prepareSql(m_db.sql(), QStringLiteral("DELETE FROM cpm_presets WHERE id = ?"), what);
    query.addBindValue(presetId);
    execPrepared(query, what);
    query.finish();
    audit(m_db, verified, QStringLiteral("preset"), presetId, QStringLiteral("deleted"),
          jsonText(QJsonObject{{QStringLiteral("name"), existing->name},
                               {QStringLiteral("patient_id"), existing->patientId},
                               {QStringLiteral("settings"), existing->settings}}),
          {});
    transaction.commit();
}

std::vector<CpmPreset> RecordStore::presets(qint64 patientId) {
    return selectAll<CpmPreset>(
        m_db,
        QStringLiteral("SELECT id, patient_id, name, settings_json FROM cpm_presets"
                       " WHERE patient_id = ? ORDER BY name, id"),
        {patientId},
        [](const QSqlQuery& q) {
            CpmPreset p;
            p.id = q.value(0).toLongLong();
            p.patientId = q.value(1).toLongLong();
            p.name = q.value(2).toString();
            p.settings = jsonObject(q.value(3).toString());
            return p;
        },
        QCoreApplication::translate("softcpm::Records", "reading presets"));
}

// --- engineering --------------------------------------------------------------------------------

namespace {

QString marginsText(const GainSetMargins& m) {
    return QStringLiteral("PM %1 deg, GM %2 dB at %3 Hz (targets %4 deg, %5 dB)")
        .arg(m.phaseMarginDeg, 0, 'f', 1)
        .arg(m.gainMarginDb, 0, 'f', 1)
        .arg(m.crossoverHz, 0, 'f', 2)
        .arg(m.targetPhaseMarginDeg, 0, 'f', 1)
        .arg(m.targetGainMarginDb, 0, 'f', 1);
}

/// Replaces the predicted margins of gain set @p id (none: the set was saved by hand, and the
/// margins of an earlier tuned version no longer hold). Audited as field "predicted_margins".
void saveGainSetMargins(Database& db, const User& actor, qint64 id,
                        const std::optional<GainSetMargins>& margins, const QString& what) {
    const auto before = selectOne<QString>(
        db,
        QStringLiteral("SELECT phase_margin_deg, gain_margin_db, crossover_hz,"
                       " target_phase_margin_deg, target_gain_margin_db FROM gain_set_margins"
                       " WHERE gain_set_id = ?"),
        {id},
        [](const QSqlQuery& q) {
            GainSetMargins m;
            m.phaseMarginDeg = q.value(0).toDouble();
            m.gainMarginDb = q.value(1).toDouble();
            m.crossoverHz = q.value(2).toDouble();
            m.targetPhaseMarginDeg = q.value(3).toDouble();
            m.targetGainMarginDb = q.value(4).toDouble();
            return marginsText(m);
        },
        what);
    QSqlQuery remove = prepareSql(
        db.sql(), QStringLiteral("DELETE FROM gain_set_margins WHERE gain_set_id = ?"), what);
    remove.addBindValue(id);
    execPrepared(remove, what);
    remove.finish();
    if (margins) {
        for (double v : {margins->phaseMarginDeg, margins->gainMarginDb, margins->crossoverHz,
                         margins->targetPhaseMarginDeg, margins->targetGainMarginDb}) {
            if (!std::isfinite(v)) {
                throw InvalidRecord(QCoreApplication::translate(
                    "softcpm::Records", "The predicted margins must be finite numbers."));
            }
        }
        QSqlQuery insert =
            prepareSql(db.sql(),
                       QStringLiteral("INSERT INTO gain_set_margins (gain_set_id, phase_margin_deg,"
                                      " gain_margin_db, crossover_hz, target_phase_margin_deg,"
                                      " target_gain_margin_db, plant_json, tuned_at)"
                                      " VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
                       what);
        insert.addBindValue(id);
        insert.addBindValue(margins->phaseMarginDeg);
        insert.addBindValue(margins->gainMarginDb);
        insert.addBindValue(margins->crossoverHz);
        insert.addBindValue(margins->targetPhaseMarginDeg);
        insert.addBindValue(margins->targetGainMarginDb);
        insert.addBindValue(jsonText(margins->plant));
        insert.addBindValue(nowText());
        execPrepared(insert, what);
        insert.finish();
    }
    const QString after = margins ? marginsText(*margins) : QString();
    if (before.value_or(QString()) != after) {
        audit(db, actor, QStringLiteral("gain_set"), id, QStringLiteral("predicted_margins"),
              before.value_or(QString()), after);
    }
}

}  // namespace

qint64 RecordStore::saveGainSet(const User& actor, const GainSet& gains) {
    const User verified =
        verifiedActor(m_db, actor, Role::Engineer,
                      QCoreApplication::translate("softcpm::Records", "Saving gain sets"));
    const QString name = gains.name.trimmed();
    requireLength(QCoreApplication::translate("softcpm::Records", "Gain set name"), name, 1, 100);
    static const QStringList kinds{QStringLiteral("ASTFC"), QStringLiteral("FSMC"),
                                   QStringLiteral("PID")};
    if (!kinds.contains(gains.controllerKind)) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Controller must be one of %1 (got \"%2\").")
                .arg(kinds.join(QLatin1String(", ")), gains.controllerKind.left(40)));
    }
    if (gains.parameters.isEmpty())
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "The gain set has no parameters."));
    const QString parameters = jsonText(gains.parameters);
    const QString what = QCoreApplication::translate("softcpm::Records", "saving the gain set");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    struct Existing {
        qint64 id;
        QJsonObject parameters;
    };
    const auto existing = selectOne<Existing>(
        m_db,
        QStringLiteral("SELECT id, parameters_json FROM gain_sets WHERE controller_kind = ? AND"
                       " name = ?"),
        {gains.controllerKind, name},
        [](const QSqlQuery& q) {
            return Existing{q.value(0).toLongLong(), jsonObject(q.value(1).toString())};
        },
        what);
    const QString entity = QStringLiteral("gain_set");
    qint64 id = 0;
    if (existing) {
        id = existing->id;
        QSqlQuery query = prepareSql(
            m_db.sql(), QStringLiteral("UPDATE gain_sets SET parameters_json = ? WHERE id = ?"),
            what);
        query.addBindValue(parameters);
        query.addBindValue(id);
        execPrepared(query, what);
        query.finish();
        QStringList keys = existing->parameters.keys() + gains.parameters.keys();
        keys.removeDuplicates();
        keys.sort();
        for (const QString& key : keys) {
            const QString before = jsonValueText(existing->parameters.value(key));
            const QString after = jsonValueText(gains.parameters.value(key));
            if (before != after) audit(m_db, verified, entity, id, key, before, after);
        }
    } else {
        QSqlQuery query = prepareSql(
            m_db.sql(),
            QStringLiteral("INSERT INTO gain_sets (name, controller_kind, parameters_json,"
                           " created_by, created_at) VALUES (?, ?, ?, ?, ?)") +
                returningId(m_db.isPostgres()),
            what);
        query.addBindValue(name);
        query.addBindValue(gains.controllerKind);
        query.addBindValue(parameters);
        query.addBindValue(verified.id);
        query.addBindValue(nowText());
        id = execInsert(query, m_db.isPostgres(), what);
        audit(m_db, verified, entity, id, QStringLiteral("name"), {},
              gains.controllerKind + QLatin1Char(' ') + name);
        for (const QString& key : gains.parameters.keys()) {
            audit(m_db, verified, entity, id, key, {}, jsonValueText(gains.parameters.value(key)));
        }
    }
    saveGainSetMargins(m_db, verified, id, gains.margins, what);
    transaction.commit();
    return id;
}

std::vector<GainSet> RecordStore::gainSets(const QString& controllerKind) {
    QString sql = QStringLiteral(
        "SELECT g.id, g.name, g.controller_kind, g.parameters_json, g.created_by, g.created_at,"
        " m.phase_margin_deg, m.gain_margin_db, m.crossover_hz, m.target_phase_margin_deg,"
        " m.target_gain_margin_db, m.plant_json, m.tuned_at"
        " FROM gain_sets g LEFT JOIN gain_set_margins m ON m.gain_set_id = g.id");
    QVariantList binds;
    if (!controllerKind.isEmpty()) {
        sql += QStringLiteral(" WHERE g.controller_kind = ?");
        binds << controllerKind;
    }
    sql += QStringLiteral(" ORDER BY g.controller_kind, g.name");
    return selectAll<GainSet>(
        m_db, sql, binds,
        [](const QSqlQuery& q) {
            GainSet g;
            g.id = q.value(0).toLongLong();
            g.name = q.value(1).toString();
            g.controllerKind = q.value(2).toString();
            g.parameters = jsonObject(q.value(3).toString());
            g.createdBy = q.value(4).toLongLong();
            g.createdAt = fromDbTimestamp(q.value(5).toString());
            if (!q.isNull(6)) {
                GainSetMargins m;
                m.phaseMarginDeg = q.value(6).toDouble();
                m.gainMarginDb = q.value(7).toDouble();
                m.crossoverHz = q.value(8).toDouble();
                m.targetPhaseMarginDeg = q.value(9).toDouble();
                m.targetGainMarginDb = q.value(10).toDouble();
                m.plant = jsonObject(q.value(11).toString());
                m.tunedAt = fromDbTimestamp(q.value(12).toString());
                g.margins = m;
            }
            return g;
        },
        QCoreApplication::translate("softcpm::Records", "reading gain sets"));
}

void RecordStore::recordGainChange(const User& actor, qint64 sessionId,
                                   const QString& controllerKind, const QString& parameter,
                                   double oldValue, double newValue, bool live) {
    const User verified =
        verifiedActor(m_db, actor, Role::Engineer,
                      QCoreApplication::translate("softcpm::Records", "Changing gains"));
    requireLength(QCoreApplication::translate("softcpm::Records", "Parameter name"), parameter, 1,
                  64);
    if (!std::isfinite(oldValue) || !std::isfinite(newValue)) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "%1 must be a finite number.")
                .arg(parameter));
    }
    // The audit row has no columns for these, so the field says them: "ASTFC.eta (live)".
    const QString field = QStringLiteral("%1.%2 (%3)")
                              .arg(controllerKind, parameter,
                                   live ? QStringLiteral("live") : QStringLiteral("next session"));
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "recording the gain change"));
    audit(m_db, verified, QStringLiteral("gains"), sessionId, field, numberText(oldValue),
          numberText(newValue));
    transaction.commit();
}

void RecordStore::recordCommissioning(const User& actor, const QString& entity, qint64 entityId,
                                      const QString& field, const QString& oldValue,
                                      const QString& newValue) {
    const User verified =
        verifiedActor(m_db, actor, Role::Engineer,
                      QCoreApplication::translate("softcpm::Records", "Commissioning"));
    static const QStringList entities{QStringLiteral("gain_set"), QStringLiteral("gains"),
                                      QStringLiteral("identified_model")};
    if (!entities.contains(entity)) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Commissioning entry must be one of %1 (got \"%2\").")
                .arg(entities.join(QLatin1String(", ")), entity.left(40)));
    }
    requireLength(QCoreApplication::translate("softcpm::Records", "Audit field"), field, 1, 200);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "recording the commissioning"));
    audit(m_db, verified, entity, entityId, field, oldValue, newValue);
    transaction.commit();
}

void RecordStore::recordCalibrationChange(const User& actor, const QString& channel,
                                          const QJsonObject& oldValue,
                                          const QJsonObject& newValue) {
    const User verified =
        verifiedActor(m_db, actor, Role::Engineer,
                      QCoreApplication::translate("softcpm::Records", "Changing the calibration"));
    requireLength(QCoreApplication::translate("softcpm::Records", "Calibration channel"), channel,
                  1, 64);
    SqlTransaction transaction(
        m_db.sql(), m_db.isPostgres(),
        QCoreApplication::translate("softcpm::Records", "recording the calibration"));
    audit(m_db, verified, QStringLiteral("calibration"), 0, channel, jsonText(oldValue),
          jsonText(newValue));
    transaction.commit();
}

// --- sessions -----------------------------------------------------------------------------------

qint64 RecordStore::beginSession(const User& actor, const SessionRecord& session) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Starting sessions"));
    if (!session.simulation && session.patientId == 0) {
        throw InvalidRecord(QCoreApplication::translate(
            "softcpm::Records", "A session on a real device needs a patient; choose one first."));
    }
    requireLength(QCoreApplication::translate("softcpm::Records", "Device"), session.device, 1,
                  200);
    requireLength(QCoreApplication::translate("softcpm::Records", "Controller"),
                  session.controllerKind, 1, 64);
    const QString what = QCoreApplication::translate("softcpm::Records", "starting the session");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    if (session.patientId != 0) requirePatient(m_db, session.patientId);
    if (session.planStep)
        requirePlanOfPatient(session.planStep->proposal.planId, session.patientId);
    QString version = session.programVersion;
    if (version.isEmpty()) version = QCoreApplication::applicationVersion();
    if (version.isEmpty()) version = QStringLiteral("unknown");
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral(
            "INSERT INTO sessions (patient_id, user_id, device, simulation, station,"
            " cpm_settings_json, controller_kind, gains_json, gain_set_name,"
            " calibration_json, program_version, started_at, ended_at, status,"
            " metrics_json, sample_count, last_sample_time_s, plan_json)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, NULL, 'running', '{}', 0, 0, ?)") +
            returningId(m_db.isPostgres()),
        what);
    query.addBindValue(session.patientId != 0 ? QVariant(session.patientId) : sqlNull());
    query.addBindValue(verified.id);
    query.addBindValue(session.device);
    query.addBindValue(session.simulation ? 1 : 0);
    query.addBindValue(session.station.isEmpty() ? Database::stationName() : session.station);
    query.addBindValue(jsonText(session.cpmSettings));
    query.addBindValue(session.controllerKind);
    query.addBindValue(jsonText(session.gains));
    query.addBindValue(text(session.gainSetName));
    query.addBindValue(jsonText(session.calibration));
    query.addBindValue(version);
    query.addBindValue(nowText());
    query.addBindValue(session.planStep ? jsonText(session.planStep->toJson())
                                        : QStringLiteral("{}"));
    const qint64 id = execInsert(query, m_db.isPostgres(), what);
    if (session.planStep) {
        // Every acceptance of a plan's proposal, and every change from it, with both.
        const SessionPlanStep& step = *session.planStep;
        const PlanProposal& p = step.proposal;
        const QJsonObject proposed{
            {QStringLiteral("plan_id"), static_cast<double>(p.planId)},
            {QStringLiteral("step"), p.step},
            {QStringLiteral("steps"), p.steps},
            {QStringLiteral("basis"), p.basis},
            {QStringLiteral("lower_deg"), p.settings.lowerDeg},
            {QStringLiteral("upper_deg"), p.settings.upperDeg},
            {QStringLiteral("speed_deg_per_s"), p.settings.speedDegPerS},
        };
        const QJsonObject accepted{
            {QStringLiteral("lower_deg"), step.accepted.lowerDeg},
            {QStringLiteral("upper_deg"), step.accepted.upperDeg},
            {QStringLiteral("speed_deg_per_s"), step.accepted.speedDegPerS},
        };
        audit(m_db, verified, QStringLiteral("plan_step"), id,
              step.changed() ? QStringLiteral("changed") : QStringLiteral("accepted"),
              jsonText(proposed), jsonText(accepted));
    }
    transaction.commit();
    return id;
}

void RecordStore::requirePlanOfPatient(qint64 planId, qint64 patientId) {
    const std::optional<TherapyPlan> plan = therapyPlanById(planId);
    const std::optional<Prescription> rx =
        plan ? prescription(plan->prescriptionId) : std::optional<Prescription>();
    if (!rx || patientId == 0 || rx->patientId != patientId) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Therapy plan %1 is not a plan of this session's patient.")
                .arg(planId));
    }
}

void RecordStore::finishSession(qint64 sessionId, SessionStatus status,
                                const QJsonObject& metrics) {
    if (status == SessionStatus::Running) {
        throw InvalidRecord(QCoreApplication::translate(
            "softcpm::Records", "A finished session needs a final status (not running)."));
    }
    const QString what = QCoreApplication::translate("softcpm::Records", "finishing the session");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral(
            "UPDATE sessions SET ended_at = ?, status = ?, metrics_json = ? WHERE id = ?"),
        what);
    query.addBindValue(nowText());
    query.addBindValue(sessionStatusName(status));
    query.addBindValue(jsonText(metrics));
    query.addBindValue(sessionId);
    execPrepared(query, what);
    const int affected = query.numRowsAffected();
    query.finish();
    if (affected < 1)
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no session with id %1.")
                .arg(sessionId));
    transaction.commit();
}

void RecordStore::addSessionNote(qint64 sessionId, double timeS, const QString& kind,
                                 const QString& detail) {
    requireLength(QCoreApplication::translate("softcpm::Records", "Note kind"), kind, 1, 64);
    requireLength(QCoreApplication::translate("softcpm::Records", "Note"), detail, 0, 10000);
    if (!std::isfinite(timeS) || timeS < 0.0) {
        throw InvalidRecord(
            QCoreApplication::translate(
                "softcpm::Records", "Note time must be a finite number of seconds >= 0 (got %1).")
                .arg(numberText(timeS)));
    }
    const QString what = QCoreApplication::translate("softcpm::Records", "adding the session note");
    SqlTransaction transaction(m_db.sql(), m_db.isPostgres(), what);
    if (!exists(m_db, QStringLiteral("SELECT 1 FROM sessions WHERE id = ?"), {sessionId})) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no session with id %1.")
                .arg(sessionId));
    }
    QSqlQuery query = prepareSql(
        m_db.sql(),
        QStringLiteral("INSERT INTO events (session_id, time_s, kind, detail) VALUES (?, ?, ?, ?)"),
        what);
    query.addBindValue(sessionId);
    query.addBindValue(timeS);
    query.addBindValue(kind);
    query.addBindValue(text(detail));
    execPrepared(query, what);
    query.finish();
    transaction.commit();
}

std::optional<SessionRecord> RecordStore::session(qint64 id) {
    return selectOne<SessionRecord>(
        m_db,
        QStringLiteral("SELECT %1 FROM sessions WHERE id = ?").arg(QLatin1String(kSessionColumns)),
        {id}, sessionFromRow, QCoreApplication::translate("softcpm::Records", "reading sessions"));
}

std::vector<SessionRecord> RecordStore::sessions(qint64 patientId) {
    if (patientId == 0) {
        return selectAll<SessionRecord>(
            m_db,
            QStringLiteral("SELECT %1 FROM sessions WHERE patient_id IS NULL"
                           " ORDER BY started_at, id")
                .arg(QLatin1String(kSessionColumns)),
            {}, sessionFromRow,
            QCoreApplication::translate("softcpm::Records", "reading sessions"));
    }
    return selectAll<SessionRecord>(
        m_db,
        QStringLiteral("SELECT %1 FROM sessions WHERE patient_id = ? ORDER BY started_at, id")
            .arg(QLatin1String(kSessionColumns)),
        {patientId}, sessionFromRow,
        QCoreApplication::translate("softcpm::Records", "reading sessions"));
}

std::vector<SessionRecord> RecordStore::recentSessions(int limit) {
    return selectAll<SessionRecord>(
        m_db,
        QStringLiteral("SELECT %1 FROM sessions ORDER BY started_at DESC, id DESC LIMIT ?")
            .arg(QLatin1String(kSessionColumns)),
        {std::max(1, limit)}, sessionFromRow,
        QCoreApplication::translate("softcpm::Records", "reading sessions"));
}

// --- audit --------------------------------------------------------------------------------------

std::vector<AuditEntry> RecordStore::auditLog(const User& actor, int limit) {
    const User verified =
        verifiedActor(m_db, actor, Role::Therapist,
                      QCoreApplication::translate("softcpm::Records", "Reading the audit log"));
    QString sql = QStringLiteral(
        "SELECT id, at, user_id, login, entity, entity_id, field, old_value, new_value"
        " FROM audit_log");
    if (verified.role == Role::Therapist) {
        sql += QStringLiteral(
            " WHERE entity IN ('patient', 'prescription', 'plan', 'plan_step', 'preset')");
    }
    sql += QStringLiteral(" ORDER BY id DESC LIMIT ?");
    return selectAll<AuditEntry>(
        m_db, sql, {std::max(1, limit)},
        [](const QSqlQuery& q) {
            AuditEntry e;
            e.id = q.value(0).toLongLong();
            e.at = fromDbTimestamp(q.value(1).toString());
            e.userId = q.value(2).isNull() ? 0 : q.value(2).toLongLong();
            e.login = q.value(3).toString();
            e.entity = q.value(4).toString();
            e.entityId = q.value(5).toLongLong();
            e.field = q.value(6).toString();
            e.oldValue = q.value(7).toString();
            e.newValue = q.value(8).toString();
            return e;
        },
        QCoreApplication::translate("softcpm::Records", "reading the audit log"));
}

void RecordStore::recordAudit(const User& actor, const QString& entity, qint64 entityId,
                              const QString& field, const QString& oldValue,
                              const QString& newValue) {
    audit(m_db, actor, entity, entityId, field, oldValue, newValue);
}

User RecordStore::verifiedUser(const User& actor, Role needed, const QString& what) {
    return verifiedActor(m_db, actor, needed, what);
}

}  // namespace softcpm
