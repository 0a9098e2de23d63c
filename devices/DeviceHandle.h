#pragma once
/// @file DeviceHandle.h
/// What code above the engine (the GUI, the factories that build its rigs) holds of a joint
/// device: its name and its lifecycle, never read(), readRaw() or write(). Only a ControlEngine
/// built on the handle reaches the device, so the valves are driven from the 1 kHz thread
/// under the safety supervisor and from nowhere else (tests/test_gui_engineer.cpp checks at
/// compile time that a handle, and what the RigFactory hands out, cannot read or write).
/// Training faults and torques reach the device through the engine's command channel.
///
/// The handle enforces the lifecycle: Unconfigured -configure-> Configured -activate-> Active
/// -deactivate-> Configured -cleanup-> Unconfigured; a failed configure or activate leaves
/// Error (with the device's reason) until cleanup(). An engine is built only on an Active
/// handle.

#include <cstdint>
#include <memory>
#include <string>

#include "devices/FaultInjectingDevice.h"
#include "devices/JointDevice.h"

namespace softcpm {

class ControlEngine;

enum class DeviceLifecycle : std::uint8_t { Unconfigured, Configured, Active, Error };

class DeviceHandle {
public:
    /// Takes ownership of @p device (not yet configured). The engine sees it wrapped in a
    /// FaultInjectingDevice, which stays transparent until a training fault is armed. Off the
    /// loop.
    explicit DeviceHandle(std::unique_ptr<JointDevice> device);
    ~DeviceHandle();  ///< deactivates and cleans up what is still open
    DeviceHandle(const DeviceHandle&) = delete;
    DeviceHandle& operator=(const DeviceHandle&) = delete;

    /// As JointDevice::name(), isSimulation(). Any thread.
    std::string name() const { return m_device->name(); }
    bool isSimulation() const noexcept { return m_device->isSimulation(); }
    /// True for a lock-step simulator (the caller may then step the engine itself). Any thread.
    bool advancesPerWrite() noexcept;

    /// The lifecycle. Each step is refused (false, @p error says why) out of order; a device
    /// failure leaves Error with the device's reason. Off the loop, never while an engine runs
    /// on the handle (configure and activate may take a second on a network device: the
    /// session host calls them on a worker thread).
    bool configure(std::string* error);
    bool activate(std::string* error);
    void deactivate() noexcept;  ///< Active -> Configured (the device's safe outputs)
    void cleanup() noexcept;     ///< anything -> Unconfigured (deactivates first)
    DeviceLifecycle lifecycle() const noexcept { return m_lifecycle; }
    /// Why the last step failed (Error), empty otherwise.
    const std::string& error() const noexcept { return m_error; }

private:
    friend class ControlEngine;  // the one place that reads and writes
    bool fail(std::string reason, std::string* error);

    std::unique_ptr<JointDevice> m_device;
    FaultInjectingDevice m_engineSide;
    DeviceLifecycle m_lifecycle = DeviceLifecycle::Unconfigured;
    std::string m_error;
};

}  // namespace softcpm
