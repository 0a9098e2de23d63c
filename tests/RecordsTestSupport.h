#pragma once
/// @file RecordsTestSupport.h
/// Shared by the recorder tests and the records benchmark: a running session to record into,
/// without RecordStore's slow password hash (a test user is inserted directly), and a
/// PostgreSQL database of its own on the test server.

#include <QCoreApplication>
#include <QDateTime>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <chrono>
#include <thread>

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

/// A database of its own on the test server (created here, dropped afterwards), so parallel
/// tests never share tables. Throws RecordsError when it cannot be created.
class PostgresScratchDatabase {
public:
    explicit PostgresScratchDatabase(const DatabaseLocation& server)
        : m_server(server),
          m_name(QStringLiteral("softcpm_recorder_%1_%2")
                     .arg(QCoreApplication::applicationPid())
                     .arg(QRandomGenerator::global()->generate())) {
        QString error;
        if (!adminExec(QStringLiteral("CREATE DATABASE ") + m_name, &error)) {
            throw RecordsError(error);
        }
        location = server;
        location.databaseName = m_name;
    }
    ~PostgresScratchDatabase() {
        // An autovacuum worker may still be on it for a moment (FORCE cannot end those).
        QString error;
        bool dropped = false;
        for (int attempt = 0; attempt < 20 && !dropped; ++attempt) {
            if (attempt > 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(250));
            }
            dropped = adminExec(
                QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(m_name), &error);
        }
        if (!dropped) {
            qWarning("scratch database not dropped: %s", qPrintable(error));
        }
    }
    DatabaseLocation location;

private:
    bool adminExec(const QString& sql, QString* error) {
        const QString connection = QStringLiteral("recorder-admin-") + m_name;
        bool ok = false;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection);
            db.setHostName(m_server.host);
            db.setPort(m_server.port);
            db.setUserName(m_server.user);
            db.setPassword(m_server.password);
            db.setDatabaseName(m_server.databaseName);
            QSqlQuery q(db);
            ok = db.open() && q.exec(sql);
            if (!ok) {
                *error = sql + QStringLiteral(": ") +
                         (db.isOpen() ? q.lastError().text() : db.lastError().text());
            }
            q.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(connection);
        return ok;
    }
    DatabaseLocation m_server;
    QString m_name;
};

}  // namespace softcpm::test_support
