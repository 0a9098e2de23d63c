#include "ui/records/SessionRecorder.h"

#include "ui/records/SampleStorage.h"

#include <pthread.h>
#include <sqlite3.h>

#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <future>
#include <optional>
#include <vector>

namespace softcpm {

namespace {

using Clock = std::chrono::steady_clock;

const char* const kEventInsert =
    "INSERT INTO events (session_id, time_s, kind, cause, from_state, to_state, value, "
    "limit_value, channel, detail) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";

const char* const kSessionUpdate =
    "UPDATE sessions SET sample_count = ?, last_sample_time_s = ? WHERE id = ?";

/// NaN and infinity (a sensor fault's reading) are stored as NULL: SQLite cannot hold NaN and
/// both databases then read the same.
QVariant real(double value) {
    return std::isfinite(value) ? QVariant(value) : QVariant(QMetaType(QMetaType::Double));
}

/// The driver's message in words a clinician can act on; SQLite's own texts already are
/// ("database or disk is full", "database is locked"), PostgreSQL's get the same words in
/// front for the same causes.
QString plainWords(const QSqlError& error, bool postgres) {
    QString text = error.databaseText().trimmed();
    if (text.isEmpty()) {
        text = error.driverText().trimmed();
    }
    if (text.isEmpty()) {
        text = QStringLiteral("unknown database error");
    }
    if (postgres) {
        const QString code = error.nativeErrorCode();
        if (code.startsWith(QLatin1String("53"))) {  // insufficient resources: disk full, ...
            return QStringLiteral("database or disk is full: ") + text;
        }
        if (code == QLatin1String("55P03") || code == QLatin1String("40P01") ||
            code == QLatin1String("57014")) {  // lock not available, deadlock, lock timeout
            return QStringLiteral("database is locked: ") + text;
        }
    }
    return text;
}

/// The SQLite connection under a Qt SQL one (QSqlDriver::handle(), documented for this use),
/// or nullptr. Qt's SQLite plugin links the system libsqlite3, the one we link.
sqlite3* sqliteHandleOf(QSqlDatabase& db) {
    const QVariant handle = db.driver()->handle();
    if (handle.isValid() && qstrcmp(handle.typeName(), "sqlite3*") == 0) {
        return *static_cast<sqlite3* const*>(handle.constData());
    }
    return nullptr;
}

QSqlError sqliteError(sqlite3* db) {
    return QSqlError(QString(), QString::fromUtf8(sqlite3_errmsg(db)), QSqlError::StatementError,
                     QString::number(sqlite3_errcode(db)));
}

}  // namespace

struct SessionRecorder::Impl {
    Impl(DatabaseLocation where, qint64 session, SpscRing<EngineSample>& samples,
         SpscRing<SessionEvent>& events, RecorderOptions opts, std::atomic<bool>& failedFlag)
        : location(std::move(where)),
          sessionId(session),
          sampleRing(samples),
          eventRing(events),
          options(std::move(opts)),
          failed(failedFlag) {
        sampleBuffer.reserve(sampleRing.capacity());
        eventBuffer.reserve(eventRing.capacity());
    }

    const DatabaseLocation location;
    const qint64 sessionId;
    SpscRing<EngineSample>& sampleRing;
    SpscRing<SessionEvent>& eventRing;
    const RecorderOptions options;
    std::atomic<bool>& failed;

    // --- the writer's side (its thread, or the lock-step caller) ------------------------
    std::unique_ptr<Database> db;
    // SQLite: the transaction statements go straight to the SQLite API on Qt's connection
    // (BEGIN IMMEDIATE, and a rollback only when one is open).
    sqlite3* lite = nullptr;
    std::optional<SampleBlockWriter> blockWriter;  // one block per batch (<= 128 samples)
    std::optional<QSqlQuery> eventInsert;
    std::optional<QSqlQuery> sessionUpdate;
    bool connectionTried = false;
    bool writing = false;
    std::vector<EngineSample> sampleBuffer;
    std::vector<SessionEvent> eventBuffer;
    std::uint64_t nextSequence = 0;
    bool haveSequence = false;
    std::uint64_t committedSamples = 0;
    double lastSampleTimeS = 0.0;

