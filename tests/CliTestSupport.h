#pragma once
/// @file CliTestSupport.h
/// Shared by the tests that run the softcpm-cli binary (SOFTCPM_CLI_PATH) end to end: one run
/// with the passwords in the environment (never on the command line), and the short lock-step
/// session scenario they record.

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace softcpm::test_support {

struct CliRun {
    int exitCode = -1;
    QString out;
    QString err;
    QString all() const { return out + err; }
};

/// Runs softcpm-cli with @p args on the offscreen platform; @p password goes into
/// SOFTCPM_PASSWORD and @p newPassword into SOFTCPM_NEW_PASSWORD (unset when empty). A run
/// that has not ended after @p timeoutMs is killed (exitCode -1, err "timed out").
inline CliRun runCli(const QStringList& args, const QString& password = QString(),
                     const QString& newPassword = QString(), int timeoutMs = 300000) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("SOFTCPM_PASSWORD"));
    env.remove(QStringLiteral("SOFTCPM_NEW_PASSWORD"));
    if (!password.isEmpty()) {
        env.insert(QStringLiteral("SOFTCPM_PASSWORD"), password);
    }
    if (!newPassword.isEmpty()) {
        env.insert(QStringLiteral("SOFTCPM_NEW_PASSWORD"), newPassword);
    }
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    process.setProcessEnvironment(env);
    process.start(QStringLiteral(SOFTCPM_CLI_PATH), args);
    CliRun run;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        run.err = QStringLiteral("timed out");
        return run;
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    run.err = QString::fromLocal8Bit(process.readAllStandardError());
    return run;
}

// 3 cycles of 10 deg at 10 deg/s, short pauses: about 10 s of simulated time.
// --device sim runs in lock-step, but the supervisor still times each read with the wall
// clock: under a parallel build a preempted read took 20 ms against the default 10 ms
// (device_timeout at 0.72 s, measured here); 1 s leaves a margin of 50x.
inline const char* const kLockStepSessionScenario = R"({
  "controller": { "type": "ASTFC" },
  "session": { "lower_deg": 0, "upper_deg": 10, "speed_deg_per_s": 10,
               "acceleration_deg_per_s2": 40, "pause_lower_s": 0.2, "pause_upper_s": 0.2,
               "cycles": 3, "rest_angle_deg": 0 },
  "prescription": { "lower_deg": -40, "upper_deg": 40, "max_speed_deg_per_s": 30 },
  "supervisor": { "device_timeout_s": 1 },
  "seed": 3
})";

}  // namespace softcpm::test_support
