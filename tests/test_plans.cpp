// Therapy plans (issue 11, item 5): the proposal rule (first session, widen from the range
// reached, clamp at the goal and the prescription, hold after reverse-on-load, a patient stop
// or a session that did not complete, the step count), the validation of a plan against its
// prescription, and softcpm-cli plan set/show/propose with session --db recording the step.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <memory>

#include "CliTestSupport.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/TherapyPlan.h"

namespace softcpm {
namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_plans";
    static char* argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

Prescription prescription() {
    Prescription rx;
    rx.id = 7;
    rx.lowerDeg = -30;
    rx.upperDeg = 35;
    rx.maxSpeedDegPerS = 12;
    return rx;
}

TherapyPlan plan() {
    TherapyPlan p;
    p.id = 3;
    p.prescriptionId = 7;
    p.startLowerDeg = -10;
    p.startUpperDeg = 10;
    p.startSpeedDegPerS = 5;
    p.goalLowerDeg = -25;
    p.goalUpperDeg = 35;
    p.goalSpeedDegPerS = 10;
    p.rangeStepDeg = 5;
    p.speedStepDegPerS = 2;
    return p;
}

/// A completed session of step @p step that ran @p accepted and reached @p min .. @p max.
PlanSessionResult completed(int step, PlanSettings accepted, double min, double max) {
    PlanSessionResult r;
    r.sessionId = 40 + step;
    r.step = step;
    r.accepted = accepted;
    r.status = SessionStatus::Completed;
    r.reachedKnown = true;
    r.minAngleDeg = min;
    r.maxAngleDeg = max;
    return r;
}

TEST(PlanRule, TheFirstSessionGetsTheStartSettingsAndTheStepsToTheGoal) {
    const PlanProposal p = proposeNextSession(plan(), prescription(), std::nullopt);
    EXPECT_EQ(p.basis, QStringLiteral("first"));
    EXPECT_EQ(p.planId, 3);
    EXPECT_EQ(p.step, 1);
    // Upper end 10 -> 35 at 5 deg a session: 5 more sessions (the lower end needs 3, the
    // speed 5 -> 10 at 2 deg/s 3).
    EXPECT_EQ(p.steps, 6);
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -10);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 10);
    EXPECT_DOUBLE_EQ(p.settings.speedDegPerS, 5);
    EXPECT_EQ(p.basedOnSessionId, 0);
}

TEST(PlanRule, AnEasySessionWidensFromTheRangeReachedByTheStep) {
    const auto last = completed(1, {-10, 10, 5}, -9.7, 9.9);
    const PlanProposal p = proposeNextSession(plan(), prescription(), last);
    EXPECT_EQ(p.basis, QStringLiteral("advance"));
    EXPECT_EQ(p.step, 2);
    EXPECT_EQ(p.basedOnSessionId, 41);
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -14.7);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 14.9);
    EXPECT_DOUBLE_EQ(p.settings.speedDegPerS, 7);
    EXPECT_EQ(p.steps, 2 + 5);  // 14.9 -> 35 needs ceil(20.1 / 5) = 5
    // A reach beyond the accepted range (overshoot) counts as the accepted range, no more.
    const PlanProposal over =
        proposeNextSession(plan(), prescription(), completed(1, {-10, 10, 5}, -10.8, 10.6));
    EXPECT_DOUBLE_EQ(over.settings.lowerDeg, -15);
    EXPECT_DOUBLE_EQ(over.settings.upperDeg, 15);
}

TEST(PlanRule, TheProposalStopsAtTheGoalAndThePrescription) {
    // Lower end: -22 - 5 would pass the goal -25; upper: 33 + 5 would pass the goal 35.
    PlanProposal p =
        proposeNextSession(plan(), prescription(), completed(4, {-22, 33, 9}, -22, 33));
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -25);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 35);
    EXPECT_DOUBLE_EQ(p.settings.speedDegPerS, 10);
    EXPECT_EQ(p.basis, QStringLiteral("advance"));
    EXPECT_EQ(p.step, 5);
    EXPECT_EQ(p.steps, 5) << "the goal is reached with this step";
    // At the goal: repeated, the step stays.
    p = proposeNextSession(plan(), prescription(), completed(5, {-25, 35, 10}, -25, 35));
    EXPECT_EQ(p.basis, QStringLiteral("goal"));
    EXPECT_EQ(p.step, 5);
    EXPECT_EQ(p.steps, 5);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 35);
    // A prescription narrower than the goal (a newer prescription is not the plan's, but the
    // rule never leaves the one it is given): clamped to it.
    Prescription narrow = prescription();
    narrow.lowerDeg = -20;
    narrow.upperDeg = 30;
    narrow.maxSpeedDegPerS = 8;
    p = proposeNextSession(plan(), narrow, completed(4, {-18, 28, 7}, -18, 28));
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -20);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 30);
    EXPECT_DOUBLE_EQ(p.settings.speedDegPerS, 8);
    // Accepted settings wider than the goal (the therapist's change) come back to the goal.
    p = proposeNextSession(plan(), prescription(), completed(5, {-28, 35, 10}, -28, 35));
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -25);
}