    // --- shared with the owner, under mutex ----------------------------------------------
    mutable std::mutex mutex;
    RecorderStats stats;
    SessionMetrics metrics;
    QString failure;

    // --- thread control -----------------------------------------------------------------
    std::thread thread;
    std::mutex wakeMutex;
    std::condition_variable wake;
    bool stopRequested = false;    // under wakeMutex
    std::promise<QString> opened;  // the thread's connection: "" or why not
    bool finished = false;         // owner thread only

    /// Opens the writer's connection on the calling thread; "" or why not.
    QString openConnection() {
        connectionTried = true;
        try {
            db = Database::open(location);
            // A CLI or GUI started beside this one must not mark our live session interrupted.
            db->holdRunningSession(sessionId);
            if (options.connectionSetup) {
                options.connectionSetup(*db);
            }
        } catch (const RecordsError& e) {
            db.reset();
            return e.message();
        } catch (const std::exception& e) {
            db.reset();
            return QString::fromLocal8Bit(e.what());
        }
        lite = db->isPostgres() ? nullptr : sqliteHandleOf(db->sql());
        if (!db->isPostgres() && lite == nullptr) {
            db.reset();
            return QStringLiteral("the SQLite driver does not expose its connection");
        }
        writing = true;
        return QString();
    }

    void closeConnection() {
        lite = nullptr;
        blockWriter.reset();
        eventInsert.reset();
        sessionUpdate.reset();
        db.reset();
        writing = false;
    }

    void fail(const QString& why) {
        {
            std::lock_guard lock(mutex);
            if (failure.isEmpty()) {
                failure = why;
            }
        }
        failed.store(true, std::memory_order_release);
    }

    /// A statement prepared once on this connection.
    QSqlQuery* prepared(std::optional<QSqlQuery>& slot, const QString& sql, QSqlError* error) {
        if (!slot) {
            slot.emplace(db->sql());
            slot->setForwardOnly(true);
            if (!slot->prepare(sql)) {
                *error = slot->lastError();
                slot.reset();
                return nullptr;
            }
        }
        return &*slot;
    }

    bool liteExec(const char* sql, QSqlError* error) {
        if (sqlite3_exec(lite, sql, nullptr, nullptr, nullptr) != SQLITE_OK) {
            *error = sqliteError(lite);
            return false;
        }
        return true;
    }

    bool begin(QSqlError* error) {
        if (db->isPostgres()) {
            if (!db->sql().transaction()) {
                *error = db->sql().lastError();
                return false;
            }
            return true;
        }
        // IMMEDIATE takes the write lock now (waiting busy_timeout for it), instead of failing
        // half-way through the batch when a deferred read lock cannot be upgraded.
        return liteExec("BEGIN IMMEDIATE", error);
    }

    bool commit(QSqlError* error) {
        if (db->isPostgres()) {
            if (!db->sql().commit()) {
                *error = db->sql().lastError();
                return false;
            }
            return true;
        }
        return liteExec("COMMIT", error);
    }

    void rollback() {
        if (db->isPostgres()) {
            db->sql().rollback();
            return;
        }
        if (sqlite3_get_autocommit(lite) == 0) {  // a transaction is open
            QSqlError ignored;
            liteExec("ROLLBACK", &ignored);
        }
    }

    bool insertSamples(QSqlError* error) {
        if (!blockWriter) blockWriter.emplace(db->sql());
        try {
            return blockWriter->insert(sessionId, sampleBuffer, error);
        } catch (const std::exception& e) {  // the compressor could not allocate
            *error =
                QSqlError(QString::fromLocal8Bit(e.what()), QString(), QSqlError::UnknownError);
            return false;
        }
    }

