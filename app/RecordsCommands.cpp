#include "app/RecordsCommands.h"

#include <QDate>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QSet>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/JsonReader.h"
#include "app/LoadTest.h"
#include "ui/SessionReport.h"
#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionArchive.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionHdf5Export.h"
#include "ui/records/TherapyPlan.h"

namespace softcpm {

namespace {

std::string text(const QString& s) { return s.toStdString(); }

/// "--key value" options and "--flag" switches; anything else is refused with the usage.
class Options {
public:
    Options(const QStringList& args, const QStringList& valueOptions,
            const QStringList& flagOptions, const QString& usage)
        : m_usage(usage) {
        for (int i = 0; i < args.size(); ++i) {
            const QString& a = args[i];
            if (flagOptions.contains(a)) {
                m_flags.insert(a);
                continue;
            }
            if (!valueOptions.contains(a)) {
                throw InputError(
                    text(QStringLiteral("unexpected argument '%1' (usage: %2)").arg(a, usage)));
            }
            if (i + 1 >= args.size()) {
                throw InputError(
                    text(QStringLiteral("%1: needs a value (usage: %2)").arg(a, usage)));
            }
            if (m_values.contains(a)) {
                throw InputError(text(QStringLiteral("%1: given twice").arg(a)));
            }
            m_values.insert(a, args[++i]);
        }
    }
    bool has(const QString& key) const { return m_values.contains(key); }
    bool flag(const QString& key) const { return m_flags.contains(key); }
    QString value(const QString& key) const { return m_values.value(key); }
    QString required(const QString& key, const QString& what) const {
        const QString v = m_values.value(key);
        if (v.isEmpty()) {
            throw InputError(
                text(QStringLiteral("%1: required (%2; usage: %3)").arg(key, what, m_usage)));
        }
        return v;
    }
    double number(const QString& key, double minValue, double maxValue, const QString& unit) const {
        const QString v =
            required(key, QStringLiteral("%1 .. %2 %3").arg(minValue).arg(maxValue).arg(unit));
        bool ok = false;
        const double x = v.toDouble(&ok);
        if (!ok || !std::isfinite(x) || x < minValue || x > maxValue) {
            throw InputError(
                text(QStringLiteral("%1: '%2' is outside the allowed range %3 .. %4 %5")
                         .arg(key, v)
                         .arg(minValue)
                         .arg(maxValue)
                         .arg(unit)));
        }
        return x;
    }
    QDate date(const QString& key, std::optional<QDate> fallback) const {
        if (!has(key) && fallback) {
            return *fallback;
        }
        const QString v = required(key, QStringLiteral("a date YYYY-MM-DD"));
        const QDate d = QDate::fromString(v, Qt::ISODate);
        if (!d.isValid() || v.size() != 10) {
            throw InputError(
                text(QStringLiteral("%1: '%2' is not a date of the form YYYY-MM-DD").arg(key, v)));
        }
        return d;
    }
    /// The acting user: --as or --user (synonyms).
    QString login() const {
        if (has(QStringLiteral("--as")) && has(QStringLiteral("--user"))) {
            throw InputError("--as and --user: give one of them (they mean the same)");
        }
        return has(QStringLiteral("--as")) ? value(QStringLiteral("--as"))
                                           : value(QStringLiteral("--user"));
    }
    QString loginOption() const {
        return has(QStringLiteral("--as")) ? QStringLiteral("--as") : QStringLiteral("--user");
    }

private:
    QString m_usage;
    QMap<QString, QString> m_values;
    QSet<QString> m_flags;
};

/// Runs a command body: InputError -> 2, PermissionDenied/InvalidRecord -> 2, RecordsError -> 1.
template <class Body>
int guarded(Body body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::fprintf(stderr, "softcpm-cli: %s\n", e.what());
        return 2;
    } catch (const RecordsError& e) {
        return reportRecordsError(e);
    }
}

/// Removes a database file that this command created, with its -wal/-shm and the folders
/// created for it, unless keep() is called: a failed command leaves nothing behind.
class NewDatabaseCleanup {
public:
    explicit NewDatabaseCleanup(const QString& path) : m_path(path) {
        QString folder = QFileInfo(path).absolutePath();
        while (!QFileInfo::exists(folder)) {
            m_folders << folder;
            const QString parent = QFileInfo(folder).absolutePath();
            if (parent == folder) break;
            folder = parent;
        }
    }
    ~NewDatabaseCleanup() {
        if (m_keep) return;
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
            QFile::remove(m_path + QLatin1String(suffix));
        }
        for (const QString& folder : m_folders) QDir().rmdir(folder);  // only when empty
    }
    NewDatabaseCleanup(const NewDatabaseCleanup&) = delete;
    NewDatabaseCleanup& operator=(const NewDatabaseCleanup&) = delete;
    void keep() { m_keep = true; }

private:
    QString m_path;
    QStringList m_folders;  ///< innermost first
    bool m_keep = false;
};

Prescription prescriptionFromOptions(const Options& o) {
    Prescription p;
    p.lowerDeg = o.number(QStringLiteral("--lower"), -40, 40, QStringLiteral("deg"));
    p.upperDeg = o.number(QStringLiteral("--upper"), -40, 40, QStringLiteral("deg"));
    if (p.upperDeg < p.lowerDeg + 5.0) {
        throw InputError(text(QStringLiteral("--upper: %1 deg must be at least 5 deg above --lower "
                                             "(%2 deg)")
                                  .arg(p.upperDeg)
                                  .arg(p.lowerDeg)));
    }
    p.maxSpeedDegPerS = o.number(QStringLiteral("--max-speed"), 0.5, 60, QStringLiteral("deg/s"));
    p.sessionMinutes = o.number(QStringLiteral("--minutes"), 1, 600, QStringLiteral("min"));
    p.validFrom = o.date(QStringLiteral("--valid-from"), QDate::currentDate());
    p.notes = o.value(QStringLiteral("--prescription-notes"));
    return p;
}

