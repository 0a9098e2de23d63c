// softcpm-cli: headless runs of the closed loop for engineers (docs/cli.md).
#include <QApplication>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>

#include "app/CliCommands.h"
#include "app/CommissioningCommands.h"
#include "app/RecordsCommands.h"
#include "app/SessionCommandLine.h"
#include "ui/records/MigrationProgress.h"
#include "ui/records/PrivateFiles.h"

#ifndef SOFTCPM_VERSION
#define SOFTCPM_VERSION "unknown"
#endif

namespace {
const char* const kUsage =
    "usage: softcpm-cli COMMAND ...\n"
    "  run SCENARIO.json [--plant PLANT.json] [--gains GAINS.json] --out DIR\n"
    "      [--bumpless-start]                             start from the valves' holding dp\n"
    "                                                     simulate a scenario; writes\n"
    "                                                     DIR/samples.csv and DIR/metrics.json\n"
    "  reproduce-paper --out DIR                          the paper's experiments with ASTFC,\n"
    "                                                     FSMC and PID; writes results.md, plots\n"
    "  evaluate --plants FAMILY.json --scenarios DIR --out DIR\n"
    "          [--controllers KIND[:name=value...],...] [--gains GAINS.json] [--threads N]\n"
    "          [--commission [--phase-margin DEG] [--gain-margin DB]]\n"
    "                                                     every plant x scenario x controller;\n"
    "                                                     writes evaluation.md and .json\n"
    "  session --device sim|sim-realtime|modbus://HOST:PORT|comedi:/dev/comediN\n"
    "          --scenario SESSION.json [--out DIR] [--db DB --user LOGIN [--patient R\n"
    "          [--plan accept|scenario]]] [--device-config DEVICE.json] [--gains GAINS.json]\n"
    "          [--cpu N]\n"
    "                                                     a whole CPM session through the engine;\n"
    "                                                     --out writes samples.csv, events.csv,\n"
    "                                                     timing.json; --db records it\n"
    "  plant-params                                       every plant parameter as JSON\n"
    "  identify --device sim|modbus://HOST:PORT|comedi:/dev/comediN --out DIR\n"
    "          [--device-config DEVICE.json] [--plant PLANT.json] [--nominal-pressure BAR]\n"
    "          [--angles A,B,C] [--db DB --user LOGIN]  (--db: the stored model is audited)\n"
    "          --no-patient-attached                      identify valves, b, static map and\n"
    "                                                     friction; writes DIR/model.json and\n"
    "                                                     stores it in DEVICE.json\n"
    "  tune --model DIR/model.json --out DIR2 [--phase-margin DEG] [--gain-margin DB]\n"
    "          [--reference-period S] [--name NAME]     ASTFC, PID and FSMC gains with stated\n"
    "                                                     margins; writes DIR2/gains.json\n"
    "  whatif (--samples SAMPLES.csv | --db DB --user LOGIN --session ID)\n"
    "          --model DIR/model.json --gains DIR2/gains.json\n"
    "          [--controller ASTFC|PID|FSMC] [--period S] --out DIR3\n"
    "                                                     a recorded motion replayed on the\n"
    "                                                     identified plant with the gains\n"
    "  gains list|save|show --db DB --user LOGIN [--controller K] [--name NAME]\n"
    "          [--gains GAINS.json (save)] [--out GAINS.json (show)]\n"
    "                                                     named gain sets in the records, with\n"
    "                                                     their predicted margins (audited)\n"
    "records (DB: an existing SQLite file or postgresql://USER@HOST:PORT/DB, whose password\n"
    "comes from PGPASSWORD, ~/.pgpass (mode 0600) or a service file, never from DB; the acting\n"
    "user's password in SOFTCPM_PASSWORD, a new user's in SOFTCPM_NEW_PASSWORD):\n"
    "  user add --db DB --login L --name NAME --role therapist|engineer|administrator\n"
    "           [--as ADMIN]                              (the first user: an administrator;\n"
    "                                                     creates DB when it does not exist)\n"
    "  user lockouts --db DB --as ADMIN                   logins with failed sign-ins in a row\n"
    "  user unlock --db DB --as ADMIN --login L           clears a login's failures and wait\n"
    "  patient add --db DB --as LOGIN --record-number R --name NAME --born YYYY-MM-DD\n"
    "           --joint knee --side left|right --lower DEG --upper DEG --max-speed DEG/S\n"
    "           --minutes MIN [--notes TEXT]              a patient and their prescription\n"
    "  patient prescribe --db DB --as LOGIN --record-number R --lower DEG --upper DEG\n"
    "           --max-speed DEG/S --minutes MIN [--valid-from YYYY-MM-DD]   a new prescription\n"
    "  sessions --db DB --as LOGIN [--patient R]          list the recorded sessions\n"
    "  plan set --db DB --as LOGIN --patient R [--prescription ID] --start-lower DEG\n"
    "           --start-upper DEG --start-speed DEG/S --goal-lower DEG --goal-upper DEG\n"
    "           --goal-speed DEG/S --range-step DEG --speed-step DEG/S [--no-hold-on-reverse]\n"
    "           [--no-hold-on-patient-stop] [--no-hold-on-incomplete]\n"
    "                                                     a therapy plan for a prescription\n"
    "  plan show --db DB --as LOGIN --patient R [--prescription ID]\n"
    "                                                     the plan, planned vs achieved\n"
    "  plan propose --db DB --as LOGIN --patient R        the next session's proposal"
    "  export --db DB --user LOGIN --session ID --out DIR [--pdf-only|--no-pdf|--format hdf5]\n"
    "                                                     samples.csv, events.csv, session.json,\n"
    "                                                     report.pdf\n"
    "  archive --db DB --as ADMIN --before YYYY-MM-DD --to DIR [--dry-run]\n"
    "                                                     move older sessions' samples into one\n"
    "                                                     archive file each (administrator)\n"
    "  restore --db DB --as ADMIN --file ARCHIVE          put an archived session's samples back\n"
    "  loadtest --db DB --stations N --minutes M          N stations recording at 1 kHz into one\n"
    "                                                     (scratch) database: lag, loss, load\n"
    "  --help, --version                                  this text; the version\n"
    "exit codes: 0 ok, 1 run failed or ended by a fault, 2 bad input (nothing written)\n";

/// The command's own exit code. May throw: main() turns that into exit 1 with the message.
int runCommand(const QString& command, const QStringList& args) {
    if (command == QLatin1String("run")) {
        return softcpm::runScenarioCommand(args);
    }
    if (command == QLatin1String("evaluate")) {
        return softcpm::evaluateCommand(args);
    }
    if (command == QLatin1String("whatif")) {
        return softcpm::whatIfCommand(args);
    }
    if (command == QLatin1String("gains")) {
        return softcpm::gainsCommand(args);
    }
    if (command == QLatin1String("tune")) {
        return softcpm::tuneCommand(args);
    }
    if (command == QLatin1String("identify")) {
        return softcpm::identifyCommand(args);
    }
    if (command == QLatin1String("session")) {
        return softcpm::sessionCommand(args);
    }
    if (command == QLatin1String("plant-params")) {
        return softcpm::plantParamsCommand(args);
    }
    if (command == QLatin1String("reproduce-paper")) {
        return softcpm::reproducePaperCommand(args);
    }
    if (command == QLatin1String("user")) {
        return softcpm::userCommand(args);
    }
    if (command == QLatin1String("patient")) {
        return softcpm::patientCommand(args);
    }
    if (command == QLatin1String("plan")) {
        return softcpm::planCommand(args);
    }
    if (command == QLatin1String("sessions")) {
        return softcpm::sessionsCommand(args);
    }
    if (command == QLatin1String("export")) {
        return softcpm::exportCommand(args);
    }
    if (command == QLatin1String("archive")) {
        return softcpm::archiveCommand(args);
    }
    if (command == QLatin1String("restore")) {
        return softcpm::restoreCommand(args);
    }
    if (command == QLatin1String("loadtest")) {
        return softcpm::loadtestCommand(args);
    }
    std::fprintf(stderr, "softcpm-cli: unknown command '%s'\n%s", command.toLocal8Bit().constData(),
                 kUsage);
    return 2;
}

}  // namespace