    bool insertEvents(QSqlError* error) {
        if (eventBuffer.empty()) {
            return true;
        }
        QSqlQuery* q = prepared(eventInsert, QString::fromLatin1(kEventInsert), error);
        if (q == nullptr) {
            return false;
        }
        for (const SessionEvent& e : eventBuffer) {
            QString detail = QStringLiteral("");
            if (e.kind == EventKind::CommandRefused && std::isfinite(e.value)) {
                detail = QString::fromLatin1(
                    sessionCommandName(static_cast<SessionCommand>(static_cast<int>(e.value))));
            }
            q->bindValue(0, sessionId);
            q->bindValue(1, e.timeS);
            q->bindValue(2, QString::fromLatin1(eventKindName(e.kind)));
            // Empty, not NULL: the text columns are NOT NULL DEFAULT ''.
            q->bindValue(3, e.fault == FaultKind::None
                                ? QStringLiteral("")
                                : QString::fromLatin1(faultKindName(e.fault)));
            q->bindValue(4, QString::fromLatin1(sessionStateName(e.fromState)));
            q->bindValue(5, QString::fromLatin1(sessionStateName(e.toState)));
            q->bindValue(6, real(e.value));
            q->bindValue(7, real(e.limit));
            q->bindValue(8, static_cast<int>(e.channel));
            q->bindValue(9, detail);
            if (!q->exec()) {
                *error = q->lastError();
                return false;
            }
        }
        return true;
    }

    bool updateSession(std::uint64_t sampleCount, double lastTimeS, QSqlError* error) {
        QSqlQuery* q = prepared(sessionUpdate, QString::fromLatin1(kSessionUpdate), error);
        if (q == nullptr) {
            return false;
        }
        q->bindValue(0, static_cast<qint64>(sampleCount));
        q->bindValue(1, lastTimeS);
        q->bindValue(2, sessionId);
        if (!q->exec()) {
            *error = q->lastError();
            return false;
        }
        if (q->numRowsAffected() != 1) {
            *error = QSqlError(QStringLiteral("session %1 is not in the database").arg(sessionId),
                               QString(), QSqlError::StatementError);
            return false;
        }
        return true;
    }

    /// One transaction with what is in the buffers. False with @p error (rolled back).
    bool writeBatch(QSqlError* error) {
        if (!begin(error)) {
            rollback();
            return false;
        }
        const std::uint64_t count = committedSamples + sampleBuffer.size();
        const double lastTime =
            sampleBuffer.empty() ? lastSampleTimeS : sampleBuffer.back().loop.timeS;
        if (!insertSamples(error) || !insertEvents(error) ||
            !updateSession(count, lastTime, error) || !commit(error)) {
            rollback();
            return false;
        }
        committedSamples = count;
        lastSampleTimeS = lastTime;
        return true;
    }

    /// Drains both rings once (at most one ring's worth each) and, while writing, commits
    /// what it took. Returns true when something was drained.
    bool drainAndWrite() {
        const std::size_t waiting = sampleRing.size();
        sampleBuffer.clear();
        eventBuffer.clear();
        EngineSample sample;
        while (sampleBuffer.size() < sampleRing.capacity() && sampleRing.tryPop(sample)) {
            sampleBuffer.push_back(sample);
        }
        SessionEvent event;
        while (eventBuffer.size() < eventRing.capacity() && eventRing.tryPop(event)) {
            eventBuffer.push_back(event);
        }
        std::uint64_t gaps = 0;
        for (const EngineSample& s : sampleBuffer) {
            if (haveSequence && s.sequence > nextSequence) {
                gaps += s.sequence - nextSequence;
            } else if (!haveSequence && s.sequence > 0) {
                gaps += s.sequence;  // the engine dropped the first ones already
            }
            nextSequence = s.sequence + 1;
            haveSequence = true;
        }
        {
            std::lock_guard lock(mutex);
            for (const SessionEvent& e : eventBuffer) {
                metrics.addEvent(e);
            }
            for (const EngineSample& s : sampleBuffer) {
                metrics.add(s);
            }
            stats.sequenceGaps += gaps;
            stats.ringHighWater = std::max(stats.ringHighWater, waiting);
            stats.samplesDrained += sampleBuffer.size();
            stats.eventsDrained += eventBuffer.size();
        }
        const bool drained = !sampleBuffer.empty() || !eventBuffer.empty();
        if (!writing || !drained) {
            return drained;
        }
        const auto t0 = Clock::now();
        QSqlError error;
        if (!writeBatch(&error)) {
            fail(plainWords(error, db->isPostgres()));
            closeConnection();  // stop writing; the rings are still drained
            return drained;
        }
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        std::lock_guard lock(mutex);
        stats.samplesCommitted += sampleBuffer.size();
        stats.eventsCommitted += eventBuffer.size();
        ++stats.batches;
        stats.maxBatchMs = std::max(stats.maxBatchMs, ms);
        stats.totalBatchMs += ms;
        return drained;
    }