const QString kDb = QStringLiteral("--db");
const QString kAs = QStringLiteral("--as");
const QString kUser = QStringLiteral("--user");

Patient requirePatient(RecordStore& store, const QString& recordNumber, const QString& option) {
    const std::optional<Patient> p = store.patientByRecordNumber(recordNumber);
    if (!p) {
        throw InputError(text(
            QStringLiteral("%1 %2: no patient with this record number").arg(option, recordNumber)));
    }
    return *p;
}

QString formatNumber(const QJsonObject& o, const QString& key, int decimals) {
    const QJsonValue v = o.value(key);
    return v.isDouble() ? QString::number(v.toDouble(), 'f', decimals) : QStringLiteral("-");
}

}  // namespace

int reportRecordsError(const RecordsError& error) {
    std::fprintf(stderr, "softcpm-cli: %s\n", error.what());
    const bool badRequest = dynamic_cast<const PermissionDenied*>(&error) != nullptr ||
                            dynamic_cast<const InvalidRecord*>(&error) != nullptr;
    return badRequest ? 2 : 1;
}

CliRecords openRecordsAs(const QString& dbText, const QString& login, const QString& loginOption) {
    DatabaseLocation location;
    try {
        location = DatabaseLocation::parse(dbText);
    } catch (const InvalidRecord& e) {
        throw InputError(text(QStringLiteral("--db: %1").arg(e.message())));
    }
    if (login.isEmpty()) {
        throw InputError(text(QStringLiteral("%1 LOGIN: required with --db (the password comes "
                                             "from the environment variable SOFTCPM_PASSWORD)")
                                  .arg(loginOption)));
    }
    const QString password = qEnvironmentVariable("SOFTCPM_PASSWORD");
    if (password.isEmpty()) {
        throw InputError(text(QStringLiteral("SOFTCPM_PASSWORD: not set; it must hold the password "
                                             "of %1 %2 (passwords are never given as options)")
                                  .arg(loginOption, login)));
    }
    CliRecords records;
    // DatabaseMissing (exit 2, nothing created), read-only, cannot open, foreign, newer schema.
    records.db = Database::open(location, Database::OpenMode::OpenExisting);
    const int interrupted = records.db->markInterruptedSessions();
    if (interrupted > 0) {
        std::fprintf(stderr,
                     "softcpm-cli: %d session(s) of this station were left running by a "
                     "crash; marked interrupted\n",
                     interrupted);
    }
    RecordStore store(*records.db);
    std::optional<User> user;
    try {
        user = store.authenticate(login, password);
    } catch (const LoginThrottled& e) {
        // Too many failures in a row: wait as long as the records say, once (the wait is kept in
        // the database, so a new process cannot skip it); still refused after that: exit 2.
        std::fprintf(stderr, "softcpm-cli: %s Waiting.\n", e.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(e.retryAfterMs()));
        try {
            user = store.authenticate(login, password);
        } catch (const LoginThrottled& again) {
            throw InputError(
                text(QStringLiteral("%1 %2: %3").arg(loginOption, login, again.message())));
        }
    }
    if (!user) {
        throw InputError(text(QStringLiteral("%1 %2: wrong login or password, or the user is "
                                             "inactive (password from SOFTCPM_PASSWORD)")
                                  .arg(loginOption, login)));
    }
    records.user = *user;
    return records;
}

namespace {

/// user lockouts: the logins with failed sign-ins in a row (administrator).
int userLockouts(const QStringList& args, const QString& usage) {
    const Options o(args, {kDb, kAs, kUser}, {}, usage);
    CliRecords records =
        openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                      o.login(), o.loginOption());
    RecordStore store(*records.db);
    const std::vector<LoginFailures> rows = store.loginFailures(records.user);
    std::printf("login\tfailures_in_a_row\tlast_failure_utc\tstation\tnext_attempt_utc\n");
    for (const LoginFailures& f : rows) {
        std::printf("%s\t%d\t%s\t%s\t%s\n", f.login.toUtf8().constData(), f.failures,
                    f.lastFailure.toString(Qt::ISODate).toUtf8().constData(),
                    f.station.toUtf8().constData(),
                    f.nextAttempt.isValid()
                        ? f.nextAttempt.toString(Qt::ISODateWithMs).toUtf8().constData()
                        : "-");
    }
    return 0;
}

/// user unlock --login L: clears a login's failures and wait (administrator, audited).
int userUnlock(const QStringList& args, const QString& usage) {
    const Options o(args, {kDb, QStringLiteral("--login"), kAs, kUser}, {}, usage);
    const QString login =
        o.required(QStringLiteral("--login"), QStringLiteral("the login to unlock"));
    CliRecords records =
        openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                      o.login(), o.loginOption());
    RecordStore store(*records.db);
    store.clearLoginFailures(records.user, login);
    std::printf("failed sign-ins of %s cleared\n", login.toUtf8().constData());
    return 0;
}

}  // namespace

int userCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage = QStringLiteral(
            "softcpm-cli user add --db DB --login L --name NAME --role "
            "therapist|engineer|administrator [--as ADMIN] | softcpm-cli user lockouts --db DB "
            "--as ADMIN | softcpm-cli user unlock --db DB --as ADMIN --login L");
        const QString verb = args.isEmpty() ? QString() : args.front();
        if (verb == QLatin1String("lockouts")) return userLockouts(args.mid(1), usage);
        if (verb == QLatin1String("unlock")) return userUnlock(args.mid(1), usage);
        if (verb != QLatin1String("add")) {
            throw InputError(
                text(QStringLiteral("user: expected 'add', 'lockouts' or 'unlock' (usage: %1)")
                         .arg(usage)));
        }
        const Options o(args.mid(1),
                        {kDb, QStringLiteral("--login"), QStringLiteral("--name"),
                         QStringLiteral("--role"), kAs, kUser},
                        {}, usage);
        const QString dbText =
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://..."));
        const QString login =
            o.required(QStringLiteral("--login"), QStringLiteral("the new login"));
        const QString name = o.required(QStringLiteral("--name"), QStringLiteral("the full name"));
        const QString roleText = o.required(QStringLiteral("--role"),
                                            QStringLiteral("therapist, engineer or administrator"));
        const std::optional<Role> role = roleFromName(roleText);
        if (!role) {
            throw InputError(text(QStringLiteral("--role: '%1' is not a role (therapist, engineer, "
                                                 "administrator)")
                                      .arg(roleText)));
        }
        const QString newPassword = qEnvironmentVariable("SOFTCPM_NEW_PASSWORD");
        if (newPassword.isEmpty()) {
            throw InputError(
                "SOFTCPM_NEW_PASSWORD: not set; it must hold the new user's password "
                "(at least 8 characters)");
        }
        DatabaseLocation location;
        try {
            location = DatabaseLocation::parse(dbText);
        } catch (const InvalidRecord& e) {
            throw InputError(text(QStringLiteral("--db: %1").arg(e.message())));
        }
        // A new SQLite file (and the folders it needs) is removed again when the command fails.
        std::optional<NewDatabaseCleanup> cleanup;
        if (location.kind == DatabaseLocation::Kind::Sqlite &&
            !QFileInfo::exists(location.sqlitePath)) {
            cleanup.emplace(location.sqlitePath);
        }
        std::unique_ptr<Database> db;
        User created;
        {
            // Probe whether this is the first user before asking for an administrator's login.
            db = Database::open(location, Database::OpenMode::CreateIfMissing);
            db->markInterruptedSessions();
            RecordStore store(*db);
            if (!store.hasUsers()) {
                if (*role != Role::Administrator) {
                    throw InputError("--role: the first user must be an administrator");
                }
                if (!o.login().isEmpty()) {
                    throw InputError(text(QStringLiteral("%1: there are no users yet; the first "
                                                         "administrator is created without it")
                                              .arg(o.loginOption())));
                }
                created = store.createFirstAdministrator(login, name, newPassword);
            } else {
                if (o.login().isEmpty()) {
                    throw InputError(
                        "--as ADMIN: required (an administrator adds users; the "
                        "password comes from SOFTCPM_PASSWORD)");
                }
                db.reset();
                CliRecords records = openRecordsAs(dbText, o.login(), o.loginOption());
                RecordStore adminStore(*records.db);
                created = adminStore.createUser(records.user, login, name, *role, newPassword);
            }
        }
        db.reset();
        if (cleanup) cleanup->keep();
        std::printf("user %s (%s) created with id %lld\n", created.login.toUtf8().constData(),
                    roleName(created.role).toUtf8().constData(),
                    static_cast<long long>(created.id));
        return 0;
    });
}

int patientCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage = QStringLiteral(
            "softcpm-cli patient add --db DB --as LOGIN --record-number R --name NAME --born "
            "YYYY-MM-DD --joint JOINT --side left|right --lower DEG --upper DEG --max-speed DEG/S "
            "--minutes MIN [--notes TEXT] | softcpm-cli patient prescribe --db DB --as LOGIN "
            "--record-number R --lower DEG --upper DEG --max-speed DEG/S --minutes MIN "
            "[--valid-from YYYY-MM-DD]");
        const QString verb = args.isEmpty() ? QString() : args.front();
        if (verb != QLatin1String("add") && verb != QLatin1String("prescribe")) {
            throw InputError(text(
                QStringLiteral("patient: expected 'add' or 'prescribe' (usage: %1)").arg(usage)));
        }
        const bool add = verb == QLatin1String("add");
        QStringList valueOptions = {kDb,
                                    kAs,
                                    kUser,
                                    QStringLiteral("--record-number"),
                                    QStringLiteral("--lower"),
                                    QStringLiteral("--upper"),
                                    QStringLiteral("--max-speed"),
                                    QStringLiteral("--minutes"),
                                    QStringLiteral("--valid-from"),
                                    QStringLiteral("--prescription-notes")};
        if (add) {
            valueOptions << QStringLiteral("--name") << QStringLiteral("--born")
                         << QStringLiteral("--joint") << QStringLiteral("--side")
                         << QStringLiteral("--notes");
        }
        const Options o(args.mid(1), valueOptions, {}, usage);
        const QString dbText =
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://..."));
        const QString recordNumber = o.required(QStringLiteral("--record-number"),
                                                QStringLiteral("the patient's record number"));
        Patient patient;
        if (add) {
            patient.recordNumber = recordNumber;
            patient.name =
                o.required(QStringLiteral("--name"), QStringLiteral("the patient's name"));
            patient.dateOfBirth = o.date(QStringLiteral("--born"), std::nullopt);
            if (patient.dateOfBirth > QDate::currentDate()) {
                throw InputError("--born: the date of birth cannot be in the future");
            }
            patient.joint =
                o.required(QStringLiteral("--joint"),
                           QStringLiteral("knee, elbow, ankle, wrist, shoulder or hip"));
            patient.side = o.required(QStringLiteral("--side"), QStringLiteral("left or right"));
            if (patient.side != QLatin1String("left") && patient.side != QLatin1String("right")) {
                throw InputError(
                    text(QStringLiteral("--side: '%1' must be left or right").arg(patient.side)));
            }
            patient.notes = o.value(QStringLiteral("--notes"));
        }
        // Checked before anything is written: a patient is never stored without its
        // prescription because of a typo in it.
        Prescription prescription = prescriptionFromOptions(o);
        CliRecords records = openRecordsAs(dbText, o.login(), o.loginOption());
        RecordStore store(*records.db);
        if (add) {
            patient.id = store.addPatient(records.user, patient);
        } else {
            patient = requirePatient(store, recordNumber, QStringLiteral("--record-number"));
        }
        prescription.patientId = patient.id;
        const qint64 prescriptionId = store.addPrescription(records.user, prescription);
        std::printf(
            "patient %s (id %lld): prescription %lld: %.1f .. %.1f deg, max %.1f deg/s, "
            "%.0f min, valid from %s\n",
            patient.recordNumber.toUtf8().constData(), static_cast<long long>(patient.id),
            static_cast<long long>(prescriptionId), prescription.lowerDeg, prescription.upperDeg,
            prescription.maxSpeedDegPerS, prescription.sessionMinutes,
            prescription.validFrom.toString(Qt::ISODate).toUtf8().constData());
        return 0;
    });
}

namespace {

const QString kPatientOption = QStringLiteral("--patient");
const QString kPrescriptionOption = QStringLiteral("--prescription");

/// --patient R [--prescription ID]: the patient and the prescription meant (the current one
/// unless --prescription names one of the patient's).
std::pair<Patient, Prescription> planPrescription(RecordStore& store, const Options& o) {
    const Patient patient = requirePatient(
        store, o.required(kPatientOption, QStringLiteral("the patient's record number")),
        kPatientOption);
    if (o.has(kPrescriptionOption)) {
        bool ok = false;
        const qint64 id = o.value(kPrescriptionOption).toLongLong(&ok);
        const std::optional<Prescription> rx =
            ok && id > 0 ? store.prescription(id) : std::optional<Prescription>();
        if (!rx || rx->patientId != patient.id) {
            throw InputError(text(QStringLiteral("--prescription %1: not a prescription of "
                                                 "patient %2 (see softcpm-cli plan show)")
                                      .arg(o.value(kPrescriptionOption), patient.recordNumber)));
        }
        return {patient, *rx};
    }
    const std::optional<Prescription> rx = store.currentPrescription(patient.id);
    if (!rx) {
        throw InputError(text(QStringLiteral("--patient %1: has no prescription valid today")
                                  .arg(patient.recordNumber)));
    }
    return {patient, *rx};
}

QByteArray settingsText(const PlanSettings& s) {
    return QStringLiteral("%1 .. %2 deg, %3 deg/s")
        .arg(s.lowerDeg, 0, 'f', 1)
        .arg(s.upperDeg, 0, 'f', 1)
        .arg(s.speedDegPerS, 0, 'f', 1)
        .toUtf8();
}

void printProposal(const PlanProposal& p) {
    std::printf(
        "plan %lld step %d of %d (%s%s%s): %s\n", static_cast<long long>(p.planId), p.step, p.steps,
        p.basis.toUtf8().constData(),
        p.basedOnSessionId != 0
            ? QStringLiteral(", from session %1").arg(p.basedOnSessionId).toUtf8().constData()
            : "",
        p.holdReasons.isEmpty()
            ? ""
            : (QStringLiteral(": ") + p.holdReasons.join(QLatin1String(", "))).toUtf8().constData(),
        settingsText(p.settings).constData());
}

int planSet(const QStringList& args, const QString& usage) {
    const QStringList numbers{QStringLiteral("--start-lower"), QStringLiteral("--start-upper"),
                              QStringLiteral("--start-speed"), QStringLiteral("--goal-lower"),
                              QStringLiteral("--goal-upper"),  QStringLiteral("--goal-speed"),
                              QStringLiteral("--range-step"),  QStringLiteral("--speed-step")};
    QStringList values{kDb, kAs, kUser, kPatientOption, kPrescriptionOption};
    values << numbers;
    const Options o(
        args, values,
        {QStringLiteral("--no-hold-on-reverse"), QStringLiteral("--no-hold-on-patient-stop"),
         QStringLiteral("--no-hold-on-incomplete")},
        usage);
    // Every value is checked before the database is opened.
    TherapyPlan plan;
    plan.startLowerDeg = o.number(QStringLiteral("--start-lower"), -40, 40, QStringLiteral("deg"));
    plan.startUpperDeg = o.number(QStringLiteral("--start-upper"), -40, 40, QStringLiteral("deg"));
    plan.startSpeedDegPerS =
        o.number(QStringLiteral("--start-speed"), 0.5, 60, QStringLiteral("deg/s"));
    plan.goalLowerDeg = o.number(QStringLiteral("--goal-lower"), -40, 40, QStringLiteral("deg"));
    plan.goalUpperDeg = o.number(QStringLiteral("--goal-upper"), -40, 40, QStringLiteral("deg"));
    plan.goalSpeedDegPerS =
        o.number(QStringLiteral("--goal-speed"), 0.5, 60, QStringLiteral("deg/s"));
    plan.rangeStepDeg = o.number(QStringLiteral("--range-step"), 0, 20, QStringLiteral("deg"));
    plan.speedStepDegPerS =
        o.number(QStringLiteral("--speed-step"), 0, 20, QStringLiteral("deg/s"));
    plan.holdOnReverseOnLoad = !o.flag(QStringLiteral("--no-hold-on-reverse"));
    plan.holdOnPatientStop = !o.flag(QStringLiteral("--no-hold-on-patient-stop"));
    plan.holdOnIncomplete = !o.flag(QStringLiteral("--no-hold-on-incomplete"));
    CliRecords records =
        openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                      o.login(), o.loginOption());
    RecordStore store(*records.db);
    const auto [patient, rx] = planPrescription(store, o);
    plan.prescriptionId = rx.id;
    const qint64 id = store.setTherapyPlan(records.user, plan);  // InvalidRecord: exit 2
    std::printf(
        "plan %lld of prescription %lld (patient %s): start %s, goal %s, %g deg and %g deg/s a "
        "session\n",
        static_cast<long long>(id), static_cast<long long>(rx.id),
        patient.recordNumber.toUtf8().constData(),
        settingsText({plan.startLowerDeg, plan.startUpperDeg, plan.startSpeedDegPerS}).constData(),
        settingsText({plan.goalLowerDeg, plan.goalUpperDeg, plan.goalSpeedDegPerS}).constData(),
        plan.rangeStepDeg, plan.speedStepDegPerS);
    return 0;
}

