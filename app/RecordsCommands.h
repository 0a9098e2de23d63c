#pragma once
/// @file RecordsCommands.h
/// The records subcommands of softcpm-cli (docs/cli.md): users, patients, the session list and
/// session export, and the login shared with `softcpm-cli session --db`. Passwords come from
/// the environment (SOFTCPM_PASSWORD, SOFTCPM_NEW_PASSWORD), never from the command line.
/// Exit codes: 0 ok, 1 runtime failure (database cannot be opened or written), 2 bad input
/// (the message names the option and the allowed range), wrong password or missing role.
///
/// Thread: the main thread.

#include <QStringList>
#include <memory>

#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"

namespace softcpm {

/// An open records database and the user acting on it.
struct CliRecords {
    std::unique_ptr<Database> db;
    User user;
};

/// Opens the database named by --db (marking the sessions a crash left running as
/// interrupted) and logs @p login in with the password in SOFTCPM_PASSWORD.
/// Throws InputError (--db unparsable, SOFTCPM_PASSWORD unset, wrong login or password:
/// exit 2) or RecordsError (cannot open, not a SoftCPM database: exit 1).
CliRecords openRecordsAs(const QString& dbText, const QString& login, const QString& loginOption);

/// softcpm-cli user add --db DB --login L --name N --role ROLE [--as ADMIN]
int userCommand(const QStringList& args);
/// softcpm-cli patient add --db DB --as LOGIN --record-number R --name N --born YYYY-MM-DD
///     --joint J --side left|right --lower DEG --upper DEG --max-speed DEG/S --minutes MIN
///     [--notes TEXT];  softcpm-cli patient prescribe --db DB --as LOGIN --record-number R
///     --lower ... --upper ... --max-speed ... --minutes ... [--valid-from YYYY-MM-DD]
int patientCommand(const QStringList& args);
/// softcpm-cli plan set|show|propose --db DB --as LOGIN --patient R [--prescription ID] ...:
/// a prescription's therapy plan (ui/records/TherapyPlan.h), its sessions planned vs achieved,
/// and the next session's proposal. A plan that would leave the prescription: exit 2, the
/// message names the field and the limit, nothing written.
int planCommand(const QStringList& args);
/// softcpm-cli sessions --db DB --as LOGIN [--patient R]
int sessionsCommand(const QStringList& args);
/// softcpm-cli export --db DB --user LOGIN --session ID --out DIR [--pdf-only|--no-pdf]
/// (the PDF needs a QApplication; cli_main creates one for this command).
int exportCommand(const QStringList& args);
/// softcpm-cli archive --db DB --as ADMIN --before YYYY-MM-DD --to DIR [--dry-run]
/// (ui/records/SessionArchive.h): one archive file per session, samples removed from DB.
int archiveCommand(const QStringList& args);
/// softcpm-cli restore --db DB --as ADMIN --file ARCHIVE: the samples back into DB.
int restoreCommand(const QStringList& args);
/// softcpm-cli loadtest --db DB --stations N --minutes M (app/LoadTest.h): exit 0 when every
/// station lost nothing and lagged at most 1 s, 1 otherwise, 2 for bad input.
int loadtestCommand(const QStringList& args);

/// Maps a records exception to the exit code: 2 for PermissionDenied and InvalidRecord (the
/// request was wrong), 1 for any other RecordsError (the database failed). Prints it.
int reportRecordsError(const RecordsError& error);

}  // namespace softcpm
