#include "ui/records/TherapyPlan.h"

#include <QCoreApplication>
#include <QJsonValue>
#include <algorithm>
#include <cmath>

#include "core/CpmSession.h"

namespace softcpm {

namespace {

QString num(double value) { return QString::number(value, 'g', 15); }

void requireWithin(const QString& field, double value, double low, double high,
                   const QString& unit) {
    if (!std::isfinite(value) || value < low || value > high) {
        throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                        "%1 must be between %2 and %3 %4 (got %5).")
                                .arg(field, num(low), num(high), unit, num(value)));
    }
}

void requireAtLeast(const QString& field, double value, const QString& limitName, double limit,
                    const QString& unit) {
    if (value < limit - 1e-9) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records", "%1 must be at least %2 %3, %4 (got %5 %3).")
                                .arg(field, num(limit), unit, limitName, num(value)));
    }
}

void requireAtMost(const QString& field, double value, const QString& limitName, double limit,
                   const QString& unit) {
    if (value > limit + 1e-9) {
        throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                        "%1 must be at most %2 %3, %4 (got %5 %3).")
                                .arg(field, num(limit), unit, limitName, num(value)));
    }
}

double round1(double value) { return std::round(value * 10.0) / 10.0; }

/// Inside the goal and the prescription, rounded to 0.1.
PlanSettings clamped(const TherapyPlan& plan, const Prescription& rx, PlanSettings s) {
    const double lowest = std::max(plan.goalLowerDeg, rx.lowerDeg);
    const double highest = std::min(plan.goalUpperDeg, rx.upperDeg);
    const double fastest = std::min(plan.goalSpeedDegPerS, rx.maxSpeedDegPerS);
    s.lowerDeg = std::clamp(round1(s.lowerDeg), lowest, highest);
    s.upperDeg = std::clamp(round1(s.upperDeg), lowest, highest);
    s.speedDegPerS = std::clamp(round1(s.speedDegPerS), 0.5, std::max(0.5, fastest));
    return s;
}

}  // namespace

void validateTherapyPlan(const TherapyPlan& p, const Prescription& rx) {
    const QString deg = QStringLiteral("°");
    const QString degPerS = QStringLiteral("°/s");
    const QString startLower = QCoreApplication::translate("softcpm::Records", "Start lower angle");
    const QString startUpper = QCoreApplication::translate("softcpm::Records", "Start upper angle");
    const QString startSpeed = QCoreApplication::translate("softcpm::Records", "Start speed");
    const QString goalLower = QCoreApplication::translate("softcpm::Records", "Goal lower angle");
    const QString goalUpper = QCoreApplication::translate("softcpm::Records", "Goal upper angle");
    const QString goalSpeed = QCoreApplication::translate("softcpm::Records", "Goal speed");
    const QString rangeStep = QCoreApplication::translate("softcpm::Records", "Range step");
    const QString speedStep = QCoreApplication::translate("softcpm::Records", "Speed step");
    const double machine = CpmSession::kMaxMachineLimitDeg;
    requireWithin(startLower, p.startLowerDeg, -machine, machine, deg);
    requireWithin(startUpper, p.startUpperDeg, -machine, machine, deg);
    requireWithin(goalLower, p.goalLowerDeg, -machine, machine, deg);
    requireWithin(goalUpper, p.goalUpperDeg, -machine, machine, deg);
    requireWithin(startSpeed, p.startSpeedDegPerS, 0.5, 60.0, degPerS);
    requireWithin(goalSpeed, p.goalSpeedDegPerS, 0.5, 60.0, degPerS);
    requireWithin(rangeStep, p.rangeStepDeg, 0.0, 20.0, deg);
    requireWithin(speedStep, p.speedStepDegPerS, 0.0, 20.0, degPerS);
    // The goal inside the prescription.
    requireAtLeast(
        goalLower, p.goalLowerDeg,
        QCoreApplication::translate("softcpm::Records", "the prescription's lower limit"),
        rx.lowerDeg, deg);
    requireAtMost(goalUpper, p.goalUpperDeg,
                  QCoreApplication::translate("softcpm::Records", "the prescription's upper limit"),
                  rx.upperDeg, deg);
    requireAtMost(
        goalSpeed, p.goalSpeedDegPerS,
        QCoreApplication::translate("softcpm::Records", "the prescription's maximum speed"),
        rx.maxSpeedDegPerS, degPerS);
    // The start inside the goal (and so inside the prescription).
    requireAtLeast(startLower, p.startLowerDeg,
                   QCoreApplication::translate("softcpm::Records", "the goal lower angle"),
                   p.goalLowerDeg, deg);
    requireAtMost(startUpper, p.startUpperDeg,
                  QCoreApplication::translate("softcpm::Records", "the goal upper angle"),
                  p.goalUpperDeg, deg);
    requireAtMost(startSpeed, p.startSpeedDegPerS,
                  QCoreApplication::translate("softcpm::Records", "the goal speed"),
                  p.goalSpeedDegPerS, degPerS);
    if (p.startUpperDeg < p.startLowerDeg + CpmSession::kMinSpanDeg) {
        throw InvalidRecord(
            QCoreApplication::translate(
                "softcpm::Records",
                "Start upper angle must be at least %1 ° above the start lower "
                "angle (lower %2 °, upper %3 °).")
                .arg(num(CpmSession::kMinSpanDeg), num(p.startLowerDeg), num(p.startUpperDeg)));
    }
    const bool rangeToGo =
        p.startLowerDeg > p.goalLowerDeg + 1e-9 || p.startUpperDeg < p.goalUpperDeg - 1e-9;
    if (rangeToGo && p.rangeStepDeg <= 0.0) {
        throw InvalidRecord(QCoreApplication::translate(
            "softcpm::Records",
            "Range step must be more than 0 ° when the goal range is wider "
            "than the start range."));
    }
    if (p.startSpeedDegPerS < p.goalSpeedDegPerS - 1e-9 && p.speedStepDegPerS <= 0.0) {
        throw InvalidRecord(QCoreApplication::translate(
            "softcpm::Records",
            "Speed step must be more than 0 °/s when the goal speed is above "
            "the start speed."));
    }
}