TEST(PlanRule, ReverseOnLoadPatientStopOrAnUnfinishedSessionHoldsTheLastSettings) {
    const PlanSettings accepted{-14, 15, 7};
    PlanSessionResult last = completed(2, accepted, -13.9, 14.8);
    last.reverseOnLoadCount = 2;
    PlanProposal p = proposeNextSession(plan(), prescription(), last);
    EXPECT_EQ(p.basis, QStringLiteral("hold"));
    EXPECT_EQ(p.holdReasons, QStringList{"reverse_on_load"});
    EXPECT_EQ(p.step, 2);
    EXPECT_TRUE(p.settings.sameAs(accepted));
    EXPECT_EQ(p.steps, 2 + remainingPlanSteps(plan(), accepted));

    last = completed(2, accepted, -13.9, 14.8);
    last.patientStops = 1;
    last.status = SessionStatus::Stopped;
    p = proposeNextSession(plan(), prescription(), last);
    EXPECT_EQ(p.basis, QStringLiteral("hold"));
    EXPECT_EQ(p.holdReasons, QStringList({"patient_stop", "not_completed"}));

    for (SessionStatus status :
         {SessionStatus::Aborted, SessionStatus::Interrupted, SessionStatus::Stopped}) {
        last = completed(2, accepted, -13.9, 14.8);
        last.status = status;
        p = proposeNextSession(plan(), prescription(), last);
        EXPECT_EQ(p.holdReasons, QStringList{"not_completed"})
            << sessionStatusName(status).toStdString();
        EXPECT_TRUE(p.settings.sameAs(accepted));
    }
    // An aborted session that never ran (no angles recorded) holds as well.
    last = completed(2, accepted, 0, 0);
    last.reachedKnown = false;
    last.status = SessionStatus::Aborted;
    EXPECT_EQ(proposeNextSession(plan(), prescription(), last).basis, QStringLiteral("hold"));
}

TEST(PlanRule, APlanThatDoesNotHoldProgressesAnyway) {
    TherapyPlan noHold = plan();
    noHold.holdOnReverseOnLoad = false;
    noHold.holdOnPatientStop = false;
    noHold.holdOnIncomplete = false;
    PlanSessionResult last = completed(2, {-14, 15, 7}, -14, 15);
    last.reverseOnLoadCount = 1;
    last.patientStops = 1;
    last.status = SessionStatus::Stopped;
    const PlanProposal p = proposeNextSession(noHold, prescription(), last);
    EXPECT_EQ(p.basis, QStringLiteral("advance"));
    EXPECT_EQ(p.step, 3);
    EXPECT_DOUBLE_EQ(p.settings.lowerDeg, -19);
    EXPECT_DOUBLE_EQ(p.settings.upperDeg, 20);
    EXPECT_DOUBLE_EQ(p.settings.speedDegPerS, 9);
}

TEST(PlanRule, TheLastSessionIsTheNewestFinishedOneOfThisPlan) {
    auto record = [](qint64 id, qint64 planId, SessionStatus status, int minutes) {
        SessionRecord s;
        s.id = id;
        s.status = status;
        s.startedAt = QDateTime(QDate(2026, 12, 1), QTime(9, minutes), Qt::UTC);
        if (planId != 0) {
            SessionPlanStep step;
            step.proposal.planId = planId;
            step.proposal.step = static_cast<int>(id);
            step.accepted = {-10, 10, 5};
            s.planStep = step;
        }
        s.metrics = QJsonObject{{"min_angle_deg", -9.5}, {"max_angle_deg", 9.5}};
        return s;
    };
    const std::vector<SessionRecord> sessions{
        record(1, 3, SessionStatus::Completed, 0),  record(2, 3, SessionStatus::Stopped, 10),
        record(3, 0, SessionStatus::Completed, 20),  // no plan
        record(4, 9, SessionStatus::Completed, 30),  // another plan
        record(5, 3, SessionStatus::Running, 40),    // still running elsewhere
    };
    const auto last = lastPlanSession(sessions, 3);
    ASSERT_TRUE(last);
    EXPECT_EQ(last->sessionId, 2);
    EXPECT_EQ(last->status, SessionStatus::Stopped);
    EXPECT_TRUE(last->reachedKnown);
    EXPECT_DOUBLE_EQ(last->minAngleDeg, -9.5);
    EXPECT_FALSE(lastPlanSession(sessions, 77));
}

