#pragma once
/// @file TherapyPlan.h
/// The rule of a therapy plan: which range and speed the next session of a course gets, from
/// the last session's recorded results (range actually reached, reverse-on-load events,
/// patient stops, status), always inside the plan's goal and the prescription; and the check
/// that a plan fits its prescription. No database here (RecordStore stores plans and calls
/// these). Any thread (values only).
///
/// The rule, per session:
/// - no session of this plan yet: the plan's start settings (step 1, basis "first");
/// - the last session of the plan had a reverse-on-load event, a patient stop, or did not
///   complete (each when the plan says to hold for it): the last session's accepted settings
///   again, same step (basis "hold", the reasons listed);
/// - otherwise each end of the range moves rangeStepDeg outwards from the range actually
///   reached (taken inside the last session's accepted range), and the speed rises
///   speedStepDegPerS from the last accepted speed, neither past the goal nor the
///   prescription; rounded to 0.1 (basis "advance", step + 1). When nothing is left to
///   progress the goal settings are repeated (basis "goal", same step).
/// The number of steps is this step plus the sessions still needed from its settings to the
/// goal at full steps.

#include <optional>
#include <vector>

#include "ui/records/RecordTypes.h"

namespace softcpm {

/// What the rule needs from the last session of a plan, from its record.
struct PlanSessionResult {
    qint64 sessionId = 0;
    int step = 1;           ///< the plan step that session was
    PlanSettings accepted;  ///< the settings it ran with
    SessionStatus status = SessionStatus::Completed;
    bool reachedKnown = false;  ///< false when the session never ran (no angles recorded)
    double minAngleDeg = 0.0;   ///< smallest angle while Running
    double maxAngleDeg = 0.0;   ///< largest angle while Running
    int reverseOnLoadCount = 0;
    int patientStops = 0;
};

/// Throws InvalidRecord unless @p plan fits @p prescription: the message names the field and
/// the limit it would leave (e.g. "Goal lower angle must be at least -30 °, the
/// prescription's lower limit (got -35 °)."). Any thread.
void validateTherapyPlan(const TherapyPlan& plan, const Prescription& prescription);

/// The proposal for the next session (see the file comment). @p last: the plan's last
/// finished session, nullopt for the first. Any thread.
PlanProposal proposeNextSession(const TherapyPlan& plan, const Prescription& prescription,
                                const std::optional<PlanSessionResult>& last);

/// Sessions still needed from @p settings to the plan's goal at full steps (0 at the goal).
int remainingPlanSteps(const TherapyPlan& plan, const PlanSettings& settings);

/// The result of a recorded session of a plan, or nullopt when it has no plan step.
std::optional<PlanSessionResult> planSessionResult(const SessionRecord& session);

/// The newest finished (not running) session of @p planId among @p sessions (any order), or
/// nullopt.
std::optional<PlanSessionResult> lastPlanSession(const std::vector<SessionRecord>& sessions,
                                                 qint64 planId);

}  // namespace softcpm
