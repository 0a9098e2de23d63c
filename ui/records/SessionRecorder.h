#pragma once
/// @file SessionRecorder.h
/// The writer thread of one recorded session: it drains the engine's logger ring and event
/// ring and inserts what it took into the sample_blocks and events tables in one transaction
/// about every 100 ms (synchronous=FULL: a committed batch survives a crash or power loss). The
/// control thread never touches the database; when the database fails (disk full, locked,
/// gone) the recorder stops writing, keeps draining so the engine never sees a full ring, and
/// reports failed() so the owner puts the session in its safe state and shows the cause.
///
/// What the owner (the GUI's SessionHost, softcpm-cli session) does: poll failed() at its
/// refresh rate; once true, post SessionCommand::EmergencyStop to the engine, show failure()
/// ("database or disk is full", "database is locked", ...) and, when the database still takes
/// writes, add a "recording_failed" note (RecordStore::addSessionNote) with that text. Stop the
/// engine before finish(), then store the status (sessionStatusFor()) and metrics().
///
/// Each batch transaction inserts the samples as one compressed block (SampleStorage.h; a batch
/// of more than 128 samples, after a stall, as several), the events and the session's
/// sample_count / last_sample_time_s, so a crash leaves a session whose counters match its
/// committed blocks and loses at most the batch in progress (about 100 ms).
/// The metrics see every drained sample, also those drained after a failure.

#include <QString>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "core/SafetyTypes.h"
#include "core/SpscRing.h"
#include "core/EngineSample.h"
#include "ui/records/Database.h"
#include "ui/records/SessionMetrics.h"

namespace softcpm {

struct RecorderOptions {
    double batchPeriodS = 0.1;  ///< one transaction about this often (thread mode)
    /// Runs on the writer's thread right after its connection opened, before any write
    /// (tests: PRAGMA max_page_count to simulate a full disk). Empty by default.
    std::function<void(Database&)> connectionSetup;
};

/// What the recorder has done so far. Any thread (snapshot).
struct RecorderStats {
    std::uint64_t samplesCommitted = 0;
    std::uint64_t eventsCommitted = 0;
    std::uint64_t samplesDrained = 0;  ///< taken from the ring (also after a failure)
    std::uint64_t eventsDrained = 0;
    std::uint64_t batches = 0;       ///< committed transactions
    std::uint64_t sequenceGaps = 0;  ///< samples the engine dropped (ring full)
    std::size_t ringHighWater = 0;   ///< most samples waiting in the logger ring at a drain
    double maxBatchMs = 0.0;         ///< slowest transaction
    double totalBatchMs = 0.0;       ///< all committed transactions together
};

class SessionRecorder {
public:
    /// Records into session @p sessionId (already begun with RecordStore::beginSession) of the
    /// database at @p location (the thread opens its own connection). Starts nothing.
    /// The rings must outlive the recorder; the recorder becomes their only consumer.
    /// Owner thread (GUI or CLI).
    SessionRecorder(DatabaseLocation location, qint64 sessionId, SpscRing<EngineSample>& loggerRing,
                    SpscRing<SessionEvent>& eventRing, RecorderOptions options = {});
    ~SessionRecorder();  ///< finish() if still running

    /// Starts the writer thread. False with @p error when the database cannot be opened.
    bool start(QString* error);
    /// Lock-step use without a thread: drains and commits once on the calling thread (opens
    /// the connection on first use). False when the database failed (the rings are drained
    /// anyway). Not while the thread runs; always from the same thread.
    bool drainOnce();
    /// Drains what is left, commits, stops the thread (or closes the lock-step connection).
    /// Returns the final stats. Stop the engine first: what it pushes afterwards is not
    /// recorded. Owner thread (the one that called start() or drainOnce()).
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
    void threadMain();
    std::unique_ptr<Impl> m_impl;
    std::atomic<bool> m_failed{false};
};

}  // namespace softcpm
