#pragma once
/// @file MigrationProgress.h
/// Progress of a long schema migration step (the conversion of every sample to blocks in
/// migration 2 -> 3), for the CLI's progress line and the GUI's progress dialog. Database::open
/// runs the migrations, so the program installs one handler for the process before it opens
/// the database.

#include <QString>
#include <functional>

namespace softcpm {

struct MigrationProgress {
    QString what;     ///< "converting the samples to blocks"
    qint64 done = 0;  ///< units done (samples)
    qint64 total = 0;
};

/// Called on the migrating thread during long steps. It may throw RecordsError to abandon the
/// migration: the step's transaction is rolled back and the database stays as it was.
using MigrationProgressHandler = std::function<void(const MigrationProgress&)>;

/// Installs the process-wide handler (empty: none) and returns the previous one. Any thread;
/// install it before the migrating thread opens the database.
MigrationProgressHandler setMigrationProgressHandler(MigrationProgressHandler handler);

/// Calls the installed handler, if any. The migrating thread.
void reportMigrationProgress(const MigrationProgress& progress);

}  // namespace softcpm