TEST(PlanRule, ThePlanStepRoundTripsThroughItsJson) {
    SessionPlanStep step;
    step.proposal = proposeNextSession(plan(), prescription(), completed(2, {-14, 15, 7}, -14, 15));
    step.accepted = {-12, 15, 7};
    const QJsonObject json = step.toJson();
    EXPECT_TRUE(json.value("changed").toBool());
    const std::optional<SessionPlanStep> back = SessionPlanStep::fromJson(json);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->proposal.planId, 3);
    EXPECT_EQ(back->proposal.step, 3);
    EXPECT_EQ(back->proposal.basis, QStringLiteral("advance"));
    EXPECT_EQ(back->proposal.basedOnSessionId, 42);
    EXPECT_TRUE(back->proposal.settings.sameAs(step.proposal.settings));
    EXPECT_TRUE(back->accepted.sameAs(step.accepted));
    EXPECT_FALSE(SessionPlanStep::fromJson(QJsonObject{}));
    EXPECT_FALSE(SessionPlanStep::fromJson(QJsonObject{{"plan_id", 3}}));
}

// --- softcpm-cli ----------------------------------------------------------------------------

using test_support::CliRun;
using test_support::kLockStepSessionScenario;

CliRun cli(const QStringList& args, const QString& password = QString(),
           const QString& newPassword = QString()) {
    return test_support::runCli(args, password, newPassword);
}

const QString kAdmin = QStringLiteral("admin-secret-1");
const QString kTherapist = QStringLiteral("therapist-secret-2");

