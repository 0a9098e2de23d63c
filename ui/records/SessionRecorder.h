#pragma once
/// @file SessionRecorder.h
/// The writer thread of one recorded session: it drains the engine's logger ring and event
/// ring and inserts what it took into the samples and events tables in one transaction about
/// every 100 ms (synchronous=FULL: a committed batch survives a crash or power loss). The
/// control thread never touches the database; when the database fails (disk full, locked,
/// gone) the recorder stops writing, keeps draining so the engine never sees a full ring, and
/// reports failed() so the owner puts the session in its safe state and shows the cause.

#include <QString>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "core/SafetyTypes.h"
#include "core/SpscRing.h"
#include "devices/ControlEngine.h"
#include "ui/records/Database.h"
#include "ui/records/SessionMetrics.h"

namespace softcpm {

struct RecorderOptions {
    double batchPeriodS = 0.1;  ///< one transaction about this often
};

/// What the recorder has done so far. Any thread (snapshot).
struct RecorderStats {
    std::uint64_t samplesCommitted = 0;
    std::uint64_t eventsCommitted = 0;
    std::uint64_t batches = 0;
    std::uint64_t sequenceGaps = 0;  ///< samples the engine dropped (ring full)
    std::size_t ringHighWater = 0;   ///< most samples waiting in the logger ring at a drain
    double maxBatchMs = 0.0;         ///< slowest transaction
};

class SessionRecorder {
public:
    /// Records into session @p sessionId (already begun with RecordStore::beginSession) of the
    /// database at @p location (the thread opens its own connection). Starts nothing.
    /// The rings must outlive the recorder; the recorder becomes their only consumer.
    /// Owner thread (GUI or CLI).
    SessionRecorder(DatabaseLocation location, qint64 sessionId,
                    SpscRing<EngineSample>& loggerRing, SpscRing<SessionEvent>& eventRing,
                    RecorderOptions options = {});
    ~SessionRecorder();  ///< finish() if still running

    /// Starts the writer thread. False with @p error when the database cannot be opened.
    bool start(QString* error);
    /// Lock-step use without a thread: drains and commits once on the calling thread (opens
    /// the connection on first use). False when the database failed.
    bool drainOnce();
    /// Drains what is left, commits, stops the thread. Returns the final stats. Owner thread.
    RecorderStats finish();

    /// True once a write failed; failure() says why (e.g. "database or disk is full").
    /// Any thread.
    bool failed() const noexcept { return m_failed.load(std::memory_order_acquire); }
    QString failure() const;
    RecorderStats stats() const;
    /// Metrics so far; the final ones after finish(). Owner thread after finish(), else a copy
    /// under the recorder's lock.
    SessionMetrics metrics() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    std::atomic<bool> m_failed{false};
};

}  // namespace softcpm
