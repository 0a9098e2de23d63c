#pragma once
/// @file SimulationHooks.h
/// What only a simulated joint offers, apart from the generic JointDevice interface: its
/// lock-step clock, the training torque and a blocked joint for fault injection. Hardware devices
/// have none of it (JointDevice::simulationHooks() returns nullptr), so code that holds a
/// production device cannot reach these hooks, and the hooks cannot be mistaken for a hardware
/// feature.

namespace softcpm {

class SimulationHooks {
public:
    virtual ~SimulationHooks() = default;

    /// True when the joint's own time advances by one sample period per write() whatever the
    /// wall clock does (the lock-step simulator). Any thread.
    virtual bool advancesPerWrite() const noexcept = 0;

    /// Training mode: an extra torque (N*m, positive towards positive angles) that the
    /// simulated joint adds to its load from its next step on, until set to 0. The control
    /// engine calls it when it applies a training command. Control thread.
    virtual void setTrainingTorqueNm(double torqueNm) noexcept = 0;

    /// Fault injection: the simulated joint blocked mechanically where it is, from its next
    /// step on, until cleared. Any thread (an atomic store).
    virtual void setJointBlocked(bool blocked) noexcept = 0;
};

}  // namespace softcpm