int remainingPlanSteps(const TherapyPlan& plan, const PlanSettings& s) {
    int n = 0;
    auto need = [&](double gap, double step) {
        if (step > 0.0 && gap > 1e-6) {
            n = std::max(n, static_cast<int>(std::ceil(gap / step - 1e-6)));
        }
    };
    need(std::max(s.lowerDeg - plan.goalLowerDeg, plan.goalUpperDeg - s.upperDeg),
         plan.rangeStepDeg);
    need(plan.goalSpeedDegPerS - s.speedDegPerS, plan.speedStepDegPerS);
    return n;
}

PlanProposal proposeNextSession(const TherapyPlan& plan, const Prescription& rx,
                                const std::optional<PlanSessionResult>& last) {
    PlanProposal p;
    p.planId = plan.id;
    if (!last) {
        p.basis = QStringLiteral("first");
        p.step = 1;
        p.settings = clamped(
            plan, rx, PlanSettings{plan.startLowerDeg, plan.startUpperDeg, plan.startSpeedDegPerS});
        p.steps = p.step + remainingPlanSteps(plan, p.settings);
        return p;
    }
    p.basedOnSessionId = last->sessionId;
    if (plan.holdOnReverseOnLoad && last->reverseOnLoadCount > 0)
        p.holdReasons << QStringLiteral("reverse_on_load");
    if (plan.holdOnPatientStop && last->patientStops > 0)
        p.holdReasons << QStringLiteral("patient_stop");
    if (plan.holdOnIncomplete && last->status != SessionStatus::Completed)
        p.holdReasons << QStringLiteral("not_completed");
    const PlanSettings repeat = clamped(plan, rx, last->accepted);
    if (!p.holdReasons.isEmpty()) {
        p.basis = QStringLiteral("hold");
        p.step = std::max(1, last->step);
        p.settings = repeat;
        p.steps = p.step + remainingPlanSteps(plan, p.settings);
        return p;
    }
    const PlanSettings& a = last->accepted;
    double baseLower = a.lowerDeg;
    double baseUpper = a.upperDeg;
    if (last->reachedKnown) {
        baseLower = std::clamp(last->minAngleDeg, a.lowerDeg, a.upperDeg);
        baseUpper = std::clamp(last->maxAngleDeg, a.lowerDeg, a.upperDeg);
    }
    PlanSettings next{round1(baseLower) - plan.rangeStepDeg, round1(baseUpper) + plan.rangeStepDeg,
                      a.speedDegPerS + plan.speedStepDegPerS};
    next = clamped(plan, rx, next);
    if (next.upperDeg < next.lowerDeg + CpmSession::kMinSpanDeg) {
        // Hardly any range was reached: keep the last range rather than shrink below a span.
        next.lowerDeg = repeat.lowerDeg;
        next.upperDeg = repeat.upperDeg;
    }
    p.settings = next;
    if (next.sameAs(repeat) && remainingPlanSteps(plan, next) == 0) {
        p.basis = QStringLiteral("goal");
        p.step = std::max(1, last->step);
    } else {
        p.basis = QStringLiteral("advance");
        p.step = std::max(1, last->step) + 1;
    }
    p.steps = p.step + remainingPlanSteps(plan, p.settings);
    return p;
}

std::optional<PlanSessionResult> planSessionResult(const SessionRecord& session) {
    if (!session.planStep) return std::nullopt;
    PlanSessionResult r;
    r.sessionId = session.id;
    r.step = session.planStep->proposal.step;
    r.accepted = session.planStep->accepted;
    r.status = session.status;
    const QJsonValue minAngle = session.metrics.value(QStringLiteral("min_angle_deg"));
    const QJsonValue maxAngle = session.metrics.value(QStringLiteral("max_angle_deg"));
    r.reachedKnown = minAngle.isDouble() && maxAngle.isDouble();
    r.minAngleDeg = minAngle.toDouble();
    r.maxAngleDeg = maxAngle.toDouble();
    r.reverseOnLoadCount = session.metrics.value(QStringLiteral("reverse_on_load_count")).toInt();
    r.patientStops = session.metrics.value(QStringLiteral("patient_stops")).toInt();
    return r;
}

std::optional<PlanSessionResult> lastPlanSession(const std::vector<SessionRecord>& sessions,
                                                 qint64 planId) {
    const SessionRecord* newest = nullptr;
    for (const SessionRecord& s : sessions) {
        if (s.status == SessionStatus::Running || !s.planStep ||
            s.planStep->proposal.planId != planId) {
            continue;
        }
        if (newest == nullptr || s.startedAt > newest->startedAt ||
            (s.startedAt == newest->startedAt && s.id > newest->id)) {
            newest = &s;
        }
    }
    if (newest == nullptr) return std::nullopt;
    return planSessionResult(*newest);
}

}  // namespace softcpm
