#pragma once
/// @file RecordsTestSupport.h
/// Shared by the recorder test and the records benchmark: a running session to record into,
/// without RecordStore's slow password hash (a test user is inserted directly).

#include <QDateTime>
#include <QRandomGenerator>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>

#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"

namespace softcpm::test_support {

/// Inserts a therapist of its own (a PostgreSQL test database may hold others) and begins a
/// simulated ASTFC session for it; returns the session id. Throws RecordsError.
inline qint64 beginScratchSession(Database& db, const QString& programVersion) {
    const QString login = QStringLiteral("%1-%2-%3")
                              .arg(programVersion)
                              .arg(QDateTime::currentMSecsSinceEpoch())
                              .arg(QRandomGenerator::global()->generate());
    QSqlQuery q(db.sql());
    q.prepare(
        QStringLiteral("INSERT INTO users (login, full_name, role, password_hash, active, "
                       "created_at) VALUES (?, ?, ?, ?, 1, ?) RETURNING id"));
    q.addBindValue(login);
    q.addBindValue(programVersion);
    q.addBindValue(QStringLiteral("therapist"));
    q.addBindValue(QStringLiteral("pbkdf2-sha256$1$AA==$AA=="));
    q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    if (!q.exec() || !q.next()) {
        throw RecordsError(QStringLiteral("scratch user: ") + q.lastError().text());
    }
    User actor;
    actor.id = q.value(0).toLongLong();
    actor.login = login;
    actor.fullName = programVersion;
    actor.role = Role::Therapist;
    q.finish();

    SessionRecord r;
    r.device = QStringLiteral("SIMULATION");
    r.simulation = true;
    r.station = Database::stationName();
    r.controllerKind = QStringLiteral("ASTFC");
    r.programVersion = programVersion;
    RecordStore store(db);
    return store.beginSession(actor, r);
}

}  // namespace softcpm::test_support