int planShow(const QStringList& args, const QString& usage) {
    const Options o(args, {kDb, kAs, kUser, kPatientOption, kPrescriptionOption}, {}, usage);
    CliRecords records =
        openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                      o.login(), o.loginOption());
    RecordStore store(*records.db);
    const auto [patient, rx] = planPrescription(store, o);
    const std::optional<TherapyPlan> plan = store.therapyPlan(rx.id);
    if (!plan) {
        std::printf("prescription %lld (patient %s) has no plan\n", static_cast<long long>(rx.id),
                    patient.recordNumber.toUtf8().constData());
        return 0;
    }
    QStringList holds;
    if (plan->holdOnReverseOnLoad) holds << QStringLiteral("reverse-on-load");
    if (plan->holdOnPatientStop) holds << QStringLiteral("patient stop");
    if (plan->holdOnIncomplete) holds << QStringLiteral("not completed");
    std::printf("plan %lld of prescription %lld (patient %s; prescription %s)\n",
                static_cast<long long>(plan->id), static_cast<long long>(rx.id),
                patient.recordNumber.toUtf8().constData(),
                settingsText({rx.lowerDeg, rx.upperDeg, rx.maxSpeedDegPerS}).constData());
    std::printf(
        "start: %s\ngoal: %s\nsteps: %g deg a session at each end, %g deg/s a session\n"
        "hold after: %s\n",
        settingsText({plan->startLowerDeg, plan->startUpperDeg, plan->startSpeedDegPerS})
            .constData(),
        settingsText({plan->goalLowerDeg, plan->goalUpperDeg, plan->goalSpeedDegPerS}).constData(),
        plan->rangeStepDeg, plan->speedStepDegPerS,
        holds.isEmpty() ? "nothing" : holds.join(QLatin1String(", ")).toUtf8().constData());
    std::printf(
        "session\tstep\tsteps\tbasis\tplanned_lower_deg\tplanned_upper_deg\t"
        "planned_speed_deg_per_s\taccepted_lower_deg\taccepted_upper_deg\t"
        "accepted_speed_deg_per_s\treached_min_deg\treached_max_deg\treverse_on_load\t"
        "patient_stops\tstatus\n");
    for (const SessionRecord& s : store.sessions(patient.id)) {
        if (!s.planStep || s.planStep->proposal.planId != plan->id) continue;
        const SessionPlanStep& step = *s.planStep;
        std::printf(
            "%lld\t%d\t%d\t%s\t%.1f\t%.1f\t%.1f\t%.1f\t%.1f\t%.1f\t%s\t%s\t%d\t%d\t%s\n",
            static_cast<long long>(s.id), step.proposal.step, step.proposal.steps,
            step.proposal.basis.toUtf8().constData(), step.proposal.settings.lowerDeg,
            step.proposal.settings.upperDeg, step.proposal.settings.speedDegPerS,
            step.accepted.lowerDeg, step.accepted.upperDeg, step.accepted.speedDegPerS,
            formatNumber(s.metrics, QStringLiteral("min_angle_deg"), 1).toUtf8().constData(),
            formatNumber(s.metrics, QStringLiteral("max_angle_deg"), 1).toUtf8().constData(),
            s.metrics.value(QStringLiteral("reverse_on_load_count")).toInt(),
            s.metrics.value(QStringLiteral("patient_stops")).toInt(),
            sessionStatusName(s.status).toUtf8().constData());
    }
    return 0;
}

