#include "devices/ClosedLoop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

ClosedLoopStepper::ClosedLoopStepper(Controller& controller, const Trajectory& trajectory,
                                     JointDevice& device, const ClosedLoopOptions& options)
    : m_controller(controller), m_trajectory(trajectory), m_device(device), m_options(options) {
    if (!(options.samplePeriodS > 0.0)) {
        throw std::invalid_argument("sample period must be > 0");
    }
    ControllerContext context;
    context.samplePeriodS = options.samplePeriodS;
    context.referencePeriodS = trajectory.period();
    context.outputMinBar = options.mapping.minControlBar();
    context.outputMaxBar = options.mapping.maxControlBar();
    m_controller.configure(context);
}

bool ClosedLoopStepper::tick(ClosedLoopSample& sample) noexcept {
    const double t = timeS();
    JointReading reading;
    const bool readOk = m_device.read(reading);
    const ReferenceSample reference = m_trajectory.evaluate(t);

    ControlInput input;
    input.timeS = t;
    input.dtS = m_options.samplePeriodS;
    input.angleDeg = reading.angleDeg;
    input.reference = reference;
    input.pressureABar = reading.pressureABar;
    input.pressureBBar = reading.pressureBBar;
    if (m_tick == 0 && m_options.bumplessStart && readOk) {
        m_controller.presetOutput(0.5 * (reading.pressureABar - reading.pressureBBar));
    }
    const double control = readOk ? m_controller.update(input) : 0.0;
    const ValveCommand valves = m_options.mapping.toValves(control);
    const bool writeOk = readOk && m_device.write({valves.pressureABar, valves.pressureBBar});
    ++m_tick;

    const ControllerDiagnostics& diag = m_controller.diagnostics();
    sample.timeS = t;
    sample.referenceDeg = reference.positionDeg;
    sample.referenceVelocityDegPerS = reference.velocityDegPerS;
    sample.angleDeg = reading.angleDeg;
    sample.trueAngleDeg = reading.trueAngleDeg;
    sample.errorDeg = reading.angleDeg - reference.positionDeg;
    sample.pressureABar = reading.pressureABar;
    sample.pressureBBar = reading.pressureBBar;
    sample.commandABar = valves.pressureABar;
    sample.commandBBar = valves.pressureBBar;
    sample.controlBar = control;
    sample.slidingVariable = diag.slidingVariable;
    sample.fHat = diag.fHat;
    sample.fuzzyTerm = diag.fuzzyTerm;
    sample.disturbanceNm = reading.disturbanceNm;
    sample.saturated = diag.saturated;
    return writeOk;
}

ClosedLoopEnd streamClosedLoop(Controller& controller, const Trajectory& trajectory,
                               JointDevice& device, double durationS,
                               const ClosedLoopOptions& options, const ClosedLoopSampleSink& sink) {
    ClosedLoopStepper stepper(controller, trajectory, device, options);
    const auto ticks = static_cast<long long>(std::llround(durationS / options.samplePeriodS));
    ClosedLoopEnd end;
    ClosedLoopSample sample;
    for (long long k = 0; k < ticks; ++k) {
        const bool ok = stepper.tick(sample);
        ++end.sampleCount;
        const bool wanted = sink(sample);
        if (!ok) {
            end.deviceOk = false;
            end.error =
                "device read/write failed at t = " + std::to_string(k * options.samplePeriodS) +
                " s";
            break;
        }
        if (!wanted) {
            end.error = "stopped at t = " + std::to_string(k * options.samplePeriodS) + " s";
            break;
        }
    }
    return end;
}

ClosedLoopRun runClosedLoop(Controller& controller, const Trajectory& trajectory,
                            JointDevice& device, double durationS,
                            const ClosedLoopOptions& options) {
    ClosedLoopRun run;
    const auto ticks = std::llround(durationS / options.samplePeriodS);
    run.samples.reserve(static_cast<std::size_t>(std::max(0LL, static_cast<long long>(ticks))));
    const ClosedLoopEnd end = streamClosedLoop(controller, trajectory, device, durationS, options,
                                               [&run](const ClosedLoopSample& s) {
                                                   run.samples.push_back(s);
                                                   return true;
                                               });
    run.deviceOk = end.deviceOk;
    run.error = end.error;
    return run;
}

}  // namespace softcpm
