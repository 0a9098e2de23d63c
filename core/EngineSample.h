#pragma once
/// @file EngineSample.h
/// What the control engine publishes per tick: the loop's sample, the session state and the
/// controller's internals. Below devices so that every consumer (the records, the plots, the
/// report) can read it without depending on the engine. Plain data, any thread.

#include <array>
#include <cstdint>

#include "core/ControlTypes.h"
#include "core/SafetyTypes.h"

namespace softcpm {

/// Everything recorded about one tick. Angles deg, pressures bar, torque N*m.
struct ClosedLoopSample {
    double timeS = 0.0;
    double referenceDeg = 0.0;
    double referenceVelocityDegPerS = 0.0;
    double angleDeg = 0.0;      ///< measured
    double trueAngleDeg = 0.0;  ///< simulator ground truth (NaN on hardware)
    double errorDeg = 0.0;      ///< measured angle - reference
    double pressureABar = 0.0;  ///< measured
    double pressureBBar = 0.0;
    double commandABar = 0.0;  ///< valve commands sent
    double commandBBar = 0.0;
    double controlBar = 0.0;  ///< dp
    double slidingVariable = 0.0;
    double fHat = 0.0;
    double fuzzyTerm = 0.0;
    double disturbanceNm = 0.0;
    bool saturated = false;
};

/// Controller internals of one tick, for the engineer's live view (zero while the controller is
/// not active). Floats: the GUI draws them, nothing computes with them.
struct ControllerInternals {
    double boundaryLayer = 0.0;                       ///< phi, same unit as s
    double robustTerm = 0.0;                          ///< eta*sat(s/phi), deg/s^2
    std::array<float, kFuzzySetCount> activations{};  ///< xi(s)
    std::array<float, kFuzzySetCount> consequents{};  ///< C
};

/// One published tick. The sequence number lets every consumer count what it missed.
struct EngineSample {
    std::uint64_t sequence = 0;
    ClosedLoopSample loop;
    SessionState state = SessionState::Idle;
    bool controllerActive = false;
    double loadTorqueNm = 0.0;
    double wakeLatencyUs = 0.0;  ///< how late the tick started after its deadline
    double computeUs = 0.0;      ///< time from wake-up to the end of the tick's work
    int cyclesDone = 0;
    ControllerInternals internals;
};

}  // namespace softcpm