int planPropose(const QStringList& args, const QString& usage) {
    const Options o(args, {kDb, kAs, kUser, kPatientOption}, {}, usage);
    CliRecords records =
        openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                      o.login(), o.loginOption());
    RecordStore store(*records.db);
    const auto [patient, rx] = planPrescription(store, o);
    const std::optional<PlanProposal> proposal = store.nextPlanProposal(patient.id);
    if (!proposal) {
        throw InputError(text(QStringLiteral("--patient %1: the current prescription (%2) has no "
                                             "plan (softcpm-cli plan set)")
                                  .arg(patient.recordNumber)
                                  .arg(rx.id)));
    }
    printProposal(*proposal);
    return 0;
}

}  // namespace

int planCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage = QStringLiteral(
            "softcpm-cli plan set --db DB --as LOGIN --patient R [--prescription ID] "
            "--start-lower DEG --start-upper DEG --start-speed DEG/S --goal-lower DEG "
            "--goal-upper DEG --goal-speed DEG/S --range-step DEG --speed-step DEG/S "
            "[--no-hold-on-reverse] [--no-hold-on-patient-stop] [--no-hold-on-incomplete] | "
            "softcpm-cli plan show --db DB --as LOGIN --patient R [--prescription ID] | "
            "softcpm-cli plan propose --db DB --as LOGIN --patient R");
        const QString verb = args.isEmpty() ? QString() : args.front();
        if (verb == QLatin1String("set")) return planSet(args.mid(1), usage);
        if (verb == QLatin1String("show")) return planShow(args.mid(1), usage);
        if (verb == QLatin1String("propose")) return planPropose(args.mid(1), usage);
        throw InputError(text(
            QStringLiteral("plan: expected 'set', 'show' or 'propose' (usage: %1)").arg(usage)));
    });
}

int sessionsCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage =
            QStringLiteral("softcpm-cli sessions --db DB --as LOGIN [--patient RECORD_NUMBER]");
        const Options o(args, {kDb, kAs, kUser, QStringLiteral("--patient")}, {}, usage);
        CliRecords records =
            openRecordsAs(o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")),
                          o.login(), o.loginOption());
        RecordStore store(*records.db);
        std::vector<SessionRecord> sessions;
        if (o.has(QStringLiteral("--patient"))) {
            const Patient p = requirePatient(store, o.value(QStringLiteral("--patient")),
                                             QStringLiteral("--patient"));
            sessions = store.sessions(p.id);
        } else {
            sessions = store.recentSessions(1000);
        }
        QMap<qint64, QString> recordNumbers;
        QMap<qint64, QString> logins;
        std::printf("%6s  %-24s %9s  %-12s %-10s %-14s %-7s %-11s %9s %9s %8s\n", "id",
                    "started (UTC)", "minutes", "patient", "user", "device", "ctrl", "status",
                    "samples", "range_deg", "rms_deg");
        for (const SessionRecord& s : sessions) {
            if (s.patientId != 0 && !recordNumbers.contains(s.patientId)) {
                const std::optional<Patient> p = store.patient(s.patientId);
                recordNumbers.insert(s.patientId, p ? p->recordNumber : QStringLiteral("?"));
            }
            if (!logins.contains(s.userId)) {
                const std::optional<User> u = store.user(s.userId);
                logins.insert(s.userId, u ? u->login : QStringLiteral("?"));
            }
            // Session time (lock-step simulations run faster than the wall clock).
            const double minutes =
                s.metrics.contains(QStringLiteral("duration_s"))
                    ? s.metrics.value(QStringLiteral("duration_s")).toDouble() / 60.0
                : s.endedAt.isValid() ? s.startedAt.msecsTo(s.endedAt) / 60000.0
                                      : 0.0;
            const QString patient =
                s.patientId == 0 ? QStringLiteral("(training)") : recordNumbers.value(s.patientId);
            const QString device = s.simulation ? QStringLiteral("SIM ") + s.device : s.device;
            std::printf(
                "%6lld  %-24s %9.2f  %-12s %-10s %-14s %-7s %-11s %9lld %9s %8s\n",
                static_cast<long long>(s.id),
                s.startedAt.toUTC().toString(Qt::ISODateWithMs).toUtf8().constData(), minutes,
                patient.toUtf8().constData(), logins.value(s.userId).toUtf8().constData(),
                device.left(14).toUtf8().constData(), s.controllerKind.toUtf8().constData(),
                sessionStatusName(s.status).toUtf8().constData(),
                static_cast<long long>(s.sampleCount),
                formatNumber(s.metrics, QStringLiteral("range_reached_deg"), 1)
                    .toUtf8()
                    .constData(),
                formatNumber(s.metrics, QStringLiteral("rms_error_deg"), 3).toUtf8().constData());
        }
        return 0;
    });
}

int exportCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage = QStringLiteral(
            "softcpm-cli export --db DB --user LOGIN --session ID --out DIR "
            "[--pdf-only|--no-pdf|--format hdf5]");
        const Options o(args,
                        {kDb, kAs, kUser, QStringLiteral("--session"), QStringLiteral("--out"),
                         QStringLiteral("--format")},
                        {QStringLiteral("--pdf-only"), QStringLiteral("--no-pdf")}, usage);
        const QString format = o.has(QStringLiteral("--format"))
                                   ? o.value(QStringLiteral("--format"))
                                   : QStringLiteral("files");
        if (format != QLatin1String("files") && format != QLatin1String("hdf5")) {
            throw InputError(text(QStringLiteral("--format: '%1' is not a format (hdf5; without "
                                                 "--format: CSV, JSON and PDF)")
                                      .arg(format)));
        }
        const bool hdf5 = format == QLatin1String("hdf5");
        const QString dbText =
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://..."));
        const QString idText =
            o.required(QStringLiteral("--session"), QStringLiteral("a session id"));
        bool ok = false;
        const qint64 sessionId = idText.toLongLong(&ok);
        if (!ok || sessionId < 1) {
            throw InputError(text(
                QStringLiteral("--session: '%1' is not a session id (1 or more)").arg(idText)));
        }
        const QString outDir = o.required(QStringLiteral("--out"), QStringLiteral("a directory"));
        const bool pdfOnly = o.flag(QStringLiteral("--pdf-only"));
        const bool noPdf = o.flag(QStringLiteral("--no-pdf"));
        if (pdfOnly && noPdf) {
            throw InputError("--pdf-only and --no-pdf: give at most one");
        }
        if (hdf5 && (pdfOnly || noPdf)) {
            throw InputError("--format hdf5 writes only session.h5: without --pdf-only, --no-pdf");
        }
        const QFileInfo info(outDir);
        if (info.exists() && !info.isDir()) {
            throw InputError(
                text(QStringLiteral("--out %1: exists and is not a directory").arg(outDir)));
        }
        CliRecords records = openRecordsAs(dbText, o.login(), o.loginOption());
        RecordStore store(*records.db);
        if (!store.session(sessionId)) {
            throw InputError(text(QStringLiteral("--session %1: no such session in %2")
                                      .arg(sessionId)
                                      .arg(records.db->location().displayName())));
        }
        requireSamplesInDatabase(*records.db, sessionId);  // archived: exit 2, nothing written
        QString dirError;
        if (!makePrivateDirectory(outDir, &dirError)) {
            std::fprintf(stderr, "softcpm-cli: --out: %s\n", dirError.toLocal8Bit().constData());
            return 1;
        }
        int status = 0;
        if (hdf5) {
            const QString file = QDir(outDir).filePath(QStringLiteral("session.h5"));
            for (const DamagedSampleBlock& block :
                 exportSessionHdf5(*records.db, sessionId, file)) {
                std::fprintf(stderr, "softcpm-cli: session.h5 lacks %s\n",
                             block.describe().toLocal8Bit().constData());
                status = 1;
            }
            std::printf("session %lld exported to %s\n", static_cast<long long>(sessionId),
                        file.toLocal8Bit().constData());
            return status;
        }
        if (!pdfOnly) {
            // RecordsError -> 1; a damaged block is left out, named, and the exit status is 1.
            for (const DamagedSampleBlock& block :
                 exportSessionFiles(*records.db, sessionId, outDir)) {
                std::fprintf(stderr, "softcpm-cli: samples.csv lacks %s\n",
                             block.describe().toLocal8Bit().constData());
                status = 1;
            }
        }
        if (!noPdf) {
            QString error;
            const QString pdf = QDir(outDir).filePath(QStringLiteral("report.pdf"));
            if (!writeSessionReportPdf(*records.db, sessionId, pdf, &error)) {
                std::fprintf(stderr, "softcpm-cli: %s\n", error.toLocal8Bit().constData());
                return 1;
            }
        }
        std::printf("session %lld exported to %s (%s)\n", static_cast<long long>(sessionId),
                    outDir.toLocal8Bit().constData(),
                    pdfOnly ? "report.pdf"
                    : noPdf ? "samples.csv, events.csv, session.json"
                            : "samples.csv, events.csv, session.json, report.pdf");
        return status;
    });
}

int archiveCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage = QStringLiteral(
            "softcpm-cli archive --db DB --as ADMIN --before YYYY-MM-DD --to DIR [--dry-run]");
        const Options o(args, {kDb, kAs, kUser, QStringLiteral("--before"), QStringLiteral("--to")},
                        {QStringLiteral("--dry-run")}, usage);
        const QString dbText =
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://..."));
        const QDate before = o.date(QStringLiteral("--before"), std::nullopt);
        const QString dir = o.required(QStringLiteral("--to"), QStringLiteral("a directory"));
        if (before > QDate::currentDate()) {
            throw InputError(text(QStringLiteral("--before: %1 is in the future (today or earlier)")
                                      .arg(before.toString(Qt::ISODate))));
        }
        const QFileInfo info(dir);
        if (info.exists() && !info.isDir()) {
            throw InputError(
                text(QStringLiteral("--to %1: exists and is not a directory").arg(dir)));
        }
        CliRecords records = openRecordsAs(dbText, o.login(), o.loginOption());
        RecordStore store(*records.db);
        store.verifiedUser(records.user, Role::Administrator, QStringLiteral("archiving sessions"));
        if (o.flag(QStringLiteral("--dry-run"))) {
            const auto sessions = sessionsToArchive(*records.db, store, before);
            for (const SessionRecord& s : sessions) {
                std::printf("would archive session %lld (started %s, %lld samples)\n",
                            static_cast<long long>(s.id),
                            s.startedAt.toString(Qt::ISODate).toUtf8().constData(),
                            static_cast<long long>(s.sampleCount));
            }
            std::printf("sessions that would be archived (started before %s): %zu\n",
                        before.toString(Qt::ISODate).toUtf8().constData(), sessions.size());
            return 0;
        }
        std::vector<SessionArchiveEntry> done;
        try {
            done = archiveSessions(*records.db, store, records.user, before, dir,
                                   [](int n, int total, qint64 id) {
                                       if (id != 0) {
                                           std::fprintf(stderr,
                                                        "softcpm-cli: archiving session %lld "
                                                        "(%d of %d)\n",
                                                        static_cast<long long>(id), n + 1, total);
                                       }
                                   });
        } catch (const RecordsError&) {
            std::fprintf(stderr,
                         "softcpm-cli: the sessions before this one are archived; this "
                         "one and those after it are unchanged\n");
            throw;
        }
        for (const SessionArchiveEntry& e : done) {
            std::printf("session %lld: %lld samples archived to %s\n",
                        static_cast<long long>(e.sessionId), static_cast<long long>(e.sampleCount),
                        e.file.toLocal8Bit().constData());
        }
        std::printf("sessions archived: %zu\n", done.size());
        return 0;
    });
}

int restoreCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage =
            QStringLiteral("softcpm-cli restore --db DB --as ADMIN --file ARCHIVE");
        const Options o(args, {kDb, kAs, kUser, QStringLiteral("--file")}, {}, usage);
        const QString dbText =
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://..."));
        const QString file =
            o.required(QStringLiteral("--file"), QStringLiteral("an archive file"));
        if (!QFileInfo(file).isFile()) {
            throw InputError(text(QStringLiteral("--file %1: no such file").arg(file)));
        }
        CliRecords records = openRecordsAs(dbText, o.login(), o.loginOption());
        RecordStore store(*records.db);
        const qint64 id = restoreSession(*records.db, store, records.user, file);
        std::printf("session %lld: samples restored from %s\n", static_cast<long long>(id),
                    file.toLocal8Bit().constData());
        return 0;
    });
}

int loadtestCommand(const QStringList& args) {
    return guarded([&] {
        const QString usage =
            QStringLiteral("softcpm-cli loadtest --db DB --stations N --minutes M");
        const Options o(args, {kDb, QStringLiteral("--stations"), QStringLiteral("--minutes")}, {},
                        usage);
        LoadTestConfig config;
        config.location = DatabaseLocation::parse(
            o.required(kDb, QStringLiteral("an SQLite file or postgresql://...")));
        const double stations = o.number(QStringLiteral("--stations"), 1, 1000, QStringLiteral(""));
        if (stations != std::floor(stations)) {
            throw InputError(
                text(QStringLiteral("--stations: '%1' is not a whole number").arg(stations)));
        }
        config.stations = static_cast<int>(stations);
        config.minutes = o.number(QStringLiteral("--minutes"), 0.05, 600, QStringLiteral("min"));
        std::printf("loadtest: %d station(s) at 1 kHz for %.2f min into %s\n", config.stations,
                    config.minutes, config.location.displayName().toLocal8Bit().constData());
        std::fflush(stdout);
        double nextPrint = 10.0;
        const LoadTestResult r = runLoadTest(config, [&](double t, const LoadTestResult& now) {
            if (t < nextPrint) return;
            nextPrint += 10.0;
            double lag = 0.0;
            std::uint64_t behind = 0;
            for (const LoadTestStation& s : now.stations) {
                lag = std::max(lag, s.maxLagS);
                behind += s.produced - s.committed;
            }
            std::printf("  %5.0f s: worst lag so far %.3f s, %llu samples not yet committed\n", t,
                        lag, static_cast<unsigned long long>(behind));
            std::fflush(stdout);
        });
        std::printf("station session  produced committed  lost ring_full max_lag_s\n");
        std::uint64_t produced = 0;
        std::uint64_t lost = 0;
        double worstLag = 0.0;
        int failures = 0;
        for (std::size_t i = 0; i < r.stations.size(); ++i) {
            const LoadTestStation& s = r.stations[i];
            std::printf(
                "%7zu %7lld %9llu %9llu %5llu %9llu %9.3f%s%s\n", i + 1,
                static_cast<long long>(s.sessionId), static_cast<unsigned long long>(s.produced),
                static_cast<unsigned long long>(s.committed),
                static_cast<unsigned long long>(s.lost()),
                static_cast<unsigned long long>(s.ringFull), s.maxLagS,
                s.failure.isEmpty() ? "" : " failed: ", s.failure.toLocal8Bit().constData());
            produced += s.produced;
            lost += s.lost();
            worstLag = std::max(worstLag, s.maxLagS);
            failures += s.failure.isEmpty() ? 0 : 1;
        }
        const double seconds = std::max(r.seconds, 1e-9);
        std::printf(
            "total: %d stations, %.1f s, %llu samples (%.0f/s), lost %llu, worst lag %.3f s\n"
            "server: %lld sample_blocks rows (%.1f rows/s), %lld bytes (%.0f bytes/s, %.2f bytes "
            "per sample)\n",
            config.stations, r.seconds, static_cast<unsigned long long>(produced),
            static_cast<double>(produced) / seconds, static_cast<unsigned long long>(lost),
            worstLag, static_cast<long long>(r.serverRows),
            static_cast<double>(r.serverRows) / seconds, static_cast<long long>(r.serverBytes),
            static_cast<double>(r.serverBytes) / seconds,
            produced > 0 ? static_cast<double>(r.serverBytes) / static_cast<double>(produced)
                         : 0.0);
        const bool ok = lost == 0 && worstLag <= 1.0 && failures == 0;
        std::printf("%s\n", ok ? "PASS: no sample lost, lag <= 1 s"
                               : "LIMIT: samples lost, a station failed or lag > 1 s");
        return ok ? 0 : 1;
    });
}

}  // namespace softcpm
