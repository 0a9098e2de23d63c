#pragma once
/// @file IdentificationRun.h
/// One identification run on a joint device: the IdentificationController driven by the
/// ControlEngine under the SafetySupervisor, inside a CPM session that only provides checks,
/// the approach to the first angle and the finishing ramp. Lock-step on a simulated joint,
/// the real-time thread on hardware. Any fault ends in the session's safe state and the run
/// reports it; only a completed run is passed to the estimators.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/Identification.h"
#include "core/IdentificationPlan.h"
#include "core/SafetySupervisor.h"
#include "core/SafetyTypes.h"
#include "devices/JointDevice.h"

namespace softcpm {

/// What a run needs besides the device.
struct IdentificationRunConfig {
    IdentificationPlanConfig plan;
    double nominalPressureBar = 2.94;
    double supplyPressureBar = 5.88;
    double machineLimitDeg = 40.0;  ///< the machine's rated range is +/- this
    double restAngleDeg = 0.0;      ///< where the run starts and ends
    double periodS = 0.001;
    /// Device-related limits (timeouts, error counts); range and pressure limits are set from
    /// the fields above.
    SupervisorLimits supervisor;
    IdentificationCriteria criteria;
};

/// How a run ended.
enum class IdentificationStatus {
    Identified,  ///< the fits met the criteria: the model may be stored
    Refused,     ///< the run completed but a fit was below its quality; nothing to store
    Fault,       ///< the supervisor (or the device) stopped it: safe state, nothing to store
    Cancelled,   ///< the user stopped it; the session finished normally, nothing to store
};

struct IdentificationRunOutcome {
    IdentificationStatus status = IdentificationStatus::Fault;
    std::string message;  ///< in words: the refusal, the fault and its values, or "cancelled"
    IdentificationResult result;
    IdentificationRecord record;
    double machineTimeS = 0.0;  ///< engine time of the whole run, checks to ramp-down
    std::vector<SessionEvent> events;
};

/// Empty when @p config may run, else why not: every plan angle must lie inside the machine's
/// range with 2 deg to spare, the plan must be valid, p0 inside (0, supply). Any thread.
std::string checkIdentificationRun(const IdentificationRunConfig& config);

/// Runs the plan on @p device (configured and activated; left active). @p progress (may be
/// empty) is called from the calling thread with 0..1; @p cancel (may be null) stops the run
/// gracefully. Throws std::invalid_argument when checkIdentificationRun() refuses. Off the loop.
IdentificationRunOutcome runIdentification(JointDevice& device,
                                           const IdentificationRunConfig& config,
                                           const std::function<void(double)>& progress = {},
                                           const std::atomic<bool>* cancel = nullptr);

/// "identified", "refused", "fault", "cancelled". Any thread.
const char* identificationStatusName(IdentificationStatus status) noexcept;

}  // namespace softcpm