TEST(PlanCli, SetShowProposeAndASessionThatRecordsItsStep) {
    app();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("records.sqlite"));
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "admin", "--name", "Ada", "--role",
                   "administrator"},
                  QString(), kAdmin)
                  .exitCode,
              0);
    ASSERT_EQ(cli({"user", "add", "--db", db, "--login", "tina", "--name", "Tina", "--role",
                   "therapist", "--as", "admin"},
                  kAdmin, kTherapist)
                  .exitCode,
              0);
    const CliRun patient =
        cli({"patient",         "add",  "--db",        db,     "--as",      "tina",
             "--record-number", "K-1",  "--name",      "Karl", "--born",    "1960-04-01",
             "--joint",         "knee", "--side",      "left", "--lower",   "-30",
             "--upper",         "30",   "--max-speed", "10",   "--minutes", "30"},
            kTherapist);
    ASSERT_EQ(patient.exitCode, 0) << patient.all().toStdString();
    const QStringList base{"plan",          "set", "--db",          db,   "--as",          "tina",
                           "--patient",     "K-1", "--start-lower", "-5", "--start-upper", "5",
                           "--start-speed", "4",   "--goal-upper",  "30", "--goal-speed",  "8",
                           "--range-step",  "5",   "--speed-step",  "2"};
    // Outside the prescription: refused with the field and the limit, exit 2, nothing stored.
    CliRun r = cli(base + QStringList{"--goal-lower", "-35"}, kTherapist);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(
        r.err.contains("Goal lower angle must be at least -30 °, the prescription's "
                       "lower limit (got -35 °)"))
        << r.all().toStdString();
    // Out of the option's own range: exit 2 before the database is opened.
    r = cli(base + QStringList{"--goal-lower", "-50"}, kTherapist);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--goal-lower: '-50' is outside the allowed range -40 .. 40 deg"))
        << r.all().toStdString();
    r = cli({"plan", "show", "--db", db, "--as", "tina", "--patient", "K-1"}, kTherapist);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains("has no plan")) << r.all().toStdString();
    // No password on the command line: it comes from the environment.
    r = cli(base + QStringList{"--goal-lower", "-20"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("SOFTCPM_PASSWORD")) << r.all().toStdString();

    r = cli(base + QStringList{"--goal-lower", "-20"}, kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    r = cli({"plan", "propose", "--db", db, "--as", "tina", "--patient", "K-1"}, kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    // 5 -> 30 at 5 deg a session: 5 more after the first.
    EXPECT_TRUE(r.out.contains("step 1 of 6 (first): -5.0 .. 5.0 deg, 4.0 deg/s"))
        << r.out.toStdString();

    const QString scenario = dir.filePath(QStringLiteral("scenario.json"));
    {
        QFile f(scenario);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(kLockStepSessionScenario);
    }
    r = cli({"session", "--device", "sim", "--scenario", scenario, "--db", db, "--user", "tina",
             "--patient", "K-1"},
            kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(
        r.out.contains("plan step 1 of 6 (first): proposed -5.0 .. 5.0 deg, 4.0 deg/s; "
                       "accepted"))
        << r.out.toStdString();
    const QRegularExpression idPattern(QStringLiteral("recording as session (\\d+)"));
    const qint64 first = idPattern.match(r.out).captured(1).toLongLong();
    ASSERT_GT(first, 0);
    {
        auto records = Database::open(DatabaseLocation::parse(db));
        RecordStore store(*records);
        const std::optional<SessionRecord> s = store.session(first);
        ASSERT_TRUE(s && s->planStep);
        EXPECT_EQ(s->planStep->proposal.step, 1);
        EXPECT_FALSE(s->planStep->changed());
        EXPECT_DOUBLE_EQ(s->cpmSettings.value("lower_deg").toDouble(), -5.0)
            << "the proposal replaced the scenario's range";
        EXPECT_DOUBLE_EQ(s->cpmSettings.value("speed_deg_per_s").toDouble(), 4.0);
        EXPECT_EQ(s->status, SessionStatus::Completed);
    }
    // The next proposal comes from what that session reached.
    r = cli({"plan", "propose", "--db", db, "--as", "tina", "--patient", "K-1"}, kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("step 2 of ")) &&
                r.out.contains(QStringLiteral("(advance, from session %1)").arg(first)))
        << r.out.toStdString();
    // --plan scenario: the scenario's range and speed, recorded as a change from the proposal.
    r = cli({"session", "--device", "sim", "--scenario", scenario, "--db", db, "--user", "tina",
             "--patient", "K-1", "--plan", "scenario"},
            kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const qint64 second = idPattern.match(r.out).captured(1).toLongLong();
    r = cli({"plan", "show", "--db", db, "--as", "tina", "--patient", "K-1"}, kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains("goal: -20.0 .. 30.0 deg, 8.0 deg/s")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(
        QStringLiteral("\n%1\t1\t6\tfirst\t-5.0\t5.0\t4.0\t-5.0\t5.0\t4.0\t").arg(first)))
        << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("\n%1\t2\t").arg(second)) &&
                r.out.contains("\t0.0\t10.0\t10.0\t"))
        << "the second session ran the scenario's 0..10 deg at 10 deg/s: " << r.out.toStdString();
    {
        auto records = Database::open(DatabaseLocation::parse(db));
        RecordStore store(*records);
        const std::optional<SessionRecord> s = store.session(second);
        ASSERT_TRUE(s && s->planStep);
        EXPECT_TRUE(s->planStep->changed());
    }
    // The export's session.json (and so the HDF5 file's attributes) says which step it was.
    const QString exported = dir.filePath(QStringLiteral("export"));
    r = cli({"export", "--db", db, "--user", "tina", "--session", QString::number(second), "--out",
             exported, "--no-pdf"},
            kTherapist);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    {
        QFile f(QDir(exported).filePath(QStringLiteral("session.json")));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        const QJsonObject step =
            QJsonDocument::fromJson(f.readAll()).object().value("plan_step").toObject();
        EXPECT_EQ(step.value("step").toInt(), 2);
        EXPECT_EQ(step.value("steps").toInt(), 6);
        EXPECT_TRUE(step.value("changed").toBool());
        EXPECT_DOUBLE_EQ(step.value("accepted").toObject().value("upper_deg").toDouble(), 10.0);
        EXPECT_EQ(step.value("basis").toString(), QStringLiteral("advance"));
        EXPECT_EQ(static_cast<qint64>(step.value("based_on_session").toDouble()), first);
    }
    r = cli({"session", "--device", "sim", "--scenario", scenario, "--db", db, "--user", "tina",
             "--patient", "K-1", "--plan", "maybe"},
            kTherapist);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--plan: 'maybe' must be accept")) << r.all().toStdString();
}

}  // namespace
}  // namespace softcpm
