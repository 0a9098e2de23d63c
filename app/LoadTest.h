#pragma once
/// @file LoadTest.h
/// softcpm-cli loadtest: N stations recording at once into one records database, in one
/// process. Each station is a SessionRecorder (its own connection and writer thread, as on a
/// real station) fed at 1 kHz in real time with samples of the simulated joint running a CPM
/// session (computed once in lock-step, then replayed with each station's own sequence and
/// time). Measured per station: samples produced, committed and lost, and the lag of the
/// committed samples behind real time; for the server: rows inserted and bytes grown per second.

#include <QString>
#include <cstdint>
#include <functional>
#include <vector>

#include "ui/records/Database.h"

namespace softcpm {

struct LoadTestConfig {
    DatabaseLocation location;
    int stations = 1;
    double minutes = 1.0;
};

struct LoadTestStation {
    qint64 sessionId = 0;
    std::uint64_t produced = 0;   ///< samples the feeder made (1 per ms)
    std::uint64_t ringFull = 0;   ///< of those, dropped because the recorder's ring was full
    std::uint64_t committed = 0;  ///< samples in committed transactions
    double maxLagS = 0.0;         ///< worst (real time - time of the last committed sample)
    QString failure;              ///< the recorder's failure, if any
    std::uint64_t lost() const { return produced - committed; }
};

struct LoadTestResult {
    std::vector<LoadTestStation> stations;
    double seconds = 0.0;    ///< measured duration
    qint64 serverRows = 0;   ///< rows inserted into sample_blocks during the run
    qint64 serverBytes = 0;  ///< growth of sample_blocks on the server (or the file)
};

/// Runs the load test; @p progress (may be empty) is called about once a second on the
/// calling thread with the seconds elapsed and the stations so far. Throws RecordsError when
/// the database cannot be opened or a station cannot start (for example the server's
/// max_connections). Refuses (InvalidRecord) a database that holds patients: run it against a
/// scratch database. The calling thread.
LoadTestResult runLoadTest(const LoadTestConfig& config,
                           const std::function<void(double, const LoadTestResult&)>& progress);

}  // namespace softcpm