int main(int argc, char* argv[]) {
    softcpm::useOwnerOnlyUmask();  // patient data: whatever this process creates is owner-only
    // Our options as given: QApplication takes some of its own out of argv (it would eat
    // "--session ID" of export as a session-management option).
    QStringList args;
    for (int i = 1; i < argc; ++i) {
        args << QString::fromLocal8Bit(argv[i]);
    }
    // Only reproduce-paper and export render plots; they need a GUI application, but no screen.
    const bool renders = argc > 1 && (std::strcmp(argv[1], "reproduce-paper") == 0 ||
                                      std::strcmp(argv[1], "export") == 0);
    std::unique_ptr<QCoreApplication> app;
    if (renders) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        app = std::make_unique<QApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    // The same names as the GUI: both find the same default database and settings.
    QCoreApplication::setOrganizationName(QStringLiteral("SoftCPM"));
    QCoreApplication::setApplicationName(QStringLiteral("SoftCPM"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SOFTCPM_VERSION));
    if (!args.isEmpty() && args.front() == QLatin1String("--version")) {
        std::printf("softcpm-cli %s\n", SOFTCPM_VERSION);
        return 0;
    }
    if (args.isEmpty() || args.front() == QLatin1String("--help") ||
        args.front() == QLatin1String("-h")) {
        std::fputs(kUsage, args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? 2 : 0;
    }
    const QString command = args.takeFirst();
    // A database of an older schema is migrated when a command opens it: say how far it got,
    // on one line of stderr that is rewritten (a conversion of many sessions takes minutes).
    softcpm::setMigrationProgressHandler([](const softcpm::MigrationProgress& p) {
        const int percent = p.total > 0 ? static_cast<int>(100 * p.done / p.total) : 100;
        std::fprintf(stderr, "\rsoftcpm-cli: migrating the records: %s: %3d %% (%lld of %lld)",
                     p.what.toLocal8Bit().constData(), percent, static_cast<long long>(p.done),
                     static_cast<long long>(p.total));
        if (p.done >= p.total) std::fputc('\n', stderr);
        std::fflush(stderr);
    });
    // Every command reports its own bad input (exit 2) and failures (exit 1); anything that
    // still escapes is a failure with its message, never an abort.
    try {
        return runCommand(command, args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "softcpm-cli %s: failed: %s\n", command.toLocal8Bit().constData(),
                     e.what());
    } catch (...) {
        std::fprintf(stderr, "softcpm-cli %s: failed with an unknown error\n",
                     command.toLocal8Bit().constData());
    }
    return 1;
}
