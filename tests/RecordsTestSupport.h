#pragma once
/// @file RecordsTestSupport.h
/// Shared by the records and recorder tests and the records benchmark: the PostgreSQL test
/// server (a database of its own per test), and a running session to record into without
/// RecordStore's slow password hash (a test user is inserted directly).

#include <QCoreApplication>
#include <QDateTime>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QUrl>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"

namespace softcpm::test_support {

/// The PostgreSQL server of the tests (SOFTCPM_TEST_POSTGRES_URL, which .ci/run sets), or
/// nullopt when it is not set. SoftCPM refuses a password in a location; a URL that still holds
/// one (an older setup) has it moved into this process's PGPASSWORD, where libpq finds it.
inline std::optional<DatabaseLocation> postgresTestServer() {
    const QString text = qEnvironmentVariable("SOFTCPM_TEST_POSTGRES_URL");
    if (text.isEmpty()) return std::nullopt;
    QUrl url(text);
    if (!url.password().isEmpty()) {
        qputenv("PGPASSWORD", url.password(QUrl::FullyDecoded).toUtf8());
        url.setPassword(QString());
    }
    return DatabaseLocation::parse(url.toString(QUrl::FullyEncoded));
}

/// A database of its own on the PostgreSQL test server (created here, dropped afterwards), so
/// that parallel tests never share tables. Owner thread.
class PostgresScratchDatabase {
public:
    PostgresScratchDatabase(const DatabaseLocation& server, const QString& prefix)
        : m_server(server),
          m_name(QStringLiteral("%1_%2_%3")
                     .arg(prefix)
                     .arg(QCoreApplication::applicationPid())
                     .arg(QRandomGenerator::global()->generate())) {
        adminExec(QStringLiteral("CREATE DATABASE ") + m_name, &error);
        location = server;
        location.databaseName = m_name;
    }
    ~PostgresScratchDatabase() {
        // An autovacuum worker may still be on it for a moment (FORCE cannot end those).
        QString dropError;
        bool dropped = false;
        for (int attempt = 0; attempt < 20 && !dropped; ++attempt) {
            if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(250));
            dropped = adminExec(
                QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(m_name), &dropError);
        }
        if (!dropped) std::fprintf(stderr, "%s\n", qPrintable(dropError));
    }
    PostgresScratchDatabase(const PostgresScratchDatabase&) = delete;
    PostgresScratchDatabase& operator=(const PostgresScratchDatabase&) = delete;

    DatabaseLocation location;  ///< the scratch database
    QString error;              ///< why it could not be created; empty when it was

private:
    bool adminExec(const QString& sql, QString* failure) {
        const QString connection = QStringLiteral("scratch-admin-") + m_name;
        bool ok = false;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection);
            db.setHostName(m_server.host);
            db.setPort(m_server.port);
            db.setUserName(m_server.user);  // the password: PGPASSWORD or PGPASSFILE
            db.setDatabaseName(m_server.databaseName);
            QSqlQuery q(db);
            ok = db.open() && q.exec(sql);
            if (!ok) {
                *failure = sql + QStringLiteral(": ") +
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

/// Inserts a therapist of its own (a PostgreSQL test database may hold others) without the
/// slow password hash and returns it. Throws RecordsError.
inline User insertScratchTherapist(Database& db, const QString& name) {
    const QString login = QStringLiteral("%1-%2-%3")
                              .arg(name)
                              .arg(QDateTime::currentMSecsSinceEpoch())
                              .arg(QRandomGenerator::global()->generate());
    QSqlQuery q(db.sql());
    q.prepare(
        QStringLiteral("INSERT INTO users (login, full_name, role, password_hash, active, "
                       "created_at) VALUES (?, ?, ?, ?, 1, ?) RETURNING id"));
    q.addBindValue(login);
    q.addBindValue(name);
    q.addBindValue(QStringLiteral("therapist"));
    q.addBindValue(QStringLiteral("pbkdf2-sha256$1$AA==$AA=="));
    q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    if (!q.exec() || !q.next()) {
        throw RecordsError(QStringLiteral("scratch user: ") + q.lastError().text());
    }
    User actor;
    actor.id = q.value(0).toLongLong();
    actor.login = login;
    actor.fullName = name;
    actor.role = Role::Therapist;
    actor.active = true;
    return actor;
}

/// Begins a simulated ASTFC session for a therapist of its own; returns the session id.
/// Throws RecordsError.
inline qint64 beginScratchSession(Database& db, const QString& programVersion) {
    const User actor = insertScratchTherapist(db, programVersion);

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