    void drainRest() {
        while (drainAndWrite()) {
        }
    }
};

SessionRecorder::SessionRecorder(DatabaseLocation location, qint64 sessionId,
                                 SpscRing<EngineSample>& loggerRing,
                                 SpscRing<SessionEvent>& eventRing, RecorderOptions options)
    : m_impl(std::make_unique<Impl>(std::move(location), sessionId, loggerRing, eventRing,
                                    std::move(options), m_failed)) {}

SessionRecorder::~SessionRecorder() { finish(); }

bool SessionRecorder::start(QString* error) {
    Impl& d = *m_impl;
    if (d.thread.joinable() || d.connectionTried || d.finished) {
        if (error != nullptr) {
            *error = QStringLiteral("the recorder was already started");
        }
        return false;
    }
    d.connectionTried = true;
    std::future<QString> result = d.opened.get_future();
    d.thread = std::thread([this] { threadMain(); });
    const QString why = result.get();
    if (!why.isEmpty()) {
        d.thread.join();
        d.finished = true;
        if (error != nullptr) {
            *error = why;
        }
        return false;
    }
    return true;
}

void SessionRecorder::threadMain() {
    Impl& d = *m_impl;
    pthread_setname_np(pthread_self(), "softcpm-record");
    const QString why = d.openConnection();
    d.opened.set_value(why);
    if (!why.isEmpty()) {
        return;
    }
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::max(0.001, d.options.batchPeriodS)));
    auto next = Clock::now() + period;
    for (;;) {
        {
            std::unique_lock lock(d.wakeMutex);
            if (d.wake.wait_until(lock, next, [&d] { return d.stopRequested; })) {
                break;
            }
        }
        d.drainAndWrite();
        next += period;
        const auto now = Clock::now();
        if (next < now) {
            next = now;  // a slow batch: drain again at once, do not pile up deadlines
        }
    }
    d.drainRest();
    d.closeConnection();
}

bool SessionRecorder::drainOnce() {
    Impl& d = *m_impl;
    if (d.thread.joinable() || d.finished) {
        return !failed();
    }
    if (!d.connectionTried) {
        const QString why = d.openConnection();
        if (!why.isEmpty()) {
            d.fail(why);
        }
    }
    d.drainAndWrite();
    return !failed();
}

RecorderStats SessionRecorder::finish() {
    Impl& d = *m_impl;
    if (!d.finished) {
        d.finished = true;
        if (d.thread.joinable()) {
            {
                std::lock_guard lock(d.wakeMutex);
                d.stopRequested = true;
            }
            d.wake.notify_all();
            d.thread.join();
        } else {
            // Lock-step (or never drained): the rest on this thread.
            if (!d.connectionTried) {
                const QString why = d.openConnection();
                if (!why.isEmpty()) {
                    d.fail(why);
                }
            }
            d.drainRest();
            d.closeConnection();
        }
    }
    return stats();
}

QString SessionRecorder::failure() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->failure;
}

RecorderStats SessionRecorder::stats() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->stats;
}

SessionMetrics SessionRecorder::metrics() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->metrics;
}

}  // namespace softcpm
